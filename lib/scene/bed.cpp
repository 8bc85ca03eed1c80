#include "scene/bed.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "core/random.hpp"
#include "dem/contact_law.hpp"
#include "scene/pack.hpp"

namespace gs::scene {

void BedSpec::validate() const {
  sizes.validate();
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (n < 1) throw UsageError("bed: n must be >= 1");
  if (!positive(density)) throw UsageError("bed: density must be finite and > 0");
  if (!positive(length)) throw UsageError("bed: length must be finite and > 0");
  if (!positive(fill_fraction)) throw UsageError("bed: fill_fraction must be finite and > 0");
  if (!(std::isfinite(gravity) && gravity > 0)) throw UsageError("bed: gravity must be finite and > 0 (the bed is poured)");
  if (floor != "flat" && floor != "frozen-grains")
    throw UsageError("bed: floor '" + floor + "' is not available (flat | frozen-grains; see docs/scene.md)");
  if (!(dt_factor > 0 && dt_factor <= 0.5)) throw UsageError("bed: dt_factor must be in (0, 0.5]");
  substrate.validate("substrate material");
  slider.validate("slider material");
}

dem::System make_system(const dem::Box& box, const dem::SystemConfig& cfg,
                        const dem::PairMaterial& substrate, const dem::PairMaterial& slider) {
  dem::System sys(box, cfg);
  sys.add_material(substrate);  // kSubstrateMaterial
  sys.add_material(slider);     // kSliderMaterial
  sys.set_pair_material(kGrainType, kGrainType, kSubstrateMaterial);
  return sys;
}

std::vector<double> floor_radii(const SizeDistribution& d, double length) {
  const std::size_t species_n = species(d, 1000).size();  // validates d
  const auto diameters = [&](std::size_t m) {
    double sum = 0;
    for (double r : radii(d, m)) sum += 2 * r;
    return sum;
  };
  const std::size_t m_min = std::max<std::size_t>(2, species_n);
  if (!(diameters(m_min) <= length)) {
    std::ostringstream m;
    m << "bed: floor 'frozen-grains': the box length " << length << " m is too short for a row of "
      << m_min << " floor grains (one per species, at least 2)";
    throw UsageError(m.str());
  }
  // Sum of diameters grows with m (every species count is non-decreasing in m): guess from
  // the mean diameter, then step to the largest m that fits.
  const double mean_d = diameters(1000) / 1000.0;
  std::size_t m = std::max(m_min, static_cast<std::size_t>(length / mean_d));
  while (m > m_min && diameters(m) > length) --m;
  while (diameters(m + 1) <= length) ++m;
  return radii(d, m);
}

std::size_t frozen_count(const dem::Particles& p) {
  return static_cast<std::size_t>(std::count_if(p.frozen.begin(), p.frozen.end(), [](std::uint8_t f) { return f != 0; }));
}

std::size_t mobile_count(const dem::Particles& p) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) n += p.free(i);
  return n;
}

Scene make_bed(const BedSpec& spec) {
  spec.validate();
  const auto r = radii(spec.sizes, spec.n);
  const bool rough = spec.floor == "frozen-grains";
  Row row;
  if (rough) {
    const auto fr = floor_radii(spec.sizes, spec.length);
    const double fr_max = *std::max_element(fr.begin(), fr.end());
    row = pack_row(fr, 0.0, spec.length, fr_max, derive_seed(spec.seed, 1));
  }
  PackRegion region;
  region.length = spec.length;
  region.y_floor = rough ? 2 * row.y : 0.0;  // the frozen row's top
  region.y_top = region.y_floor + spec.fill_fraction * spec.length;
  const Packing p = pack_disks(r, region, spec.seed, spec.pack_attempts);
  const double r_max = *std::max_element(r.begin(), r.end());
  const double r_min = *std::min_element(r.begin(), r.end());

  dem::Box box;
  box.x0 = 0;
  box.length = spec.length;
  box.y_lo = -r_max;
  box.y_hi = region.y_top + 0.5 * (region.y_top - region.y_floor);  // headroom for the shear
  box.periodic_x = true;
  dem::SystemConfig cfg;
  cfg.gravity_y = -spec.gravity;
  cfg.inertia = spec.inertia;
  cfg.law.damping_mode = spec.damping;
  cfg.law.stable_safety = spec.stable_safety;
  cfg.max_overlap_fraction = spec.max_overlap_fraction;
  cfg.threads = spec.threads;

  std::vector<double> masses;
  masses.reserve(p.radius.size());
  for (double ri : p.radius) masses.push_back(dem::sphere_mass(ri, spec.density));
  const auto h = estimate_hydrostatic(p.radius, masses, spec.length, spec.gravity, spec.substrate);
  Timescales ts;
  ts.basis = "hydrostatic";
  ts.dt_factor = spec.dt_factor;
  ts.omega_n = h.omega_n;
  ts.damping_ratio = h.damping_ratio;
  finish_timescales(ts, r_min, spec.gravity);
  cfg.dt = ts.dt;

  Scene s{make_system(box, cfg, spec.substrate, spec.slider), SceneInfo{}};
  for (std::size_t i = 0; i < p.x.size(); ++i)
    s.system.add_particle(p.x[i], p.y[i], p.radius[i], spec.density, kGrainType);
  for (std::size_t k = 0; k < row.x.size(); ++k) {
    const std::size_t i = s.system.add_particle(row.x[k], row.y, row.radius[k], spec.density, kGrainType);
    s.system.particles().frozen[i] = 1;
  }
  // Wall 0: the floor (flat), or the safety net below the frozen row (frozen-grains).
  s.system.walls().add_line(0.0, 0.0, 0.0, 1.0, kSubstrateMaterial);
  s.info.stage = "packed";
  s.info.seed = spec.seed;
  s.info.floor = spec.floor;
  s.info.density = spec.density;
  s.info.n = spec.n;
  s.info.sizes = spec.sizes;
  s.info.r_small = r_min;
  s.info.timescales = ts;
  s.system.setup();
  return s;
}

std::vector<std::string> describe_friction_loss(const BedSpec& spec, double r_small) {
  const double m = 4.0 / 3.0 * M_PI * r_small * r_small * r_small * spec.density;
  const double f_n = m * spec.gravity;
  std::vector<std::string> out;
  for (const auto& [name, mat] : {std::pair{"substrate", &spec.substrate}, std::pair{"slider", &spec.slider}}) {
    const double v = dem::friction_loss_speed(*mat, r_small, m, f_n);
    const double vr = dem::rolling_friction_loss_speed(*mat, f_n);
    char rolling[64] = "";
    if (mat->gamma_r > 0) std::snprintf(rolling, sizeof rolling, ", rolling above %.2g m/s", vr);
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s contacts lose their sliding friction when they slip faster than %.2g m/s%s "
                  "(the cap reset with eta v > mu F_n; docs/contact-law.md)",
                  name, v, rolling);
    out.emplace_back(line);
  }
  return out;
}

}  // namespace gs::scene
