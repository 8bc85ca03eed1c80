// The eight-wide pair path (pair_batch.hpp) must give the same bits as the scalar law, pair
// by pair and step after step: same positions, velocities, forces and contact history, for
// both damping modes, with sliding and rolling caps acting, two materials mixed within one
// batch (the fallback), frozen partners, the periodic seam, and on 1 and 2 threads.
#include <gtest/gtest.h>

#include <random>

#include "dem/system.hpp"

namespace gs::dem {
namespace {

// A shaken, overlapping bed: a triangular lattice squeezed to 97 % of contact spacing, random
// velocities and fast spins (so that many contacts slide and roll at their caps), two grain
// types whose cross pairs use a second material, a frozen bottom row, gravity, a floor, and x
// periodic with grains across the seam. 2 760 disks: above kParallelMin, so 2 threads split.
// With two materials most batches of eight mix them and take the scalar fallback; with one,
// nearly every batch is eight pairs of one material, the eight-wide law's own case. `shake`
// scales the velocities and spins.
struct Shaking {
  double shake;
  bool two_materials;
};
System shaken_bed(DampingMode mode, bool batched, int threads, Shaking how) {
  Box box;
  box.x0 = 0;
  box.length = 60 * 4.6e-3;
  box.y_lo = -0.01;
  box.y_hi = 0.5;
  SystemConfig cfg;
  cfg.dt = 2e-6;
  cfg.gravity_y = -10;
  cfg.law.damping_mode = mode;
  cfg.batched_pairs = batched;
  cfg.threads = threads;
  cfg.max_overlap_fraction = 0.9;
  System sys(box, cfg);
  PairMaterial a = PairMaterial::paper_substrate();
  a.mu_t = 0.3;  // slides easily
  a.mu_r = 0.05;
  PairMaterial b = a;
  b.k_n = 3e6;  // stiffer, with no rolling resistance (has_rolling() false)
  b.k_r = b.gamma_r = b.mu_r = 0;
  b.x_gammat = 2;
  const int ma = sys.add_material(a), mb = sys.add_material(b);
  sys.set_pair_material(0, 0, ma);
  sys.set_pair_material(1, 1, ma);
  sys.set_pair_material(0, 1, how.two_materials ? mb : ma);
  sys.walls().add_line(0, 0, 0, 1, ma);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const double pitch = 4.6e-3;
  for (int row = 0; row < 46; ++row)
    for (int col = 0; col < 60; ++col) {
      const double r = (col * 7 + row * 3) % 5 == 0 ? 2.0e-3 : 2.37e-3;
      const double x = pitch * (col + 0.5 * (row % 2)) + 0.3 * pitch;  // last column wraps
      const double y = 2.4e-3 + pitch * 0.866 * row;
      const bool frozen = row == 0;
      const int type = (col + row) % 3 == 0 ? 1 : 0;
      const std::size_t i = sys.add_particle(std::fmod(x, box.length), y, r, 2.5e4, type,
                                             frozen ? 0 : 0.05 * how.shake * u(rng), frozen ? 0 : 0.05 * how.shake * u(rng),
                                             frozen ? 0 : 80 * how.shake * u(rng));
      sys.particles().frozen[i] = frozen ? 1 : 0;
    }
  return sys;
}

void expect_same_bits(const System& s, const System& v) {
  const Particles& p = s.particles();
  const Particles& q = v.particles();
  ASSERT_EQ(p.size(), q.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.x[i], q.x[i]) << "disk " << i;
    ASSERT_EQ(p.y[i], q.y[i]) << "disk " << i;
    ASSERT_EQ(p.vx[i], q.vx[i]) << "disk " << i;
    ASSERT_EQ(p.vy[i], q.vy[i]) << "disk " << i;
    ASSERT_EQ(p.omega[i], q.omega[i]) << "disk " << i;
    ASSERT_EQ(p.fx[i], q.fx[i]) << "disk " << i;
    ASSERT_EQ(p.torque[i], q.torque[i]) << "disk " << i;
  }
  const auto hs = s.contact_history(), hv = v.contact_history();
  ASSERT_EQ(hs.size(), hv.size());
  for (std::size_t c = 0; c < hs.size(); ++c) {
    ASSERT_EQ(hs[c].a, hv[c].a);
    ASSERT_EQ(hs[c].b, hv[c].b);
    ASSERT_EQ(hs[c].history.xt, hv[c].history.xt) << "contact " << c;
    ASSERT_EQ(hs[c].history.yt, hv[c].history.yt) << "contact " << c;
    ASSERT_EQ(hs[c].history.xr, hv[c].history.xr) << "contact " << c;
    ASSERT_EQ(hs[c].history.yr, hv[c].history.yr) << "contact " << c;
  }
}

TEST(PairBatch, SameBitsAsTheScalarLaw) {
  if (!kPairBatchAvailable) GTEST_SKIP() << "this build targets neither AVX-512 nor AVX2 (ARCH)";
  // Shaken hard, nearly every contact slides at its cap, whose reset makes the history a
  // function of that step's velocities alone; shaken gently, most stick, so a history that
  // went to the wrong pair (lanes swapped in the batch's load or store) shows too.
  for (const Shaking how : {Shaking{1.0, true}, Shaking{1.0, false}, Shaking{0.02, false}}) {
    for (DampingMode mode : {DampingMode::stable, DampingMode::exact}) {
      System scalar = shaken_bed(mode, false, 1, how);
      scalar.setup();
      scalar.run(200);
      // Enough contacts to fill hundreds of batches every step.
      ASSERT_GT(scalar.contact_count(), 4000u);
      for (int threads : {1, 2}) {
        System batched = shaken_bed(mode, true, threads, how);
        batched.setup();
        batched.run(200);
        SCOPED_TRACE(testing::Message() << to_string(mode) << ", " << threads << " thread(s), shake " << how.shake
                     << (how.two_materials ? ", two materials" : ", one material"));
        expect_same_bits(scalar, batched);
        // The comparison means something only if the wide law ran, in full batches where one
        // material fills them (a change to the queue could silently send every pair to the
        // scalar fallback, which would pass the bit test by itself).
        // (With two materials nearly every batch mixes them: the fallback is what that bed tests.)
        EXPECT_EQ(scalar.wide_law_batches(), 0u);
        if (!how.two_materials) {
          ASSERT_GT(batched.wide_law_batches(), 0u);
          EXPECT_GT(batched.wide_law_pairs(), 7.5 * static_cast<double>(batched.wide_law_batches()))
              << "mostly full batches of eight";
          EXPECT_GT(batched.wide_law_pairs(), 200u * batched.contact_count() * 9 / 10)
              << "nearly every contact of every step through the wide law";
        }
      }
    }
  }
}

}  // namespace
}  // namespace gs::dem
