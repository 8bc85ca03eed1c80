// Static loads of a bed at rest, measured from the geometry (independent of the DEM's force
// sums, so tests can check the DEM against them).
//
//   floor_load  = sum over disks touching a static line wall of the elastic Hertz force's
//                 component along the wall normal, k_n · delta · sqrt(R_i · delta) · m_y
//                 (walls: R_eff = R_i); the damping part is dropped, which at rest
//                 (KE/N < 1e-10 J, v < ~4e-4 m/s) is below 1e-3 of the elastic part [N].
//                 plus, on the rough floor (frozen grains, bed.hpp), the vertical load the
//                 frozen grains carry, -sum over frozen disks of fy (their fy after a force
//                 evaluation is the contact force of the mobile grains on them, dem/state.hpp).
//                 That part is the DEM's own force sum, not geometry: in the row's dimples
//                 the tangential (history) forces carry part of the weight, which the positions
//                 alone do not give. [N]
//   frozen_load = that frozen-grain part alone (0 on a flat floor) [N].
//   bed_weight  = sum of m_i |g| over mobile grains (frozen ones feel no gravity) [N];
//                 slider_weight = M |g| [N].
#pragma once

namespace gs::dem { class System; }

namespace gs::scene {

double floor_load(const dem::System& sys);
double frozen_load(const dem::System& sys);
double bed_weight(const dem::System& sys);

}  // namespace gs::scene
