// The analysis tools run as a user runs them: real files in, exit codes and files out.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/hdf5.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "run_tool.hpp"
#include "synthetic_series.hpp"
#include "seismic/catalog_file.hpp"

namespace {

// A granseis.series whose power is a train of `events` triangular pulses of height 2 W on a
// `floor` W floor (default 0), each 10 samples wide, spaced 50 samples apart: with Udot_c = 1 W
// every pulse is one event of duration 5 dt·... computed below.
// Samples [from, to) of it (to < 0: to the end) make one segment of the series.
void write_pulse_series(const std::string& path, int events, double dt, double nan_at = -1,
                        double floor = 0, int from = 0, int to = -1) {
  const int n = to < 0 ? 50 * events + 20 : to;
  synthetic::SeriesAttrs attrs;
  attrs.sample_interval = dt;
  attrs.chunk_rows = 64;
  synthetic::write_series(path, n, [&](int k, std::vector<double>& row) {
    const int phase = k % 50;
    // Pulse: 0 at phase 10, rising 0.4 per sample to 2 at phase 15, back to 0 at phase 20.
    double p = floor;
    if (phase > 10 && phase < 20 && k < 50 * events) p = 2.0 - 0.4 * std::abs(phase - 15);
    if (k == nan_at) p = std::nan("");
    row[synthetic::kT] = k * dt;
    row[synthetic::kPower] = p;
  }, attrs, from);
}

class AnalysisCli : public ScratchDir {};

TEST_F(AnalysisCli, EventsFindsEveryPulseWithItsAnalyticSize) {
  const double dt = 0.01;
  write_pulse_series(path("s.h5"), 7, dt);
  const auto r = run_tool("gs-events", "-q -i " + path("s.h5") + " -o " + path("c.h5") +
                                           " --threshold 1 --chunk 7", path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto c = gs::seismic::load_catalog(path("c.h5"));
  ASSERT_EQ(c.count(), 7u);
  // Above Udot_c = 1 the pulse is a triangle of half-width 2.5 samples and height 1:
  // T = 5 dt, S = ½·T·1 = 2.5 dt, onset at phase 12.5.
  for (std::size_t i = 0; i < c.count(); ++i) {
    EXPECT_NEAR(c.duration[i], 5 * dt, 1e-12);
    EXPECT_NEAR(c.size[i], 2.5 * dt, 1e-12);
    EXPECT_NEAR(c.onset[i], (50.0 * i + 12.5) * dt, 1e-9);
    EXPECT_DOUBLE_EQ(c.peak[i], 2.0);
  }
}

TEST_F(AnalysisCli, EventsRecordsTheTimeAboveTheThresholdAndThePowerPercentiles) {
  const double dt = 0.01;
  write_pulse_series(path("s.h5"), 7, dt);
  ASSERT_EQ(run_tool("gs-events", "-q -i " + path("s.h5") + " -o " + path("c.h5") + " --threshold 1", path("")).exit_code, 0);
  const auto f = gs::io::File::open(path("c.h5"), gs::io::Mode::read);
  // 7 events of 5 dt in a series of 370 samples (369 dt).
  EXPECT_NEAR(f.attr_double("/events", "active_fraction"), 35.0 / 369.0, 1e-12);
  EXPECT_EQ(f.attr_unit("/events", "active_fraction"), "1");
  EXPECT_NEAR(f.attr_double("/events", "span"), 369 * dt, 1e-12);  // the simulated time analysed
  EXPECT_EQ(f.attr_unit("/events", "span"), "s");
  // 307 of the 370 samples are 0; then 14 each of 0.4, 0.8, 1.2, 1.6 and 7 of 2.0 W.
  EXPECT_EQ(f.attr_double("/events", "power_median"), 0.0);
  EXPECT_NEAR(f.attr_double("/events", "power_p90"), 0.8, 0.8 * 0.012);  // rank 333
  EXPECT_EQ(f.attr_unit("/events", "power_p90"), "W");
}

TEST_F(AnalysisCli, BridgingJoinsPulsesWhoseRestsStayAboveTheBridgeAndIsRecorded) {
  // Seven pulses on a floor of 0.8 W: each rest's lowest sample is the pulses' own foot, 0.4 W
  // (phases 11 and 19). A bridge below 0.4 W joins all seven; one above it none.
  const double dt = 0.01;
  write_pulse_series(path("s.h5"), 7, dt, -1, 0.8);
  auto events = [&](const std::string& bridge, const std::string& out) {
    return run_tool("gs-events", "-q -i " + path("s.h5") + " -o " + path(out) + " --threshold 1 --bridge-power " + bridge,
                    path(""));
  };
  ASSERT_EQ(events("0.3", "joined.h5").exit_code, 0);
  const auto c = gs::seismic::load_catalog(path("joined.h5"));
  ASSERT_EQ(c.count(), 1u);
  EXPECT_NEAR(c.onset[0], 12.5 * dt, 1e-9);
  EXPECT_NEAR(c.duration[0], (300 + 5) * dt, 1e-9);  // first onset to the seventh pulse's end
  EXPECT_NEAR(c.size[0], 7 * 2.5 * dt, 1e-12);
  auto f = gs::io::File::open(path("joined.h5"), gs::io::Mode::read);
  EXPECT_EQ(f.attr_double("/events", "bridge_power"), 0.3);
  EXPECT_EQ(f.attr_unit("/events", "bridge_power"), "W");
  ASSERT_EQ(events("0.5", "apart.h5").exit_code, 0);
  EXPECT_EQ(gs::seismic::load_catalog(path("apart.h5")).count(), 7u);
  ASSERT_EQ(events("0", "plain.h5").exit_code, 0);
  EXPECT_EQ(gs::io::File::open(path("plain.h5"), gs::io::Mode::read).attr_double("/events", "bridge_power"), 0.0);
  // Catalogs cut with different bridges do not join; a bridge at or above Udot_c is refused.
  const auto mixed = run_tool("gs-join", "-q -i " + path("apart.h5") + " " + path("plain.h5") + " -o " + path("k.h5"), path(""));
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_NE(mixed.err.find("rests bridged above 0 W"), std::string::npos) << mixed.err;
  const auto high = events("1", "high.h5");
  EXPECT_EQ(high.exit_code, 1);
  EXPECT_NE(high.err.find("not below Udot_c"), std::string::npos) << high.err;
  EXPECT_FALSE(std::filesystem::exists(path("high.h5")));
}

TEST_F(AnalysisCli, SegmentsOfOneRunGiveTheCatalogOfTheWholeSeries) {
  const double dt = 0.01;
  write_pulse_series(path("whole.h5"), 7, dt);
  // Cut inside the fourth pulse (samples 160..170 are above 1 W around 165) and after the sixth.
  write_pulse_series(path("a.h5"), 7, dt, -1, 0, 0, 165);
  write_pulse_series(path("b.h5"), 7, dt, -1, 0, 165, 290);
  write_pulse_series(path("c.h5"), 7, dt, -1, 0, 290);
  ASSERT_EQ(run_tool("gs-events", "-q -i " + path("whole.h5") + " -o " + path("w.h5") + " --threshold 1", path("")).exit_code, 0);
  const auto joined = run_tool("gs-events", "-q -i " + path("a.h5") + " " + path("b.h5") + " " + path("c.h5") +
                                                " --segments 3 -o " + path("j.h5") + " --threshold 1", path(""));
  ASSERT_EQ(joined.exit_code, 0) << joined.err;
  const auto w = gs::seismic::load_catalog(path("w.h5")), j = gs::seismic::load_catalog(path("j.h5"));
  ASSERT_EQ(j.count(), 7u);
  EXPECT_EQ(j.onset, w.onset);
  EXPECT_EQ(j.size, w.size);
  EXPECT_EQ(j.duration, w.duration);
  EXPECT_EQ(j.replica, std::vector<std::int32_t>(7, 0));
  // As three replicas, the pulse across the first seam is cut in two and both halves dropped.
  ASSERT_EQ(run_tool("gs-events", "-q -i " + path("a.h5") + " " + path("b.h5") + " " + path("c.h5") + " -o " +
                         path("r.h5") + " --threshold 1", path("")).exit_code, 0);
  EXPECT_EQ(gs::seismic::load_catalog(path("r.h5")).count(), 6u);
}

TEST_F(AnalysisCli, SegmentsThatDoNotContinueEachOtherAreRefused) {
  const double dt = 0.01;
  write_pulse_series(path("a.h5"), 7, dt, -1, 0, 0, 165);
  write_pulse_series(path("gap.h5"), 7, dt, -1, 0, 175);  // ten samples missing
  auto r = run_tool("gs-events", "-q -i " + path("a.h5") + " " + path("gap.h5") + " --segments 2 -o " + path("j.h5"), path(""));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("gap.h5: does not continue"), std::string::npos) << r.err;
  r = run_tool("gs-events", "-q -i " + path("gap.h5") + " " + path("a.h5") + " --segments 2 -o " + path("j.h5"), path(""));
  EXPECT_EQ(r.exit_code, 2) << "a segment that starts before the previous one ends";
  r = run_tool("gs-events", "-q -i " + path("a.h5") + " " + path("gap.h5") + " --segments 3 -o " + path("j.h5"), path(""));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--segments"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("j.h5")));
}

// Joining catalogs is gs-events over all their series at once: the same events, replicas
// numbered on in input order, and the same sums. Different Udot_c are refused.
TEST_F(AnalysisCli, JoinedCatalogsAreTheCatalogOfAllTheirSeries) {
  const double dt = 0.01;
  write_pulse_series(path("a.h5"), 7, dt);
  write_pulse_series(path("b.h5"), 5, dt, -1, 0.1);
  write_pulse_series(path("c.h5"), 3, dt);
  auto events = [&](const std::string& in, const std::string& out, const std::string& threshold) {
    return run_tool("gs-events", "-q -i " + in + " -o " + path(out) + " --threshold " + threshold, path("")).exit_code;
  };
  ASSERT_EQ(events(path("a.h5") + " " + path("b.h5") + " " + path("c.h5"), "all.h5", "1"), 0);
  ASSERT_EQ(events(path("a.h5"), "ca.h5", "1"), 0);
  ASSERT_EQ(events(path("b.h5") + " " + path("c.h5"), "cbc.h5", "1"), 0);
  const auto r = run_tool("gs-join", "-q -i " + path("ca.h5") + " " + path("cbc.h5") + " -o " + path("j.h5"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto want = gs::seismic::load_catalog(path("all.h5")), got = gs::seismic::load_catalog(path("j.h5"));
  ASSERT_EQ(got.count(), 15u);
  EXPECT_EQ(got.onset, want.onset);
  EXPECT_EQ(got.duration, want.duration);
  EXPECT_EQ(got.size, want.size);
  EXPECT_EQ(got.peak, want.peak);
  EXPECT_EQ(got.replica, want.replica);
  const auto w = gs::io::File::open(path("all.h5"), gs::io::Mode::read);
  const auto j = gs::io::File::open(path("j.h5"), gs::io::Mode::read);
  for (const char* a : {"replicas", "samples", "censored_dropped", "count"})
    EXPECT_EQ(j.attr_int("/events", a), w.attr_int("/events", a)) << a;
  for (const char* a : {"threshold", "span", "active_time", "active_fraction"})
    EXPECT_NEAR(j.attr_double("/events", a), w.attr_double("/events", a), 1e-12) << a;
  EXPECT_EQ(j.attr_unit("/events", "span"), "s");
  // Sample-weighted: each input's fraction is in whole 1 % bins of its own samples.
  EXPECT_NEAR(j.attr_double("/events", "paper_active_fraction"), w.attr_double("/events", "paper_active_fraction"), 0.02);
  EXPECT_FALSE(j.has_attr("/events", "power_median")) << "percentiles cannot be pooled from catalogs";
  EXPECT_EQ(j.attr_int("/events", "joined"), 2);

  ASSERT_EQ(events(path("c.h5"), "c2.h5", "1.5"), 0);
  const auto bad = run_tool("gs-join", "-q -i " + path("ca.h5") + " " + path("c2.h5") + " -o " + path("k.h5"), path(""));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(is_one_line_error(bad, "gs-join")) << bad.err;
  EXPECT_NE(bad.err.find("c2.h5: Udot_c = 1.5 W"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(path("k.h5")));
  const auto series = run_tool("gs-join", "-q -i " + path("a.h5") + " -o " + path("k.h5"), path(""));
  EXPECT_EQ(series.exit_code, 2) << "a series is not a catalog";
  std::filesystem::copy_file(path("ca.h5"), path("copy.h5"));
  const auto twice = run_tool("gs-join", "-q -i " + path("ca.h5") + " " + path("cbc.h5") + " " + path("copy.h5") +
                                             " -o " + path("k.h5"), path(""));
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("copy.h5: the same file as"), std::string::npos) << twice.err;
  EXPECT_FALSE(std::filesystem::exists(path("k.h5")));
}

// A creep floor log-normal in Udot (median 10^m W, 0.2 decades) with `slips` slips of 1e-4 W,
// 10 samples each, over n samples 1 ms apart.
void write_floor_series(const std::string& path, double m, std::uint64_t seed, int n = 200000, int slips = 40) {
  std::uint64_t x = seed;
  auto uniform = [&] { x = x * 6364136223846793005ull + 1442695040888963407ull; return ((x >> 11) + 0.5) / 9007199254740992.0; };
  synthetic::SeriesAttrs attrs;
  attrs.chunk_rows = 4096;
  synthetic::write_series(path, n, [&](int k, std::vector<double>& row) {
    const double g = std::sqrt(-2 * std::log(uniform())) * std::cos(2 * M_PI * uniform());
    double p = std::pow(10.0, m + 0.2 * g);
    if (k % (n / slips) >= 100 && k % (n / slips) < 110) p = 1e-4;
    row[synthetic::kT] = k * 1e-3;
    row[synthetic::kPower] = p;
  }, attrs);
}

// The floor rule puts Udot_c at 10^(-7 + 3 x 0.2) W on a 1e-7 W floor, and finds every slip.
TEST_F(AnalysisCli, TheFloorRuleSitsThreeUpperWidthsAboveTheFloor) {
  const int slips = 40;
  write_floor_series(path("s.h5"), -7, 12345);
  const auto r = run_tool("gs-events", "-q -i " + path("s.h5") + " -o " + path("c.h5") + " --threshold-rule floor", path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto f = gs::io::File::open(path("c.h5"), gs::io::Mode::read);
  const double want = std::pow(10.0, -7 + 3 * 0.2);
  // Quantiles to half a bin (0.005 decades) and to their sampling error (~0.003 decades at
  // n = 2e5; the slips shift the median by 0.2 % of the samples, ~0.001 decades).
  EXPECT_NEAR(std::log10(f.attr_double("/events", "threshold")), std::log10(want), 0.05);
  EXPECT_NEAR(f.attr_double("/events", "floor_sigma_log10"), 0.2, 0.015);
  EXPECT_NE(f.attr_string("/events", "threshold_rule").find("floor"), std::string::npos);
  EXPECT_EQ(f.attr_double("/events", "threshold_paper"), 1e-6);
  // Slips fill 0.2 % of the samples; the floor exceeds 1e-6 W only 5 sigma out.
  EXPECT_NEAR(f.attr_double("/events", "paper_active_fraction"), 0.002, 2e-4);
  const auto c = gs::seismic::load_catalog(path("c.h5"));
  // Every slip; floor noise above 3 sigma adds events of a sample or two, at 0.13 % of the
  // floor's samples each (about 260), all far smaller than a slip.
  std::size_t big = 0;
  for (double s : c.size) big += s > 1e-4 * 5e-3;
  EXPECT_EQ(big, static_cast<std::size_t>(slips));
  EXPECT_EQ(run_tool("gs-events", "-q -i " + path("s.h5") + " -o " + path("d.h5") + " --threshold-rule floor --threshold 1e-6", path("")).exit_code, 1);
}

// Replicas whose floors differ by a decade: Udot_c is the higher floor's rule value (pooling
// would put it below that floor), and each replica's own value is recorded.
TEST_F(AnalysisCli, TheFloorRuleTakesTheHighestReplicaFloor) {
  write_floor_series(path("low.h5"), -7, 1);
  write_floor_series(path("high.h5"), -6, 2);
  const auto r = run_tool("gs-events", "-q -i " + path("low.h5") + " " + path("high.h5") + " -o " + path("c.h5") +
                                           " --threshold-rule floor", path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto f = gs::io::File::open(path("c.h5"), gs::io::Mode::read);
  const auto per = f.read_doubles("/threshold/per_replica", 2);
  EXPECT_NEAR(std::log10(per[0]), -7 + 0.6, 0.05);
  EXPECT_NEAR(std::log10(per[1]), -6 + 0.6, 0.05);
  EXPECT_EQ(f.attr_double("/events", "threshold"), per[1]);
  EXPECT_EQ(f.unit("/threshold/per_replica"), "W");
}

TEST_F(AnalysisCli, InfoListsEveryInputOnItsOwnIndentedLine) {
  write_pulse_series(path("a.h5"), 3, 0.01);
  write_pulse_series(path("b.h5"), 4, 0.01);
  ASSERT_EQ(run_tool("gs-events", "-q -i " + path("a.h5") + " " + path("b.h5") + " -o " + path("c.h5") + " --threshold 1", path("")).exit_code, 0);
  const auto r = run_tool("gs-info", path("c.h5"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto at = r.out.find("  inputs:\n");
  ASSERT_NE(at, std::string::npos) << r.out;
  std::istringstream lines(r.out.substr(at + 10));
  for (const char* name : {"a.h5", "b.h5"}) {
    std::string l;
    std::getline(lines, l);
    EXPECT_EQ(l.rfind("    ", 0), 0u) << l;
    EXPECT_NE(l.find(name), std::string::npos) << l;
  }
}

TEST_F(AnalysisCli, EventsWarnsEvenWhenQuietIfTheThresholdIsBelowTheFloor) {
  write_pulse_series(path("s.h5"), 7, 0.01, -1, 0.5);
  const auto r = run_tool("gs-events", "-q -i " + path("s.h5") + " -o " + path("c.h5") + " --threshold 0.1", path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("gs-events: warning: Udot > Udot_c = 0.1 W for 100.0 %"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("below the quiet floor"), std::string::npos) << r.err;
  // The one event spans the whole series and is censored: an empty catalog, and no warning
  // at a threshold above the floor.
  EXPECT_EQ(gs::seismic::load_catalog(path("c.h5")).count(), 0u);
  const auto ok = run_tool("gs-events", "-q -i " + path("s.h5") + " -o " + path("d.h5") + " --threshold 1", path(""));
  EXPECT_EQ(ok.err, "");
}

TEST_F(AnalysisCli, ShuffleKeepsTheSizesAndIsSeeded) {
  write_pulse_series(path("s.h5"), 5, 0.01);
  ASSERT_EQ(run_tool("gs-events", "-q -i " + path("s.h5") + " -o " + path("c.h5") + " --threshold 0.5", path("")).exit_code, 0);
  for (const char* name : {"a.h5", "b.h5"}) {
    const auto r = run_tool("gs-shuffle", "-q -i " + path("c.h5") + " -o " + path(name) + " -k 3 --seed 9", path(""));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto a = gs::seismic::load_shuffles(path("a.h5"));
  const auto b = gs::seismic::load_shuffles(path("b.h5"));
  ASSERT_EQ(a.size(), 3u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].size, b[k].size);
    EXPECT_EQ(a[k].onset, b[k].onset);
  }
}

TEST_F(AnalysisCli, SpectrumOfASineForcePeaksAtItsFrequency) {
  const double dt = 1e-3, f0 = 5.0;  // the paper's fast-driving peak is near 5 Hz
  synthetic::write_series(path("s.h5"), 40000, [&](int k, std::vector<double>& row) {
    row[synthetic::kT] = k * dt;
    row[synthetic::kForce] = 0.3 + 0.1 * std::sin(2 * M_PI * f0 * k * dt);
  });
  const auto r = run_tool("gs-spectrum", "-q -i " + path("s.h5") + " -o " + path("p.h5") +
                                             " --segment 8192 --table " + path("p.txt"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto f = gs::io::File::open(path("p.h5"), gs::io::Mode::read);
  // Frequency resolution 1/(8192 dt) = 0.12 Hz; parabolic refinement does better.
  EXPECT_NEAR(f.attr_double("/fit", "peak_frequency"), f0, 0.03);
  EXPECT_EQ(f.unit("/psd/density"), "(N)^2/Hz");
  EXPECT_TRUE(std::filesystem::exists(path("p.txt")));
}

TEST_F(AnalysisCli, SynthRecordsTheEtasGenealogy) {
  const auto r = run_tool("gs-synth", "-q --model etas --t-end 200 --seed 3 -o " + path("e.h5"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto f = gs::io::File::open(path("e.h5"), gs::io::Mode::read);
  const auto n = static_cast<long long>(f.shape("/events/size")[0]);
  const auto parent = f.read_int64("/truth/parent", n);
  // Every parent precedes its child; there is background (parent -1) and triggering.
  std::size_t background = 0;
  for (long long i = 0; i < n; ++i) {
    EXPECT_LT(parent[i], i);
    background += parent[i] < 0;
  }
  EXPECT_GT(background, 0u);
  EXPECT_LT(background, static_cast<std::size_t>(n));
}

// Bad input: one line naming the problem, the documented exit code, and no output file.
struct BadInput {
  const char* name;
  const char* tool;
  const char* args;  // {d} is the scratch directory
  int exit_code;
  const char* message;
};

class BadInputs : public ScratchDir, public ::testing::WithParamInterface<BadInput> {};

std::string expand(std::string s, const std::string& dir) {
  for (auto p = s.find("{d}"); p != std::string::npos; p = s.find("{d}")) s.replace(p, 3, dir);
  return s;
}

TEST_P(BadInputs, FailLoudlyAndLeaveNoOutput) {
  const auto& c = GetParam();
  write_pulse_series(path("s.h5"), 3, 0.01);
  write_pulse_series(path("nan.h5"), 3, 0.01, 60);
  std::ofstream(path("text.h5")) << "plain text\n";
  std::ofstream(path("unknown.toml")) << "threshold = 1\nthreshhold = 2\n";
  std::ofstream(path("badtype.toml")) << "threshold = \"high\"\n";
  const auto r = run_tool(c.tool, expand(c.args, path("")), path(""));
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  EXPECT_TRUE(is_one_line_error(r, c.tool)) << r.err;
  EXPECT_NE(r.err.find(expand(c.message, path(""))), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("out.h5")));
  EXPECT_FALSE(std::filesystem::exists(path("out.h5.partial")));
}

const BadInput kBadInputs[] = {
    {"missing_input", "gs-events", "-i {d}/none.h5 -o {d}/out.h5", 2, "none.h5: no such file"},
    {"not_hdf5", "gs-events", "-i {d}/text.h5 -o {d}/out.h5", 2, "not an HDF5 file"},
    {"wrong_schema", "gs-shuffle", "-i {d}/s.h5 -o {d}/out.h5", 2, "is a granseis.series file, expected granseis.catalog"},
    {"nan_in_series", "gs-events", "-i {d}/nan.h5 -o {d}/out.h5", 2, "sample 60"},
    {"negative_threshold", "gs-events", "-i {d}/s.h5 -o {d}/out.h5 --threshold -1", 1, "--threshold"},
    {"nan_threshold", "gs-events", "-i {d}/s.h5 -o {d}/out.h5 --threshold nan", 1, "must be finite"},
    {"unknown_config_key", "gs-events", "-i {d}/s.h5 -o {d}/out.h5 --config {d}/unknown.toml", 1, "unknown config key 'threshhold'"},
    {"wrong_type_in_config", "gs-events", "-i {d}/s.h5 -o {d}/out.h5 --config {d}/badtype.toml", 1, "threshold"},
    {"unknown_flag", "gs-shuffle", "-i {d}/s.h5 -o {d}/out.h5 --frobnicate", 1, "frobnicate"},
    {"zero_shuffles", "gs-shuffle", "-i {d}/s.h5 -o {d}/out.h5 -k 0", 1, "--count"},
    {"info_missing", "gs-info", "{d}/none.h5", 2, "no such file"},
    {"spectrum_nan", "gs-spectrum", "-i {d}/nan.h5 -o {d}/out.h5 --column power", 2, "sample 60 is not finite"},
    {"spectrum_bad_band", "gs-spectrum", "-i {d}/s.h5 -o {d}/out.h5 --band-lo 10 --band-hi 1", 1, "--band-hi must exceed"},
    {"spectrum_bad_column", "gs-spectrum", "-i {d}/s.h5 -o {d}/out.h5 --column nope", 2, "/series/nope: missing dataset"},
    {"synth_bad_beta", "gs-synth", "-o {d}/out.h5 --beta 0.5", 1, "--beta"},
    {"synth_bad_cutoffs", "gs-synth", "-o {d}/out.h5 --s-min 1 --s-max 0.5", 1, "--s-max must exceed"},
};
INSTANTIATE_TEST_SUITE_P(Tools, BadInputs, ::testing::ValuesIn(kBadInputs),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
