// Frozen disks (Particles::frozen, LAMMPS `fix freeze`): the building block of a rough floor.
// A frozen disk must act exactly as the limit of an infinitely heavy partner (pair_granular's
// freeze rule m_eff = m_mobile), never move, carry the load of what rests on it, and be left
// alone by the overlap checks against other frozen disks and walls.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "helpers.hpp"

namespace gs::dem {
namespace {

using test::TwoDisks;

constexpr double kR = 2.5e-3;
constexpr double kRho = 2.5e4;

struct Final {
  double x, y, vx, vy, omega;
};

// Disk 0 (mobile) hits disk 1 obliquely with spin; disk 1 is frozen or `heavy` times heavier
// (with the inertia to match).
Final collide(bool frozen, double heavy, DampingMode mode) {
  TwoDisks t(PairMaterial::paper_substrate(), 2e-6, kR, 1.2 * kR, 2.3 * kR, kRho, mode);
  Particles& p = t.sys.particles();
  if (frozen) {
    p.frozen[1] = 1;
  } else {
    p.mass[1] *= heavy;
    p.inertia[1] *= heavy;
  }
  p.y[0] += 0.4 * kR;
  p.vx[0] = 0.05;
  p.vy[0] = -0.01;
  p.omega[0] = 20;
  const double x1 = p.x[1], y1 = p.y[1];
  t.sys.setup();
  t.sys.run(12000);  // meets it after ~7 ms; the contact lasts ~ 1.5 ms
  if (frozen) {
    EXPECT_EQ(p.x[1], x1);
    EXPECT_EQ(p.y[1], y1);
    EXPECT_EQ(p.vx[1], 0.0);
    EXPECT_EQ(p.omega[1], 0.0);
  }
  return {p.x[0], p.y[0], p.vx[0], p.vy[0], p.omega[0]};
}

TEST(Frozen, CollisionEqualsTheInfinitelyHeavyPartnerLimit) {
  for (DampingMode mode : {DampingMode::exact, DampingMode::stable}) {
    const Final f = collide(true, 0, mode);
    const Final h = collide(false, 1e12, mode);
    // The heavy partner differs from the frozen one by O(1e-12) in m_eff and recoil.
    EXPECT_NEAR(f.vx, h.vx, 1e-9);
    EXPECT_NEAR(f.vy, h.vy, 1e-9);
    EXPECT_NEAR(f.omega, h.omega, 1e-9 * 20);
    EXPECT_NEAR(f.x, h.x, 1e-12);
    // And the collision happened: the disk bounced back off the mostly -x normal.
    EXPECT_LT(f.vx, 0.0);
  }
}

TEST(Frozen, FrozenLayerCarriesTheWeightAndIgnoresItsOwnOverlaps) {
  Box box;
  box.x0 = 0;
  box.length = 20 * 1.4 * kR;  // the row below is seamless across x
  box.y_lo = -0.01;
  box.y_hi = 0.05;
  SystemConfig cfg;
  cfg.dt = 5e-6;
  cfg.gravity_y = -10;
  cfg.law.damping_mode = DampingMode::stable;
  System sys(box, cfg);
  const int mat = sys.add_material(PairMaterial::paper_substrate());
  sys.set_pair_material(0, 0, mat);
  const int floor = sys.walls().add_line(0, 0, 0, 1, mat);
  // A row of frozen disks overlapping each other and the floor by 60 % of R (beyond
  // max_overlap_fraction 0.5: those contacts are never evaluated).
  const int row = 20;
  for (int k = 0; k < row; ++k) sys.add_particle(k * 1.4 * kR, 0.4 * kR, kR, kRho, 0);
  for (int k = 0; k < row; ++k) sys.particles().frozen[static_cast<std::size_t>(k)] = 1;
  // Three mobile disks resting in the row's dimples.
  for (int k = 0; k < 3; ++k) sys.add_particle((4.5 + 5 * k) * 1.4 * kR, 2.3 * kR, kR, kRho, 0);
  const Particles& p = sys.particles();
  const std::vector<double> x0(p.x.begin(), p.x.begin() + row), y0(p.y.begin(), p.y.begin() + row);
  sys.setup();
  sys.run(40000);  // 0.2 s: several hundred contact periods, damped to rest

  double load_y = 0, weight = 0;
  for (int k = 0; k < row; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    EXPECT_EQ(p.x[i], x0[i]);
    EXPECT_EQ(p.y[i], y0[i]);
    load_y += p.fy[i];
  }
  for (std::size_t i = row; i < p.size(); ++i) {
    weight += p.mass[i] * 10;
    EXPECT_LT(std::hypot(p.vx[i], p.vy[i]), 1e-5) << "disk " << i << " not at rest";
  }
  EXPECT_NEAR(load_y, -weight, 1e-4 * weight);  // the frozen row carries the mobile weight
  EXPECT_EQ(sys.wall_reaction(floor).fy, 0.0);  // and nothing reaches the floor wall
  EXPECT_EQ(sys.contact_count(), 6u);           // two dimple contacts per mobile disk
}

TEST(Frozen, AMovingFrozenDiskIsRejected) {
  TwoDisks t(test::elastic_material(), 1e-6, kR, kR, 3 * kR);
  t.sys.particles().frozen[1] = 1;
  t.sys.particles().vx[1] = 1e-3;
  EXPECT_THROW(t.sys.setup(), UsageError);
}

}  // namespace
}  // namespace gs::dem
