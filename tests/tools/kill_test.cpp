// Kill at any moment (issue 7): gs-shear is killed with SIGKILL at 24 seeded moments —
// after a series row, between flushing the rows and writing a checkpoint, and between writing
// an output and renaming it into place — and resumed each time. The final series and state
// must be identical, value for value, to one uninterrupted run, and no killed run may leave a
// file under the output's name that is not the complete output.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/random.hpp"
#include "io/hdf5.hpp"
#include "run_tool.hpp"

namespace fs = std::filesystem;

namespace {

class KillTest : public ScratchDir {
 protected:
  void SetUp() override {
    ScratchDir::SetUp();
    const ToolResult bed = make_ci_bed(path(""));
    ASSERT_EQ(bed.exit_code, 0) << bed.err;
    shear_ = "-q --speed 1e-3 --duration 0.5 --sample-every 5 --checkpoint-every-steps 200 --flush-every 0 --threads 1";
  }
  ToolResult shear(const std::string& out, const std::string& fault, bool resume) {
    const std::string env = fault.empty() ? "" : "GRANSEIS_FAULT=" + fault + " ";
    const std::string io = resume ? " --resume" : " -i " + path("relaxed.h5");
    return run_tool_env(env, "gs-shear", shear_ + io + " -o " + path(out) + " --state-out " + path(out + ".state"), path(""));
  }
  std::string shear_;
};

template <class T>
void expect_same(const gs::io::File& a, const gs::io::File& b, const std::string& dataset) {
  if constexpr (std::is_same_v<T, double>) {
    EXPECT_EQ(a.read_doubles(dataset), b.read_doubles(dataset)) << dataset;
  } else {
    EXPECT_EQ(a.read_int64(dataset), b.read_int64(dataset)) << dataset;
  }
}

TEST_F(KillTest, TwentyFourSigkillsThenResumeGiveTheUninterruptedBits) {
  ASSERT_EQ(shear("ref.h5", "", false).exit_code, 0);
  const auto ref = gs::io::File::open(path("ref.h5"), gs::io::Mode::read);
  const auto rows = ref.shape("/series/t")[0];
  ASSERT_GT(rows, 100u);

  gs::Rng rng(20261214);
  const char* points[] = {"shear-row", "shear-row", "shear-checkpoint", "output-commit"};
  int kills = 0, restarts = 0;
  bool started = false;
  for (int attempt = 0; attempt < 200 && !fs::exists(path("run.h5")); ++attempt) {
    std::string fault;
    if (kills < 24) {
      const char* point = points[rng.below(4)];
      // Rows: anywhere in the next two checkpoint intervals; checkpoints and commits: the
      // first few a process reaches.
      const auto n = std::string(point) == "shear-row" ? 1 + rng.below(80) : 1 + rng.below(3);
      fault = std::string(point) + ":" + std::to_string(n);
    }
    const bool resume = started && fs::exists(path("run.h5.checkpoint.h5"));
    if (started && !resume) ++restarts;  // killed before its first checkpoint: start again
    const auto r = shear("run.h5", fault, resume);
    started = true;
    if (r.exit_code == 137) {
      ++kills;
      // A killed run never leaves a finished-looking series: either none, or the whole one.
      if (fs::exists(path("run.h5"))) {
        const auto f = gs::io::File::open(path("run.h5"), gs::io::Mode::read);
        EXPECT_EQ(f.shape("/series/t")[0], rows);
      }
      continue;
    }
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_GE(kills, 24);
  ASSERT_TRUE(fs::exists(path("run.h5")));
  const auto run = gs::io::File::open(path("run.h5"), gs::io::Mode::read);
  for (const auto& c : {"t", "force", "x", "y", "vx", "vy", "angle", "omega", "power", "kinetic_energy", "drive_x"})
    expect_same<double>(ref, run, std::string("/series/") + c);
  const auto a = gs::io::File::open(path("ref.h5.state"), gs::io::Mode::read);
  const auto b = gs::io::File::open(path("run.h5.state"), gs::io::Mode::read);
  for (const auto& c : {"x", "y", "vx", "vy", "omega", "fx", "fy", "torque"})
    expect_same<double>(a, b, std::string("/particles/") + c);
  EXPECT_FALSE(fs::exists(path("run.h5.partial")));
  EXPECT_FALSE(fs::exists(path("run.h5.checkpoint.h5")));
  RecordProperty("kills", kills);
  RecordProperty("restarts_before_first_checkpoint", restarts);
}

}  // namespace
