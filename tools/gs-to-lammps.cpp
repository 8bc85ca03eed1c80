// gs-to-lammps: a granseis state (bed + disk slider + spring) as a LAMMPS data file and input
// deck that continue the same experiment (lib/scene/lammps_deck.hpp); gs-from-lammps turns
// the run's series.txt back into a granseis.series.
#include "cli/tool.hpp"
#include "core/error.hpp"
#include "scene/lammps_deck.hpp"
#include "scene/state_file.hpp"

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-to-lammps",
                     "Writes DIR/scene.data, DIR/in.scene.lmp and DIR/scene.meta: the state's "
                     "grains, disk slider (fix rigid single), floor, spring (drive end continued "
                     "at --speed), gravity, materials and dt as a LAMMPS 29 Sep 2021 run of "
                     "--duration or --distance, printing the granseis.series columns every "
                     "--sample-every steps to series.txt. Run it with `cd DIR && lmp -in "
                     "in.scene.lmp`, then gs-from-lammps. The wall slider has no LAMMPS "
                     "counterpart and is refused; contact history and a damping mode other "
                     "than exact cannot be carried (stated in the deck).");
  std::string in, dir;
  gs::scene::LammpsDeckOptions o;
  double distance = 0;
  tool.add_input(in, "granseis.state file (relaxed or sheared, with a disk slider)");
  tool.app().add_option("-o,--out", dir, "directory for the deck")->required();
  tool.app().add_option("--speed", o.speed, "drive speed c [m/s]")->check(gs::cli::finite_range(0, 1e3))->capture_default_str();
  tool.app().add_option("--duration", o.duration, "simulated time [s]")->check(gs::cli::positive());
  tool.app().add_option("--distance", distance, "pull distance [m] (instead of --duration)")->check(gs::cli::positive());
  tool.app().add_option("--sample-every", o.sample_every, "steps between series rows")->check(CLI::Range(1L, 1L << 40))->capture_default_str();
  tool.app().add_option("--thermo-every", o.thermo_every, "steps between LAMMPS progress lines")->check(CLI::Range(1L, 1L << 40))->capture_default_str();
  return tool.run(argc, argv, [&] {
    if ((o.duration > 0) == (distance > 0)) throw gs::UsageError("give exactly one of --duration and --distance");
    if (distance > 0) {
      if (!(o.speed > 0)) throw gs::UsageError("--distance needs --speed > 0");
      o.duration = distance / o.speed;
    }
    tool.provenance().add_input(in);
    const auto scene = gs::scene::load_state(in, 1);
    const auto d = gs::scene::write_lammps_deck(dir, scene, o);
    for (const auto& c : d.caveats) tool.warn(c);
    tool.note(std::to_string(scene.system.particles().size()) + " atoms, " + std::to_string(d.steps) +
              " steps -> " + dir + "/in.scene.lmp (run: cd " + dir + " && lmp -in in.scene.lmp)");
  });
}
