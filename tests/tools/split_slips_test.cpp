// pipelines/split_slips.py on a made-up bed: a creep floor of constant power with, every 3 s,
// a large pulse (a mainshock) and 0.2 s later a small one. Between the two the power either
// stays at 5x the floor (a slip that dipped below Udot_c) or falls to half of it (a stop),
// alternately, so the table's fractions are known: half of the gaps after mainshocks stay
// above 3x the floor, half fall below it, and every other gap sits on the floor.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_tool.hpp"
#include "script_tree.hpp"
#include "synthetic_series.hpp"

namespace fs = std::filesystem;

namespace {

using script_tree::slurp;

constexpr int kSegment = 6000;  // samples: 20 periods of 300
constexpr int kPeriod = 300;
constexpr double kFloor = 1e-5;  // W

double power(int i) {
  const int period = i / kPeriod, phase = i % kPeriod;
  auto pulse = [&](int centre, double height) { return height * std::max(0.0, 1.0 - std::abs(phase - centre) / 5.0); };
  if (phase > 10 && phase < 25) return kFloor + pulse(20, 1e-2);   // the mainshock: S ~ 5e-4 J
  const double gap = period % 2 ? 5 * kFloor : 0.5 * kFloor;  // until the aftershock is over
  if (phase >= 25 && phase < 45) return gap + pulse(40, 3e-4);  // the "aftershock": S ~ 1e-6 J
  return kFloor;
}

class SplitSlips : public ScratchDir {
 protected:
  std::string series(int k) const { return path("runs/results/r1/seg-00" + std::to_string(k) + ".series.h5"); }
  int events(const std::string& args) const { return run_tool("gs-events", "-q " + args, path("")).exit_code; }

  void SetUp() override {
    ScratchDir::SetUp();
    for (const char* d : {"pipelines", "results/base/parts", "runs/results/r1"}) fs::create_directories(path(d));
    script_tree::copy_in(path(""), {"pipelines/split_slips.py", "pipelines/compare_replicas.py"});
    synthetic::SeriesAttrs attrs;
    attrs.sample_interval = 0.01;
    for (int k = 1; k <= 2; ++k)
      synthetic::write_series(series(k), k * kSegment, [](int i, std::vector<double>& row) {
        row[synthetic::kT] = 0.01 * i;
        row[synthetic::kPower] = power(i);
      }, attrs, (k - 1) * kSegment);
    std::ofstream(path("results/base/parts/live.segments")) << "r1 1 2\n";
    ASSERT_EQ(events("-i " + series(1) + " " + series(2) + " --segments 2 --threshold 1e-4 -o " +
                     path("results/base/parts/live.catalog.h5")),
              0);
  }
};

TEST_F(SplitSlips, TellsGapsThatStayAboveTheFloorFromStops) {
  const ToolResult r = script_tree::run_in(path(""), "python3 pipelines/split_slips.py --bin " + script_tree::bin());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string table = slurp(path("results/base/split-slips.md"));
  // 40 periods, each one mainshock-aftershock gap; 39 gaps from an aftershock to the next
  // mainshock, on the floor. Gap minima: 5x (20 gaps) and 0.5x (20): median 2.75x.
  EXPECT_NE(table.find("| within 2 s of a mainshock with S ≥ 1e-05 J | 40 | "), std::string::npos) << table;
  EXPECT_NE(table.find(" | 2.8 | 0.50 | 0.50 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| all others | 39 | "), std::string::npos) << table;
  EXPECT_NE(table.find(" | 1.0 | 0.00 | 0.00 |"), std::string::npos) << table;
  EXPECT_NE(table.find("creep floor: 1e-05 W"), std::string::npos) << table;

  // --part reads a frozen part the same way (its segments and catalog), and says which.
  for (const char* x : {"segments", "catalog.h5"})
    fs::rename(path(std::string("results/base/parts/live.") + x), path(std::string("results/base/parts/part-3.") + x));
  const ToolResult live = script_tree::run_in(path(""), "python3 pipelines/split_slips.py --bin " + script_tree::bin());
  EXPECT_NE(live.exit_code, 0);
  EXPECT_NE(live.err.find("results/base/parts/live.segments is missing"), std::string::npos) << live.err;
  const ToolResult part = script_tree::run_in(path(""), "python3 pipelines/split_slips.py --bin " + script_tree::bin() +
                                                            " --part part-3 --out p3.md");
  ASSERT_EQ(part.exit_code, 0) << part.err;
  const std::string p3 = slurp(path("p3.md"));
  EXPECT_NE(p3.find("Gaps between consecutive events of part-3 (r1 1 2;"), std::string::npos) << p3;
  EXPECT_EQ(p3.substr(p3.find("| gaps |")), table.substr(table.find("| gaps |"))) << p3;
}

}  // namespace
