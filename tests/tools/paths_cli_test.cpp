// The tool frame's path check (lib/cli/paths.hpp), run as a user runs the tools: an output
// that is an input or another output (by name, through a symbolic link, or a hard link) is
// exit 1 before anything is read or written, and every file in the directory is left as it
// was; an output that cannot be written is found before the work starts (exit 4).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "io/provenance.hpp"
#include "run_tool.hpp"

namespace {

namespace fs = std::filesystem;

struct Collision {
  const char* name;
  const char* tool;
  const char* args;  // {d} is the scratch directory
  const char* says;  // a fragment of the one-line error
};

const Collision kCollisions[] = {
    {"ShearSeriesIsState", "gs-shear", "-i {d}/c.h5 -o {d}/s.h5 --state-out {d}/s.h5 --distance 1e-3", "are the same file"},
    {"ShearCheckpointIsState", "gs-shear", "-i {d}/c.h5 -o {d}/s.h5 --checkpoint {d}/f.h5 --state-out {d}/f.h5 --distance 1e-3", "are the same file"},
    {"ShearCheckpointIsInput", "gs-shear", "-i {d}/c.h5 -o {d}/s.h5 --checkpoint {d}/c.h5 --state-out {d}/f.h5 --distance 1e-3", "must not overwrite an input"},
    {"ShearDefaultCheckpointIsInput", "gs-shear", "-i {d}/s.h5.checkpoint.h5 -o {d}/s.h5 --state-out {d}/f.h5 --distance 1e-3", "must not overwrite an input"},
    {"ShearStateIsSeriesPartial", "gs-shear", "-i {d}/c.h5 -o {d}/s.h5 --state-out {d}/s.h5.partial --distance 1e-3", "written under until complete"},
    {"EventsOutputIsInput", "gs-events", "-i {d}/c.h5 -o {d}/c.h5", "must not overwrite an input"},
    {"EventsOutputIsSecondInput", "gs-events", "-i {d}/other.h5 {d}/c.h5 -o {d}/c.h5", "must not overwrite an input"},
    {"ShuffleOutputIsSymlinkToInput", "gs-shuffle", "-k 2 -i {d}/c.h5 -o {d}/link.h5", "must not overwrite an input"},
    {"ShuffleOutputIsHardLinkToInput", "gs-shuffle", "-k 2 -i {d}/c.h5 -o {d}/hard.h5", "must not overwrite an input"},
    {"ShuffleOutputThroughDotDot", "gs-shuffle", "-k 2 -i {d}/c.h5 -o {d}/sub/../c.h5", "must not overwrite an input"},
    {"StatsOutputIsShuffles", "gs-stats", "-i {d}/c.h5 --shuffles {d}/other.h5 -o {d}/other.h5", "must not overwrite an input"},
    {"StatsTableIsInput", "gs-stats", "-i {d}/sizes.txt -o {d}/st.h5 --tables {d}", "must not overwrite an input"},
    {"SpectrumTableIsOutput", "gs-spectrum", "-i {d}/c.h5 -o {d}/p.h5 --table {d}/p.h5", "are the same file"},
    {"ExportXyzIsInput", "gs-export", "state -i {d}/c.h5 -o {d}/t.txt --xyz {d}/c.h5", "must not overwrite an input"},
    {"ExportLammpsIsOutput", "gs-export", "state -i {d}/c.h5 -o {d}/t.txt --lammps {d}/t.txt", "are the same file"},
    {"ExponentsTableIsSpectrum", "gs-exponents", "-i {d}/c.h5 --spectrum {d}/other.h5 -o {d}/e.h5 --table {d}/other.h5", "must not overwrite an input"},
    {"RelaxOutputIsInput", "gs-relax", "-i {d}/c.h5 -o {d}/link.h5", "must not overwrite an input"},
    {"BowWaveOutputIsSecondInput", "gs-bow-wave", "-i {d}/other.h5 {d}/c.h5 -o {d}/c.h5", "must not overwrite an input"},
};

std::string expand(std::string s, const std::string& dir) {
  for (std::size_t p; (p = s.find("{d}")) != std::string::npos;) s.replace(p, 3, dir);
  return s;
}

// Every file of the directory with its content hash (the .stdout/.stderr captures aside).
std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name == ".stdout" || name == ".stderr") continue;
    m[e.path().string()] = e.is_regular_file() && !e.is_symlink() ? gs::io::sha256_file(e.path().string()) : "-";
  }
  return m;
}

class PathCollisions : public ScratchDir, public ::testing::WithParamInterface<Collision> {};

TEST_P(PathCollisions, AreExitOneAndTouchNothing) {
  const Collision& c = GetParam();
  const std::string d = path("");
  auto r = run_tool("gs-synth", "-q --events 50 -o " + path("c.h5"), d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_tool("gs-synth", "-q --events 50 --seed 2 -o " + path("other.h5"), d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  fs::copy_file(path("c.h5"), path("sizes.txt"));
  fs::copy_file(path("c.h5"), path("s.h5.checkpoint.h5"));
  fs::create_symlink(path("c.h5"), path("link.h5"));
  fs::create_hard_link(path("c.h5"), path("hard.h5"));
  fs::create_directories(path("sub"));
  const auto before = snapshot(d);
  r = run_tool(c.tool, "-q " + expand(c.args, d), d);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(is_one_line_error(r, c.tool)) << r.err;
  EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(d), before) << "a file was written, changed or removed";
}

INSTANTIATE_TEST_SUITE_P(Tools, PathCollisions, ::testing::ValuesIn(kCollisions),
                         [](const auto& test) { return std::string(test.param.name); });

// Distinct paths that only look alike are not collisions.
TEST(PathCheck, DistinctOutputsPass) {
  const std::string d = fs::temp_directory_path() / ("granseis-paths-" + std::to_string(::getpid()));
  fs::create_directories(d);
  auto r = run_tool("gs-synth", "-q --events 50 -o " + d + "/c.h5", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_tool("gs-shuffle", "-q -k 2 -i " + d + "/c.h5 -o " + d + "/c.h5.shuffles.h5", d);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  fs::remove_all(d);
}

// An output in a directory that is not one (a file in the way) is exit 4 before any work.
TEST(PathCheck, OutputUnderAFileIsExitFourBeforeWork) {
  const std::string d = fs::temp_directory_path() / ("granseis-paths2-" + std::to_string(::getpid()));
  fs::create_directories(d);
  auto r = run_tool("gs-synth", "-q --events 50 -o " + d + "/c.h5", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ofstream(d + "/afile") << "x";
  // The fault point would kill gs-stats (exit 137) at its first unit of work.
  r = run_tool_env("GRANSEIS_FAULT=output-commit:1 ", "gs-stats", "-q -i " + d + "/c.h5 -o " + d + "/st.h5 --tables " + d + "/afile/t", d);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_TRUE(is_one_line_error(r, "gs-stats")) << r.err;
  EXPECT_NE(r.err.find("not a directory"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/st.h5"));
  fs::remove_all(d);
}

}  // namespace
