// pipelines/segment_drift.py on a made-up tree: one bed of three segments whose force, slider
// height and tilt are known per segment (the force alternates a ± d, so its mean is a and its
// standard deviation d), with a power pulse every 50 samples on a floor that is the median.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_tool.hpp"
#include "script_tree.hpp"
#include "synthetic_series.hpp"

namespace fs = std::filesystem;

namespace {

constexpr int kSegment = 1000;  // samples; 0.01 s apart: 10 s a segment
constexpr int kForce = synthetic::kForce, kY = 3, kAngle = 6, kPower = synthetic::kPower;

class SegmentDrift : public ScratchDir {
 protected:
  void SetUp() override {
    ScratchDir::SetUp();
    fs::create_directories(path("runs/results/r1"));
    fs::create_directories(path("results/base/parts"));
    script_tree::copy_in(path(""), {"pipelines/segment_drift.py", "pipelines/compare_replicas.py"});
    synthetic::SeriesAttrs attrs;
    attrs.sample_interval = 0.01;
    for (int k = 1; k <= 3; ++k) {
      synthetic::write_series(series(k), k * kSegment, [k](int i, std::vector<double>& row) {
        row[synthetic::kT] = 0.01 * i;
        row[kForce] = 0.1 * k + (i % 2 ? 0.02 : -0.02);
        row[kY] = 0.1 + 0.001 * k;
        row[kAngle] = 0.002 * k;
        const int phase = i % 50;  // a pulse of 2 W over phases 11-19, else the 1e-3 W floor
        row[kPower] = phase > 10 && phase < 20 ? 2.0 - 0.4 * std::abs(phase - 15) : 1e-3;
      }, attrs, (k - 1) * kSegment);
    }
    // A relaxed bed as segment 2's final state (its bow wave is what gs-bow-wave measures).
    ASSERT_EQ(run_tool("gs-pack", "-q --grains 40 --length 0.06 --fill-fraction 0.8 --seed 3 -o " + path("p.h5"), path("")).exit_code, 0);
    ASSERT_EQ(run_tool("gs-relax", "-q --slider-length 0.03 --threads 1 -i " + path("p.h5") + " -o " +
                       path("runs/results/r1/seg-002.state.h5"), path("")).exit_code, 0);
    // The Udot_c the script takes from part-1: 1 W.
    ASSERT_EQ(run_tool("gs-events", "-q -i " + series(1) + " --threshold 1 -o " + path("results/base/parts/part-1.catalog.h5"),
                       path("")).exit_code, 0);
  }
  std::string series(int k) const { return path("runs/results/r1/seg-00" + std::to_string(k) + ".series.h5"); }
};

TEST_F(SegmentDrift, ReportsEachSegmentsForceHeightTiltFloorRateAndBowWave) {
  const auto r = script_tree::run_in(path(""), "python3 pipelines/segment_drift.py --bin " + script_tree::bin() + " --beds r1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string table = script_tree::slurp(path("results/base/segment-drift.md"));
  ASSERT_EQ(run_tool("gs-bow-wave", "-q -i " + path("runs/results/r1/seg-002.state.h5") + " -o " + path("w.txt"), path("")).exit_code, 0);
  std::istringstream w(script_tree::slurp(path("w.txt")));
  for (std::string header; w.peek() == '#';) std::getline(w, header);
  std::vector<double> bw(11);
  for (double& v : bw) {
    std::string cell;
    w >> cell;
    v = cell == "nan" ? std::nan("") : std::stod(cell);
  }
  ASSERT_TRUE(w) << script_tree::slurp(path("w.txt"));
  char cells[120];
  // (The 6 cm box leaves no stretch ahead of the heap's window: no bed ahead, a dash.)
  ASSERT_TRUE(std::isnan(bw[10]));
  std::snprintf(cells, sizeof cells, " | %.0f | %.1f | — |\n", bw[5], 1e3 * bw[6]);
  const auto at2 = table.find("| 2 | ");
  ASSERT_NE(at2, std::string::npos) << table;
  EXPECT_EQ(table.find(cells, at2), table.find('\n', at2) + 1 - std::string(cells).size()) << cells << table;
  char face[80];
  std::snprintf(face, sizeof face, "face stands %.1f mm above", 1e3 * bw[4]);
  EXPECT_NE(table.find(face), std::string::npos) << table;
  // Segment k: force 0.1 k ± 0.02 N, y 100 + k mm, angle 2 k mrad; median power 1e-3 W (the
  // floor: 41 of every 50 samples; gs-events' percentiles sit in 1 % bins); 20 pulses above
  // 1 W in a span of 9.99 s (1000 samples), none cut by a seam (1000 = 20 x 50).
  for (int k = 1; k <= 3; ++k) {
    std::ostringstream want;
    want << "| " << k << " | " << std::fixed;
    want.precision(3);
    want << 0.1 * k << " ± 0.020 | ";
    want.precision(2);
    want << 100.0 + k << " | ";
    want.precision(1);
    want << 2.0 * k << " | ";
    const auto at = table.find(want.str());
    ASSERT_NE(at, std::string::npos) << want.str() << "\n" << table;
    std::istringstream rest(table.substr(at + want.str().size()));
    double median = 0, rate = 0;
    std::string bar;
    rest >> median >> bar >> rate;
    EXPECT_NEAR(median, 1e-3, 0.015e-3) << table;
    EXPECT_NEAR(rate, 2000 / 9.99, 0.05) << table;
  }
  // Only segment 2 has its final state here: its row ends with gs-bow-wave's numbers, the
  // others with dashes.
  EXPECT_NE(table.find("| 200.2 | — | — | — |"), std::string::npos) << table;
  // The plain table: the same numbers in SI units, NaN where the markdown has a dash.
  std::istringstream plain(script_tree::slurp(path("results/base/segment-drift.txt")));
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(plain, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::vector<double> v;
    for (std::string c; words >> c;) v.push_back(c == "nan" ? std::nan("") : std::stod(c));
    rows.push_back(v);
  }
  ASSERT_EQ(rows.size(), 3u) << script_tree::slurp(path("results/base/segment-drift.txt"));
  for (int k = 1; k <= 3; ++k) {
    const auto& v = rows[k - 1];
    ASSERT_EQ(v.size(), 10u);
    EXPECT_EQ(v[0], k);
    EXPECT_NEAR(v[1], 0.1 * k, 1e-9);
    EXPECT_NEAR(v[2], 0.02, 1e-9);
    EXPECT_NEAR(v[3], 0.1 + 0.001 * k, 1e-9);
    EXPECT_NEAR(v[4], 0.002 * k, 1e-12);
    EXPECT_EQ(std::isnan(v[7]), k != 2) << "the heap only where the state is";
  }
  EXPECT_EQ(rows[1][7], bw[5]);
  EXPECT_NEAR(rows[1][8], bw[6], 1e-12);
  EXPECT_TRUE(std::isnan(rows[1][9])) << "no bed ahead in the 6 cm box";
  const auto none = script_tree::run_in(path(""), "python3 pipelines/segment_drift.py --bin " + script_tree::bin() + " --beds r7");
  EXPECT_NE(none.exit_code, 0);
  EXPECT_NE(none.err.find("no series of bed r7"), std::string::npos) << none.err;
}

// A new machine has only some of the series: the rows of the others are kept from the
// committed table as they are, not dropped; a segment measured here replaces its row.
TEST_F(SegmentDrift, KeepsTheCommittedRowsOfSegmentsWhoseSeriesAreGone) {
  const std::string cmd = "python3 pipelines/segment_drift.py --bin " + script_tree::bin() + " --beds r1";
  ASSERT_EQ(script_tree::run_in(path(""), cmd).exit_code, 0);
  const std::string table_path = path("results/base/segment-drift.txt");
  std::string plain = script_tree::slurp(table_path);
  // Mark segment 1's committed row (force 9.5 N): only the table can supply it once its series
  // is gone. Segment 3's row gets the same mark, but its series stays: it must be re-measured.
  for (const std::string k : {"1 ", "3 "}) {
    const auto at = plain.find("\n" + k);
    ASSERT_NE(at, std::string::npos) << plain;
    const auto cell = at + 1 + k.size(), end = plain.find(' ', cell);
    plain.replace(cell, end - cell, "9.5");
  }
  {
    std::ofstream out(table_path);
    out << plain;
  }
  fs::remove(series(1));
  fs::remove(path("runs/results/r1/seg-002.state.h5"));  // seg 2's heap: kept from the table too
  const auto r = script_tree::run_in(path(""), cmd);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = script_tree::slurp(path("results/base/segment-drift.md"));
  EXPECT_NE(md.find("| 1 | 9.500 ± 0.020 | 101.00 | 2.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 3 | 0.300 ± 0.020 | 103.00 | 6.0 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| 3 | 9.500"), std::string::npos) << md;
  const auto at2 = md.find("| 2 | ");
  ASSERT_NE(at2, std::string::npos) << md;
  EXPECT_EQ(md.substr(at2, md.find('\n', at2) - at2).find("| — | — |"), std::string::npos)
      << "segment 2's heap, measured before its state was removed, is kept:\n" << md;
  // A table that is not one is refused, naming its file and line.
  {
    std::ofstream out(table_path, std::ios::app);
    out << "4 1 2 3\n";
  }
  const auto bad = script_tree::run_in(path(""), cmd);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("segment-drift.txt:"), std::string::npos) << bad.err;
}

}  // namespace
