// A granseis scene as a LAMMPS run that continues the same experiment (LAMMPS 29 Sep 2021,
// Debian `lammps`; semantics in shared/reference/lammps-granular-notes.md and
// tests/lammps/rigid/README.md):
//
//   scene.data      atoms: grains type 1, the disk slider's members type 2, frozen floor grains
//                   type 3; diameter, density (so that LAMMPS's 4/3 pi r^3 rho is our mass),
//                   position with image flags (members unwrapped about the body's centre),
//                   velocity and spin (members: the body's rigid motion).
//   in.scene.lmp    units si, 2d, pair_style granular with each type pair's material,
//                   `neigh_modify exclude type 2 2` (and 3 3), the floor as fix wall/gran on
//                   the mobile grains, fix freeze on frozen grains, fix gravity and the spring
//                   (fix addforce spread by mass: no torque) *before* fix rigid single (fix
//                   rigid sums its body's force in its own setup), fix enforce2d last; the
//                   spring's drive end continues from the state at speed c; `fix print` writes
//                   the granseis.series columns every sample_every steps to series.txt.
//   scene.meta      what gs-lammps import needs to make a granseis.series of series.txt.
//
// What cannot be carried (listed in the deck's header and returned as caveats): the contact
// history (LAMMPS reads it only from its own restart files: tangential and rolling springs
// start from zero), and a damping mode other than `exact` (LAMMPS runs the exact law). The
// wall slider has no LAMMPS counterpart (a spring cannot drive fix wall/gran/region): refused.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace gs::scene {

struct LammpsDeckOptions {
  double speed = 1e-4;             // c [m/s]
  double duration = 0;             // simulated time to run [s], > 0
  std::int64_t sample_every = 10;  // steps between series rows
  std::int64_t thermo_every = 10000;  // steps between LAMMPS's progress lines
};

struct LammpsDeck {
  std::string data, input, meta;
  std::vector<std::string> caveats;
  std::int64_t steps = 0;
};

LammpsDeck lammps_deck(const Scene& s, const LammpsDeckOptions& o);

// Writes dir/scene.data, dir/in.scene.lmp, dir/scene.meta (each atomically); returns the deck.
LammpsDeck write_lammps_deck(const std::string& dir, const Scene& s, const LammpsDeckOptions& o);

}  // namespace gs::scene
