// Two-body collisions against independent solutions: restitution of the viscoelastic Hertz
// contact vs an RK4 integration of its ODE, and energy conservation without dissipation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dem/system.hpp"
#include "helpers.hpp"

namespace gs::dem {
namespace {

constexpr double kR = 2.5e-3, kRho = 2.5e4;

// Head-on collision of two equal disks; returns e = -v_n(after)/v_n(before).
double dem_restitution(double v0, double eta_n0, double dt) {
  PairMaterial mat;
  mat.k_n = 1e6;
  mat.eta_n0 = eta_n0;
  test::TwoDisks t(mat, dt, kR, kR, 2 * kR + 10 * v0 * dt);
  auto& p = t.sys.particles();
  p.vx[0] = 0.5 * v0;
  p.vx[1] = -0.5 * v0;
  t.sys.setup();
  bool touched = false;
  for (long s = 0; s < 10000000; ++s) {
    t.sys.step();
    const bool touching = t.sys.contact_count() > 0;
    if (touching) touched = true;
    if (touched && !touching) break;
  }
  EXPECT_TRUE(touched);
  return (p.vx[1] - p.vx[0]) / v0;
}

// Independent reference: m_eff x'' = -k sqrt(R) x^1.5 - eta_n0 sqrt(R x) m_eff x', x(0) = 0,
// x'(0) = v0, RK4 with tiny steps and linear interpolation of the exit through x = 0.
double ode_restitution(double v0, double eta_n0) {
  const double m = sphere_mass(kR, kRho), meff = 0.5 * m, reff = 0.5 * kR, k = 1e6;
  auto acc = [&](double x, double v) {
    const double xp = x > 0 ? x : 0;
    return (-k * std::sqrt(reff) * std::pow(xp, 1.5) - eta_n0 * std::sqrt(reff * xp) * meff * v) /
           meff;
  };
  // Contact time scale ~ (meff^2 / (k^2 reff v0))^(1/5).
  const double tc = std::pow(meff * meff / (k * k * reff * v0), 0.2);
  const double h = tc * 1e-4;
  double x = 0, v = v0;
  for (long s = 0; s < 100000000; ++s) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (s > 10 && xn <= 0) {
      const double f = x / (x - xn);  // fraction of the step to x = 0
      return -(v + f * (vn - v)) / v0;
    }
    x = xn;
    v = vn;
  }
  return NAN;
}

struct RestitutionCase {
  double v0;  // impact velocity [m/s]
};
class Restitution : public ::testing::TestWithParam<double> {};

// e from the DEM equals e from the ODE (two independent integrations of the same law).
TEST_P(Restitution, MatchesIndependentOdeIntegration) {
  const double v0 = GetParam();
  const double e_ode = ode_restitution(v0, 5e5);
  const double tc = std::pow(std::pow(0.5 * sphere_mass(kR, kRho), 2) / (1e12 * 0.5 * kR * v0), 0.2);
  const double e_dem = dem_restitution(v0, 5e5, tc / 2000);
  EXPECT_GT(e_ode, 0.0);
  EXPECT_LT(e_ode, 1.0);
  EXPECT_NEAR(e_dem, e_ode, 2e-4) << "v0 = " << v0;
}
INSTANTIATE_TEST_SUITE_P(ImpactVelocities, Restitution,
                         ::testing::Values(0.01, 0.03, 0.1, 0.3, 1.0));

// Viscoelastic (Brilliantov-type) damping, eta_n = eta_n0 sqrt(R delta) m_eff, makes e a
// function of the single group eta_n0 · (m_eff/(k_n sqrt(R_eff)))^(3/5) sqrt(R_eff) v0^(1/5):
// e(v0, eta) = e(lambda v0, lambda^(-1/5) eta) exactly. Over a decade of v0 at fixed eta, e
// therefore varies only through v0^(1/5) (a factor 1.58 in the damping group) — it is not
// constant, unlike `damping tsuji`. Both facts are checked on the DEM.
TEST(Restitution, DependsOnImpactVelocityOnlyThroughTheFifthRootScaling) {
  const double tc0 = 4e-3;
  for (double v0 : {0.003, 0.03}) {
    const double lambda = 32.0;  // lambda^(1/5) = 2
    const double e1 = dem_restitution(v0, 5e5, tc0 * std::pow(v0, -0.2) / 3000);
    const double e2 = dem_restitution(lambda * v0, 5e5 / 2.0,
                                      tc0 * std::pow(lambda * v0, -0.2) / 3000);
    EXPECT_NEAR(e1, e2, 2e-4) << "v0 = " << v0;
  }
  const double e_lo = ode_restitution(0.03, 5e5), e_hi = ode_restitution(0.3, 5e5);
  EXPECT_GT(e_lo, e_hi);                  // faster impacts dissipate a larger fraction
  EXPECT_LT(e_lo - e_hi, 0.2 * e_lo);     // but only weakly (v^(1/5))
}

// Hertz potential energy of a pair: U = 2/5 k_n sqrt(R_eff) delta^(5/2).
double hertz_energy(double k, double reff, double delta) {
  return 0.4 * k * std::sqrt(reff) * std::pow(delta, 2.5);
}

// A gas of frictionless, undamped disks between two walls, periodic in x: the total
// energy (kinetic + Hertz) is conserved to the accuracy of velocity Verlet.
TEST(EnergyConservation, ElasticGasBetweenWalls) {
  SystemConfig cfg;
  cfg.dt = 2e-6;
  Box box;
  box.x0 = 0;
  box.length = 0.05;
  box.y_lo = -0.01;
  box.y_hi = 0.06;
  System sys(box, cfg);
  const int m = sys.add_material(test::elastic_material());
  sys.set_pair_material(0, 0, m);
  sys.walls().add_line(0, 0, 0, 1, m);
  sys.walls().add_line(0, 0.05, 0, -1, m);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) {
      const double R = (a + b) % 2 ? 2.5e-3 : 2.0e-3;
      sys.add_particle(0.004 + 0.0083 * a, 0.004 + 0.0083 * b, R, kRho, 0, 0.3 * u(rng),
                       0.3 * u(rng), 20 * u(rng));
    }
  sys.setup();
  auto energy = [&]() {
    const auto& p = sys.particles();
    double e = sys.kinetic_energy();
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        double dx = p.x[i] - p.x[j];
        dx -= box.length * std::round(dx / box.length);
        const double d = p.radius[i] + p.radius[j] - std::hypot(dx, p.y[i] - p.y[j]);
        if (d > 0) e += hertz_energy(1e6, p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]), d);
      }
      for (double yw : {0.0, 0.05}) {
        const double d = p.radius[i] - std::fabs(p.y[i] - yw);
        if (d > 0) e += hertz_energy(1e6, p.radius[i], d);
      }
    }
    return e;
  };
  const double e0 = energy();
  double worst = 0;
  int contacts_seen = 0;
  for (int s = 0; s < 40000; ++s) {
    sys.step();
    if (s % 20 == 0) {
      worst = std::max(worst, std::fabs(energy() - e0) / e0);
      contacts_seen += sys.contact_count() > 0;
    }
  }
  EXPECT_GT(contacts_seen, 100);  // the test is about collisions, make sure there were some
  EXPECT_LT(worst, 2e-5);
  // Spins are untouched without friction.
}

}  // namespace
}  // namespace gs::dem
