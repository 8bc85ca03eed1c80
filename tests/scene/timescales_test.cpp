// omega_n per contact (pair and floor, LAMMPS conventions) and the hydrostatic estimate.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/system.hpp"
#include "scene/timescales.hpp"

namespace gs::scene {
namespace {

TEST(Timescales, MeasuredContactsFollowHertz) {
  dem::SystemConfig cfg;
  cfg.dt = 1e-5;
  dem::System sys(dem::Box{0.0, 0.2, -0.01, 0.1, true}, cfg);
  const auto mat = dem::PairMaterial::paper_substrate();
  sys.set_pair_material(0, 0, sys.add_material(mat));
  const double r1 = 2.5e-3, r2 = 2e-3, d_pair = 2e-4, d_floor = 1e-4;
  sys.add_particle(0.05, r1 - d_floor, r1, 2.5e4, 0);                 // on the floor
  sys.add_particle(0.05 + r1 + r2 - d_pair, r1 - d_floor, r2, 2.5e4, 0);  // beside it
  sys.walls().add_line(0, 0, 0, 1, 0);
  sys.setup();
  const auto s = measure_contacts(sys);
  EXPECT_EQ(s.pairs, 1u);
  EXPECT_EQ(s.floor, 1u);
  const auto& p = sys.particles();
  const double re = r1 * r2 / (r1 + r2), me = p.mass[0] * p.mass[1] / (p.mass[0] + p.mass[1]);
  const double w_pair = std::sqrt(std::sqrt(re * d_pair) * mat.k_n / me);
  const double w_floor = std::sqrt(std::sqrt(r1 * d_floor) * mat.k_n / p.mass[0]);
  EXPECT_NEAR(s.omega_stiffest, std::max(w_pair, w_floor), 1e-9 * w_pair);
  EXPECT_NEAR(s.damping_ratio_stiffest * s.omega_stiffest,
              std::sqrt((w_pair > w_floor ? re * d_pair : r1 * d_floor)) * mat.eta_n0, 1e-6);
  EXPECT_NEAR(s.overlap_max, std::max(d_pair / r2, d_floor / r1), 1e-12);
  const auto t = timescales_from_contacts(s, "stiffest", 0.05, r2, 10.0, 1e-4);
  EXPECT_DOUBLE_EQ(t.dt, 0.05 / t.omega_n);
  EXPECT_DOUBLE_EQ(t.sqrt_g_over_rs, std::sqrt(10.0 / r2));
  EXPECT_DOUBLE_EQ(t.c_over_rs, 1e-4 / r2);
}

TEST(Timescales, HydrostaticEstimateInvertsHertzForTheColumnLoad) {
  const auto mat = dem::PairMaterial::paper_substrate();
  const std::vector<double> r(100, 2e-3), m(100, 1e-3);
  const auto h = estimate_hydrostatic(r, m, 0.1, 10.0, mat);
  EXPECT_NEAR(h.load, 100 * 1e-3 * 10 * 2 * 2e-3 / 0.1, 1e-15);  // column weight, 0.04 N
  // The pair (R_eff = R/2, m_eff = m/2) is the stiffer; Hertz gives back the load.
  const double delta = h.overlap * 2e-3, re = 1e-3;
  EXPECT_NEAR(mat.k_n * std::sqrt(re) * std::pow(delta, 1.5), h.load, 1e-12);
  EXPECT_NEAR(h.omega_n, std::sqrt(std::sqrt(re * delta) * mat.k_n / 5e-4), 1e-9);
}

}  // namespace
}  // namespace gs::scene
