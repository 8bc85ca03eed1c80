// gs-events: the avalanche catalog of one or more gs-shear series (one replica each).
#include <cstdio>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "seismic/catalog_file.hpp"
#include "seismic/series_events.hpp"

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-events",
                     "Avalanche catalog from the power Udot = F·v of gs-shear series: an event is "
                     "a maximal interval with Udot > Udot_c (crossings linearly interpolated; "
                     "events cut by the series' start or end are dropped). Each input file is "
                     "one replica.");
  std::vector<std::string> inputs;
  std::string out;
  gs::seismic::EventOptions options;
  std::size_t chunk = 1 << 20;
  tool.app().add_option("-i,--in", inputs, "granseis.series files (one per replica)")->required();
  tool.declare("-i", gs::cli::PathRole::input, inputs);
  tool.add_output(out, "granseis.catalog file to write");
  tool.app().add_option("--threshold", options.threshold, "Udot_c [W]")
      ->check(gs::cli::positive())->capture_default_str();
  tool.app().add_option("--chunk", chunk, "samples read per chunk")->check(CLI::Range(1ul, 1ul << 30))->capture_default_str();
  return tool.run(argc, argv, [&] {
    auto& prov = tool.provenance();
    for (const auto& in : inputs) prov.add_input(in);
    gs::seismic::SeriesEventsSummary sum;
    const auto catalog = gs::seismic::extract_catalog(inputs, options, chunk, &sum);
    if (const auto warning = gs::seismic::threshold_warning(sum, options.threshold); !warning.empty()) {
      tool.warn(warning);
    }
    gs::io::write_output(out, gs::io::kCatalogSchema, prov, [&](gs::io::File& f) {
      gs::seismic::write_catalog(f, "/events", catalog);
      f.set_attr("/events", "threshold", options.threshold, "W");
      f.set_attr("/events", "censored_dropped", static_cast<std::int64_t>(sum.censored), "1");
      f.set_attr("/events", "samples", static_cast<std::int64_t>(sum.samples), "1");
      f.set_attr("/events", "replicas", static_cast<std::int64_t>(inputs.size()), "1");
      f.set_attr("/events", "active_fraction", sum.active_fraction(), "1");
      f.set_attr("/events", "span", sum.span, "s");
      f.set_attr("/events", "power_p10", sum.power.quantile(0.1), "W");
      f.set_attr("/events", "power_median", sum.power.quantile(0.5), "W");
      f.set_attr("/events", "power_p90", sum.power.quantile(0.9), "W");
    });
    char active[32];
    std::snprintf(active, sizeof active, "%.1f", 100 * sum.active_fraction());
    tool.note(std::to_string(catalog.count()) + " events from " + std::to_string(sum.samples) + " samples (" +
              std::to_string(sum.censored) + " censored dropped; Udot > Udot_c " + active + " % of the time) -> " + out);
  });
}
