// gs-bow-wave as a user runs it: on a relaxed bed it reports what the library measures on
// the same state (the slider's pose from the file), and it refuses a bed without a slider,
// naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_tool.hpp"
#include "scene/bow_wave.hpp"
#include "scene/state_file.hpp"

namespace {

class BowWaveCli : public ScratchDir {};

std::vector<double> only_row(const std::string& path) {
  std::ifstream in(path);
  std::vector<double> row;
  int rows = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    ++rows;
    std::istringstream s(line);
    for (std::string v; s >> v;) row.push_back(v == "nan" ? std::nan("") : std::stod(v));
  }
  EXPECT_EQ(rows, 1);
  return row;
}

TEST_F(BowWaveCli, ReportsTheLibrarysMeasureOfTheState) {
  const ToolResult bed = make_small_bed(path("r.h5"), path(""));
  ASSERT_EQ(bed.exit_code, 0) << bed.err;
  const auto r = run_tool("gs-bow-wave", "-q -i " + path("r.h5") + " -o " + path("w.txt") + " --window 0.01", path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto row = only_row(path("w.txt"));
  ASSERT_EQ(row.size(), 11u);
  const auto scene = gs::scene::load_state(path("r.h5"), 1);
  gs::scene::BowWaveOptions o;
  o.window = 0.01;
  const auto w = gs::scene::measure_bow_wave(scene, o);
  const auto& body = scene.system.body(scene.info.slider_body);
  EXPECT_NEAR(row[0], scene.system.time(), 1e-9 * scene.system.time());
  EXPECT_NEAR(row[1], body.x, 1e-10);
  EXPECT_NEAR(row[2], body.theta, 1e-12);
  EXPECT_EQ(row[3], 1);
  EXPECT_NEAR(row[4], scene.info.slider.height, 1e-12);
  EXPECT_EQ(row[5], static_cast<double>(w.front_grains));
  EXPECT_NEAR(row[6], w.front_peak, 1e-12);
  EXPECT_EQ(row[7], static_cast<double>(w.back_grains));
  EXPECT_NEAR(row[8], w.back_peak, 1e-12);
  EXPECT_EQ(row[9], static_cast<double>(w.roof_grains));
  // The 6 cm box leaves 1.5 cm beyond each face: the 1 cm window and 0.5 cm of the stretch.
  EXPECT_DOUBLE_EQ(w.window, 0.01);
  EXPECT_NEAR(w.ahead, 0.005, 1e-12);
  if (w.surface_bins > 0) {
    EXPECT_NEAR(row[10], w.surface_ahead, 1e-12);
  } else {
    EXPECT_TRUE(std::isnan(row[10]));
  }
}

// Several states: one row each, in the order given.
TEST_F(BowWaveCli, OneRowPerStateInTheOrderGiven) {
  for (int seed : {3, 4}) {
    const ToolResult bed = make_small_bed(path("r" + std::to_string(seed) + ".h5"), path(""), seed);
    ASSERT_EQ(bed.exit_code, 0) << bed.err;
  }
  const auto r = run_tool("gs-bow-wave", "-q -i " + path("r4.h5") + " " + path("r3.h5") + " -o " + path("w.txt"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(path("w.txt"));
  std::vector<double> xs;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    double t = 0, x = 0;
    row >> t >> x;
    xs.push_back(x);
  }
  ASSERT_EQ(xs.size(), 2u);
  const auto slider_x = [](const gs::scene::Scene& s) { return s.system.body(s.info.slider_body).x; };
  EXPECT_NEAR(xs[0], slider_x(gs::scene::load_state(path("r4.h5"), 1)), 1e-10);
  EXPECT_NEAR(xs[1], slider_x(gs::scene::load_state(path("r3.h5"), 1)), 1e-10);
  EXPECT_NE(xs[0], xs[1]) << "two beds, two slider positions: the order is seen";
}

TEST_F(BowWaveCli, RefusesABedWithoutASlider) {
  ASSERT_EQ(run_tool("gs-pack", "-q --grains 40 --length 0.06 --fill-fraction 0.8 --seed 3 -o " + path("p.h5"), path("")).exit_code, 0);
  const auto r = run_tool("gs-bow-wave", "-i " + path("p.h5") + " -o " + path("w.txt"), path(""));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path("p.h5")), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no slider"), std::string::npos) << r.err;
  EXPECT_FALSE(std::ifstream(path("w.txt")).good());
}

TEST_F(BowWaveCli, RefusesABinWiderThanTheStretch) {
  ASSERT_EQ(run_tool("gs-pack", "-q --grains 40 --length 0.06 --fill-fraction 0.8 --seed 3 -o " + path("p.h5"), path("")).exit_code, 0);
  const auto r = run_tool("gs-bow-wave", "-i " + path("p.h5") + " -o " + path("w.txt") + " --bin 0.2", path(""));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bin must be"), std::string::npos) << r.err;
}

}  // namespace
