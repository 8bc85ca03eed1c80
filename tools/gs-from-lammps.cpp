// gs-from-lammps: the series.txt of a LAMMPS run made by gs-to-lammps as a granseis.series
// (lib/scene/lammps_series.hpp), for gs-events, gs-spectrum and the rest.
#include "cli/tool.hpp"
#include "scene/lammps_series.hpp"

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-from-lammps",
                     "Reads the series.txt that a gs-to-lammps deck's fix print wrote and the "
                     "deck's scene.meta, checks every row, and writes a granseis.series "
                     "(/series@engine = lammps).");
  std::string in, meta, out;
  tool.add_input(in, "series.txt written by the LAMMPS run");
  tool.app().add_option("--meta", meta, "the deck's scene.meta (default: beside the input)");
  tool.add_output(out, "granseis.series file to write");
  return tool.run(argc, argv, [&] {
    if (meta.empty()) {
      const auto slash = in.find_last_of('/');
      meta = (slash == std::string::npos ? std::string() : in.substr(0, slash + 1)) + "scene.meta";
    }
    tool.provenance().add_input(in);
    tool.provenance().add_input(meta);
    const auto r = gs::scene::import_lammps_series(in, meta, out, tool.provenance());
    tool.note(std::to_string(r.rows) + " rows, t = " + std::to_string(r.t_first) + " .. " +
              std::to_string(r.t_last) + " s -> " + out);
  });
}
