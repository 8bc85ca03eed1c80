// scripts/results-dt-check.sh's reading of DT_SCALE and DAMPING (docs/results-runs.md, "The
// time step"): which gs-shear flags the first segment gets, and what it refuses before running
// anything. BIN is a folder whose gs-shear only writes its arguments down and fails, so the
// script stops (set -e) right after its first call; no DEM runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "script_tree.hpp"

namespace fs = std::filesystem;

namespace {

class ResultsDtCheck : public ScratchDir {
 protected:
  void SetUp() override {
    ScratchDir::SetUp();
    script_tree::copy_in(path(""), {"scripts/results-dt-check.sh"});
    fs::create_directories(path("runs/results/dt-check"));
    std::ofstream(path("runs/results/dt-check/r1-seg011.state.h5")) << "stand-in\n";
    fs::create_directories(path("fakebin"));
    std::ofstream(path("fakebin/gs-shear")) << "#!/bin/sh\necho \"$@\" > " << path("args") << "\nexit 1\n";
    fs::permissions(path("fakebin/gs-shear"), fs::perms::owner_all);
  }
  ToolResult run(const std::string& env) const {
    fs::remove(path("args"));
    return script_tree::run_in(path(""), env + " BIN=" + path("fakebin") + " scripts/results-dt-check.sh 12");
  }
  // The first segment's gs-shear arguments, or "" when it was never called.
  std::string args() const { return fs::exists(path("args")) ? script_tree::slurp(path("args")) : ""; }
  static bool has(const std::string& args, const std::string& flag) { return args.find(flag) != std::string::npos; }
};

TEST_F(ResultsDtCheck, HalfStepByDefaultSampledAtTheBaseTimes) {
  run("");
  const auto a = args();
  EXPECT_TRUE(has(a, "--dt-scale 0.5 ")) << a;
  EXPECT_TRUE(has(a, "--sample-every 20 ")) << a;
  EXPECT_FALSE(has(a, "--damping")) << a;
  EXPECT_TRUE(has(a, "r1-seg012-dt0.5.series.h5")) << a;
}

TEST_F(ResultsDtCheck, AFractionIsTheExactFactorAndAWholeSampleStep) {
  run("DT_SCALE=5/3");
  const auto a = args();
  EXPECT_TRUE(has(a, "--dt-scale 1.6666666666666667 ")) << a;  // 5/3 to double precision
  EXPECT_TRUE(has(a, "--sample-every 6 ")) << a;                  // 10 steps of dt = 6 of 5/3 dt
  EXPECT_TRUE(has(a, "r1-seg012-dt5over3.series.h5")) << a;
  run("DT_SCALE=2");
  EXPECT_TRUE(has(args(), "--dt-scale 2 ")) << args();
  EXPECT_TRUE(has(args(), "--sample-every 5 ")) << args();
}

TEST_F(ResultsDtCheck, ADampingModeKeepsTheStepUnlessToldOtherwise) {
  run("DAMPING=stable-implicit-walls");
  auto a = args();
  EXPECT_TRUE(has(a, "--damping stable-implicit-walls ")) << a;
  EXPECT_FALSE(has(a, "--dt-scale")) << a;
  EXPECT_TRUE(has(a, "--sample-every 10 ")) << a;
  EXPECT_TRUE(has(a, "r1-seg012-dt1-stable-implicit-walls.series.h5")) << a;
  run("DAMPING=exact DT_SCALE=0.5");
  a = args();
  EXPECT_TRUE(has(a, "--damping exact ")) << a;
  EXPECT_TRUE(has(a, "--dt-scale 0.5 ")) << a;
}

TEST_F(ResultsDtCheck, RefusesBeforeRunningAnything) {
  for (const char* env : {"DT_SCALE=1.6", "DT_SCALE=abc", "DT_SCALE=0", "DT_SCALE=3", "DAMPING=implicit", "DT_SCALE=1", "DT_SCALE=2/2"}) {
    const auto r = run(env);
    EXPECT_EQ(r.exit_code, 1) << env;
    EXPECT_NE(r.err.find("results-dt-check: "), std::string::npos) << env << ": " << r.err;
    EXPECT_EQ(args(), "") << env << ": gs-shear was called";
  }
}

}  // namespace
