// The shear protocol: the series and final state of an interrupted-and-resumed run (and of a
// run resumed after a crash past its last checkpoint) are bit-identical to an uninterrupted
// run; and the paper's transition from stick-slip to steady sliding on a reduced bed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "../io/test_dir.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "fixtures.hpp"
#include "io/hdf5.hpp"
#include "io/schemas.hpp"
#include "scene/shear.hpp"
#include "scene/state_file.hpp"

namespace gs::scene {
namespace {

namespace fs = std::filesystem;
using testing::kMedium;
using testing::kSmall;
using testing::read_series;
using testing::relaxed_state;


void expect_same_state(const std::string& a, const std::string& b) {
  const Scene x = load_state(a), y = load_state(b);
  EXPECT_EQ(x.system.particles().x, y.system.particles().x);
  EXPECT_EQ(x.system.particles().vx, y.system.particles().vx);
  EXPECT_EQ(x.system.particles().omega, y.system.particles().omega);
  EXPECT_EQ(x.system.particles().fy, y.system.particles().fy);
  EXPECT_EQ(x.system.body(0).x, y.system.body(0).x);
  EXPECT_EQ(x.system.body(0).omega, y.system.body(0).omega);
  EXPECT_EQ(x.system.time(), y.system.time());
  EXPECT_EQ(x.system.step_count(), y.system.step_count());
  EXPECT_EQ(x.info.stage, "sheared");
  const auto h = x.system.contact_history(), g = y.system.contact_history();
  ASSERT_EQ(h.size(), g.size());
  for (std::size_t k = 0; k < h.size(); ++k) EXPECT_EQ(h[k].history.xt, g[k].history.xt);
}

double fixture_dt() {
  static const double dt = load_state(relaxed_state(kSmall)).system.config().dt;
  return dt;
}

class Shear : public ScratchDir {
 protected:
  ShearOptions options(const std::string& name) const {
    ShearOptions o;
    o.speed = 5e-3;
    o.duration = 3000 * fixture_dt();  // 3000 steps
    o.sample_every = 7;
    o.chunk_rows = 16;
    o.checkpoint_every_s = 0;
    o.progress_every_s = 0;  // progress (and our hooks) every 64 steps
    o.out = path(name + ".h5");
    o.state_out = path(name + ".state.h5");
    return o;
  }
  const io::Provenance prov = io::Provenance::begin("test", 0, nullptr);

  // The uninterrupted reference.
  void reference() {
    Scene s = load_state(relaxed_state(kSmall), 1);
    const auto r = run_shear(s, options("ref"), prov);
    ASSERT_EQ(r.status, ShearStatus::finished);
    EXPECT_FALSE(fs::exists(path("ref.h5.checkpoint.h5")));
    EXPECT_FALSE(fs::exists(path("ref.h5.partial")));
  }
};

TEST_F(Shear, InterruptedAndResumedRunIsBitIdentical) {
  reference();
  ShearOptions o = options("int");
  Scene s = load_state(relaxed_state(kSmall), 1);
  const auto first = run_shear(s, o, prov, [](const ShearProgress& p) {
    if (p.run_step % 1000 > 900) request_interrupt();  // mid-run, between two samples
  });
  clear_interrupt();
  ASSERT_EQ(first.status, ShearStatus::interrupted);
  EXPECT_TRUE(fs::exists(o.checkpoint_path()));
  EXPECT_TRUE(fs::exists(o.out + ".partial"));
  EXPECT_FALSE(fs::exists(o.out));
  o.resume = true;
  const auto second = resume_shear(o, prov, 2);  // another thread count, same bits
  ASSERT_EQ(second.result.status, ShearStatus::finished);
  EXPECT_EQ(first.steps + second.result.steps, 3000);
  EXPECT_EQ(read_series(path("ref.h5")), read_series(o.out));
  expect_same_state(path("ref.state.h5"), o.state_out);
  EXPECT_FALSE(fs::exists(o.checkpoint_path()));
}

// A crash after the last checkpoint leaves more rows in the partial than the checkpoint
// counts: resume truncates them and recomputes the same rows.
TEST_F(Shear, ResumeAfterACrashTruncatesTheSeriesToTheCheckpoint) {
  reference();
  ShearOptions o = options("crash");
  o.checkpoint_every_steps = 500;
  o.flush_every_s = 0;  // flush every 64 steps: the partial runs ahead of the checkpoint
  bool saved = false;
  Scene s = load_state(relaxed_state(kSmall), 1);
  const auto r = run_shear(s, o, prov, [&](const ShearProgress& p) {
    if (!saved && p.run_step > 500 && p.run_step % 500 > 300) {  // a checkpoint and ~300 more steps of rows on disk
      fs::copy_file(o.out + ".partial", path("snap.partial"));
      fs::copy_file(o.checkpoint_path(), path("snap.ckpt"));
      saved = true;
    }
  });
  ASSERT_EQ(r.status, ShearStatus::finished);
  ASSERT_TRUE(saved);
  ShearOptions c = options("crashed");
  c.resume = true;
  fs::copy_file(path("snap.partial"), c.out + ".partial");
  fs::copy_file(path("snap.ckpt"), c.checkpoint_path());
  const auto resumed = resume_shear(c, prov, 1);
  ASSERT_EQ(resumed.result.status, ShearStatus::finished);
  EXPECT_EQ(read_series(path("ref.h5")), read_series(c.out));
  expect_same_state(path("ref.state.h5"), c.state_out);
}

// Writing checkpoints (here every 64 steps, the wall-clock path) never perturbs the run.
TEST_F(Shear, FrequentCheckpointsDoNotChangeTheBits) {
  reference();
  ShearOptions o = options("often");
  o.checkpoint_every_s = 1e-9;
  Scene s = load_state(relaxed_state(kSmall), 1);
  const auto r = run_shear(s, o, prov);
  ASSERT_EQ(r.status, ShearStatus::finished);
  EXPECT_GE(r.checkpoints, 40);
  EXPECT_EQ(read_series(path("ref.h5")), read_series(o.out));
  expect_same_state(path("ref.state.h5"), o.state_out);
  EXPECT_FALSE(fs::exists(o.checkpoint_path()));
}

TEST_F(Shear, SeriesRowsAreTheSpringAndSlider) {
  ShearOptions o = options("rows");
  Scene s = load_state(relaxed_state(kSmall), 1);
  const double dt = fixture_dt();
  ASSERT_EQ(run_shear(s, o, prov).status, ShearStatus::finished);
  const auto c = read_series(o.out);
  ASSERT_EQ(c[0].size(), 3000u / 7 + 1);
  const double k = 70.0;
  for (std::size_t i = 1; i < c[0].size(); ++i) {
    EXPECT_NEAR(c[0][i] - c[0][i - 1], 7 * dt, 1e-9);                            // t
    EXPECT_DOUBLE_EQ(c[1][i], k * (c[10][i] - c[2][i]));                          // F
    EXPECT_DOUBLE_EQ(c[8][i], c[1][i] * c[4][i]);                                 // Udot = F v
    EXPECT_NEAR(c[10][i] - c[10][0], o.speed * (c[0][i] - c[0][0]), 1e-12);      // X_drive
  }
  EXPECT_LT(std::fabs(c[1][0]), 1e-3);  // attached with F = 0, then relaxed at rest
}

// A run may change the state's time step and damping mode (gs-shear --dt-scale, --damping):
// the run steps with them and the states it writes record them.
TEST_F(Shear, OverriddenTimeStepAndDampingAreRunAndRecorded) {
  StateOverrides ov;
  ov.dt_scale = 0.5;
  ov.damping_mode = dem::DampingMode::stable_implicit_walls;
  Scene s = load_state(relaxed_state(kSmall), 1, ov);
  const double dt = fixture_dt();
  EXPECT_EQ(s.system.config().dt, 0.5 * dt);
  EXPECT_EQ(s.system.config().law.damping_mode, dem::DampingMode::stable_implicit_walls);
  const ShearOptions o = options("half");  // 3000 steps of the state's dt
  const auto r = run_shear(s, o, prov);
  ASSERT_EQ(r.status, ShearStatus::finished);
  EXPECT_EQ(r.steps, 6000);
  const auto c = read_series(o.out);
  EXPECT_NEAR(c[0][1] - c[0][0], 7 * 0.5 * dt, 1e-12);
  const Scene end = load_state(o.state_out);
  EXPECT_EQ(end.system.config().dt, 0.5 * dt);
  EXPECT_EQ(end.system.config().law.damping_mode, dem::DampingMode::stable_implicit_walls);
  EXPECT_EQ(end.info.timescales.dt, 0.5 * load_state(relaxed_state(kSmall)).info.timescales.dt);
}

// An override that changes the law evaluates the forces anew instead of taking the file's:
// a state whose stored force on grain 0 is wrong keeps it without overrides and gets the
// law's back with one; on a bed at rest with the same law the fresh forces are the stored
// ones, up to the history's last increment (v_t·dt at rest).
TEST_F(Shear, ForcesAreEvaluatedAnewWhenTheLawIsOverridden) {
  const Scene stored = load_state(relaxed_state(kSmall), 1);
  Scene tampered = load_state(relaxed_state(kSmall), 1);
  tampered.system.particles().fy[0] = 12345.0;
  save_state(path("tampered.h5"), tampered, prov);
  EXPECT_EQ(load_state(path("tampered.h5"), 1).system.particles().fy[0], 12345.0);
  StateOverrides ov;
  ov.damping_mode = stored.system.config().law.damping_mode;
  const Scene fresh = load_state(path("tampered.h5"), 1, ov);
  const auto& a = stored.system.particles();
  const auto& b = fresh.system.particles();
  double scale = 0;
  for (double f : a.fy) scale = std::max(scale, std::fabs(f));
  ASSERT_GT(scale, 0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(b.fx[i], a.fx[i], 1e-6 * scale) << i;
    EXPECT_NEAR(b.fy[i], a.fy[i], 1e-6 * scale) << i;
  }
  StateOverrides bad;
  bad.dt_scale = 0;
  EXPECT_THROW(load_state(relaxed_state(kSmall), 1, bad), UsageError);
}

// The paper's transition from stick-slip to steady sliding, on a reduced bed (240 grains in a
// 12 cm box, a 6 cm slider with 6 grooves), checked on three independent bed realisations.
//
// What the reduced bed does (measured on 32 realisations, not one: seeds 1-16 numbered as
// packed, and again in spatial order; the numbers below are their ranges): the slider never
// comes to rest, because its contacts with the grains are a very soft tangential spring
// (k_t = 1 N/m) with strong damping, so "stuck" is a creep and a stuck-time fraction is
// useless (a few % of the time below 0.2 c). Pulled slowly from rest, the bed's shear compliance
// is about the spring's (the slider creeps at ~0.5 c while the force rises at ~k c/2), and the
// force needs ~10 s at 1 mm/s to reach the level where the bed yields (0.2-0.4 N, depending
// on the realisation): the former test, an 8 s pull from rest calibrated on seed 1, had 0-2
// slips in its second half (p99/median 2.5-19 on 8 seeds, against 1.3-2.1 at 100 mm/s; CV
// 0.31 against 0.21 on seed 2). So the spring is first loaded at 5 mm/s for 3 s (to 0.2-0.38
// N), then pulled at c = 1 mm/s for 12 s, and the statistics skip its first 2 s. The slider
// then creeps at a median 0.5-0.73 c and slips a few times at 3-23 c, each slip lasting tens
// of ms, so the speed's 99.9th percentile (the fastest ~10 ms of the 10 s) lies in a slip:
// 4.3-42 times the median, CV 0.59-2.2. At c = 100 mm/s (0.15 m from rest, second half) the
// slider follows the drive (median 0.81-1.06 c) with the modulation of the grooves passing
// (CV 0.12-0.34) and at most one excursion to 2.1 c: p99.9/median 1.21-2.15.
// The threshold 3.0 is a factor 1.43 below the weakest stick-slip of the 32 realisations and
// 1.40 above the most irregular steady sliding; the slow pull's CV exceeds the fast pull's by
// a factor >= 3.06 on every realisation (asserted: 1.75). A trajectory changed at the bit
// level (renumbering, rounding) is another draw from these statistics (the test records its
// values: --gtest_output=xml).
// (Longer or faster pulls are not usable on this bed: 0.3 m at 100 mm/s, or 300 mm/s, tilt
// the free slider by up to ~0.3 rad and crush a grain against a groove corner beyond the
// DEM's overlap check.)
struct VelocityStats {
  double cv = 0;          // std(v) / |mean(v)|
  double peak_ratio = 0;  // 99.9th percentile / median of v: how far slips exceed the creep
};

VelocityStats velocity_stats(const std::string& path, double skip_fraction) {
  const auto all = read_series(path)[4];
  const std::vector<double> v(all.begin() + static_cast<std::ptrdiff_t>(skip_fraction * static_cast<double>(all.size())), all.end());
  double m = 0, q = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  for (double x : v) q += (x - m) * (x - m);
  std::vector<double> s = v;
  std::sort(s.begin(), s.end());
  const auto at = [&](double f) { return s[static_cast<std::size_t>(f * static_cast<double>(s.size() - 1))]; };
  return {std::sqrt(q / static_cast<double>(v.size())) / std::fabs(m), at(0.999) / at(0.5)};
}

class Transition : public ScratchDir, public ::testing::WithParamInterface<std::uint64_t> {
 protected:
  ShearOptions pull(const std::string& name, double speed, int sample_every) const {
    ShearOptions o;
    o.speed = speed;
    o.sample_every = sample_every;
    o.checkpoint_every_s = 0;
    o.progress_every_s = 0;
    o.out = path(name + ".h5");
    o.state_out = path(name + ".state.h5");
    return o;
  }
};

TEST_P(Transition, SlowPullingIsIntermittentFastPullingSlidesSteadily) {
  const io::Provenance prov = io::Provenance::begin("test", 0, nullptr);
  const std::string relaxed = relaxed_state(kMedium, GetParam());
  ShearOptions load = pull("load", 5e-3, 100);
  load.duration = 3.0;
  ShearOptions slow = pull("slow", 1e-3, 10);
  slow.duration = 12.0;
  ShearOptions fast = pull("fast", 0.1, 5);
  fast.distance = 0.15;
  for (const auto& [o, from] : {std::pair{&load, relaxed}, std::pair{&slow, load.state_out},
                                std::pair{&fast, relaxed}}) {
    Scene s = load_state(from, 1);
    ASSERT_EQ(run_shear(s, *o, prov).status, ShearStatus::finished) << o->out;
  }
  const auto a = velocity_stats(slow.out, 2.0 / 12.0);
  const auto b = velocity_stats(fast.out, 0.5);
  // The measured values, for the record (--gtest_output=xml), whether or not they pass.
  RecordProperty("slow_peak_ratio", std::to_string(a.peak_ratio));
  RecordProperty("fast_peak_ratio", std::to_string(b.peak_ratio));
  RecordProperty("slow_cv", std::to_string(a.cv));
  RecordProperty("fast_cv", std::to_string(b.cv));
  EXPECT_GT(a.peak_ratio, 3.0) << "slow: p99.9/median " << a.peak_ratio;
  EXPECT_LT(b.peak_ratio, 3.0) << "fast: p99.9/median " << b.peak_ratio;
  EXPECT_GT(a.cv, 1.75 * b.cv) << "slow CV " << a.cv << ", fast CV " << b.cv;
}

INSTANTIATE_TEST_SUITE_P(BedSeeds, Transition, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace gs::scene
