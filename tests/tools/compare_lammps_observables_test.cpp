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
// Above the script's Udot_c = 1e-6 W; the first inside the 10 s a slow pull skips.
const Pulse kPulses[] = {{5.0, 1e-2}, {30.0, 2e-5}, {55.0, 4e-5}, {80.0, 3e-5}};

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

}  // namespace
