// gs-exponents: the fitted exponents of one or more studies beside the paper's values.
#include <cstdio>
#include <filesystem>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "io/table.hpp"
#include "seismic/exponents.hpp"

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-exponents",
                     "Gathers every fitted exponent of one or more studies (granseis.stats from "
                     "gs-stats; delta from a granseis.spectrum) beside the paper's values, with "
                     "uncertainties and fit ranges: a text table (one block per study) and a "
                     "granseis.exponents file. Computes nothing.");
  std::vector<std::string> stats, studies, spectra;
  std::string out, table;
  tool.app().add_option("-i,--in", stats, "granseis.stats files, one per study")->required();
  tool.app().add_option("--study", studies, "study names, one per input (default: each input's folder name)");
  tool.app().add_option("--spectrum", spectra, "granseis.spectrum files, one per input ('-': none)");
  tool.add_output(out, "granseis.exponents file to write");
  tool.app().add_option("--table", table, "also write the text table here ('-': standard output)");
  tool.declare("-i", gs::cli::PathRole::input, stats);
  tool.declare("--spectrum", gs::cli::PathRole::input, spectra);
  tool.declare("--table", gs::cli::PathRole::output, table);
  return tool.run(argc, argv, [&] {
    if (!studies.empty() && studies.size() != stats.size())
      throw gs::UsageError("--study: " + std::to_string(studies.size()) + " names for " +
                           std::to_string(stats.size()) + " inputs");
    if (!spectra.empty() && spectra.size() != stats.size())
      throw gs::UsageError("--spectrum: " + std::to_string(spectra.size()) + " files for " +
                           std::to_string(stats.size()) + " inputs (use '-' for none)");
    auto& prov = tool.provenance();
    std::vector<gs::seismic::StudyExponents> read;
    for (std::size_t k = 0; k < stats.size(); ++k) {
      const std::string name = studies.empty()
                                   ? std::filesystem::absolute(stats[k]).parent_path().filename().string()
                                   : studies[k];
      const std::string spectrum = spectra.empty() || spectra[k] == "-" ? "" : spectra[k];
      prov.add_input(stats[k]);
      if (!spectrum.empty()) prov.add_input(spectrum);
      read.push_back(gs::seismic::read_study_exponents(name, stats[k], spectrum));
    }
    const auto t = gs::seismic::exponent_table(read);
    gs::io::write_output(out, gs::io::kExponentsSchema, prov, [&](gs::io::File& f) { gs::seismic::write_exponent_table(f, t); });
    const std::string text = gs::seismic::format_exponent_table(t);
    if (table == "-") {
      std::fputs(text.c_str(), stdout);
    } else if (!table.empty()) {
      gs::io::write_text(table, text);
    }
    tool.note(std::to_string(t.rows.size()) + " quantities of " + std::to_string(t.studies.size()) + " studies -> " + out);
  });
}
