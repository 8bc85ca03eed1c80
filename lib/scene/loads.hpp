// Static loads of a bed at rest, measured from the geometry (independent of the DEM's force
// sums, so tests can check the DEM against them).
//
//   floor_load  = sum over disks touching a static line wall of the elastic Hertz force's
//                 component along the wall normal, k_n · delta · sqrt(R_i · delta) · m_y
//                 (walls: R_eff = R_i); the damping part is dropped, which at rest
//                 (KE/N < 1e-10 J, v < ~4e-4 m/s) is below 1e-3 of the elastic part [N].
//   bed_weight  = sum_i m_i |g|  [N];  slider_weight = M |g| [N].
#pragma once

namespace gs::dem { class System; }

namespace gs::scene {

double floor_load(const dem::System& sys);
double bed_weight(const dem::System& sys);

}  // namespace gs::scene
