// Unit tests of the pure contact law: exact values, caps, sticking, projections.
#include "dem/contact_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace gs::dem {
namespace {

ContactGeometry geom(double nx, double ny, double delta, double ri, double rj) {
  ContactGeometry g;
  const double n = std::hypot(nx, ny);
  g.nx = nx / n;
  g.ny = ny / n;
  g.delta = delta;
  g.r_i = ri;
  g.r_j = rj;
  g.r_eff = ri * rj / (ri + rj);
  return g;
}

ContactKinematics kin(double vx, double vy, double wsum, double wrel, double meff) {
  ContactKinematics k;
  k.vx = vx;
  k.vy = vy;
  k.wsum = wsum;
  k.wrel = wrel;
  k.m_eff = meff;
  k.inv_mass_n = 2.0 / meff;  // unused in exact mode
  return k;
}

// Stiff Hertz normal (k_n = 1e6) and a soft tangential spring (k_t = 10), no damping: the
// tangential tests' material, which differ only in their Coulomb coefficient.
PairMaterial tangential(double mu_t) {
  PairMaterial p;
  p.k_n = 1e6;
  p.k_t = 10;
  p.mu_t = mu_t;
  return p;
}

ContactStep step(double dt, bool update = true) {
  ContactStep s;
  s.dt = dt;
  s.update_history = update;
  return s;
}

// Hertz: F_n = k_n sqrt(R_eff) delta^(3/2), along +n on i, no tangential force at rest.
class HertzForce : public ::testing::TestWithParam<double> {};
TEST_P(HertzForce, MatchesAnalyticValue) {
  const double delta = GetParam();
  PairMaterial p;
  p.k_n = 1e6;
  const double ri = 2.5e-3, rj = 2.0e-3;
  const ContactGeometry g = geom(0.6, 0.8, delta, ri, rj);
  const ContactForce f = evaluate_contact(g, kin(0, 0, 0, 0, 1e-3), p, {}, step(1e-6));
  const double reff = ri * rj / (ri + rj);
  const double expected = 1e6 * std::sqrt(reff) * std::pow(delta, 1.5);
  EXPECT_NEAR(f.fn, expected, 1e-13 * expected);
  EXPECT_NEAR(f.fx, 0.6 * expected, 1e-13 * expected);
  EXPECT_NEAR(f.fy, 0.8 * expected, 1e-13 * expected);
  EXPECT_EQ(f.torque_i(), 0.0);
  EXPECT_EQ(f.torque_j(), 0.0);
}
INSTANTIATE_TEST_SUITE_P(Overlaps, HertzForce, ::testing::Values(1e-7, 1e-5, 1e-4, 5e-4));

// Viscoelastic damping: F_n = F_ne - eta_n0 a m_eff v_n.
TEST(ContactLaw, NormalDampingIsViscoelastic) {
  PairMaterial p;
  p.k_n = 1e6;
  p.eta_n0 = 5e5;
  const ContactGeometry g = geom(1, 0, 1e-4, 2e-3, 2e-3);
  const double meff = 8e-4, vn = -0.03;
  const ContactForce f = evaluate_contact(g, kin(vn, 0, 0, 0, meff), p, {}, step(1e-6));
  const double a = std::sqrt(1e-3 * 1e-4);
  EXPECT_NEAR(f.fn, 1e6 * a * 1e-4 - 5e5 * a * meff * vn, 1e-12);
}

// Property: |F_t| <= mu_t |F_n| and |F_r| <= mu_r |F_n| for random states and histories.
TEST(ContactLaw, CapsHoldForRandomStates) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1, 1);
  PairMaterial p = PairMaterial::paper_substrate();
  p.mu_t = 0.5;
  p.mu_r = 0.1;
  for (int it = 0; it < 20000; ++it) {
    const ContactGeometry g = geom(u(rng), u(rng), 1e-5 + 4e-4 * std::fabs(u(rng)), 2.5e-3, 2e-3);
    const ContactKinematics k = kin(u(rng), u(rng), 1e-2 * u(rng), 10 * u(rng), 1e-3);
    ContactHistory h{1e-2 * u(rng), 1e-2 * u(rng), 1e-2 * u(rng), 1e-2 * u(rng)};
    const ContactForce f = evaluate_contact(g, k, p, h, step(5e-5));
    const double ft = std::hypot(f.ft_x, f.ft_y), fr = std::hypot(f.fr_x, f.fr_y);
    ASSERT_LE(ft, p.mu_t * std::fabs(f.fn) * (1 + 1e-12) + 1e-300) << it;
    ASSERT_LE(fr, p.mu_r * std::fabs(f.fn) * (1 + 1e-12) + 1e-300) << it;
    // F_t is tangential.
    ASSERT_NEAR(f.ft_x * g.nx + f.ft_y * g.ny, 0.0, 1e-9 * (ft + 1e-300) + 1e-300) << it;
    // After a capped step, the stored history reproduces the capped force exactly.
    if (f.sliding) {
      ContactStep s0 = step(5e-5, /*update=*/false);
      const ContactForce again = evaluate_contact(g, k, p, f.history, s0);
      ASSERT_NEAR(again.ft_x, f.ft_x, 1e-9 * ft);
      ASSERT_NEAR(again.ft_y, f.ft_y, 1e-9 * ft);
    }
  }
}

// Below the cap the contact sticks: the tangential spring force is -k_t xi with xi the
// integral of the relative tangential velocity, and no sliding is flagged.
TEST(ContactLaw, ContactBelowCapSticks) {
  const PairMaterial p = tangential(/*mu_t=*/10);
  const ContactGeometry g = geom(0, 1, 2e-4, 2.5e-3, 2.5e-3);
  ContactHistory h;
  const double vt = 1e-3, dt = 1e-5;
  for (int s = 0; s < 100; ++s) {
    const ContactForce f = evaluate_contact(g, kin(vt, 0, 0, 0, 1e-3), p, h, step(dt));
    ASSERT_FALSE(f.sliding);
    h = f.history;
  }
  EXPECT_NEAR(h.xt, 100 * vt * dt, 1e-15);
  const ContactForce f = evaluate_contact(g, kin(0, 0, 0, 0, 1e-3), p, h, step(dt, false));
  EXPECT_NEAR(f.ft_x, -10 * 100 * vt * dt, 1e-12);
}

// When the cap is active the history is reset so that |F_t| = mu |F_n| exactly and the
// force opposes the sliding direction.
TEST(ContactLaw, SlidingContactIsAtTheCap) {
  const PairMaterial p = tangential(/*mu_t=*/0.1);
  const ContactGeometry g = geom(0, 1, 2e-4, 2.5e-3, 2.5e-3);
  ContactHistory h;
  ContactForce f;
  for (int s = 0; s < 20000; ++s) {
    f = evaluate_contact(g, kin(1e-1, 0, 0, 0, 1e-3), p, h, step(1e-5));
    h = f.history;
  }
  EXPECT_TRUE(f.sliding);
  EXPECT_NEAR(f.ft_x, -0.1 * f.fn, 1e-12 * f.fn);
  EXPECT_NEAR(h.xt, 0.1 * f.fn / 10, 1e-14);
}

// Tangential velocity includes the spin term: disks rolling on each other without
// slip (v_t = R_i w_i + R_j w_j e_z x n) give no tangential displacement.
TEST(ContactLaw, RigidRotationHasNoTangentialSlip) {
  const PairMaterial p = tangential(/*mu_t=*/10);
  const ContactGeometry g = geom(1, 0, 1e-4, 2e-3, 3e-3);
  // e_z x n = (0, 1): v_t = W (0, 1).
  const double W = 0.02;
  const ContactForce f = evaluate_contact(g, kin(0, W, W, 0, 1e-3), p, {}, step(1e-5));
  EXPECT_EQ(f.history.xt, 0.0);
  EXPECT_NEAR(f.history.yt, 0.0, 1e-20);
  EXPECT_NEAR(f.ft_y, 0.0, 1e-15);
}

// Sign conventions and lever arms, worked by hand: n = +x, history xi = (0, 1e-4) gives
// F_t = (0, -k_t 1e-4); (n x F_t)_z = -k_t 1e-4; torques -(R - delta/2)(n x F_t)_z.
TEST(ContactLaw, TorqueSignsAndLeverArms) {
  const PairMaterial p = tangential(/*mu_t=*/10);
  const double ri = 2e-3, rj = 3e-3, d = 1e-4;
  const ContactGeometry g = geom(1, 0, d, ri, rj);
  const ContactForce f =
      evaluate_contact(g, kin(0, 0, 0, 0, 1e-3), p, {0, 1e-4, 0, 0}, step(1e-5, false));
  EXPECT_DOUBLE_EQ(f.ft_y, -1e-3);
  EXPECT_DOUBLE_EQ(f.torque_i(), (ri - d / 2) * 1e-3);
  EXPECT_DOUBLE_EQ(f.torque_j(), (rj - d / 2) * 1e-3);
  // Disk i lies at +x of the contact point: a force -y on its left side spins it
  // counter-clockwise (r x F = (-(R - delta/2)) (-F) > 0); j gets +F on its right side, also
  // counter-clockwise.
  EXPECT_GT(f.torque_i(), 0);
}

// Rolling: the torque opposes the relative rotation, T_i = -T_j, capped at mu_r |F_n| R_eff.
TEST(ContactLaw, RollingTorqueOpposesRelativeSpinAndIsCapped) {
  PairMaterial p;
  p.k_n = 1e6;
  p.k_r = 10;
  p.gamma_r = 0;
  p.mu_r = 0.05;
  const ContactGeometry g = geom(0, 1, 2e-4, 2.5e-3, 2.5e-3);
  ContactHistory h;
  ContactForce f;
  double tmax = 0;
  for (int s = 0; s < 200000; ++s) {
    f = evaluate_contact(g, kin(0, 0, 0, 1.0, 1e-3), p, h, step(1e-5));
    h = f.history;
    ASSERT_LT(f.torque_roll, 0.0);
    tmax = std::max(tmax, std::fabs(f.torque_roll));
    ASSERT_LE(std::fabs(f.torque_roll), 0.05 * f.fn * g.r_eff * (1 + 1e-12));
  }
  EXPECT_TRUE(f.roll_capped);
  EXPECT_NEAR(tmax, 0.05 * f.fn * g.r_eff, 1e-12 * tmax);
  EXPECT_DOUBLE_EQ(f.torque_i(), -f.torque_j());
}

// The history is rotated onto the current tangent, keeping its length.
TEST(ContactLaw, HistoryIsProjectedAndRescaled) {
  const PairMaterial p = tangential(/*mu_t=*/10);
  const ContactGeometry g = geom(1, 1, 1e-4, 2.5e-3, 2.5e-3);
  const ContactForce f = evaluate_contact(g, kin(0, 0, 0, 0, 1e-3), p, {0, 1e-4, 0, 0}, step(1e-5));
  EXPECT_NEAR(f.history.xt * g.nx + f.history.yt * g.ny, 0.0, 1e-4 * 1e-14);
  EXPECT_NEAR(std::hypot(f.history.xt, f.history.yt), 1e-4, 1e-18);
  // Not during set-up (history not advanced).
  const ContactForce s0 =
      evaluate_contact(g, kin(0, 0, 0, 0, 1e-3), p, {0, 1e-4, 0, 0}, step(1e-5, false));
  EXPECT_EQ(s0.history.xt, 0.0);
  EXPECT_EQ(s0.history.yt, 1e-4);
}

}  // namespace
}  // namespace gs::dem
