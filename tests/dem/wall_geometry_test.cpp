// Wall geometry: an elastic grain bouncing through grooves, corners and flat lands conserves
// energy (the overlap is continuous where the contact passes from one element to the next,
// and no surface is counted twice), and a groove on a moving, rotating body carries a grain.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dem/system.hpp"
#include "helpers.hpp"

namespace gs::dem {
namespace {

constexpr double kRho = 2.5e4;

// A floor with two concave pits (lower semicircles, r = 3 mm, and a shallow arc h = 0.4 r)
// between flat lands, built from segments, corner vertices and arcs like the slider's base.
void add_pitted_floor(Walls& w, int m, int body = -1) {
  const double r = 3e-3;
  // Full semicircle pit centred at x = 0.02: lands [0, 0.017] and [0.023, 0.05].
  w.add_segment(0.0, 0.0, 0.02 - r, 0.0, m, body);
  w.add_arc(0.02, 0.0, r, -M_PI, 0.0, m, body);
  w.add_vertex(0.02 - r, 0.0, m, body, -1, 0, 0, -1);  // left land, down into the pit
  w.add_vertex(0.02 + r, 0.0, m, body, 1, 0, 0, -1);
  // Shallow pit at x = 0.035: depth h = 0.4 r, centre at y = r - h above the floor line.
  const double h = 0.4 * r, c = r - h, half = std::sqrt(r * r - c * c);
  const double a0 = std::atan2(-c, -half), a1 = std::atan2(-c, half);  // lower arc ends
  w.add_segment(0.02 + r, 0.0, 0.035 - half, 0.0, m, body);
  w.add_arc(0.035, c, r, a0, a1, m, body);
  // Tangent of the arc at its ends, pointing into the arc: d/dtheta (cos, sin) = (-sin, cos)
  // at the start (theta increasing into the arc), its negative at the end.
  w.add_vertex(0.035 - half, 0.0, m, body, -1, 0, -std::sin(a0), std::cos(a0));
  w.add_vertex(0.035 + half, 0.0, m, body, 1, 0, std::sin(a1), -std::cos(a1));
  w.add_segment(0.035 + half, 0.0, 0.05, 0.0, m, body);
}

TEST(WallGeometry, ElasticGrainConservesEnergyOverGroovesAndCorners) {
  SystemConfig cfg;
  cfg.dt = 2e-6;
  cfg.gravity_y = -10;
  cfg.max_overlap_fraction = 0.9;  // fast impacts on soft walls; this test is about geometry
  Box box;
  box.x0 = 0;
  box.length = 0.05;
  box.y_lo = -0.01;
  box.y_hi = 0.05;
  System sys(box, cfg);
  const int m = sys.add_material(test::elastic_material());
  sys.set_pair_material(0, 0, m);
  add_pitted_floor(sys.walls(), m);
  sys.walls().add_line(0, 0.015, 0, -1, m);  // ceiling
  const double R = 2.0e-3;
  sys.add_particle(0.012, 0.008, R, kRho, 0, 0.37, 0.8, 0);
  sys.setup();
  const auto& p = sys.particles();
  auto energy = [&] { return sys.kinetic_energy() + p.mass[0] * 10 * p.y[0]; };
  const double e0 = energy();
  double worst = 0;
  int free_samples = 0, contacts = 0;
  bool was_touching = false;
  std::vector<int> hits(sys.walls().size(), 0);
  for (int s = 0; s < 600000; ++s) {
    sys.step();
    const bool touching = sys.contact_count() > 0;
    if (touching && !was_touching) ++contacts;
    was_touching = touching;
    ASSERT_LE(sys.contact_count(), 2u) << "step " << s;  // never more than a corner's two
    if (!touching && s % 50 == 0) {
      worst = std::max(worst, std::fabs(energy() - e0) / e0);
      ++free_samples;
    }
    if (touching)
      for (std::size_t e = 0; e < sys.walls().size(); ++e)
        if (sys.wall_reaction(static_cast<int>(e)).fy != 0) ++hits[e];
  }
  EXPECT_GT(contacts, 30);
  EXPECT_GT(free_samples, 1000);
  EXPECT_LT(worst, 1e-5);
  // The bounces visited the arcs and at least one corner vertex.
  EXPECT_GT(hits[1], 0);
  EXPECT_GT(hits[5], 0);
  EXPECT_GT(hits[2] + hits[3] + hits[6] + hits[7], 0);
}

// A grain resting in a groove of a body that translates and rotates slowly follows it: the
// groove geometry moves with the body frame.
TEST(WallGeometry, GrooveOnAMovingBodyCarriesTheGrain) {
  SystemConfig cfg;
  cfg.dt = 1e-5;
  cfg.law.damping_mode = DampingMode::stable;
  Box box;
  box.x0 = 0;
  box.length = 0.2;
  box.y_lo = -0.1;
  box.y_hi = 0.1;
  System sys(box, cfg);
  PairMaterial mat = PairMaterial::paper_substrate();
  const int m = sys.add_material(mat);
  sys.set_pair_material(0, 0, m);
  RigidBody body;
  body.x = 0.1;
  body.y = 0.0;
  body.mass = 1e3;  // effectively kinematic
  body.inertia = 1e3;
  body.gravity = false;
  body.vx = 0.01;
  body.omega = 0.2;
  const int b = sys.add_body(body);
  // A bowl (lower semicircle, r = 3 mm) centred on the body's origin; gravity towards -y is
  // replaced by pulling the grain towards the bowl bottom with the body's own frame: use g.
  sys.walls().add_arc(0.0, 0.0, 3e-3, -M_PI, 0.0, m, b);
  const double R = 2.5e-3;
  sys.add_particle(0.1, -(3e-3 - R) - 1e-6, R, kRho, 0, 0.01, 0, 0.2);
  sys.setup();
  sys.run(20000);  // 0.2 s: body moved 2 mm and turned 0.04 rad
  const RigidBody& rb = sys.body(b);
  const auto& p = sys.particles();
  const double d = std::hypot(p.x[0] - rb.x, p.y[0] - rb.y);
  EXPECT_NEAR(rb.x, 0.1 + 0.01 * 0.2, 1e-6);
  EXPECT_NEAR(rb.theta, 0.04, 1e-6);
  // Still inside the groove, touching it (no gravity: it rides along the wall it was on).
  EXPECT_LT(d, 3e-3 - R + 1e-4);
}


// A disk wider than the groove (R = 2 r, as the paper's 3-7 mm polydisperse grains under its
// 2.5 mm grooves) rests on the two rim vertices and never touches the arc. Frictionless, so
// at rest 2 F_n(delta) y/D = m g with D = sqrt(r^2 + y^2) the centre-rim distance, delta =
// R - D and the wall Hertz force F_n = k_n sqrt(R) delta^(3/2); solved here by bisection.
TEST(WallGeometry, ADiskWiderThanTheGrooveRestsOnItsRims) {
  SystemConfig cfg;
  cfg.dt = 1e-5;
  cfg.gravity_y = -10;
  Box box;
  box.x0 = 0;
  box.length = 0.05;
  box.y_lo = -0.01;
  box.y_hi = 0.05;
  box.periodic_x = false;  // the 6 mm disk would make the lands too long for periodicity
  System sys(box, cfg);
  PairMaterial mat = test::elastic_material();
  mat.eta_n0 = 5e5;  // normal damping only: it comes to rest, and F_n is elastic there
  const int m = sys.add_material(mat);
  sys.set_pair_material(0, 0, m);
  add_pitted_floor(sys.walls(), m);  // full pit r = 3 mm at x = 0.02: elements 1 (arc), 2, 3
  const double r = 3e-3, R = 2 * r;
  sys.add_particle(0.02, 5.3e-3, R, kRho, 0);  // just above its contact height sqrt(R^2 - r^2)
  sys.setup();
  sys.run(50000);  // 0.5 s: the damped bounce has died out
  const auto& p = sys.particles();
  const double weight = p.mass[0] * 10;
  auto excess = [&](double y) {
    const double D = std::hypot(r, y), delta = R - D;
    return 2 * mat.k_n * std::sqrt(R) * std::pow(delta, 1.5) * y / D - weight;
  };
  double lo = 1e-4, hi = std::sqrt(R * R - r * r);  // excess > 0 at lo, < 0 at hi
  for (int k = 0; k < 200; ++k) (excess(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  EXPECT_NEAR(p.y[0], 0.5 * (lo + hi), 1e-9);
  EXPECT_NEAR(p.x[0], 0.02, 1e-12);
  EXPECT_EQ(sys.wall_reaction(1).fy, 0.0);  // the arc
  EXPECT_NEAR(sys.wall_reaction(2).fy, -0.5 * weight, 1e-6 * weight);  // each rim
  EXPECT_NEAR(sys.wall_reaction(3).fy, -0.5 * weight, 1e-6 * weight);
}

}  // namespace
}  // namespace gs::dem
