// gs-events: the avalanche catalog of one or more gs-shear series (one replica each, or
// consecutive segments of one run joined with --segments).
#include <cstdio>
#include <numeric>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "seismic/catalog_file.hpp"
#include "seismic/series_events.hpp"

namespace {

std::vector<gs::seismic::SeriesRun> group_runs(const std::vector<std::string>& inputs,
                                               const std::vector<std::size_t>& segments) {
  std::vector<gs::seismic::SeriesRun> runs;
  if (segments.empty()) {
    for (const auto& in : inputs) runs.push_back({in});
    return runs;
  }
  if (std::accumulate(segments.begin(), segments.end(), std::size_t{0}) != inputs.size()) {
    throw gs::UsageError("--segments: the counts add up to " +
                         std::to_string(std::accumulate(segments.begin(), segments.end(), std::size_t{0})) +
                         ", but there are " + std::to_string(inputs.size()) + " input files");
  }
  std::size_t next = 0;
  for (std::size_t n : segments) {
    if (n == 0) throw gs::UsageError("--segments: a replica needs at least one file");
    runs.emplace_back(inputs.begin() + next, inputs.begin() + next + n);
    next += n;
  }
  return runs;
}

}  // namespace

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-events",
                     "Avalanche catalog from the power Udot = F·v of gs-shear series: an event is "
                     "a maximal interval with Udot > Udot_c (crossings linearly interpolated; "
                     "events cut by the series' start or end are dropped). Each input file is "
                     "one replica, unless --segments groups consecutive segments of one run.");
  std::vector<std::string> inputs;
  std::vector<std::size_t> segments;
  std::string out, rule = "fixed";
  gs::seismic::ThresholdChoice choice;
  std::size_t chunk = 1 << 20;
  double bridge_power = 0;
  tool.app().add_option("-i,--in", inputs, "granseis.series files (one per replica, or see --segments)")->required();
  tool.declare("-i", gs::cli::PathRole::input, inputs);
  tool.add_output(out, "granseis.catalog file to write");
  tool.app().add_option("--segments", segments,
                        "files per replica, in input order: e.g. 3,2 = the first three files are one run's "
                        "consecutive segments (each gs-shear -i the previous one's --state-out), the next two another's")
      ->delimiter(',');
  auto* threshold = tool.app().add_option("--threshold", choice.fixed, "Udot_c [W] (--threshold-rule fixed)")
      ->check(gs::cli::positive())->capture_default_str();
  tool.app().add_option("--threshold-rule", rule,
                        "fixed: --threshold; floor: Udot_c = 10^(m + k sigma+) from the power distribution "
                        "(m = log10 median, sigma+ = (log10 p75 - m)/0.6745, k = --floor-sigmas; "
                        "lib/seismic/threshold_rule.hpp)")
      ->check(CLI::IsMember({"fixed", "floor"}))->capture_default_str();
  tool.app().add_option("--floor-sigmas", choice.sigmas, "k of the floor rule")
      ->check(gs::cli::positive())->capture_default_str();
  tool.app().add_option("--bridge-power", bridge_power,
                        "join events across rests whose Udot never falls to this [W] (below Udot_c; "
                        "lib/seismic/events.hpp); 0: off, the paper's definition")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  tool.app().add_option("--chunk", chunk, "samples read per chunk")->check(CLI::Range(1ul, 1ul << 30))->capture_default_str();
  return tool.run(argc, argv, [&] {
    choice.from_floor = rule == "floor";
    if (choice.from_floor && threshold->count() > 0) {
      throw gs::UsageError("--threshold is the fixed rule's value; with --threshold-rule floor leave it out");
    }
    auto& prov = tool.provenance();
    for (const auto& in : inputs) prov.add_input(in);
    const auto runs = group_runs(inputs, segments);
    const auto res = gs::seismic::catalog_from_series(runs, choice, chunk, bridge_power);
    if (const auto warning = gs::seismic::threshold_warning(res.summary, res.threshold); !warning.empty()) {
      tool.warn(warning);
    }
    const auto& sum = res.summary;
    gs::io::write_output(out, gs::io::kCatalogSchema, prov, [&](gs::io::File& f) {
      gs::seismic::write_catalog(f, "/events", res.catalog);
      gs::seismic::CatalogSummary summary;
      summary.threshold = res.threshold;
      summary.rule = res.rule;
      summary.paper_active_fraction = res.paper_active_fraction;
      for (const auto& t : res.per_replica) summary.per_replica.push_back(t.threshold);
      summary.censored_dropped = static_cast<std::int64_t>(sum.censored);
      summary.samples = static_cast<std::int64_t>(sum.samples);
      summary.replicas = static_cast<std::int64_t>(runs.size());
      summary.span = sum.span;
      summary.active_time = sum.active_time;
      summary.bridge_power = res.bridge_power;
      gs::seismic::write_catalog_summary(f, summary);
      if (choice.from_floor) {
        f.set_attr("/events", "floor_median", res.floor.median, "W");
        f.set_attr("/events", "floor_sigma_log10", res.floor.sigma_log10, "1");
        f.set_attr("/events", "floor_sigmas", res.floor.sigmas, "1");
      }
      f.set_attr("/events", "power_p10", sum.power.quantile(0.1), "W");
      f.set_attr("/events", "power_median", sum.power.quantile(0.5), "W");
      f.set_attr("/events", "power_p90", sum.power.quantile(0.9), "W");
    });
    char line[400];
    std::snprintf(line, sizeof line,
                  "Udot_c = %.3g W (%s); time %s %.4g s of %.4g s (%.2f %%); above the paper's %.3g W: %.2f %%",
                  res.threshold, res.rule.c_str(), res.bridge_power > 0 ? "inside events (bridged rests too)" : "above it",
                  sum.active_time, sum.span, 100 * sum.active_fraction(),
                  gs::seismic::kPaperThreshold, 100 * res.paper_active_fraction);
    tool.note(line);
    if (res.bridge_power > 0) {
      std::snprintf(line, sizeof line, "rests whose Udot stays above %.3g W bridged (not the paper's definition)",
                    res.bridge_power);
      tool.note(line);
    }
    for (std::size_t r = 0; r < res.per_replica.size(); ++r) {
      std::snprintf(line, sizeof line, "replica %zu: the floor rule alone gives %.3g W", r, res.per_replica[r].threshold);
      tool.note(line);
    }
    tool.note(std::to_string(res.catalog.count()) + " events from " + std::to_string(sum.samples) + " samples (" +
              std::to_string(sum.censored) + " censored dropped) -> " + out);
  });
}
