// gs-export: granseis files as what plotting and viewing programs read.
//   series   chosen columns of a granseis.series, decimated to at most --max-rows rows
//   state    a granseis.state as tables (disks, contacts, slider outline, spring) and,
//            optionally, extended XYZ (OVITO) and a LAMMPS dump
//   catalog  the events of a granseis.catalog (or one member of a granseis.shuffles) with
//            S > S_c: onset, T, S, peak, replica, tau, tau_w, the next event's tau_w and each
//            event's aftershock sequence (N_as, S_as^max, censored) - the scatter plots
#include <sstream>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "io/hdf5.hpp"
#include "io/schemas.hpp"
#include "io/series_export.hpp"
#include "io/table.hpp"
#include "scene/state_export.hpp"
#include "scene/state_file.hpp"
#include "seismic/aftershock.hpp"
#include "seismic/catalog_file.hpp"

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// The catalog's selected events and their aftershock sequences as one table.
gs::io::TableBlock catalog_table(const std::string& in, std::size_t member, double s_c) {
  const auto file = gs::io::File::open(in, gs::io::Mode::read);
  const bool shuffles = gs::io::schema_of(file) == gs::io::kShufflesSchema.name;
  gs::seismic::Catalog c;
  if (shuffles) {
    const gs::seismic::ShufflesFile ensemble(in);  // reads only the member asked for
    if (member >= ensemble.size())
      throw gs::UsageError("--member " + std::to_string(member) + ": the file holds " +
                           std::to_string(ensemble.size()) + " shuffles");
    c = ensemble.member(member);
  } else {
    c = gs::seismic::load_catalog(in);
  }
  const auto seq = gs::seismic::find_aftershocks(c, s_c);
  const auto& e = seq.events;
  const std::size_t n = e.count();
  std::vector<double> peak(n), rep(n), next_tw(n, std::nan("")), nas(n), cens(n);
  for (std::size_t k = 0; k < n; ++k) {
    peak[k] = c.peak[e.row[k]];
    rep[k] = e.replica[k];
    if (k + 1 < n && e.replica[k + 1] == e.replica[k]) next_tw[k] = e.tau_w[k + 1];
    nas[k] = static_cast<double>(seq.n_aftershocks[k]);
    cens[k] = seq.censored(k) ? 1 : 0;
  }
  std::ostringstream title;
  title << (shuffles ? "shuffled catalog member " + std::to_string(member) + " of " : "catalog ") << in
        << ": " << n << " events with S > S_c = " << s_c << " J (of " << c.count() << ")";
  return {title.str(),
          {{"onset", "s", e.onset}, {"duration", "s", e.duration}, {"size", "J", e.size}, {"peak", "W", peak},
           {"replica", "1", rep}, {"tau", "s", e.tau}, {"tau_w", "s", e.tau_w}, {"next_tau_w", "s", next_tw},
           {"n_as", "1", nas}, {"s_as_max", "J", seq.max_aftershock}, {"censored", "1", cens}}};
}

}  // namespace

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-export",
                     "Exports granseis files for plotting and viewing. KIND series: columns of a "
                     "series as a text table, decimated to at most --max-rows rows (minmax: each "
                     "bucket keeps the samples where each column is smallest and largest, so "
                     "extremes survive; stride: every k-th sample). KIND state: text tables of "
                     "disks (x y radius type speed ...), contacts (x1 y1 x2 y2 normal_force), the "
                     "slider outline and the spring (gnuplot index 0-3); --xyz and --lammps add "
                     "extended XYZ (OVITO) and a LAMMPS dump. KIND catalog: the events with S > "
                     "S_c and their aftershock sequences (a granseis.shuffles input: --member).");
  std::string kind, in, out, columns = "t,force,vx,power", decimation = "minmax", xyz, lammps;
  gs::io::SeriesExportOptions so;
  std::size_t member = 0;
  double s_c = 1e-6;
  tool.app().add_option("kind", kind, "series | state | catalog")->required()->check(CLI::IsMember({"series", "state", "catalog"}));
  tool.add_input(in, "granseis.series, .state, .catalog or .shuffles file");
  tool.add_output(out, "text table to write");
  tool.app().add_option("--columns", columns, "series: comma-separated columns")->capture_default_str();
  tool.app().add_option("--max-rows", so.max_rows, "series: at most this many rows")->check(CLI::Range(1ul, 100000000ul))->capture_default_str();
  tool.app().add_option("--decimation", decimation, "series: minmax | stride")->check(CLI::IsMember({"minmax", "stride"}))->capture_default_str();
  tool.app().add_option("--t-min", so.t_min, "series: window start [s]");
  tool.app().add_option("--t-max", so.t_max, "series: window end [s]");
  tool.app().add_option("--xyz", xyz, "state: also write extended XYZ here");
  tool.app().add_option("--lammps", lammps, "state: also write a LAMMPS dump here");
  tool.declare("--xyz", gs::cli::PathRole::output, xyz);
  tool.declare("--lammps", gs::cli::PathRole::output, lammps);
  tool.app().add_option("--s-c", s_c, "catalog: size threshold S_c [J]")->check(gs::cli::finite_range(0, 1e300))->capture_default_str();
  tool.app().add_option("--member", member, "catalog: which shuffle of a granseis.shuffles")->capture_default_str();
  return tool.run(argc, argv, [&] {
    if (kind != "state" && !(xyz.empty() && lammps.empty())) throw gs::UsageError("--xyz and --lammps are for KIND state");
    if (kind == "series") {
      so.columns = split(columns);
      so.decimation = decimation == "stride" ? gs::io::Decimation::stride : gs::io::Decimation::minmax;
      const auto r = gs::io::export_series(in, so);
      gs::io::write_tables(out, {r.table});
      tool.note(std::to_string(r.kept) + " of " + std::to_string(r.samples) + " samples -> " + out);
    } else if (kind == "state") {
      const auto scene = gs::scene::load_state(in, 1);
      gs::io::write_tables(out, gs::scene::state_tables(scene));
      if (!xyz.empty()) gs::scene::write_xyz(xyz, scene);
      if (!lammps.empty()) gs::scene::write_lammps_dump(lammps, scene);
      tool.note(std::to_string(scene.system.particles().size()) + " disks -> " + out);
    } else {
      const auto table = catalog_table(in, member, s_c);
      gs::io::write_tables(out, {table});
      tool.note(table.title + " -> " + out);
    }
  });
}
