// gs-pack's library entry point: a bed of grains at rest above a floor, ready to be poured.
//
// N radii from the size distribution, placed by pack_disks() in x in [0, L) (periodic) and
// y in [0, fill_fraction · L] (paper: 0.3 L). The floor is a flat static line wall at y = 0
// with the substrate/substrate material — LAMMPS `fix wall/gran` analogue: R_eff = R_i,
// m_eff = m_i, and with the table's mu_t = 10 and rolling resistance the first layer cannot
// slide on it, so it acts as a rough floor for the bed above. (A floor of frozen grains is
// not offered: the DEM has no frozen particles, and static vertex walls are not equivalent,
// their contacts having R_eff = R_i instead of R_i R_j/(R_i + R_j).)
//
// The box is x in [0, L), y in [-R_max, 1.5 x fill top]: a grain whose centre goes below the
// floor by more than R_max, or far above the fill region, has escaped (gs::NumericalError from
// the DEM). The slider is a rigid body, which the box does not bound.
// dt comes from the hydrostatic estimate (timescales.hpp) until gs-relax measures contacts.
#pragma once

#include <cstdint>

#include "dem/material.hpp"
#include "dem/state.hpp"
#include "scene/scene.hpp"

namespace gs::scene {

struct BedSpec {
  std::size_t n = 7770;
  SizeDistribution sizes;
  double density = 2.5e4;       // [kg/m^3]
  double length = 1.5;          // L [m]
  double fill_fraction = 0.3;   // fill height / L
  double gravity = 10.0;        // |g| [m/s^2], pointing -y
  std::string floor = "flat";
  dem::PairMaterial substrate = dem::PairMaterial::paper_substrate();
  dem::PairMaterial slider = dem::PairMaterial::paper_slider();
  dem::DampingMode damping = dem::DampingMode::stable;
  double stable_safety = dem::ContactLawOptions{}.stable_safety;  // the DEM's (12)
  dem::InertiaConvention inertia = dem::InertiaConvention::sphere;
  double dt_factor = 0.05;      // dt = dt_factor / omega_n
  double max_overlap_fraction = 0.5;
  std::uint64_t seed = 1;
  int pack_attempts = 10000;
  int threads = 0;              // DEM force-loop threads (0 = OpenMP default)

  void validate() const;  // throws UsageError
};

Scene make_bed(const BedSpec& spec);

// An empty System configured like every scene's (box, gravity, law, materials, pair table).
dem::System make_system(const dem::Box& box, const dem::SystemConfig& cfg,
                        const dem::PairMaterial& substrate, const dem::PairMaterial& slider);

}  // namespace gs::scene
