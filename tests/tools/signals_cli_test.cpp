// Signals in every tool (issue 16, item 5): SIGINT/SIGTERM stop a tool at its next unit of
// work (core/progress.hpp tick(): a shuffled member, a chunk of samples, a relax check) with
// exit 128 + signal and nothing left that looks complete; exit 5 is gs-shear's alone, with a
// checkpoint; --help promises --resume only where it exists. The signal is delivered by the
// process itself at a seeded poll (GRANSEIS_FAULT=tick:<n>:INT), so the tests race no timer:
// "stopped at the next poll" is what they prove, where gs-stats used to carry on for 24 s,
// write its output and exit 5.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "io/hdf5.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "run_tool.hpp"
#include "synthetic_series.hpp"

namespace {

namespace fs = std::filesystem;

// A series of n uniform samples (dt = 1 ms) with a few power pulses; `edit` may spoil row k.
void write_test_series(const std::string& path, int n, const synthetic::Row& edit = {}) {
  synthetic::SeriesAttrs attrs;
  attrs.speed = 1e-4;
  synthetic::write_series(path, n, [&](int k, std::vector<double>& row) {
    row[synthetic::kT] = 1e-3 * k;
    row[synthetic::kForce] = std::sin(0.01 * k);
    row[synthetic::kPower] = k % 100 > 40 && k % 100 < 50 ? 2.0 : 0.0;
    if (edit) edit(k, row);
  }, attrs);
}

struct SignalCase {
  const char* name;
  const char* tool;
  const char* args;    // {d}: the scratch directory
  const char* fault;   // GRANSEIS_FAULT
  int exit_code;
  const char* stopped; // in the one-line error
};

const SignalCase kSignals[] = {
    {"stats_int", "gs-stats", "-i {d}/c.h5 --shuffles {d}/sh.h5 -o {d}/st.h5 --tables {d}/t --bootstrap 5", "tick:3:INT", 130, "interrupted by SIGINT"},
    {"stats_term", "gs-stats", "-i {d}/c.h5 --shuffles {d}/sh.h5 -o {d}/st.h5 --tables {d}/t --bootstrap 5", "tick:40:TERM", 143, "interrupted by SIGTERM"},
    {"shuffle_int", "gs-shuffle", "-k 20 -i {d}/c.h5 -o {d}/out.h5", "tick:5:INT", 130, "shuffles: interrupted"},
    {"events_int", "gs-events", "-i {d}/s.h5 -o {d}/out.h5 --threshold 1 --chunk 100", "tick:4:INT", 130, "series: interrupted"},
    {"spectrum_term", "gs-spectrum", "-i {d}/s.h5 -o {d}/out.h5 --table {d}/out.txt --segment 64", "tick:1:TERM", 143, "spectrum: interrupted"},
    {"export_int", "gs-export", "series -i {d}/s.h5 -o {d}/out.txt", "tick:1:INT", 130, "export: interrupted"},
    {"relax_int", "gs-relax", "--threads 1 --slider-length 0.03 -i {d}/bed.h5 -o {d}/out.h5", "body:1:INT", 130, "relax: interrupted"},
};

std::string expand(std::string s, const std::string& dir) {
  for (std::size_t p; (p = s.find("{d}")) != std::string::npos;) s.replace(p, 3, dir);
  return s;
}

class SignalsCli : public ScratchDir, public ::testing::WithParamInterface<SignalCase> {};

TEST_P(SignalsCli, StopAtTheNextPollWithNothingWritten) {
  const SignalCase& c = GetParam();
  ASSERT_EQ(run_tool("gs-synth", "-q --events 300 -o " + path("c.h5"), path("")).exit_code, 0);
  ASSERT_EQ(run_tool("gs-shuffle", "-q -k 50 -i " + path("c.h5") + " -o " + path("sh.h5"), path("")).exit_code, 0);
  ASSERT_EQ(run_tool("gs-pack", "-q --grains 40 --length 0.06 --fill-fraction 0.8 -o " + path("bed.h5"), path("")).exit_code, 0);
  write_test_series(path("s.h5"), 1000);
  const auto r = run_tool_env(std::string("GRANSEIS_FAULT=") + c.fault + " ", c.tool, "-q " + expand(c.args, path("")), path(""));
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  EXPECT_TRUE(is_one_line_error(r, c.tool)) << r.err;
  EXPECT_NE(r.err.find(c.stopped), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r.err;
  for (const char* f : {"out.h5", "out.h5.partial", "out.txt", "out.txt.partial", "st.h5", "st.h5.partial"})
    EXPECT_FALSE(fs::exists(path(f))) << f;
  if (fs::exists(path("t"))) {
    EXPECT_TRUE(fs::is_empty(path("t"))) << "a table was left";
  }
}

INSTANTIATE_TEST_SUITE_P(Tools, SignalsCli, ::testing::ValuesIn(kSignals),
                         [](const auto& test) { return std::string(test.param.name); });

// --help promises --resume and exit 5 only where they exist.
TEST(SignalsHelp, ResumeAndExitFiveOnlyWhereTheyExist) {
  const std::string d = fs::temp_directory_path().string();
  for (const char* tool : {"gs-pack", "gs-relax", "gs-events", "gs-shuffle", "gs-stats", "gs-spectrum", "gs-export",
                           "gs-exponents", "gs-synth", "gs-info"}) {
    const auto r = run_tool(tool, "--help", d);
    EXPECT_EQ(r.exit_code, 0) << tool;
    EXPECT_EQ(r.out.find("--resume"), std::string::npos) << tool << " --help mentions --resume";
    EXPECT_NE(r.out.find("130/143"), std::string::npos) << tool;
  }
  const auto r = run_tool("gs-shear", "--help", d);
  EXPECT_NE(r.out.find("--resume"), std::string::npos);
  EXPECT_NE(r.out.find("5 interrupted"), std::string::npos);
}

}  // namespace
