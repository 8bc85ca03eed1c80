// DampingMode::stable (issue 3, "The paper's parameters must run as given"): it equals the
// LAMMPS-exact law where the explicit step resolves the damping, converges to it as dt -> 0,
// and keeps a settled bed with the paper's table at rest at dt = 0.05/omega_n, where the exact
// law blows up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "dem/system.hpp"
#include "helpers.hpp"

namespace gs::dem {
namespace {

constexpr double kRho = 2.5e4;

// Two overlapping disks spinning against each other: the paper's rolling damping
// gamma_r = 1e4 kg/s relaxes the relative spin at gamma_r R_eff^2 (1/I_i + 1/I_j) = 7.6e6 1/s.
// The spin (+-0.01 rad/s) is small enough that the rolling cap mu_r |F_n| never acts, so
// only the damping is compared.
double spin_after(DampingMode mode, double dt, double t_end, double w0 = 0.01) {
  test::TwoDisks t(PairMaterial::paper_substrate(), dt, 2.5e-3, 2.5e-3, 5e-3 - 2e-4, kRho, mode);
  t.sys.particles().omega[0] = w0;
  t.sys.particles().omega[1] = -w0;
  t.sys.setup();
  t.sys.run(std::lround(t_end / dt));
  return t.sys.particles().omega[0];
}

TEST(StableDamping, IdenticalToExactWhereTheCapIsInactive) {
  // gamma_r w_r dt safety <= 1 for dt <= 1.1e-8 s here: the cap never binds, same bits.
  EXPECT_EQ(spin_after(DampingMode::stable, 5e-9, 2e-6), spin_after(DampingMode::exact, 5e-9, 2e-6));
}

TEST(StableDamping, ConvergesToExactAsDtShrinks) {
  const double t_end = 4e-7;  // ~3 relaxation times of the relative spin
  const double ref = spin_after(DampingMode::exact, 1e-9, t_end);
  double prev = INFINITY;
  for (double dt : {1e-7, 5e-8, 2.5e-8, 1.25e-8}) {
    const double err = std::fabs(spin_after(DampingMode::stable, dt, t_end) - ref);
    EXPECT_LT(err, prev) << "dt = " << dt;
    prev = err;
  }
  EXPECT_LT(prev, 0.1 * 0.01);
}

TEST(StableDamping, ExactIsUnstableAndStableDampsAtThePaperTimeStep) {
  // dt = 5e-6 s (10x below the paper's): the exact law amplifies the relative spin ~37x per
  // step until the rolling cap stops it; the stable law removes it.
  double exact = 0;
  try {
    exact = spin_after(DampingMode::exact, 5e-6, 1e-3);
  } catch (const NumericalError&) {
    exact = INFINITY;
  }
  EXPECT_FALSE(std::fabs(exact) < 10 * 0.01) << exact;
  EXPECT_LT(std::fabs(spin_after(DampingMode::stable, 5e-6, 1e-3)), 1e-3 * 0.01);
}

// omega_n = sqrt(k_n a / m_eff) of every contact of the bed (pairs and floor), by brute force.
std::vector<double> contact_omegas(const System& sys, const PairMaterial& mat) {
  const auto& p = sys.particles();
  const double L = sys.box().length;
  std::vector<double> w;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double dx = p.x[i] - p.x[j];
      dx -= L * std::round(dx / L);
      const double d = p.radius[i] + p.radius[j] - std::hypot(dx, p.y[i] - p.y[j]);
      if (d <= 0) continue;
      const double reff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      const double meff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
      w.push_back(test::omega_n(mat.k_n, reff, meff, d));
    }
    const double d = p.radius[i] - p.y[i];
    if (d > 0) w.push_back(test::omega_n(mat.k_n, p.radius[i], p.mass[i], d));
  }
  return w;
}

// A bed of 200 bidisperse disks with the paper's table (substrate/substrate), floor of the
// same material, g = 10. Settled with DampingMode::stable, then the time step is set to
// 0.05/omega_n of the median contact (the paper's rule) and the bed must stay at rest over a
// long quiet run: kinetic energy per particle below the relax threshold 1e-10 J throughout,
// no grain drifting. The exact law from the same state does not stay at rest.
TEST(StableDamping, PaperTableBedStaysAtRestAtThePaperTimeStep) {
  const PairMaterial mat = PairMaterial::paper_substrate();
  const int nx = 20, ny = 10;
  SystemConfig cfg;
  cfg.dt = 5e-5;
  cfg.gravity_y = -10;
  cfg.law.damping_mode = DampingMode::stable;
  Box b;
  b.length = nx * 5e-3;
  b.y_lo = -0.01;
  b.y_hi = 0.2;
  System sys(b, cfg);
  const int m = sys.add_material(mat);
  sys.set_pair_material(0, 0, m);
  sys.walls().add_line(0, 0, 0, 1, m);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double r = (i * 7 + j * 3) % 7 < 2 ? 2.0e-3 : 2.5e-3;  // 2:5 small:big
      sys.add_particle(5e-3 * (i + 0.5 + 0.05 * ((i * 13 + j * 5) % 7 - 3)), 3e-3 + 5.2e-3 * j,
                       r, kRho, 0);
    }
  sys.setup();
  const double n = static_cast<double>(sys.particles().size());
  sys.run(20000);  // pour (1 s)
  std::vector<double> w = contact_omegas(sys, mat);
  ASSERT_GT(w.size(), 300u);
  std::nth_element(w.begin(), w.begin() + static_cast<long>(w.size() / 2), w.end());
  const double dt = 0.05 / w[w.size() / 2];
  EXPECT_GT(dt, 3e-5);  // ~5e-5 s for this bed (the notes: 6.5e-5 s for the full bed)
  EXPECT_LT(dt, 1e-4);
  sys.set_dt(dt);
  // Relax until the bed is at rest (the gs-relax criterion), at most 4 s.
  long steps = 0;
  while (sys.kinetic_energy() / n >= 1e-10 && steps < static_cast<long>(4.0 / dt)) {
    sys.run(1000);
    steps += 1000;
  }
  ASSERT_LT(sys.kinetic_energy() / n, 1e-10) << "bed did not settle";
  const Particles rest = sys.particles();
  const auto history = sys.contact_history();

  // Quiet run: 1 s of simulated time.
  double ke_max = 0;
  for (int s = 0; s < 20; ++s) {
    sys.run(static_cast<long>(0.05 / dt));
    ke_max = std::max(ke_max, sys.kinetic_energy() / n);
  }
  EXPECT_LT(ke_max, 1e-10);
  EXPECT_LT(sys.max_overlap_ratio(), 0.5);
  double drift = 0;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    double dx = sys.particles().x[i] - rest.x[i];
    dx -= b.length * std::round(dx / b.length);
    drift = std::max(drift, std::hypot(dx, sys.particles().y[i] - rest.y[i]));
  }
  EXPECT_LT(drift, 1e-3 * 2e-3);  // < 0.1 % of a radius
  // At rest the floor carries the bed's weight (static equilibrium, no other support).
  double weight = 0;
  for (double mi : sys.particles().mass) weight += mi * 10;
  EXPECT_NEAR(sys.wall_reaction(0).fy, -weight, 1e-6 * weight);  // residual creep ~5e-9

  // Same state, exact law: round-off excites the unresolved damped modes.
  SystemConfig ecfg = cfg;
  ecfg.dt = dt;
  ecfg.law.damping_mode = DampingMode::exact;
  System ex(b, ecfg);
  ex.add_material(mat);
  ex.set_pair_material(0, 0, 0);
  ex.walls().add_line(0, 0, 0, 1, 0);
  for (std::size_t i = 0; i < rest.size(); ++i)
    ex.add_particle(rest.x[i], rest.y[i], rest.radius[i], kRho, 0);
  ex.particles() = rest;
  ex.set_contact_history(history);
  ex.setup(false);
  bool quiet = true;
  try {
    for (int s = 0; s < 40 && quiet; ++s) {
      ex.run(250);
      quiet = ex.kinetic_energy() / n < 1e-10;
    }
  } catch (const NumericalError&) {
    quiet = false;
  }
  EXPECT_FALSE(quiet) << "the exact law was expected to be unstable at dt = " << dt;
}

// The slider/substrate column (x_gammat = 1e4, tangential damping rate ~6e6 1/s for a grain
// on a slider-material floor): at the paper's time step the exact law turns a 1e-9 m/s
// tangential seed into Coulomb-cap chatter, while `stable` keeps the grain at rest.
double grain_on_slider_floor_ke(DampingMode mode) {
  SystemConfig cfg;
  cfg.dt = 5e-5;
  cfg.gravity_y = -10;
  cfg.law.damping_mode = mode;
  Box b;
  b.length = 0.1;
  b.y_lo = -0.01;
  b.y_hi = 0.1;
  System sys(b, cfg);
  const int sub = sys.add_material(PairMaterial::paper_substrate());
  const int sli = sys.add_material(PairMaterial::paper_slider());
  sys.set_pair_material(0, 0, sub);
  sys.walls().add_line(0, 0, 0, 1, sli);
  const double R = 2.5e-3;
  const double delta = std::pow(sphere_mass(R, kRho) * 10 / (1e6 * std::sqrt(R)), 2.0 / 3.0);
  sys.add_particle(0.05, R - delta, R, kRho, 0, 1e-9, 0, 0);  // at rest on the floor
  sys.setup();
  double ke_max = 0;
  for (int s = 0; s < 100; ++s) {
    sys.run(200);
    ke_max = std::max(ke_max, sys.kinetic_energy());
  }
  return ke_max;
}

TEST(StableDamping, GrainOnSliderMaterialStaysAtRest) {
  EXPECT_LT(grain_on_slider_floor_ke(DampingMode::stable), 1e-16);
  EXPECT_GT(grain_on_slider_floor_ke(DampingMode::exact), 1e-10);
}

}  // namespace
}  // namespace gs::dem
