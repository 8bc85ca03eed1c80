// gs-pack's library entry point: a bed of grains at rest above a floor, ready to be poured.
//
// N radii from the size distribution, placed by pack_disks() in x in [0, L) (periodic) and
// y in [y_f, y_f + fill_fraction · L] above the floor's top y_f (paper: filled to 0.3 L). Two
// floors (BedSpec::floor; docs/scene.md, "Floor"):
//   flat           (default) y_f = 0: a flat static line wall at y = 0 with the
//                  substrate/substrate material — LAMMPS `fix wall/gran` analogue: R_eff = R_i,
//                  m_eff = m_i; with the table's mu_t = 10 and rolling resistance the first
//                  layer hardly slides on it.
//   frozen-grains  a rough floor: one row of frozen grains (dem::Particles::frozen, LAMMPS
//                  `fix freeze`) drawn from the bed's size distribution (floor_radii, seeded
//                  shuffle: pack_row with derive_seed(seed, 1)), touching each other across
//                  the periodic box, centres at y = R_max of the row (every one wholly above
//                  y = 0, the largest touching it), so y_f = 2 R_max; contacts with them are
//                  grain-grain contacts (R_eff = R_i R_j/(R_i + R_j), m_eff = the mobile mass).
//                  The flat wall at y = 0 is kept below as a safety net and keeps the scene's
//                  conventions (wall 0 is the floor; the floor load is the frozen grains' load
//                  plus the wall's, loads.hpp). The N bed grains come first (indices 0..N-1),
//                  the m frozen grains after them; N counts the bed only.
//
// The box is x in [0, L), y in [-R_max, 1.5 x fill height above y_f]: a grain whose centre
// goes below the floor line by more than R_max, or far above the fill region, has escaped
// (gs::NumericalError from the DEM). The slider is a rigid body, which the box does not bound.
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
  std::string floor = "flat";   // flat | frozen-grains (see above)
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

// The rough floor's radii: the largest m whose radii(d, m) (exact species counts) have a sum
// of diameters <= length, so that the row closes across the periodic box with a gap between
// neighbours of (length - sum) / m < 2 R_max / m. UsageError if fewer than 2 (or fewer than
// one per species) fit.
std::vector<double> floor_radii(const SizeDistribution& d, double length);

// Number of frozen disks (the rough floor's grains) and of mobile ones.
// One line per material (substrate, slider): the slip speed above which the law's cap reset
// takes its sliding friction away (dem::friction_loss_speed), and the rolling analogue, for
// the smallest grain (r_small) resting under its weight on a wall of that material.
std::vector<std::string> describe_friction_loss(const BedSpec& spec, double r_small);

std::size_t frozen_count(const dem::Particles& p);
// Grains that move on their own: neither frozen nor a member of a rigid body (a disk slider).
std::size_t mobile_count(const dem::Particles& p);

// An empty System configured like every scene's (box, gravity, law, materials, pair table).
dem::System make_system(const dem::Box& box, const dem::SystemConfig& cfg,
                        const dem::PairMaterial& substrate, const dem::PairMaterial& slider);

}  // namespace gs::scene
