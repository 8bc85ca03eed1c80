// System-level tests: conservation laws, symmetries, the periodic seam, history across
// neighbour rebuilds, thread-count independence, walls, bodies, errors, resume.
#include "dem/system.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <functional>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "helpers.hpp"

namespace gs::dem {
namespace {

constexpr double kRho = 2.5e4;

// A paper-like material that an explicit step at ~1e-6 s follows (gamma_r reduced).
PairMaterial lively_material() {
  PairMaterial m = PairMaterial::paper_substrate();
  m.mu_t = 0.3;
  m.gamma_r = 10;
  m.mu_r = 0.5;
  return m;
}

struct Disk {
  double x, y, r, vx, vy, w;
};

// Bidisperse disks on a slightly compressed triangular lattice with random velocities.
std::vector<Disk> lattice(int nx, int ny, double x0, double y0, unsigned seed, double vscale,
                          double pitch = 4.9e-3) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Disk> d;
  for (int b = 0; b < ny; ++b)
    for (int a = 0; a < nx; ++a) {
      const double r = (a * 7 + b * 3) % 4 == 0 ? 2.0e-3 : 2.5e-3;
      d.push_back({x0 + pitch * (a + 0.5 * (b % 2)), y0 + pitch * 0.866 * b, r,
                   vscale * u(rng), vscale * u(rng), 200 * vscale * u(rng)});
    }
  return d;
}

System make_system(const std::vector<Disk>& disks, const Box& box, double dt, double gy,
                   bool floor, const PairMaterial& mat, double skin = 0) {
  SystemConfig cfg;
  cfg.dt = dt;
  cfg.gravity_y = gy;
  cfg.skin = skin;
  System sys(box, cfg);
  const int m = sys.add_material(mat);
  sys.set_pair_material(0, 0, m);
  if (floor) sys.walls().add_line(0, 0, 0, 1, m);
  for (const Disk& k : disks) sys.add_particle(k.x, k.y, k.r, kRho, 0, k.vx, k.vy, k.w);
  return sys;
}

Box box(double L, double ylo, double yhi, bool periodic = true) {
  Box b;
  b.x0 = 0;
  b.length = L;
  b.y_lo = ylo;
  b.y_hi = yhi;
  b.periodic_x = periodic;
  return b;
}

// Newton's third law and angular momentum: in a closed box without gravity and walls the
// contact forces sum to zero and their total torque about the origin vanishes (this needs
// the R - delta/2 lever arm of pair_style granular).
TEST(Conservation, ContactForcesObeyNewtonsThirdLawAndConserveAngularMomentum) {
  auto disks = lattice(8, 8, 0.02, 0.02, 3, 0.05);
  System sys = make_system(disks, box(0.2, 0, 0.2, /*periodic=*/false), 1e-6, 0, false,
                           lively_material());
  sys.setup();
  int checked = 0;
  for (int s = 0; s < 600; ++s) {
    sys.step();
    if (s % 50 != 49) continue;
    const auto& p = sys.particles();
    double sfx = 0, sfy = 0, sl = 0, scale = 0, lscale = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      sfx += p.fx[i];
      sfy += p.fy[i];
      sl += p.torque[i] + p.x[i] * p.fy[i] - p.y[i] * p.fx[i];
      scale += std::hypot(p.fx[i], p.fy[i]);
      lscale += std::fabs(p.torque[i]) + std::hypot(p.x[i], p.y[i]) * std::hypot(p.fx[i], p.fy[i]);
    }
    ASSERT_GT(scale, 0);
    EXPECT_LT(std::fabs(sfx), 1e-13 * scale);
    EXPECT_LT(std::fabs(sfy), 1e-13 * scale);
    EXPECT_LT(std::fabs(sl), 1e-13 * lscale);
    ++checked;
  }
  EXPECT_EQ(checked, 12);
  EXPECT_GT(sys.contact_count(), 50u);
}

// Relabelling the particles changes nothing but round-off.
TEST(Symmetry, PermutationOfParticleOrder) {
  auto disks = lattice(10, 6, 0.0, 0.003, 11, 0.05);
  auto reversed = disks;
  std::reverse(reversed.begin(), reversed.end());
  const Box b = box(0.049, -0.01, 0.1);
  System s1 = make_system(disks, b, 1e-6, -10, true, lively_material());
  System s2 = make_system(reversed, b, 1e-6, -10, true, lively_material());
  s1.setup();
  s2.setup();
  s1.run(1500);
  s2.run(1500);
  const auto& p1 = s1.particles();
  const auto& p2 = s2.particles();
  const std::size_t n = p1.size();
  double worst_x = 0, worst_v = 0, worst_w = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = n - 1 - i;
    double dx = p1.x[i] - p2.x[k];
    dx -= b.length * std::round(dx / b.length);
    worst_x = std::max({worst_x, std::fabs(dx), std::fabs(p1.y[i] - p2.y[k])});
    worst_v = std::max({worst_v, std::fabs(p1.vx[i] - p2.vx[k]), std::fabs(p1.vy[i] - p2.vy[k])});
    worst_w = std::max(worst_w, std::fabs(p1.omega[i] - p2.omega[k]));
  }
  EXPECT_LT(worst_x, 1e-14);
  EXPECT_LT(worst_v, 1e-11);
  EXPECT_LT(worst_w, 1e-8);
  EXPECT_GT(s1.contact_count(), 30u);
}

// An oblique collision with spin behaves identically in the middle of the box and straddling
// the periodic seam at x = L (same relative motion to round-off of the absolute x).
TEST(Periodic, PairAcrossTheSeamIsTheSamePair) {
  auto run = [](double xc) {
    System sys(box(0.1, 0, 0.1), [] {
      SystemConfig c;
      c.dt = 1e-6;
      return c;
    }());
    const int m = sys.add_material(lively_material());
    sys.set_pair_material(0, 0, m);
    auto wrap = [](double x) { return x < 0 ? x + 0.1 : (x >= 0.1 ? x - 0.1 : x); };
    sys.add_particle(wrap(xc - 2.2e-3), 0.05, 2.5e-3, kRho, 0, 0.05, 0.0, 30);
    sys.add_particle(wrap(xc + 2.2e-3), 0.0515, 2.0e-3, kRho, 0, -0.05, 0.0, -45);
    sys.setup();
    std::vector<double> traj;
    for (int s = 0; s < 8000; ++s) {
      sys.step();
      const auto& p = sys.particles();
      double dx = p.x[1] - p.x[0];
      dx -= 0.1 * std::round(dx / 0.1);
      traj.insert(traj.end(), {dx, p.y[1] - p.y[0], p.vx[0], p.vy[0], p.vx[1], p.vy[1],
                               p.omega[0], p.omega[1]});
    }
    return traj;
  };
  const auto mid = run(0.05), seam = run(0.0);
  ASSERT_EQ(mid.size(), seam.size());
  // Scales: 2.5 mm for the relative position, 0.05 m/s, 50 rad/s. The only difference between
  // the runs is the rounding of absolute x (x ~ 0.05 vs ~0.1 and ~0), which the collision
  // with active Coulomb caps amplifies to ~1e-11 of these scales; an error in the seam
  // handling would be of order 1.
  const double scale[8] = {2.5e-3, 2.5e-3, 0.05, 0.05, 0.05, 0.05, 50, 50};
  double worst = 0;
  for (std::size_t k = 0; k < mid.size(); ++k)
    worst = std::max(worst, std::fabs(mid[k] - seam[k]) / scale[k % 8]);
  EXPECT_LT(worst, 1e-10);
  // And they did collide (relative spin changed).
  EXPECT_GT(std::fabs(mid.back() - (-45)), 1.0);
}

// Rebuilding the neighbour list every step or every few hundred steps gives the same bits:
// the contact history (including sticking contacts on the floor) is carried over exactly and
// the force sums do not depend on the list.
TEST(NeighborList, HistorySurvivesRebuildsBitForBit) {
  auto disks = lattice(10, 6, 0.0, 0.003, 5, 0.03);
  const Box b = box(0.049, -0.01, 0.1);
  System often = make_system(disks, b, 1e-6, -10, true, lively_material(), /*skin=*/2e-7);
  System rarely = make_system(disks, b, 1e-6, -10, true, lively_material(), /*skin=*/2e-3);
  often.setup();
  rarely.setup();
  often.run(3000);
  rarely.run(3000);
  EXPECT_GT(often.neighbor_builds(), 20 * rarely.neighbor_builds());
  const auto& p1 = often.particles();
  const auto& p2 = rarely.particles();
  for (std::size_t i = 0; i < p1.size(); ++i) {
    ASSERT_EQ(p1.x[i], p2.x[i]) << i;
    ASSERT_EQ(p1.y[i], p2.y[i]) << i;
    ASSERT_EQ(p1.vx[i], p2.vx[i]) << i;
    ASSERT_EQ(p1.omega[i], p2.omega[i]) << i;
  }
  // Non-trivial history was involved.
  const auto h = rarely.contact_history();
  double hmax = 0;
  for (const auto& r : h) hmax = std::max(hmax, std::hypot(r.history.xt, r.history.yt));
  EXPECT_GT(hmax, 1e-7);
}

// The force loop gives the same bits on 1, 2 and 3 threads (system large enough for the
// parallel path, kParallelMin).
TEST(Determinism, BitIdenticalForOneAndTwoThreads) {
  auto disks = lattice(60, 45, 0.0, 0.003, 9, 0.03);
  ASSERT_GT(disks.size(), static_cast<std::size_t>(kParallelMin));
  const Box b = box(60 * 4.9e-3, -0.01, 0.3);
  auto run = [&](int threads) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    System sys = make_system(disks, b, 1e-6, -10, true, lively_material());
    sys.setup();
    sys.run(60);
    omp_set_num_threads(before);
    return sys.particles();
  };
  // 3 threads: two share boundaries, one of them inside a thread's pairs and another's
  // particles (the cross pairs of System::compute_forces).
  const Particles a = run(1);
  for (int threads : {2, 3}) {
    const Particles c = run(threads);
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.x[i], c.x[i]) << i << " on " << threads << " threads";
      ASSERT_EQ(a.vy[i], c.vy[i]) << i;
      ASSERT_EQ(a.omega[i], c.omega[i]) << i;
      ASSERT_EQ(a.torque[i], c.torque[i]) << i;
      ASSERT_EQ(a.fx[i], c.fx[i]) << i;
    }
  }
}

// Resume from a checkpoint (state, forces, history) is bit-identical to an uninterrupted run.
TEST(Checkpoint, ResumeIsBitIdentical) {
  auto disks = lattice(10, 6, 0.0, 0.003, 21, 0.03);
  const Box b = box(0.049, -0.01, 0.1);
  System full = make_system(disks, b, 1e-6, -10, true, lively_material());
  full.setup();
  full.run(2000);

  System first = make_system(disks, b, 1e-6, -10, true, lively_material());
  first.setup();
  first.run(1000);
  System second = make_system(disks, b, 1e-6, -10, true, lively_material());
  second.particles() = first.particles();
  second.set_time(first.time(), first.step_count());
  second.set_contact_history(first.contact_history());
  second.setup(/*compute_forces=*/false);
  second.run(1000);
  const auto& p1 = full.particles();
  const auto& p2 = second.particles();
  for (std::size_t i = 0; i < p1.size(); ++i) {
    ASSERT_EQ(p1.x[i], p2.x[i]) << i;
    ASSERT_EQ(p1.vx[i], p2.vx[i]) << i;
    ASSERT_EQ(p1.omega[i], p2.omega[i]) << i;
  }
  EXPECT_EQ(full.step_count(), second.step_count());
}

// --- walls ---

double hertz_overlap(double weight, double k_n, double r_eff) {
  return std::pow(weight / (k_n * std::sqrt(r_eff)), 2.0 / 3.0);
}

// Settles a single disk under gravity; returns the system.
System settle_disk(const std::function<void(System&, int)>& add_walls, double x, double y,
                   double R, int steps = 40000,
                   const PairMaterial& mat = PairMaterial::paper_substrate()) {
  SystemConfig cfg;
  cfg.dt = 2e-5;
  cfg.gravity_y = -10;
  cfg.law.damping_mode = DampingMode::stable;
  System sys(box(1.0, -0.1, 0.2), cfg);
  const int m = sys.add_material(mat);
  sys.set_pair_material(0, 0, m);
  add_walls(sys, m);
  sys.add_particle(x, y, R, kRho, 0);
  sys.setup();
  sys.run(steps);
  return sys;
}

TEST(Walls, DiskRestsOnFloorAtHertzOverlap) {
  const double R = 2.5e-3;
  System sys = settle_disk([](System& s, int m) { s.walls().add_line(0, 0, 0, 1, m); }, 0.3, R, R);
  const double weight = sphere_mass(R, kRho) * 10;
  EXPECT_NEAR(sys.particles().y[0], R - hertz_overlap(weight, 1e6, R), 1e-12);
  EXPECT_NEAR(sys.particles().vy[0], 0.0, 1e-9);
}

// A frictionless disk in a concave groove (arc of radius r >= R, lower half: a bowl) settles
// at its bottom with the wall/gran overlap (R_eff = R): |x - c| = r - R + delta.
TEST(Walls, DiskSettlesAtTheBottomOfAConcaveArc) {
  const double R = 2.0e-3, r = 2.5e-3, cx = 0.4, cy = 0.05;
  System sys = settle_disk(
      [&](System& s, int m) { s.walls().add_arc(cx, cy, r, -M_PI, 0.0, m); }, cx,
      cy - (r - R), R, 80000, [] {
        PairMaterial m;
        m.k_n = 1e6;
        m.eta_n0 = 5e5;
        return m;
      }());
  const auto& p = sys.particles();
  const double weight = sphere_mass(R, kRho) * 10;
  EXPECT_NEAR(p.x[0], cx, 1e-9);
  EXPECT_NEAR(std::hypot(p.x[0] - cx, p.y[0] - cy), r - R + hertz_overlap(weight, 1e6, R), 1e-10);
  EXPECT_EQ(sys.contact_count(), 1u);
}

// Two collinear segments of a polyline: a disk anywhere across their joint touches exactly
// one element (segment interior or the joint vertex) with the same force.
class PolylineJoint : public ::testing::TestWithParam<double> {};
TEST_P(PolylineJoint, ExactlyOneContactWithTheSameForce) {
  const double R = 2.5e-3, delta = 1e-5;
  SystemConfig cfg;
  cfg.dt = 1e-6;
  System sys(box(1.0, -0.1, 0.2), cfg);
  const int m = sys.add_material(test::elastic_material());
  sys.set_pair_material(0, 0, m);
  sys.walls().add_polyline({0.2, 0.5, 0.8}, {0.0, 0.0, 0.0}, false, m);
  sys.add_particle(0.5 + GetParam(), R - delta, R, kRho, 0);
  sys.setup();
  EXPECT_EQ(sys.contact_count(), 1u);
  EXPECT_NEAR(sys.particles().fy[0], 1e6 * std::sqrt(R) * std::pow(delta, 1.5), 1e-12);
  EXPECT_NEAR(sys.particles().fx[0], 0.0, 1e-16);
}
INSTANTIATE_TEST_SUITE_P(Offsets, PolylineJoint, ::testing::Values(-1e-3, -1e-12, 0.0, 1e-12, 1e-3));

// At a convex corner the vertex pushes along the line from the corner to the centre.
TEST(Walls, ConvexCornerVertexPushesRadially) {
  const double R = 2.5e-3, delta = 2e-5;
  SystemConfig cfg;
  cfg.dt = 1e-6;
  System sys(box(1.0, -0.1, 0.2), cfg);
  const int m = sys.add_material(test::elastic_material());
  sys.set_pair_material(0, 0, m);
  // A step: floor at y = 0 for x < 0.5, the corner at (0.5, 0), down to y = -0.05.
  sys.walls().add_polyline({0.3, 0.5, 0.5}, {0.0, 0.0, -0.05}, false, m);
  // Centre in the corner's outer quadrant (beyond both segments' ends).
  const double d = R - delta, ang = M_PI / 6;
  sys.add_particle(0.5 + d * std::cos(ang), d * std::sin(ang), R, kRho, 0);
  sys.setup();
  EXPECT_EQ(sys.contact_count(), 1u);
  const double f = 1e6 * std::sqrt(R) * std::pow(delta, 1.5);
  EXPECT_NEAR(sys.particles().fx[0], f * std::cos(ang), 1e-12);
  EXPECT_NEAR(sys.particles().fy[0], f * std::sin(ang), 1e-12);
}

// Disks hitting a free rigid body (segments + a groove, friction and damping on): total
// linear and angular momentum of disks + body are conserved.
TEST(Bodies, MomentumAndAngularMomentumAreConserved) {
  SystemConfig cfg;
  cfg.dt = 1e-6;
  System sys(box(1.0, -0.5, 0.5, /*periodic=*/false), cfg);
  const int m = sys.add_material(lively_material());
  sys.set_pair_material(0, 0, m);
  RigidBody body;
  body.x = 0.5;
  body.y = 0.0;
  body.mass = 0.01;
  body.inertia = 0.01 * 0.02 * 0.02 / 3;
  body.gravity = false;
  const int b = sys.add_body(body);
  sys.walls().add_polyline({-0.02, -0.005, 0.005, 0.02}, {0, 0, 0, 0}, false, m, b);
  sys.walls().add_arc(0.0, 0.0, 2.6e-3, 0.0, M_PI, m, b);
  const double R = 2.5e-3;
  sys.add_particle(0.5 - 0.01, -R - 1e-4, R, kRho, 0, 0.02, 0.3, 10);
  sys.add_particle(0.5 + 0.012, -R - 3e-4, R, kRho, 0, -0.05, 0.2, -5);
  sys.add_particle(0.5 + 0.0001, -3e-3, 2.0e-3, kRho, 0, 0.0, 0.25, 0);
  sys.setup();
  auto momentum = [&](double& px, double& py, double& L) {
    const auto& p = sys.particles();
    const RigidBody& rb = sys.body(b);
    px = rb.mass * rb.vx;
    py = rb.mass * rb.vy;
    L = rb.inertia * rb.omega + rb.mass * (rb.x * rb.vy - rb.y * rb.vx);
    for (std::size_t i = 0; i < p.size(); ++i) {
      px += p.mass[i] * p.vx[i];
      py += p.mass[i] * p.vy[i];
      L += p.inertia[i] * p.omega[i] + p.mass[i] * (p.x[i] * p.vy[i] - p.y[i] * p.vx[i]);
    }
  };
  double px0, py0, L0;
  momentum(px0, py0, L0);
  std::size_t max_contacts = 0;
  for (int s = 0; s < 20000; ++s) {
    sys.step();
    max_contacts = std::max(max_contacts, sys.contact_count());
  }
  double px, py, L;
  momentum(px, py, L);
  EXPECT_GE(max_contacts, 2u);
  EXPECT_GT(sys.body(b).vy, 1e-3);  // the body was pushed
  EXPECT_NEAR(px, px0, 1e-15);
  EXPECT_NEAR(py, py0, 1e-15);
  EXPECT_NEAR(L, L0, 1e-15);
}

// The external wrench is evaluated every step at the new pose: a body on a spring (no
// contacts) oscillates at sqrt(k/M).
TEST(Bodies, ExternalCallbackDrivesTheBody) {
  SystemConfig cfg;
  cfg.dt = 1e-4;
  System sys(box(1.0, -0.5, 0.5), cfg);
  const int m = sys.add_material(test::elastic_material());
  sys.set_pair_material(0, 0, m);
  RigidBody body;
  body.x = 0.51;
  body.mass = 8.5e-2;
  body.lock_rotation = true;
  body.gravity = false;
  body.external = [](const RigidBody& rb, double) { return Wrench{-70.0 * (rb.x - 0.5), 0, 0}; };
  const int b = sys.add_body(body);
  sys.add_particle(0.1, 0.3, 2.5e-3, kRho, 0);
  sys.setup();
  const double w = std::sqrt(70.0 / 8.5e-2);
  const int steps = static_cast<int>(std::round(M_PI / w / cfg.dt));
  sys.run(steps);
  EXPECT_NEAR(sys.body(b).x - 0.5, 0.01 * std::cos(w * sys.time()), 2e-5);
}

// --- errors ---

TEST(Errors, NumericalFailuresNameParticleAndStep) {
  auto disks = lattice(4, 1, 0.01, 0.01, 1, 0.0);
  {
    System sys = make_system(disks, box(0.1, 0, 0.1), 1e-6, 0, false, lively_material());
    sys.setup();
    sys.run(3);
    sys.particles().vy[2] = NAN;
    try {
      sys.step();
      FAIL() << "no error";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("particle 2"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("step 4"), std::string::npos) << e.what();
    }
  }
  {
    System sys = make_system(disks, box(0.1, 0, 0.1), 1e-3, 0, false, lively_material());
    sys.particles().vy[1] = 200;  // leaves y_hi = 0.1 within one step
    sys.setup();
    try {
      sys.step();
      FAIL() << "no error";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("particle 1"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("left the box"), std::string::npos) << e.what();
    }
  }
  {
    System sys = make_system(disks, box(0.1, 0, 0.1), 1e-6, 0, false, lively_material());
    sys.particles().x[3] = sys.particles().x[2] + 1e-3;  // overlap ~ 4 mm >> 0.5 R
    EXPECT_THROW(sys.setup(), NumericalError);
  }
  {
    System sys = make_system(disks, box(0.1, 0, 0.1), 1e-6, 0, false, lively_material());
    sys.set_pair_material(0, 1, 5);  // type 1 unused: fine; material index bad only if used
    sys.particles().type[0] = 1;
    EXPECT_THROW(sys.setup(), UsageError);
  }
}

}  // namespace
}  // namespace gs::dem
