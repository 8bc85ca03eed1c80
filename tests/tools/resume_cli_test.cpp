// A resume that cannot lie (issue 16, item 1), replayed as the issue found it: a run killed
// after its first checkpoint, a fresh run with other flags over the same -o, then --resume
// with the new flags. Before, that was exit 0 with the old run's speed, 6 s of data and a
// drive position jumping backwards where the two runs' rows were spliced. Now every step that
// could mix two runs is refused with one line saying what differs, the matching resume
// continues bit-identically and carries the original run's provenance, and --resume-or-start
// (the Make stages) starts afresh, saying so, when the checkpoint is not this run's.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/hdf5.hpp"
#include "io/provenance.hpp"
#include "io/schemas.hpp"
#include "run_tool.hpp"

namespace {

namespace fs = std::filesystem;

// Run A: --speed 1e-3 --duration 0.5; run B: --speed 3e-3 --duration 1. Checkpoints every 200
// steps = 40 rows (sample every 5); kills are delivered at a seeded row (GRANSEIS_FAULT).
const std::string kCommon = " -q --sample-every 5 --checkpoint-every-steps 200 --flush-every 0";
const std::string kRunA = " --speed 1e-3 --duration 0.5";
const std::string kRunB = " --speed 3e-3 --duration 1";

class ResumeCli : public ScratchDir {
 protected:
  void SetUp() override {
    ScratchDir::SetUp();
    const ToolResult bed = make_ci_bed(path(""));
    ASSERT_EQ(bed.exit_code, 0) << bed.err;
  }
  ToolResult shear(const std::string& how, const std::string& run, const std::string& fault = "",
                   const std::string& extra = " --threads 1") {
    const std::string env = fault.empty() ? "" : "GRANSEIS_FAULT=" + fault + " ";
    return run_tool_env(env, "gs-shear", how + kCommon + run + extra + " -o " + path("s.h5") + " --state-out " + path("f.h5"),
                        path(""));
  }
  std::string fresh() const { return "-i " + path("relaxed.h5"); }
  std::string sha(const std::string& f) const { return gs::io::sha256_file(path(f)); }
  std::vector<double> column(const std::string& f, const char* c) const {
    return gs::io::File::open(path(f), gs::io::Mode::read).read_doubles(std::string("/series/") + c);
  }
  // Run A killed at row 100: checkpoints at rows 40 and 80 exist.
  void kill_run_a() {
    ASSERT_EQ(shear(fresh(), kRunA, "shear-row:100").exit_code, 137);
    ASSERT_TRUE(fs::exists(path("s.h5.checkpoint.h5")));
    ASSERT_TRUE(fs::exists(path("s.h5.partial")));
  }
};

TEST_F(ResumeCli, TheIssueScenarioIsRefusedAtEveryStepAndTheRightResumeIsExact) {
  ASSERT_EQ(run_tool("gs-shear", "-i " + path("relaxed.h5") + kCommon + kRunA + " --threads 1 -o " + path("ref.h5") +
                                     " --state-out " + path("ref.state.h5"), path("")).exit_code, 0);
  kill_run_a();
  const std::string ck = sha("s.h5.checkpoint.h5"), log = sha("s.h5.partial");

  // A fresh run over the same -o would replace the checkpointed run's row log: refused.
  auto r = shear(fresh(), kRunB);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(is_one_line_error(r, "gs-shear")) << r.err;
  EXPECT_NE(r.err.find("continue it with --resume"), std::string::npos) << r.err;
  EXPECT_EQ(sha("s.h5.checkpoint.h5"), ck);
  EXPECT_EQ(sha("s.h5.partial"), log);

  // --resume with other flags: refused, naming each option that differs.
  r = shear("--resume", kRunB);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(is_one_line_error(r, "gs-shear")) << r.err;
  EXPECT_NE(r.err.find("--speed 0.001 (now 0.003)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--duration 0.5 (now 1)"), std::string::npos) << r.err;
  EXPECT_EQ(sha("s.h5.checkpoint.h5"), ck);
  EXPECT_EQ(sha("s.h5.partial"), log);
  EXPECT_FALSE(fs::exists(path("s.h5")));

  // --max-overlap too: an ignored option is a refused option.
  r = shear("--resume", kRunA, "", " --threads 1 --max-overlap 0.5");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("--max-overlap"), std::string::npos) << r.err;

  // The splice itself: B killed before its first checkpoint overwrote the row log, A's
  // checkpoint put back beside it. Resuming with A's flags must see the log is not A's.
  // (B checkpoints rarely here, so that its log is longer than A's checkpoint counts.)
  fs::rename(path("s.h5.checkpoint.h5"), path("a.checkpoint"));
  r = run_tool_env("GRANSEIS_FAULT=shear-row:300 ", "gs-shear",
                   fresh() + " -q --sample-every 5 --checkpoint-every-steps 100000 --flush-every 0 --threads 1" + kRunB +
                       " -o " + path("s.h5") + " --state-out " + path("f.h5"), path(""));
  ASSERT_EQ(r.exit_code, 137) << r.err;
  ASSERT_FALSE(fs::exists(path("s.h5.checkpoint.h5")));
  fs::rename(path("a.checkpoint"), path("s.h5.checkpoint.h5"));
  r = shear("--resume", kRunA);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("overwritten by another run"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("s.h5")));

  // A's run again: the matching resume, with another thread count, is exact.
  fs::remove(path("s.h5.checkpoint.h5"));
  fs::remove(path("s.h5.partial"));
  kill_run_a();
  r = shear("--resume -i " + path("relaxed.h5"), kRunA, "", " --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* c : {"t", "x", "force", "drive_x"}) EXPECT_EQ(column("s.h5", c), column("ref.h5", c)) << c;
  const auto drive = column("s.h5", "drive_x");
  for (std::size_t k = 1; k < drive.size(); ++k) ASSERT_GT(drive[k], drive[k - 1]) << "row " << k;
}

TEST_F(ResumeCli, ResumeSaysWhereAndWhatItAppliedAndKeepsTheRunsProvenance) {
  kill_run_a();
  // -q off for this one: the notes are what is tested.
  const auto r = run_tool("gs-shear", "--resume --progress-every 1e9" + kCommon.substr(3) + kRunA + " --threads 2 -i " +
                                          path("relaxed.h5") + " -o " + path("s.h5") + " --state-out " + path("f.h5"),
                          path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("resuming " + path("s.h5.checkpoint.h5") + " at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("81 rows kept"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("applied on resume: --threads 2 (was 1)"), std::string::npos) << r.err;
  const auto f = gs::io::File::open(path("s.h5"), gs::io::Mode::read);
  const auto p = gs::io::read_provenance(f);
  EXPECT_EQ(p.command_line.find("--resume"), std::string::npos) << "the run's own command line: " << p.command_line;
  ASSERT_EQ(p.inputs.size(), 1u);
  EXPECT_EQ(p.inputs[0].path, path("relaxed.h5")) << "not the checkpoint, which is gone";
  EXPECT_EQ(p.inputs[0].sha256, sha("relaxed.h5"));
  EXPECT_TRUE(p.has_seed);
  ASSERT_EQ(p.resumed.size(), 1u);
  EXPECT_NE(p.resumed[0].find("--resume"), std::string::npos) << p.resumed[0];
  const auto info = run_tool("gs-info", path("s.h5"), path(""));
  EXPECT_NE(info.out.find("  resumed:\n    20"), std::string::npos) << info.out;
  EXPECT_FALSE(fs::exists(path("s.h5.checkpoint.h5")));
}

// Another build of gs-shear (here: the same executable with one byte appended, which still
// runs) may not continue the checkpoint: bit-identical continuation is a promise of one build.
TEST_F(ResumeCli, AnotherBuildIsRefused) {
  kill_run_a();
  fs::create_directories(path("otherbin"));
  fs::copy_file(tool_path("gs-shear"), path("otherbin/gs-shear"));
  std::ofstream(path("otherbin/gs-shear"), std::ios::app) << '\n';
  const char* old = std::getenv("GRANSEIS_BIN");
  const std::string saved = old ? old : "";
  ::setenv("GRANSEIS_BIN", path("otherbin").c_str(), 1);
  const auto r = shear("--resume", kRunA);
  if (old) ::setenv("GRANSEIS_BIN", saved.c_str(), 1); else ::unsetenv("GRANSEIS_BIN");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("another build of granseis"), std::string::npos) << r.err;
}

TEST_F(ResumeCli, ChangedInputIsRefused) {
  kill_run_a();
  fs::copy_file(path("bed.h5"), path("other.h5"));
  const auto r = shear("--resume -i " + path("other.h5"), kRunA);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(is_one_line_error(r, "gs-shear")) << r.err;
  EXPECT_NE(r.err.find("has changed since the run started"), std::string::npos) << r.err;
}

// The Make stage's mode: a stale checkpoint (other flags) is reported and the stage starts
// afresh, giving the bits of a fresh run; a matching one is continued.
TEST_F(ResumeCli, ResumeOrStartStartsAfreshFromAStaleCheckpointAndSaysSo) {
  ASSERT_EQ(run_tool("gs-shear", "-i " + path("relaxed.h5") + kCommon + kRunB + " --threads 1 -o " + path("ref.h5") +
                                     " --state-out " + path("ref.state.h5"), path("")).exit_code, 0);
  kill_run_a();
  auto r = shear("--resume-or-start " + fresh(), kRunB);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("gs-shear: warning: not resuming: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("starting afresh"), std::string::npos) << r.err;
  EXPECT_EQ(column("s.h5", "drive_x"), column("ref.h5", "drive_x"));
  EXPECT_EQ(column("s.h5", "x"), column("ref.h5", "x"));

  fs::remove(path("s.h5"));
  ASSERT_EQ(shear(fresh(), kRunB, "shear-row:100").exit_code, 137);
  r = shear("--resume-or-start " + fresh(), kRunB);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_EQ(column("s.h5", "x"), column("ref.h5", "x"));
}

}  // namespace
