// gs-pack, gs-relax and gs-shear run as a user runs them: a tiny bed end to end, an
// interrupted (SIGINT) shear resumed bit-identically, and the bad-input matrix.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/hdf5.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "run_tool.hpp"

namespace {

namespace fs = std::filesystem;

const char* kPackArgs = "-q --grains 40 --length 0.06 --fill-fraction 0.8 --seed 3";
const char* kRelaxArgs = "-q --slider-length 0.03 --threads 1";

class SceneCli : public ScratchDir {
 protected:
  void pack_and_relax() {
    auto r = run_tool("gs-pack", std::string(kPackArgs) + " -o " + path("pack.h5"), path(""));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = run_tool("gs-relax", std::string(kRelaxArgs) + " -i " + path("pack.h5") + " -o " + path("relax.h5"), path(""));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::vector<std::vector<double>> series(const std::string& p) {
    const auto f = gs::io::File::open(p, gs::io::Mode::read);
    gs::io::require_schema(f, gs::io::kSeriesSchema);
    std::vector<std::vector<double>> cols;
    for (const auto& c : gs::io::kSeriesColumns) cols.push_back(f.read_doubles(std::string("/series/") + c.name));
    return cols;
  }
};

TEST_F(SceneCli, PackRelaxShearEndToEnd) {
  pack_and_relax();
  const auto r = run_tool("gs-shear", "-i " + path("relax.h5") + " -o " + path("s.h5") + " --state-out " +
                                          path("end.h5") + " --speed 1e-2 --distance 2e-3 --progress-every 0",
                          path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("steps/s"), std::string::npos) << r.err;  // progress line
  EXPECT_NE(r.err.find("ETA"), std::string::npos) << r.err;
  EXPECT_GT(series(path("s.h5"))[0].size(), 10u);
  const auto f = gs::io::File::open(path("end.h5"), gs::io::Mode::read);
  EXPECT_EQ(gs::io::schema_of(f), "granseis.state");
  EXPECT_EQ(f.attr_string("/scene", "stage"), "sheared");
  EXPECT_EQ(gs::io::File::open(path("s.h5"), gs::io::Mode::read).attr_string("/series", "ended"), "finished");
  EXPECT_FALSE(fs::exists(path("s.h5.checkpoint.h5")));
}

// --fraction scales the configured pull: a quarter of 8 mm is the same run as 2 mm, bit for bit.
TEST_F(SceneCli, ShearFractionPullsThatPartOfTheDistance) {
  pack_and_relax();
  const std::string common = " --speed 1e-2 --threads 1 --progress-every 0 -q";
  auto r = run_tool("gs-shear", "-i " + path("relax.h5") + " -o " + path("a.h5") + " --state-out " + path("a.state.h5") +
                                    common + " --distance 8e-3 --fraction 0.25", path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_tool("gs-shear", "-i " + path("relax.h5") + " -o " + path("b.h5") + " --state-out " + path("b.state.h5") +
                               common + " --distance 2e-3", path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(series(path("a.h5")), series(path("b.h5")));
}

// SIGINT and SIGTERM (a cluster's pre-emption) arrive at a seeded series row, delivered by the
// process itself (GRANSEIS_FAULT, lib/core/fault.hpp) so the test never races a timer.
class PreemptCli : public SceneCli, public ::testing::WithParamInterface<const char*> {};

TEST_P(PreemptCli, CheckpointsExitsFiveAndResumesBitIdentically) {
  pack_and_relax();
  const std::string common = " --speed 1e-3 --duration 5 --threads 1 --sample-every 5";
  auto r = run_tool("gs-shear", "-q -i " + path("relax.h5") + " -o " + path("ref.h5") + " --state-out " +
                                    path("ref.state.h5") + common, path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_tool_env(std::string("GRANSEIS_FAULT=shear-row:137:") + GetParam() + " ", "gs-shear",
                   "-q -i " + path("relax.h5") + " -o " + path("int.h5") + " --state-out " + path("int.state.h5") + common,
                   path(""));
  ASSERT_EQ(r.exit_code, 5) << "interrupted runs exit 5: " << r.err;
  EXPECT_TRUE(fs::exists(path("int.h5.checkpoint.h5")));
  EXPECT_TRUE(fs::exists(path("int.h5.partial")));
  EXPECT_FALSE(fs::exists(path("int.h5")));
  r = run_tool("gs-shear", "-q --resume -o " + path("int.h5") + " --state-out " + path("int.state.h5") +
                               common, path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(series(path("ref.h5")), series(path("int.h5")));
  const auto a = gs::io::File::open(path("ref.state.h5"), gs::io::Mode::read);
  const auto b = gs::io::File::open(path("int.state.h5"), gs::io::Mode::read);
  EXPECT_EQ(a.read_doubles("/particles/x"), b.read_doubles("/particles/x"));
  EXPECT_EQ(a.read_doubles("/particles/omega"), b.read_doubles("/particles/omega"));
  EXPECT_EQ(a.read_doubles("/contacts/xi_t_x"), b.read_doubles("/contacts/xi_t_x"));
  EXPECT_EQ(a.attr_double("/run", "time"), b.attr_double("/run", "time"));
}
INSTANTIATE_TEST_SUITE_P(Signals, PreemptCli, ::testing::Values("INT", "TERM"));

// Driving far beyond anything the contacts can follow: the DEM's overlap check stops the run
// and the user sees its message (step and particles), exit 3. Nothing is left under the
// output names, but the evidence is (issue 16, item 3): the series up to the failing step as
// out.failed.h5, a complete granseis.series whose /series@ended says how it ended, and the
// state at the failure as end.failed.h5. With checkpoints, the rows after the last one are
// in it too (they used to be lost), and the checkpoint is kept.
class BlowUp : public SceneCli, public ::testing::WithParamInterface<int> {};

TEST_P(BlowUp, IsExit3NamingTheStepAndParticleAndKeepsTheEvidence) {
  pack_and_relax();
  const int every = GetParam();
  const auto r = run_tool("gs-shear", "-i " + path("relax.h5") + " -o " + path("out.h5") + " --state-out " +
                                          path("end.h5") + " --speed 20 --duration 0.05 --threads 1 --sample-every 5" +
                                          (every ? " --checkpoint-every-steps " + std::to_string(every) : std::string()),
                          path(""));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(is_one_line_error(r, "gs-shear")) << r.err;
  EXPECT_NE(r.err.find("step "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("particle "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("kept the series so far in " + path("out.failed.h5")), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.h5")));
  EXPECT_FALSE(fs::exists(path("end.h5")));
  EXPECT_EQ(fs::exists(path("out.h5.partial")), every > 0) << "the row log is kept exactly when a checkpoint is";
  EXPECT_EQ(fs::exists(path("out.h5.checkpoint.h5")), every > 0);

  const auto s = series(path("out.failed.h5"));
  ASSERT_GT(s[0].size(), 2u);
  for (std::size_t k = 1; k < s[0].size(); ++k) ASSERT_GT(s[0][k], s[0][k - 1]) << "t, row " << k;
  const auto f = gs::io::File::open(path("out.failed.h5"), gs::io::Mode::read);
  const std::string ended = f.attr_string("/series", "ended");
  EXPECT_EQ(ended.rfind("numerical failure: ", 0), 0u) << ended;
  EXPECT_NE(ended.find("particle "), std::string::npos) << ended;
  EXPECT_EQ(f.attr_string("/provenance", "tool"), "gs-shear");
  const auto st = gs::io::File::open(path("end.failed.h5"), gs::io::Mode::read);
  EXPECT_EQ(gs::io::schema_of(st), "granseis.state");
  EXPECT_EQ(st.attr_string("/scene", "stage"), "failed");
  EXPECT_GT(st.attr_double("/run", "time"), s[0].back()) << "the state is at the failing step, after the last row";
  if (every > 0) {
    const auto ck = gs::io::File::open(path("out.h5.checkpoint.h5"), gs::io::Mode::read);
    EXPECT_GT(static_cast<std::int64_t>(s[0].size()), ck.attr_int("/checkpoint", "series_rows"))
        << "the rows after the last checkpoint are in the failed series";
  }
}
INSTANTIATE_TEST_SUITE_P(Checkpoints, BlowUp, ::testing::Values(0, 50));

// Every shipped config of the experiment (ci, demo, paper) parses (unknown or mistyped keys would exit 1): pack configs run for
// real, relax/shear configs are given a missing input, which fails later (exit 2).
TEST_F(SceneCli, ShippedConfigsParse) {
  ASSERT_TRUE(fs::exists("configs")) << "run from the repository root";
  int checked = 0;
  for (const char* dir : {"configs/ci", "configs/demo", "configs/paper"}) {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string(), file = e.path().string();
      if (e.path().extension() != ".toml") continue;
      ToolResult r;
      if (name.rfind("pack", 0) == 0) {
        r = run_tool("gs-pack", "-q --config " + file + " -o " + path("p.h5"), path(""));
        EXPECT_EQ(r.exit_code, 0) << file << ": " << r.err;
      } else if (name.rfind("relax", 0) == 0) {
        r = run_tool("gs-relax", "-q --config " + file + " -i " + path("none.h5") + " -o " + path("r.h5"), path(""));
        EXPECT_EQ(r.exit_code, 2) << file << ": " << r.err;
      } else if (name.rfind("shear", 0) == 0) {
        r = run_tool("gs-shear", "-q --config " + file + " -i " + path("none.h5") + " -o " + path("s.h5") +
                                     " --state-out " + path("e.h5"), path(""));
        EXPECT_EQ(r.exit_code, 2) << file << ": " << r.err;
      } else {
        continue;
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 9);
}

// Bad input: one line naming the problem, the documented exit code, and no output file.
struct BadRun {
  const char* name;
  const char* tool;
  const char* args;  // {d}: scratch directory; {d}/pack.h5 a packed bed, {d}/s.h5 a series
  int exit_code;
  const char* message;
};

class SceneBadInputs : public ScratchDir, public ::testing::WithParamInterface<BadRun> {};

std::string expand(std::string s, const std::string& dir) {
  for (auto p = s.find("{d}"); p != std::string::npos; p = s.find("{d}")) s.replace(p, 3, dir);
  return s;
}

TEST_P(SceneBadInputs, FailLoudlyAndLeaveNoOutput) {
  const auto& c = GetParam();
  ASSERT_EQ(run_tool("gs-pack", std::string(kPackArgs) + " -o " + path("pack.h5"), path("")).exit_code, 0);
  gs::io::write_output(path("s.h5"), gs::io::kSeriesSchema, gs::io::Provenance::begin("test", 0, nullptr),
                       [](gs::io::File&) {});
  std::ofstream(path("unknown.toml")) << "grains = 10\ngrian = 3\n";
  std::ofstream(path("relax.toml")) << "slider-length = 0.02\nslider-lenght = 0.02\n";
  const auto r = run_tool(c.tool, expand(c.args, path("")), path(""));
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  EXPECT_TRUE(is_one_line_error(r, c.tool)) << r.err;
  EXPECT_NE(r.err.find(expand(c.message, path(""))), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.h5")));
  EXPECT_FALSE(fs::exists(path("out.h5.partial")));
}

const BadRun kBadRuns[] = {
    {"pack_unknown_config_key", "gs-pack", "-o {d}/out.h5 --config {d}/unknown.toml", 1, "unknown config key 'grian'"},
    {"pack_zero_grains", "gs-pack", "-o {d}/out.h5 --grains 0", 1, "--grains"},
    {"pack_nan_length", "gs-pack", "-o {d}/out.h5 --length nan", 1, "must be finite"},
    {"pack_unknown_distribution", "gs-pack", "-o {d}/out.h5 --distribution tri", 1, "--distribution"},
    {"pack_negative_friction", "gs-pack", "-o {d}/out.h5 --substrate-mu-t -1", 1, "--substrate-mu-t"},
    {"pack_too_dense", "gs-pack", "-o {d}/out.h5 --grains 2000 --length 0.06 --fill-fraction 0.3", 1, "found no free place"},
    {"pack_poly_step", "gs-pack", "-o {d}/out.h5 --distribution poly --r-min 3e-3 --r-max 3.5e-3 --dr 0.3e-3", 1, "must be an integer"},
    {"relax_missing_input", "gs-relax", "-i {d}/none.h5 -o {d}/out.h5", 2, "none.h5: no such file"},
    {"relax_wrong_schema", "gs-relax", "-i {d}/s.h5 -o {d}/out.h5", 2, "is a granseis.series file, expected granseis.state"},
    {"relax_deep_grooves", "gs-relax", "-i {d}/pack.h5 -o {d}/out.h5 --groove-depth-ratio 1.5", 1, "--groove-depth-ratio"},
    {"relax_long_slider", "gs-relax", "-i {d}/pack.h5 -o {d}/out.h5 --slider-length 0.07", 1, "longer than the box"},
    {"relax_unknown_config_key", "gs-relax", "-i {d}/pack.h5 -o {d}/out.h5 --config {d}/relax.toml", 1, "unknown config key 'slider-lenght'"},
    {"pack_no_gravity", "gs-pack", "-o {d}/out.h5 --gravity 0", 1, "--gravity"},
    {"relax_basis", "gs-relax", "-i {d}/pack.h5 -o {d}/out.h5 --omega-basis mean", 1, "--omega-basis"},
    {"shear_no_slider", "gs-shear", "-i {d}/pack.h5 -o {d}/out.h5 --state-out {d}/st.h5 --duration 1", 2, "no slider"},
    {"shear_wrong_schema", "gs-shear", "-i {d}/s.h5 -o {d}/out.h5 --state-out {d}/st.h5 --duration 1", 2, "expected granseis.state"},
    {"shear_distance_and_duration", "gs-shear", "-i {d}/pack.h5 -o {d}/out.h5 --state-out {d}/st.h5 --duration 1 --distance 1", 1, "exactly one of distance and duration"},
    {"shear_negative_speed", "gs-shear", "-i {d}/pack.h5 -o {d}/out.h5 --state-out {d}/st.h5 --duration 1 --speed -1", 1, "--speed"},
    {"shear_max_overlap_range", "gs-shear", "-i {d}/pack.h5 -o {d}/out.h5 --state-out {d}/st.h5 --duration 1 --max-overlap 2", 1, "--max-overlap"},
    {"shear_unknown_damping", "gs-shear", "-i {d}/pack.h5 -o {d}/out.h5 --state-out {d}/st.h5 --duration 1 --damping soft", 1, "--damping"},
    {"shear_zero_dt_scale", "gs-shear", "-i {d}/pack.h5 -o {d}/out.h5 --state-out {d}/st.h5 --duration 1 --dt-scale 0", 1, "--dt-scale"},
    {"shear_resume_twice", "gs-shear", "--resume --resume-or-start -o {d}/out.h5 --state-out {d}/st.h5 --duration 1", 1, "give one"},
    {"shear_zero_max_overlap", "gs-shear", "-i {d}/pack.h5 -o {d}/out.h5 --state-out {d}/st.h5 --duration 1 --max-overlap 0", 1, "--max-overlap"},
    {"shear_fraction_above_one", "gs-shear", "-i {d}/pack.h5 -o {d}/out.h5 --state-out {d}/st.h5 --duration 1 --fraction 2", 1, "--fraction"},
    {"shear_no_state_out", "gs-shear", "-i {d}/pack.h5 -o {d}/out.h5 --duration 1", 1, "--state-out"},
    {"shear_no_input", "gs-shear", "-o {d}/out.h5 --state-out {d}/st.h5 --duration 1", 1, "--in is required"},
    {"shear_resume_nothing", "gs-shear", "--resume -o {d}/out.h5 --state-out {d}/st.h5 --duration 1", 2, "no checkpoint {d}/out.h5.checkpoint.h5"},
};
INSTANTIATE_TEST_SUITE_P(Tools, SceneBadInputs, ::testing::ValuesIn(kBadRuns),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
