// gs-join: catalogs cut at one Udot_c joined into one (lib/seismic/catalog_join.hpp).
#include <cstdio>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "seismic/catalog_file.hpp"
#include "seismic/catalog_join.hpp"

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-join",
                     "Joins granseis.catalog files cut at the same Udot_c into one, e.g. the catalog of "
                     "runs whose series are gone beside gs-events of newer segments: each input's "
                     "replicas stay separate runs, numbered on after the previous inputs'. Spans, times "
                     "above Udot_c, samples and censored events add up; the power percentiles and the "
                     "floor rule's numbers cannot be pooled from catalogs and are left out.");
  std::vector<std::string> inputs;
  std::string out;
  tool.app().add_option("-i,--in", inputs, "granseis.catalog files, in replica order")->required();
  tool.declare("-i", gs::cli::PathRole::input, inputs);
  tool.add_output(out, "granseis.catalog file to write");
  return tool.run(argc, argv, [&] {
    auto& prov = tool.provenance();
    std::vector<gs::seismic::CatalogPart> parts;
    for (const auto& in : inputs) {
      prov.add_input(in);
      // The same events twice would count every one of them twice, silently.
      for (std::size_t k = 0; k + 1 < prov.inputs.size(); ++k)
        if (prov.inputs[k].sha256 == prov.inputs.back().sha256)
          throw gs::InputError(in + ": the same file as " + prov.inputs[k].path + " (SHA-256 " +
                               prov.inputs[k].sha256.substr(0, 12) + "...): its events would be joined twice");
      parts.push_back(gs::seismic::read_catalog_part(in));
    }
    const auto j = gs::seismic::join_catalogs(parts);
    gs::io::write_output(out, gs::io::kCatalogSchema, prov, [&](gs::io::File& f) {
      gs::seismic::write_catalog(f, "/events", j.catalog);
      gs::seismic::write_catalog_summary(f, j.summary);
      f.set_attr("/events", "joined", static_cast<std::int64_t>(parts.size()), "1");
    });
    char line[200];
    std::snprintf(line, sizeof line, "%zu events, %lld replicas, %.6g s from %zu catalogs at Udot_c = %.4g W -> ",
                  j.catalog.count(), static_cast<long long>(j.summary.replicas), j.summary.span, parts.size(),
                  j.summary.threshold);
    tool.note(line + out);
  });
}
