// pipelines/compare/compare_lammps.py's observables() on a made-up slow pull: triangular power
// pulses, the largest inside the start that a slow pull leaves out. With the start skipped no
// row may see that pulse: not the event counts, not the largest size (a pulse's size is its
// triangle's area, h w dt, known here without gs-events).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "run_tool.hpp"
#include "script_tree.hpp"
#include "synthetic_series.hpp"

namespace {

using script_tree::slurp;

constexpr double kDt = 0.01;   // s between samples
constexpr int kSamples = 10000;  // 100 s
constexpr int kHalfWidth = 5;  // samples
struct Pulse {
  double t, height;
};
constexpr int kPeriod = 1000;         // samples of one sawtooth, 10 s
constexpr double kCreepPower = 1e-7;  // W: below Udot_c = 1e-6 W
constexpr double kForceLow = 0.04, kForceRise = 0.02;  // N
// Above the script's Udot_c = 1e-6 W; the first inside the 10 s a slow pull skips.
const Pulse kPulses[] = {{5.0, 1e-2}, {30.0, 2e-5}, {55.0, 4e-5}, {80.0, 2.5e-5}};

class CompareLammpsObservables : public ScratchDir {
 protected:
  // observables(series, speed, mass, fast, skip_s) as JSON on stdout.
  std::string observables(double skip_s) const {
    const std::string py = "import json, sys; sys.path.insert(0, 'pipelines/compare'); import compare_lammps as c; c.BIN = '" +
                           script_tree::bin() + "'; print(json.dumps(c.observables('pull.series.h5', 1e-4, 0.008752, False, " +
                           std::to_string(skip_s) + ")))";
    const ToolResult r = script_tree::run_in(path(""), "python3 -c \"" + py + "\"");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.out;
  }
  static double field(const std::string& json, const std::string& key) {
    const auto at = json.find("\"" + key + "\": ");
    if (at == std::string::npos) return NAN;
    return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
  }
  void SetUp() override {
    ScratchDir::SetUp();
    script_tree::copy_in(path(""), {"pipelines/compare/compare_lammps.py"});
    synthetic::SeriesAttrs attrs;
    attrs.sample_interval = kDt;
    attrs.speed = 1e-4;
    synthetic::write_series(path("pull.series.h5"), kSamples, [](int i, std::vector<double>& row) {
      row[synthetic::kT] = kDt * i;
      row[synthetic::kVx] = 2e-5;  // creep at v/c = 0.2
      // Between the pulses the power and the force are sawtooths, uniform over a period.
      const double phase = static_cast<double>(i % kPeriod) / kPeriod;
      row[synthetic::kPower] = kCreepPower * phase;
      row[synthetic::kForce] = kForceLow + kForceRise * phase;
      for (const Pulse& p : kPulses) {
        const int d = i - static_cast<int>(std::lround(p.t / kDt));
        if (std::abs(d) < kHalfWidth) row[synthetic::kPower] = p.height * (1.0 - std::abs(d) / double(kHalfWidth));
      }
    }, attrs);
  }
};

TEST_F(CompareLammpsObservables, TheSkippedStartIsLeftOutOfEveryEventRow) {
  const std::string all = observables(0.0), skipped = observables(10.0);
  EXPECT_EQ(field(all, "events"), 4) << all;
  EXPECT_EQ(field(skipped, "events"), 3) << skipped;
  const double area = kHalfWidth * kDt;  // a triangle's size per watt of height
  EXPECT_NEAR(field(all, "largest_S_J"), 1e-2 * area, 1e-2 * area * 0.05) << all;
  EXPECT_NEAR(field(skipped, "largest_S_J"), 4e-5 * area, 4e-5 * area * 0.05) << skipped;
  EXPECT_NEAR(field(skipped, "creep_v_over_c"), 0.2, 1e-12) << skipped;
}

// The spread rows: deciles of a power uniform on [0, 1e-7) W (the 27 pulse samples of 9 000
// shift them by under 0.5 %), the mean of a force uniform on [0.04, 0.06) N, and the median of
// the three kept pulses' sizes: the 2.5e-5 W pulse's, at most its triangle's area and more
// than the 2e-5 W one's (whatever part of a pulse gs-events counts; the three sizes' mean lies
// above that range).
TEST_F(CompareLammpsObservables, PowerDecilesMeanForceAndMedianSize) {
  const std::string o = observables(10.0);
  EXPECT_NEAR(field(o, "power_p10_W"), 0.1 * kCreepPower, 0.005 * kCreepPower) << o;
  EXPECT_NEAR(field(o, "power_p90_W"), 0.9 * kCreepPower, 0.005 * kCreepPower) << o;
  const double mg = 0.008752 * 10.0;  // the script's slider mass and g
  EXPECT_NEAR(field(o, "mean_F_over_Mg"), (kForceLow + 0.5 * kForceRise) / mg, 1e-3 * 0.05 / mg) << o;
  const double area = kHalfWidth * kDt;
  EXPECT_GT(field(o, "median_S_J"), 2e-5 * area) << o;
  EXPECT_LE(field(o, "median_S_J"), 2.5e-5 * area) << o;
}

}  // namespace
