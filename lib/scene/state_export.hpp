// State export: a granseis.state as files other programs draw or open.
//
//   tables       plain-text blocks (io/table.hpp) for gnuplot's `index`:
//                0 disks     x y radius type speed vx vy omega id frozen  (type = size class,
//                            below; frozen = 1 for the rough floor's frozen grains)
//                1 contacts  x1 y1 x2 y2 normal_force: every grain-grain and grain-wall
//                            contact in touch, centre to centre (wall: centre to contact point);
//                            frozen-frozen and frozen-wall overlaps are not contacts (the DEM
//                            never evaluates them)
//                2 outline   x1 y1 x2 y2: the slider's walls (arcs as 16 chords each) and
//                            the floor, in the lab frame
//                3 spring    x1 y1 x2 y2: slider centre -> the spring's pulled end
//   extended XYZ (OVITO): Properties=id:I:1:type:I:1:pos:R:3:radius:R:1:velo:R:3:omegaz:R:1:frozen:I:1
//   LAMMPS dump: ITEM: ATOMS id type x y z radius vx vy vz omegaz frozen (types from 1)
//
// Size class ("type"): the rank of a grain's radius among the distinct radii of the bed
// (0 = smallest; bi: 0 small, 1 big; mono: all 0). Every grain has DEM type 0, so this is
// what "disks by type" can colour.
//
// Normal force of a contact: the elastic Hertz part F_n = k_n sqrt(R_eff) delta^(3/2) of the
// contact's pair material (paper eq. EqForceNormal; R_eff = R_i for walls), from the
// positions alone — the damping part needs relative velocities and vanishes at rest, which
// is when the set-up picture is drawn. Periodic x: the minimum image; a contact across the
// seam is drawn from its first grain outward (x2 may lie outside [x0, x0 + L)). The slider's
// x is wrapped into the box for drawing; where it crosses the seam its outline is repeated
// one box length over, so clipping to the box shows both parts.
#pragma once

#include <string>
#include <vector>

#include "io/table.hpp"
#include "scene/scene.hpp"

namespace gs::scene {

std::vector<io::TableBlock> state_tables(const Scene& s);
void write_xyz(const std::string& path, const Scene& s);
void write_lammps_dump(const std::string& path, const Scene& s);

}  // namespace gs::scene
