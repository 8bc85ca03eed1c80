// The block-spring-friction problem with the DEM's Coulomb contacts, against its analytic
// solution.
//
// Set-up (no bed, no gravity): three disks of mass 1e12 kg (immobile on the time scale of the
// test) under a rigid block of mass M whose flat base is a wall segment; the block is pressed
// onto them by a constant external force N, cannot rotate, and is pulled by the spring k whose
// free end moves at speed c. With one friction coefficient mu (static = kinetic), the block
//   sticks while k c t < mu N  (the spring force is balanced by the static friction),
//   slips at t_s = mu N / (k c), and then follows v = c (1 - cos w t'), F = mu N + (k c/w) sin w t'
//   with w = sqrt(k/M), t' = t - t_s: a periodic motion of period 2 pi/w whose force
//   oscillates by 2 k c / w about mu N, the slider coming to rest once per period.
// The contact's tangential stiffness (k_t = 1e4 N/m per disk) is far above k, so the elastic
// pre-slip (x = F/(3 k_t)) is small; the stick test accounts for it exactly.
// Tangential damping is off (x_gammat = 0): the disks' wall-convention m_eff = m_i = 1e12 kg
// would make eta_t huge, and the stable mode's cap 1/(safety dt w_t) ~ M/(4 dt) then acts,
// while the block decelerates, like an added mass of ~M/4 per contact (measured: the period
// 10% long and the block never coming to rest) — an artefact of immobile heavy disks, not of
// the paper's contacts, where m_eff is a grain's mass.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dem/system.hpp"
#include "scene/spring.hpp"

namespace gs::scene {
namespace {

constexpr double kM = 0.085, kK = 70.0, kN = 0.85, kMu = 0.5, kC = 0.01, kR = 2.5e-3, kDt = 1e-5,
                 kKt = 1e4;

struct Trace {
  std::vector<double> t, f, v, contact_fx;
};

Trace run_block(double duration) {
  dem::SystemConfig cfg;
  cfg.dt = kDt;
  cfg.law.damping_mode = dem::DampingMode::stable;
  dem::System sys(dem::Box{0.0, 1.0, -0.1, 0.1, true}, cfg);
  dem::PairMaterial contact;
  contact.k_n = 1e6;
  contact.eta_n0 = 5e5;
  contact.k_t = kKt;
  contact.x_gammat = 0;  // see the note on tangential damping above
  contact.mu_t = kMu;
  const int m = sys.add_material(contact);
  sys.set_pair_material(0, 0, m);
  for (double x : {0.45, 0.5, 0.55}) sys.add_particle_with_mass(x, 0.0, kR, 1e12, 0);
  // Hertz overlap under N/3 per disk: delta = (F / (k_n sqrt(R)))^(2/3).
  const double delta = std::pow(kN / 3 / (contact.k_n * std::sqrt(kR)), 2.0 / 3.0);
  dem::RigidBody block;
  block.x = 0.5;
  block.y = kR - delta;
  block.mass = kM;
  block.inertia = 1e-3;
  block.lock_rotation = true;
  block.gravity = false;
  block.ext_fy = -kN;
  const int b = sys.add_body(block);
  sys.walls().add_segment(-0.1, 0.0, 0.1, 0.0, m, b);
  sys.setup();
  Spring sp = attach_spring(sys, b, kK);
  sys.run(static_cast<std::int64_t>(0.05 / kDt));  // settle the normal contacts
  sp = start_pulling(sys, sp, kC);
  Trace tr;
  const auto steps = static_cast<std::int64_t>(duration / kDt);
  for (std::int64_t s = 0; s < steps; ++s) {
    sys.step();
    const auto& body = sys.body(b);
    tr.t.push_back(sys.time() - sp.t0);
    tr.f.push_back(sp.force(body.x, sys.time()));
    tr.v.push_back(body.vx);
    tr.contact_fx.push_back(body.contact_fx);
  }
  return tr;
}

const Trace& trace() {
  static const Trace tr = run_block(1.5);
  return tr;
}

TEST(BlockSpringFriction, SticksWithTheSpringBalancedByFriction) {
  const Trace& tr = trace();
  const double t_slip = kMu * kN / (kK * kC);  // 0.607 s
  double residual = 0, force = 0;
  for (std::size_t i = 0; i < tr.t.size(); ++i) {
    if (tr.t[i] < 0.1 || tr.t[i] > 0.8 * t_slip) continue;
    ASSERT_LT(std::fabs(tr.v[i]), 5e-3 * kC) << "t = " << tr.t[i];  // elastic pre-slip k c/(3 k_t)
    // The spring and the three contacts' tangential springs in series.
    const double f = kK * kC * tr.t[i] * 3 * kKt / (kK + 3 * kKt);
    ASSERT_NEAR(tr.f[i], f, 1e-3 * f) << "t = " << tr.t[i];
    // Static balance: friction = -spring force, up to M a of the (undamped) tangential
    // contact vibration the start of the pull excites (amplitude ~7e-4 N), which averages out.
    ASSERT_NEAR(tr.f[i] + tr.contact_fx[i], 0.0, 2e-3) << "t = " << tr.t[i];
    residual += tr.f[i] + tr.contact_fx[i];
    force += tr.f[i];
  }
  EXPECT_LT(std::fabs(residual), 1e-3 * force);
}

TEST(BlockSpringFriction, SlipOnsetPeriodAndForceOscillationMatchTheAnalyticSolution) {
  const Trace& tr = trace();
  const double t_slip = kMu * kN / (kK * kC);
  const double w = std::sqrt(kK / kM);
  std::size_t onset = 0;
  while (onset < tr.v.size() && tr.v[onset] < 0.01 * kC) ++onset;
  ASSERT_LT(onset, tr.v.size());
  EXPECT_NEAR(tr.t[onset], t_slip, 0.02 * t_slip);
  // Upward crossings of v = c: once per period (w t' = pi/2 + 2 pi n).
  std::vector<double> up;
  for (std::size_t i = onset + 1; i < tr.v.size(); ++i)
    if (tr.v[i - 1] < kC && tr.v[i] >= kC) up.push_back(tr.t[i]);
  ASSERT_GE(up.size(), 3u);
  const double period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  EXPECT_NEAR(period, 2 * M_PI / w, 0.01 * 2 * M_PI / w);
  // Over whole periods after the onset: force range 2 k c / w about mu N; v in [0, 2c].
  double fmin = 1e300, fmax = -1e300, fsum = 0, vmin = 1e300, vmax = -1e300;
  std::size_t n = 0;
  for (std::size_t i = 0; i < tr.t.size(); ++i) {
    if (tr.t[i] < up.front() || tr.t[i] >= up.back()) continue;
    fmin = std::min(fmin, tr.f[i]);
    fmax = std::max(fmax, tr.f[i]);
    vmin = std::min(vmin, tr.v[i]);
    vmax = std::max(vmax, tr.v[i]);
    fsum += tr.f[i];
    ++n;
  }
  const double swing = 2 * kK * kC / w;  // 0.0488 N
  EXPECT_NEAR(fmax - fmin, swing, 0.05 * swing);
  EXPECT_NEAR(fsum / static_cast<double>(n), kMu * kN, 0.01 * kMu * kN);
  EXPECT_NEAR(vmax, 2 * kC, 0.05 * kC);
  EXPECT_NEAR(vmin, 0.0, 0.05 * kC);
}

}  // namespace
}  // namespace gs::scene
