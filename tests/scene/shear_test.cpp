// The shear protocol: the series and final state of an interrupted-and-resumed run (and of a
// run resumed after a crash past its last checkpoint) are bit-identical to an uninterrupted
// run; and the paper's transition from stick-slip to steady sliding on a reduced bed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "../io/test_dir.hpp"
#include "core/interrupt.hpp"
#include "fixtures.hpp"
#include "io/hdf5.hpp"
#include "io/schemas.hpp"
#include "scene/shear.hpp"

namespace gs::scene {
namespace {

namespace fs = std::filesystem;
using testing::kMedium;
using testing::kSmall;
using testing::relaxed_state;

std::vector<std::vector<double>> read_series(const std::string& path) {
  const auto f = io::File::open(path, io::Mode::read);
  io::require_schema(f, io::kSeriesSchema);
  std::vector<std::vector<double>> cols;
  for (const auto& c : io::kSeriesColumns) cols.push_back(f.read_doubles(std::string("/series/") + c.name));
  return cols;
}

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

// Velocity statistics of the slider over the second half of a run.
struct VelocityStats {
  double cv = 0;          // std(v) / |mean(v)|
  double peak_ratio = 0;  // 99th percentile / median of v: how far slips exceed the creep
};

VelocityStats velocity_stats(const std::string& path) {
  const auto c = read_series(path);
  std::vector<double> v(c[4].begin() + static_cast<std::ptrdiff_t>(c[4].size() / 2), c[4].end());
  double m = 0, q = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  for (double x : v) q += (x - m) * (x - m);
  std::sort(v.begin(), v.end());
  const auto at = [&](double f) { return v[static_cast<std::size_t>(f * static_cast<double>(v.size() - 1))]; };
  return {std::sqrt(q / static_cast<double>(v.size())) / std::fabs(m), at(0.99) / at(0.5)};
}

// The paper's transition on a reduced bed (240 grains, 6 cm slider): at c = 1 mm/s the
// slider creeps at ~0.6 c (elastic loading of the thin, soft bed) and slips abruptly at 2-3 c;
// at c = 100 mm/s it slides with a quasi-periodic modulation about c. Measured (seed 1):
// slow CV 0.47, p99/median 3.8; fast CV 0.23, p99/median 1.6. The peak ratio is the sharper
// discriminator (slips far above the creep); CV only roughly doubles.
TEST_F(Shear, SlowPullingIsIntermittentFastPullingSlidesSteadily) {
  ShearOptions slow = options("slow");
  slow.speed = 1e-3;
  slow.duration = 8.0;
  slow.sample_every = 10;
  slow.chunk_rows = 4096;
  ShearOptions fast = slow;
  fast.speed = 0.1;
  fast.duration = 0;
  fast.distance = 0.15;
  fast.sample_every = 5;
  fast.out = path("fast.h5");
  fast.state_out = path("fast.state.h5");
  for (const ShearOptions* o : {&slow, &fast}) {
    Scene s = load_state(relaxed_state(kMedium), 2);
    ASSERT_EQ(run_shear(s, *o, prov).status, ShearStatus::finished);
  }
  const auto a = velocity_stats(slow.out), b = velocity_stats(fast.out);
  EXPECT_GT(a.cv, 1.5 * b.cv) << "slow " << a.cv << ", fast " << b.cv;
  EXPECT_GT(a.peak_ratio, 2.5);
  EXPECT_LT(b.peak_ratio, 2.0);
}

}  // namespace
}  // namespace gs::scene
