// gs-stats: every statistic of the paper for a catalog and its shuffled null model.
#include <malloc.h>

#include <iostream>
#include <optional>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/random.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "io/table.hpp"
#include "seismic/catalog_file.hpp"
#include "seismic/stats_report.hpp"

// The random stream of the generated whole-event members, apart from the bootstrap's.
constexpr std::uint64_t kWholeEventStream = 0x77686f6c65ULL;  // "whole"

int main(int argc, char** argv) {
  // Every pass allocates and frees member-sized buffers (megabytes, a few dozen per member);
  // glibc would hand each back to the kernel and fault it in afresh (a fifth of the CPU time
  // at 1e6 events). Keep freed memory for the next member instead: peak RSS is unchanged.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  gs::cli::Tool tool("gs-stats",
                     "Statistics of an avalanche catalog against its shuffled ensemble: P(S) with "
                     "the MLE exponent beta (KS-chosen x_min, bootstrap error) and the GR b-value; "
                     "T vs S (gamma); rescaled P(tau), P(tau_w) per S_c; the ratio test; c(n); "
                     "aftershock productivity (alpha, F/(1-F)), Omori rates (p) and Bath's ratio. "
                     "Writes a granseis.stats file, one text table per statistic and a summary "
                     "of every fitted number with its error and range.");
  std::string in, shuffles_path, out, tables;
  gs::seismic::StatsOptions o;
  std::uint64_t seed = 1;
  auto& app = tool.app();
  tool.add_input(in, "granseis.catalog file");
  tool.add_output(out, "granseis.stats file to write");
  tool.add_seed(seed);
  app.add_option("--shuffles", shuffles_path, "granseis.shuffles file (the null model)");
  app.add_option("--tables", tables, "directory for the text tables and summary.txt");
  tool.declare("--shuffles", gs::cli::PathRole::input, shuffles_path);
  tool.declare("--tables", gs::cli::PathRole::output_dir, tables);
  tool.declare("--tables", gs::cli::PathRole::output, [&] {
    std::vector<std::string> files;
    if (!tables.empty())
      for (const char* name : gs::seismic::stats_table_names()) files.push_back(tables + "/" + name + ".txt");
    if (!tables.empty()) files.push_back(tables + "/summary.txt");
    return files;
  });
  app.add_option("--s-c", o.s_c, "size thresholds S_c [J]; the first is the primary one")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--bins-per-decade", o.bins_per_decade, "log bins per decade")->check(CLI::Range(1ul, 100ul))->capture_default_str();
  app.add_option("--bootstrap", o.powerlaw.bootstrap, "bootstrap resamples for beta")->check(CLI::Range(0ul, 100000ul))->capture_default_str();
  app.add_option("--min-tail", o.powerlaw.min_tail, "fewest events above a candidate x_min")->check(CLI::Range(2ul, 100000000ul))->capture_default_str();
  app.add_option("--c0", o.c0, "magnitude m = c0 log10 S - c1")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--max-lag", o.max_lag, "c(n) for n = -N..N")->check(CLI::Range(0, 1000))->capture_default_str();
  app.add_option("--gamma-fit-lo", o.duration.fit_lo, "T vs S fit range, lower S [J]")->check(gs::cli::finite_range(0, 1e300))->capture_default_str();
  app.add_option("--gamma-fit-hi", o.duration.fit_hi, "T vs S fit range, upper S [J]")->check(gs::cli::not_nan())->capture_default_str();
  app.add_option("--tau-fit-lo", o.interevent.fit_lo, "P(tau/mean) fit range, lower")->check(gs::cli::finite_range(0, 1e300))->capture_default_str();
  app.add_option("--tau-fit-hi", o.interevent.fit_hi, "P(tau/mean) fit range, upper")->check(gs::cli::not_nan())->capture_default_str();
  app.add_option("--alpha-fit-lo", o.productivity.fit_lo, "productivity fit range, lower S_ms [J]")->check(gs::cli::finite_range(0, 1e300))->capture_default_str();
  app.add_option("--alpha-fit-hi", o.productivity.fit_hi, "productivity fit range, upper S_ms [J]")->check(gs::cli::not_nan())->capture_default_str();
  app.add_option("--p-fit-lo", o.omori.fit_lo, "Omori fit range, lower delay [s]")->check(gs::cli::finite_range(0, 1e300))->capture_default_str();
  app.add_option("--p-fit-hi", o.omori.fit_hi, "Omori fit range, upper delay [s]")->check(gs::cli::not_nan())->capture_default_str();
  app.add_option("--ratio-bins", o.ratio.bins, "bins of P(R) on (0,1)")->check(CLI::Range(2ul, 1000ul))->capture_default_str();
  app.add_option("--whole-event-shuffles", o.whole_event_members,
                 "whole-event shuffles for the side-by-side tests when --shuffles holds the paper's (0: as many)")
      ->check(CLI::Range(0ul, 100000ul))->capture_default_str();
  app.add_option("--min-mainshocks", o.omori.min_mainshocks,
                 "fewest mainshocks for a productivity or Omori class test (fewer: too few)")
      ->check(CLI::Range(1ul, 100000000ul))->capture_default_str();
  return tool.run(argc, argv, [&] {
    for (auto [lo, hi, name] : {std::tuple{o.duration.fit_lo, o.duration.fit_hi, "gamma"},
                                {o.interevent.fit_lo, o.interevent.fit_hi, "tau"},
                                {o.productivity.fit_lo, o.productivity.fit_hi, "alpha"},
                                {o.omori.fit_lo, o.omori.fit_hi, "p"}}) {
      if (!(hi > lo)) throw gs::UsageError(std::string("--") + name + "-fit-hi must exceed --" + name + "-fit-lo");
    }
    o.powerlaw.seed = seed;
    // Not --seed itself: the bootstrap's resample b and whole-event member k would share a stream.
    o.whole_event_seed = gs::derive_seed(seed, kWholeEventStream);
    o.productivity.min_mainshocks = o.omori.min_mainshocks;
    auto& prov = tool.provenance();
    prov.add_input(in);
    prov.set_seed(seed);
    const auto catalog = gs::seismic::load_catalog(in);
    // The ensemble is streamed from the file, one member at a time (memory independent of K).
    std::optional<gs::seismic::ShufflesFile> file;
    const std::vector<gs::seismic::Catalog> none;
    const gs::seismic::EnsembleView no_shuffles(none);
    if (!shuffles_path.empty()) {
      prov.add_input(shuffles_path);
      file.emplace(shuffles_path);
      if (file->size() > 0 && file->events() != catalog.count()) {
        throw gs::InputError(shuffles_path + ": shuffles have " + std::to_string(file->events()) +
                             " events, the catalog " + in + " has " + std::to_string(catalog.count()));
      }
      // The shuffles file records the SHA-256 of the catalog it shuffled: another catalog with
      // the same event count is not its null model.
      if (const auto sf = gs::io::File::open(shuffles_path, gs::io::Mode::read); sf.exists("/provenance")) {
        const auto made = gs::io::read_provenance(sf);
        if (!made.inputs.empty() && made.inputs[0].sha256 != prov.inputs[0].sha256)
          throw gs::InputError(shuffles_path + ": shuffles of " + made.inputs[0].path + " (SHA-256 " +
                               made.inputs[0].sha256.substr(0, 12) + "...), not of " + in + " (" +
                               prov.inputs[0].sha256.substr(0, 12) + "...)");
      }
    }
    gs::seismic::StatsReport report;
    try {
      report = gs::seismic::compute_stats(catalog, file ? static_cast<const gs::seismic::Ensemble&>(*file) : no_shuffles, o);
    } catch (const gs::seismic::ShufflesFileError&) {
      throw;
    } catch (const gs::InputError& e) {
      throw gs::InputError(in + ": " + e.what());
    }
    // All or nothing: the tables, then stats.h5, each complete before any is renamed.
    const std::string summary = gs::seismic::stats_summary(report);
    gs::io::OutputSet outputs;
    if (!tables.empty()) {
      for (const auto& [name, blocks] : gs::seismic::stats_tables(report)) outputs.add_tables(tables + "/" + name + ".txt", blocks);
      outputs.add_text(tables + "/summary.txt", summary);
    }
    outputs.add_hdf5(out, gs::io::kStatsSchema, prov, [&](gs::io::File& f) { gs::seismic::write_stats(f, report); });
    outputs.commit();
    for (const auto& w : report.warnings) tool.warn(w);
    if (!tool.quiet()) std::cout << summary;  // results on stdout, diagnostics on stderr
  });
}
