// DampingMode::stable_implicit_walls: the backward-Euler wall dashpot (implicit_walls.hpp).
// References: the analytic solution of the contact ODE and the exact law at a step small
// enough to resolve the dashpot (eta w dt < 0.1), i.e. an independent discretisation.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "dem/implicit_walls.hpp"
#include "dem/system.hpp"

namespace gs::dem {
namespace {

constexpr double kR = 2.5e-3, kRho = 2.5e4, kG = 10.0;

double sphere_mass(double r) { return 4.0 / 3.0 * M_PI * r * r * r * kRho; }

// Hertz overlap of a contact carrying force f [N] (R_eff = kR).
double rest_overlap(const PairMaterial& mat, double f) {
  return std::pow(f / (mat.k_n * std::sqrt(kR)), 2.0 / 3.0);
}

// A 10 m periodic box with a floor line y = 0 of material `mat`, gravity (gx, -kG) and no
// particle yet (material index 0, type 0).
System floor_system(DampingMode mode, double dt, const PairMaterial& mat, double gx = 0) {
  SystemConfig cfg;
  cfg.dt = dt;
  cfg.gravity_x = gx;
  cfg.gravity_y = -kG;
  cfg.law.damping_mode = mode;
  Box b;
  b.length = 10.0;
  b.y_lo = -0.01;
  b.y_hi = 0.1;
  System sys(b, cfg);
  const int id = sys.add_material(mat);
  sys.set_pair_material(0, 0, id);
  sys.walls().add_line(0, 0, 0, 1, id);
  return sys;
}

// ... with one disk resting on the floor, launched at vx.
System disk_on_floor(DampingMode mode, double dt, const PairMaterial& mat, double gx, double vx) {
  System sys = floor_system(mode, dt, mat, gx);
  sys.add_particle(5.0, kR - rest_overlap(mat, sphere_mass(kR) * kG), kR, kRho, 0, vx, 0, 0);
  sys.setup();
  return sys;
}

// --- One contact's solve ----------------------------------------------------------------

ImplicitWallContact contact(double spring, double crit) {
  ImplicitWallContact c;
  c.tx = 1;
  c.ty = 0;
  c.eta = 100;
  c.k = 2;
  c.crit = crit;
  c.spring = spring;
  c.hx = -spring / c.k;
  return c;
}

TEST(ImplicitDashpot, MakesTheNewVelocityConsistentWithTheDashpot) {
  const double dt = 1e-3, w = 50, s_pred = 0.2;
  const DashpotSolution d = solve_dashpot(contact(0.01, 1e9), s_pred, w, dt);
  const double s_new = s_pred + dt * w * d.dashpot;
  EXPECT_NEAR(d.dashpot, -100 * s_new, 1e-12);  // D = -eta s'
  EXPECT_FALSE(d.sliding);
  EXPECT_DOUBLE_EQ(d.force, 0.01 + d.dashpot);
}

TEST(ImplicitDashpot, CapsSpringPlusDashpotAndResetsLikePairGranular) {
  const double dt = 1e-3, w = 50, s_pred = 0.2;
  const ImplicitWallContact c = contact(0.01, 0.5);
  const DashpotSolution d = solve_dashpot(c, s_pred, w, dt);
  EXPECT_TRUE(d.sliding);
  EXPECT_DOUBLE_EQ(d.force, -0.5);
  EXPECT_DOUBLE_EQ(d.dashpot, -0.5 - 0.01);
  // The reset makes -k xi - eta s' equal the capped force at the velocity the step produces.
  const double s_new = s_pred + dt * w * d.dashpot;
  EXPECT_NEAR(-c.k * d.hx - c.eta * s_new, -0.5, 1e-12);
  EXPECT_EQ(d.hy, 0.0);
}

// --- A disk on a slider-material floor, pushed along the floor --------------------------
// With g_t along the tangent t and no rolling resistance, the slip s = v·t - R w obeys
//   xi'' + w eta xi' + w k xi = g_t,  s = xi',  w = 1/m + R^2/I,
// so from rest s(t) = g_t (e^{r1 t} - e^{r2 t})/(r1 - r2): after a transient of 1/(w eta)
// the contact creeps at ~ g_t/(w eta), 1e-7 m/s here, while the disk rolls at ~ cm/s.

struct DiskOnFloor {
  double eta = 0, w = 0, k = 0, g_t = 0;
  double slip_exact(double t) const {
    const double b = w * eta, c = w * k;
    const double r1 = -2 * c / (b + std::sqrt(b * b - 4 * c));  // slow root, no cancellation
    const double r2 = c / r1;
    return g_t * (std::exp(r1 * t) - std::exp(r2 * t)) / (r1 - r2);
  }
};

// The slip after `t_end` of the simulation, and the model it should follow.
double simulated_slip(DampingMode mode, double dt, double t_end, DiskOnFloor* model) {
  const double g_t = 1.0;  // t = e_z x n = (-1, 0) on a floor
  const PairMaterial mat = PairMaterial::paper_slider();
  System sys = disk_on_floor(mode, dt, mat, -g_t, 0);
  sys.run(static_cast<std::int64_t>(std::llround(t_end / dt)));
  const Particles& p = sys.particles();
  if (model != nullptr) {
    const double m = sphere_mass(kR);
    model->eta = mat.x_gammat * mat.eta_n0 * std::sqrt(kR * rest_overlap(mat, m * kG)) * m;
    model->w = 1 / m + kR * kR / p.inertia[0];
    model->k = mat.k_t;
    model->g_t = g_t;
  }
  return -p.vx[0] - kR * p.omega[0];
}

TEST(ImplicitWalls, TheAnalyticCreepIsWhatTheExactLawGivesAtASmallStep) {
  // Guards the model: eta w dt = 0.06 here, the exact law resolves the dashpot.
  DiskOnFloor model;
  const double t = 2e-4;
  const double s = simulated_slip(DampingMode::exact, 1e-8, t, &model);
  EXPECT_GT(model.eta * model.w * 1e-8, 0.01);
  EXPECT_NEAR(s, model.slip_exact(t), 0.01 * model.slip_exact(t));
}

TEST(ImplicitWalls, CreepsAtTheExactRateAtThePapersStep) {
  const double dt = 5e-5;  // eta w dt ~ 300
  for (double t : {2e-3, 2e-2, 0.1}) {
    DiskOnFloor model;
    const double s = simulated_slip(DampingMode::stable_implicit_walls, dt, t, &model);
    ASSERT_GT(model.eta * model.w * dt, 100);
    EXPECT_NEAR(s, model.slip_exact(t), 0.01 * model.slip_exact(t)) << "t = " << t;
    // The cap alone creeps ~ eta w dt · safety = 3600x faster: the reason for this mode.
    const double capped = simulated_slip(DampingMode::stable, dt, t, nullptr);
    EXPECT_GT(capped, 1000 * model.slip_exact(t)) << "t = " << t;
  }
}

// --- A body on a disk on a floor: contacts coupled through the disk and the body ---------
// A locked rigid body (a segment of slider material) rests on one disk that rests on the
// slider-material floor; a constant force pushes the body along x. The disk rolls between
// the two surfaces; both contacts creep. Reference: the exact law at dt = 1e-8.

struct Sandwich {
  double body_vx, slip_floor, slip_body;
};

// A body of mass M (rotation locked, its flat base of material `mat`) resting on `disks`
// disks in a row on the floor, at the Hertz overlaps of rest, pushed along +x by 0.2 M g.
// Returns the body's index; the caller sets up.
int add_body_on_disks(System& sys, const PairMaterial& mat, int material, int disks, double M) {
  const double m = sphere_mass(kR);
  // Overlaps at rest: the body's weight shared on top, body share + disk below.
  const double top = rest_overlap(mat, M * kG / disks);
  const double yc = kR - rest_overlap(mat, (M / disks + m) * kG);
  for (int k = 0; k < disks; ++k) sys.add_particle(5.0 + 2.2 * kR * k, yc, kR, kRho, 0);
  RigidBody body;
  body.x = 5.0 + 1.1 * kR * (disks - 1);
  body.y = yc + kR - top;
  body.mass = M;
  body.inertia = 1;
  body.lock_rotation = true;
  body.ext_fx = 0.2 * M * kG;
  const int bi = sys.add_body(body);
  sys.walls().add_segment(-0.1, 0, 0.1, 0, material, bi);
  return bi;
}

Sandwich sandwich(DampingMode mode, double dt, double t_end) {
  const PairMaterial mat = PairMaterial::paper_slider();
  System sys = floor_system(mode, dt, mat);
  const int sli = 0;
  const int bi = add_body_on_disks(sys, mat, sli, 1, 2 * sphere_mass(kR));
  sys.setup();
  sys.run(static_cast<std::int64_t>(std::llround(t_end / dt)));
  const Particles& p = sys.particles();
  const RigidBody& rb = sys.body(bi);
  Sandwich out;
  out.body_vx = rb.vx;
  out.slip_floor = -p.vx[0] - kR * p.omega[0];            // floor: n = +y, t = -x
  out.slip_body = (p.vx[0] - rb.vx) - kR * p.omega[0];    // body: n = -y, t = +x
  return out;
}

TEST(ImplicitWalls, CoupledContactsFollowTheExactLaw) {
  const double t = 2e-3;
  const Sandwich ref = sandwich(DampingMode::exact, 1e-8, t);
  const Sandwich imp = sandwich(DampingMode::stable_implicit_walls, 5e-5, t);
  const Sandwich cap = sandwich(DampingMode::stable, 5e-5, t);
  ASSERT_GT(std::fabs(ref.slip_floor), 0);
  ASSERT_GT(std::fabs(ref.slip_body), 0);
  EXPECT_NEAR(imp.body_vx, ref.body_vx, 1e-3 * std::fabs(ref.body_vx));
  EXPECT_NEAR(imp.slip_floor, ref.slip_floor, 0.01 * std::fabs(ref.slip_floor));
  EXPECT_NEAR(imp.slip_body, ref.slip_body, 0.01 * std::fabs(ref.slip_body));
  EXPECT_GT(std::fabs(cap.slip_body), 100 * std::fabs(ref.slip_body));
}

// --- The law's reset with an overdamped dashpot: sliding friction vanishes ---------------
// A disk launched sliding at v0 = 0.1 m/s without spin on a slider-material floor. Coulomb
// friction would stop the slip within v0/(3.5 mu g) = 2.9 ms and leave it rolling at v0/1.4.
// The law's first capped step resets the history to xi = -(F_crit t + eta v)/k_t, i.e. a
// spring of eta·v/k_t = 282 m, whose force then cancels the dashpot: F_t ~ 0 while the disk
// keeps sliding, for ~eta/k_t = 2800 s. The exact law at a resolving step does this, and so
// does the implicit dashpot (it is that law). The stable cap does it on a smaller scale: its
// eta_cap·v = 0.08 N still exceeds mu F_n = 0.016 N, so the disk keeps most of its speed too
// (0.094 m/s after 10 ms, against the 0.071 m/s of Coulomb friction).
double speed_after_sliding(DampingMode mode, double dt) {
  System sys = disk_on_floor(mode, dt, PairMaterial::paper_slider(), 0, 0.1);
  sys.run(static_cast<std::int64_t>(std::llround(0.01 / dt)));
  return sys.particles().vx[0];
}

TEST(ImplicitWalls, TheLawsResetRemovesSlidingFrictionWhenTheDashpotDominates) {
  const double coulomb = 0.1 / 1.4;  // rolling after a Coulomb slip
  EXPECT_GT(speed_after_sliding(DampingMode::exact, 2e-8), 0.999 * 0.1);
  EXPECT_GT(speed_after_sliding(DampingMode::stable_implicit_walls, 5e-5), 0.99 * 0.1);
  const double stable = speed_after_sliding(DampingMode::stable, 5e-5);
  EXPECT_LT(stable, 0.95 * 0.1);
  EXPECT_GT(stable, coulomb + 0.5 * (0.1 - coulomb));
}

// friction_loss_speed: below it a sliding disk ends rolling at v0/1.4 as with Coulomb
// friction (the dashpot stops the slip), far above it the disk keeps sliding (exact law).
TEST(ImplicitWalls, FrictionLossSpeedSeparatesTheTwoRegimes) {
  const PairMaterial mat = PairMaterial::paper_slider();
  const double m = sphere_mass(kR);
  const double v_star = friction_loss_speed(mat, kR, m, m * kG);
  EXPECT_NEAR(v_star, 5.8e-6, 0.1e-6);  // mu g / (x_gammat eta_n0 a), a = 3.45e-4 m
  auto final_speed = [&](double v0) {
    System sys = disk_on_floor(DampingMode::exact, 2e-8, mat, 0, v0);
    sys.run(10000);  // 2e-4 s: > 10 Coulomb stopping times v0/(3.5 mu g) at 30 v*
    return sys.particles().vx[0] / v0;
  };
  EXPECT_NEAR(final_speed(0.3 * v_star), 1 / 1.4, 0.02);
  EXPECT_GT(final_speed(30 * v_star), 0.95);
  PairMaterial undamped;
  undamped.k_n = 1e6;
  EXPECT_EQ(friction_loss_speed(undamped, kR, m, m * kG), HUGE_VAL);
  EXPECT_NEAR(rolling_friction_loss_speed(PairMaterial::paper_substrate(), 0.016), 1.6e-5, 1e-9);
}

// Where the cap does not bind (every contact of a soft material), the mode is `stable`.
TEST(ImplicitWalls, SameBitsAsStableWhereTheCapDoesNotBind) {
  auto run = [](DampingMode mode) {
    PairMaterial mat = PairMaterial::paper_slider();
    mat.x_gammat = 1e-3;  // eta w dt ~ 3e-5
    System sys = floor_system(mode, 5e-5, mat, -1);
    sys.add_particle(0.5, kR * 0.99, kR, kRho, 0);
    sys.setup();
    sys.run(2000);
    return std::array<double, 3>{sys.particles().x[0], sys.particles().vx[0],
                                 sys.particles().omega[0]};
  };
  EXPECT_EQ(run(DampingMode::stable_implicit_walls), run(DampingMode::stable));
}

// --- Convergence of the Gauss–Seidel pass -------------------------------------------------
// A body pushed along on n disks couples their contacts through 1/M. With the body twice a
// disk's mass the pass converges at every evaluation; with it 100 times lighter than a disk
// its contacts (tiny normal forces, all at the Coulomb cap) make the sweeps cycle without
// converging in kMaxImplicitSweeps (measured: all 21 evaluations). The paper's slider is ~50
// disk masses over ~50 contacts: 2–4 sweeps. The System counts such evaluations rather than
// passing them silently.
std::int64_t unconverged_with_body_mass(double body_mass_over_disk, int disks) {
  const PairMaterial mat = PairMaterial::paper_slider();
  System sys = floor_system(DampingMode::stable_implicit_walls, 5e-5, mat);
  add_body_on_disks(sys, mat, 0, disks, body_mass_over_disk * sphere_mass(kR));
  sys.setup();
  sys.run(20);
  return sys.implicit_unconverged();
}

TEST(ImplicitWalls, AnUnconvergedPassIsCounted) {
  EXPECT_EQ(unconverged_with_body_mass(2.0, 2), 0);
  EXPECT_GT(unconverged_with_body_mass(1e-2, 2), 0);
}

}  // namespace
}  // namespace gs::dem
