// The small lies and surprises of issue 16 (items 6, 8, 10), one row each: every row failed
// before the fix (the tool accepted the input, or said something untrue about it).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/hdf5.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "run_tool.hpp"
#include "synthetic_series.hpp"

namespace {

namespace fs = std::filesystem;

void write_series(const std::string& path, int n, int bad_row, double bad_t, double bad_force) {
  synthetic::SeriesAttrs attrs;
  attrs.speed = 1e-4;
  synthetic::write_series(path, n, [&](int k, std::vector<double>& row) {
    row[synthetic::kT] = k == bad_row ? bad_t : 1e-3 * k;
    row[synthetic::kForce] = k == bad_row ? bad_force : std::sin(0.01 * k);
  }, attrs);
}

struct Lie {
  const char* name;
  const char* tool;
  const char* args;  // {d}: the scratch directory
  int exit_code;
  const char* says;  // in the one-line error
};

const Lie kLies[] = {
    {"seed_negative", "gs-shuffle", "--seed -1 -i {d}/c.h5 -o {d}/out.h5", 1, "--seed"},
    {"seed_two_to_64", "gs-shuffle", "--seed 18446744073709551616 -i {d}/c.h5 -o {d}/out.h5", 1, "exceeds"},
    {"seed_real", "gs-synth", "--seed 1e23 -o {d}/out.h5", 1, "not a whole number"},
    {"flag_three_in_config", "gs-relax", "--config {d}/flag3.toml -i {d}/c.h5 -o {d}/out.h5", 1, "'3' is not true or false"},
    {"hdf5_as_config", "gs-shuffle", "--config {d}/c.h5 -i {d}/c.h5 -o {d}/out.h5", 1, "an HDF5 file, not a TOML config"},
    {"nan_fit_bound", "gs-stats", "-i {d}/c.h5 -o {d}/out.h5 --gamma-fit-hi nan", 1, "NaN"},
    {"zero_max_overlap", "gs-shear", "-i {d}/c.h5 -o {d}/out.h5 --state-out {d}/f.h5 --duration 1 --max-overlap 0", 1, "--max-overlap"},
    {"shuffles_of_another_catalog", "gs-stats", "-i {d}/c2.h5 --shuffles {d}/sh.h5 -o {d}/out.h5", 2, "shuffles of"},
    {"export_nan", "gs-export", "series -i {d}/nan.h5 -o {d}/out.txt", 2, "/series/force: sample 7 is not finite"},
    {"export_time_backwards", "gs-export", "series -i {d}/back.h5 -o {d}/out.txt", 2, "/series/t: sample 7 is not later"},
    {"spectrum_nan_time", "gs-spectrum", "-i {d}/nant.h5 -o {d}/out.h5 --segment 64", 2, "/series/t: sample 7"},
    // Accepted now: the shown default --threads 0, and a command-line --duration over a
    // config's distance (both exit 2 here only because the input is not a state).
    {"threads_zero_is_accepted", "gs-relax", "--threads 0 -i {d}/c.h5 -o {d}/out.h5", 2, "granseis.state"},
    {"duration_replaces_config_distance", "gs-shear", "--config configs/paper/shear.toml --duration 5 -i {d}/c.h5 -o {d}/out.h5 --state-out {d}/f.h5", 2, "granseis.state"},
};

std::string expand(std::string s, const std::string& dir) {
  for (std::size_t p; (p = s.find("{d}")) != std::string::npos;) s.replace(p, 3, dir);
  return s;
}

class SmallLies : public ScratchDir, public ::testing::WithParamInterface<Lie> {};

TEST_P(SmallLies, AreOneLineErrorsWithTheRightExitCode) {
  const Lie& c = GetParam();
  ASSERT_EQ(run_tool("gs-synth", "-q --events 60 -o " + path("c.h5"), path("")).exit_code, 0);
  ASSERT_EQ(run_tool("gs-synth", "-q --events 60 --seed 9 -o " + path("c2.h5"), path("")).exit_code, 0);
  ASSERT_EQ(run_tool("gs-shuffle", "-q -k 3 -i " + path("c.h5") + " -o " + path("sh.h5"), path("")).exit_code, 0);
  std::ofstream(path("flag3.toml")) << "lock-rotation = 3\n";
  write_series(path("nan.h5"), 200, 7, 7e-3, std::nan(""));
  write_series(path("back.h5"), 200, 7, 1e-3, 0);
  write_series(path("nant.h5"), 200, 7, std::nan(""), 0);
  const auto r = run_tool(c.tool, "-q " + expand(c.args, path("")), path(""));
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  EXPECT_TRUE(is_one_line_error(r, c.tool)) << r.err;
  EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.h5")));
  EXPECT_FALSE(fs::exists(path("out.txt")));
}

INSTANTIATE_TEST_SUITE_P(Issue16, SmallLies, ::testing::ValuesIn(kLies),
                         [](const auto& test) { return std::string(test.param.name); });

// The largest seed is a seed, and --help says what --threads does below 2048 grains.
TEST(SmallTruths, LargestSeedAndThreadsHelp) {
  const std::string d = fs::temp_directory_path() / ("granseis-truths-" + std::to_string(::getpid()));
  fs::create_directories(d);
  auto r = run_tool("gs-synth", "-q --events 10 --seed 18446744073709551615 -o " + d + "/c.h5", d);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_tool("gs-relax", "--help", d);
  EXPECT_NE(r.out.find("from 2048 grains up"), std::string::npos) << r.out;
  fs::remove_all(d);
}

// A command-line --duration replaces the config's distance, in the run and in the
// configuration its provenance records (which used to say both).
TEST(SmallTruths, DurationOnTheCommandLineReplacesTheConfigsDistance) {
  const std::string d = fs::temp_directory_path() / ("granseis-truths2-" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream(d + "/shear.toml") << "speed = 1e-2\ndistance = 5.0\nsample-every = 5\n";
  auto r = run_tool("gs-pack", "-q --grains 40 --length 0.06 --fill-fraction 0.8 -o " + d + "/bed.h5", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_tool("gs-relax", "-q --slider-length 0.03 --threads 1 -i " + d + "/bed.h5 -o " + d + "/relaxed.h5", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_tool("gs-shear", "-q --config " + d + "/shear.toml --duration 2e-3 --threads 1 -i " + d + "/relaxed.h5 -o " + d +
                               "/s.h5 --state-out " + d + "/f.h5", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto f = gs::io::File::open(d + "/s.h5", gs::io::Mode::read);
  const std::string config = f.read_string("/provenance/config");
  EXPECT_NE(config.find("duration=2e-3"), std::string::npos) << config;
  EXPECT_NE(config.find("distance=\"\""), std::string::npos) << config;
  const auto t = f.read_doubles("/series/t");
  EXPECT_NEAR(t.back() - t.front(), 2e-3, 2e-4) << "a 2 ms pull, not the config's 5 m (500 s)";
  fs::remove_all(d);
}

}  // namespace
