// gs-synth: synthetic catalogs with known answers, for tests and calibration.
#include "cli/tool.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "seismic/catalog_file.hpp"
#include "seismic/random.hpp"
#include "seismic/synth.hpp"

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-synth",
                     "Synthetic catalogs: 'independent' (power-law sizes, renewal rest times: "
                     "exponential or Pareto, optionally at a rate that drifts from block to block) or 'etas' (branching with an Omori kernel and "
                     "productivity K (S/S_min)^alpha; /truth holds each event's parent).");
  std::string out, model = "independent", rest = "exponential";
  std::uint64_t seed = 1;
  std::size_t replicas = 1;
  gs::seismic::IndependentParams ind;
  gs::seismic::EtasParams etas;
  gs::seismic::SizeLaw size;
  gs::seismic::DurationLaw dur;
  auto& app = tool.app();
  tool.add_output(out, "granseis.catalog file to write");
  tool.add_seed(seed);
  app.add_option("--model", model, "independent | etas")->check(CLI::IsMember({"independent", "etas"}))->capture_default_str();
  app.add_option("--replicas", replicas, "independent replicas (seeds derived from --seed)")->check(CLI::Range(1ul, 10000ul))->capture_default_str();
  app.add_option("--beta", size.beta, "size exponent, P(S) ~ S^-beta")->check(gs::cli::finite_range(1.0001, 10))->capture_default_str();
  app.add_option("--s-min", size.s_min, "lower size cutoff [J]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--s-max", size.s_max, "upper size cutoff [J] (inf: none)")->capture_default_str();
  app.add_option("--t0", dur.t0, "duration of an event of size s_min [s] (0: point events)")->check(gs::cli::finite_range(0, 1e9))->capture_default_str();
  app.add_option("--gamma", dur.gamma, "T ~ S^(1/gamma)")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--duration-scatter", dur.sigma, "sd of ln T")->check(gs::cli::finite_range(0, 10))->capture_default_str();
  app.add_option("--events", ind.n_events, "independent: events per replica")->check(CLI::Range(1ul, 100000000ul))->capture_default_str();
  app.add_option("--rest", rest, "independent: exponential | pareto")->check(CLI::IsMember({"exponential", "pareto"}))->capture_default_str();
  app.add_option("--rest-mean", ind.rest.mean, "exponential: mean rest time [s]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--rest-exponent", ind.rest.exponent, "pareto: a in P ~ tau_w^-(1+a)")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--rest-min", ind.rest.x_min, "pareto: lower cutoff [s]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--drift-block", ind.drift.block, "independent: the rate drifts from block to block of this length [s] (0: steady)")->check(gs::cli::finite_range(0, 1e12))->capture_default_str();
  app.add_option("--drift-sigma", ind.drift.sigma, "independent: sd of the log rate between blocks")->check(gs::cli::finite_range(0, 10))->capture_default_str();
  app.add_option("--mu", etas.mu, "etas: background rate [1/s]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--t-end", etas.t_end, "etas: catalog length [s]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--K", etas.K, "etas: productivity prefactor")->check(gs::cli::finite_range(0, 1e6))->capture_default_str();
  app.add_option("--alpha", etas.alpha, "etas: productivity exponent")->check(gs::cli::finite_range(0, 10))->capture_default_str();
  app.add_option("--c", etas.c, "etas: Omori offset c [s]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--p", etas.p, "etas: Omori exponent (> 1)")->check(gs::cli::finite_range(1.0001, 10))->capture_default_str();
  return tool.run(argc, argv, [&] {
    if (!(size.s_max > size.s_min)) throw gs::UsageError("--s-max must exceed --s-min");
    auto& prov = tool.provenance();
    prov.set_seed(seed);
    gs::seismic::Catalog all;
    std::vector<std::int64_t> parent;
    std::vector<std::int32_t> generation;
    for (std::size_t r = 0; r < replicas; ++r) {
      gs::tick("replicas", r, replicas);
      const auto rseed = gs::seismic::derive_seed(seed, r);
      const auto rep = static_cast<std::int32_t>(r);
      gs::seismic::Catalog c;
      if (model == "independent") {
        ind.size = size;
        ind.duration = dur;
        ind.rest.kind = rest == "pareto" ? gs::seismic::Renewal::pareto : gs::seismic::Renewal::exponential;
        c = gs::seismic::synth_independent(ind, rseed, rep);
      } else {
        etas.size = size;
        etas.duration = dur;
        const auto e = gs::seismic::synth_etas(etas, rseed, rep);
        c = e.catalog;
        const auto offset = static_cast<std::int64_t>(all.count());
        for (auto p : e.parent) parent.push_back(p < 0 ? -1 : p + offset);
        for (auto g : e.generation) generation.push_back(static_cast<std::int32_t>(g));
      }
      for (std::size_t i = 0; i < c.count(); ++i) all.push_back(c.onset[i], c.duration[i], c.size[i], c.peak[i], rep);
    }
    gs::io::write_output(out, gs::io::kCatalogSchema, prov, [&](gs::io::File& f) {
      gs::seismic::write_catalog(f, "/events", all);
      f.set_attr("/events", "replicas", static_cast<std::int64_t>(replicas), "1");
      f.set_attr("/events", "synthetic_model", model);
      if (model == "independent" && ind.drift.block > 0 && ind.drift.sigma > 0) {
        f.set_attr("/events", "synthetic_drift_block", ind.drift.block, "s");
        f.set_attr("/events", "synthetic_drift_sigma", ind.drift.sigma, "1");
      }
      if (model == "etas") {
        f.write("/truth/parent", parent, "1");
        f.write("/truth/generation", generation, "1");
        f.set_attr("/truth", "branching_ratio", gs::seismic::branching_ratio(etas), "1");
      }
    });
    tool.note(std::to_string(all.count()) + " " + model + " events -> " + out);
  });
}
