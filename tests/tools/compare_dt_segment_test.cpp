// pipelines/compare_dt_segment.py's two fits of durations on sizes, on points built so that
// the answer is known: log10 T = 0.6 log10 S + 2 + e with residuals e = ±0.1 orthogonal to
// log10 S, so least squares returns the slope 0.6 exactly and the residuals themselves.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "run_tool.hpp"
#include "script_tree.hpp"

namespace {

class CompareDtSegment : public ScratchDir {
 protected:
  void SetUp() override {
    ScratchDir::SetUp();
    script_tree::copy_in(path(""), {"pipelines/compare_dt_segment.py", "pipelines/compare_replicas.py"});
  }
  // Two numbers printed by `expr` (a Python expression of sizes S and durations T).
  std::pair<double, double> eval(const std::string& expr) const {
    const std::string py =
        "import sys; sys.path.insert(0, 'pipelines'); import compare_dt_segment as c; "
        "x = [-6, -5, -4, -3]; e = [0.1, -0.1, -0.1, 0.1]; S = [10 ** u for u in x]; "
        "T = [10 ** (0.6 * u + 2 + d) for u, d in zip(x, e)]; print(*" + expr + ")";
    const ToolResult r = script_tree::run_in(path(""), "python3 -c \"" + py + "\"");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::pair<double, double> v{NAN, NAN};
    char* end = nullptr;
    v.first = std::strtod(r.out.c_str(), &end);
    v.second = std::strtod(end, nullptr);
    return v;
  }
};

TEST_F(CompareDtSegment, LogSlopeIsLeastSquaresWithItsStandardError) {
  const auto [slope, se] = eval("c.log_slope(S, T)");
  EXPECT_NEAR(slope, 0.6, 1e-12);
  // Residual sum 4 x 0.01, n - 2 = 2, sum (x - mean)^2 = 5.
  EXPECT_NEAR(se, std::sqrt(0.04 / 2 / 5), 1e-12);
}

TEST_F(CompareDtSegment, DurationAtFixedSizeIsTheMeanOfTheShiftedLogs) {
  // log10 T - 0.55 log10 S = 0.05 x + 2 + e: mean 2 + 0.05 x (-4.5), spread from x and e.
  const auto [mean, se] = eval("c.duration_at_fixed_size(S, T)");
  EXPECT_NEAR(mean, 2 - 0.05 * 4.5, 1e-12);
  const double r[] = {0.05 * -6 + 0.1, 0.05 * -5 - 0.1, 0.05 * -4 - 0.1, 0.05 * -3 + 0.1};
  double m = 0, ss = 0;
  for (double v : r) m += v / 4;
  for (double v : r) ss += (v - m) * (v - m);
  EXPECT_NEAR(se, std::sqrt(ss / 3 / 4), 1e-12);
}

// The caption says what the columns are: the time-step check's by default, a given title else,
// with the common Udot_c either way.
TEST_F(CompareDtSegment, CaptionNamesTheColumnsAndTheThreshold) {
  const auto run = [&](const std::string& title) {
    const std::string py = "import sys; sys.path.insert(0, 'pipelines'); import compare_dt_segment as c; "
                           "print(c.caption(" + title + ", ['dt', 'dt/2'], 400.2, 1.0234e-4))";
    const ToolResult r = script_tree::run_in(path(""), "python3 -c \"" + py + "\"");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.out;
  };
  EXPECT_EQ(run("None"), "The same stretch of replica 1 (400 s) run two ways (dt; dt/2), at one Udot_c = "
                         "0.0001023 W; `pipelines/compare_dt_segment.py`.\n");
  EXPECT_EQ(run("'Bed 1 before and after'"),
            "Bed 1 before and after, at one Udot_c = 0.0001023 W; `pipelines/compare_dt_segment.py`.\n");
}

}  // namespace
