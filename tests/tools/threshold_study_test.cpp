// pipelines/threshold_study.py on a made-up tree: two beds of two segments, each a train of
// triangular power pulses of known heights at irregular gaps, none crossing a seam. A pulse is
// an event at Udot_c exactly when its peak exceeds Udot_c, and then lasts 2 w (1 - Udot_c / h)
// (the triangle is linear between samples, so the interpolated crossings are exact): the
// study's event counts and times above Udot_c are computed here without gs-events.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "run_tool.hpp"
#include "script_tree.hpp"
#include "synthetic_series.hpp"

namespace fs = std::filesystem;

namespace {

using script_tree::slurp;

constexpr int kSegment = 10000;  // samples per segment
constexpr int kHalfWidth = 5;    // samples: a pulse is non-zero on its centre +- 4
constexpr double kDt = 0.01;     // s between samples
const double kThresholds[] = {1.5e-5, 3e-5, 6e-5, 3e-4};  // the last leaves too few for the fits

struct Pulse {
  int centre;
  double height;
};

// Heights 1e-5 / u with u spread over (0.01, 1] (a power law of exponent 2 in h), gaps of
// 11 + 5/u' samples (a heavy tail, capped): deterministic, so the test needs no seed.
std::vector<Pulse> pulses(int bed) {
  std::vector<Pulse> out;
  int c = 20;
  for (int j = 0;; ++j) {
    const double u = 0.01 + 0.99 * std::fmod(0.5 + (j + 1000 * bed) * 0.6180339887498949, 1.0);
    const double v = 0.01 + 0.99 * std::fmod(0.25 + (j + 1000 * bed) * 0.4142135623730951, 1.0);
    c += 11 + std::min(300, static_cast<int>(5.0 / v));
    const int seam = (c / kSegment + 1) * kSegment;  // the next segment boundary
    if (c + kHalfWidth + 1 >= seam) c = seam + kHalfWidth + 1;
    if (c + kHalfWidth + 1 >= 2 * kSegment) return out;
    out.push_back({c, 1e-5 / u});
  }
}

// The cells of the markdown row whose label is `label` (NaN: not a number).
std::vector<double> row(const std::string& table, const std::string& label) {
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| " + label + " |", 0) != 0) continue;
    std::vector<double> cells;
    std::istringstream cols(line.substr(label.size() + 4));
    for (std::string cell; std::getline(cols, cell, '|');)
      if (cell.find_first_not_of(' ') != std::string::npos) {
        char* end = nullptr;
        const double v = std::strtod(cell.c_str(), &end);
        cells.push_back(end == cell.c_str() ? NAN : v);
      }
    return cells;
  }
  return {};
}

class ThresholdStudy : public ScratchDir {
 protected:
  std::string series(int r, int k) const { return path("runs/results/r" + std::to_string(r) + "/seg-00" + std::to_string(k) + ".series.h5"); }
  std::string keep(int r) const { return path("results/base/r" + std::to_string(r)); }
  int events(const std::string& args) const { return run_tool("gs-events", "-q " + args, path("")).exit_code; }
  int study(std::string* err) const {
    const ToolResult r = script_tree::run_in(path(""), "python3 pipelines/threshold_study.py --bin " + script_tree::bin() +
                                                       " --thresholds 1.5e-5,3e-5,6e-5,3e-4 --shuffles 20");
    *err = r.err;
    return r.exit_code;
  }

  void SetUp() override {
    ScratchDir::SetUp();
    for (const char* d : {"pipelines", "results/base/parts", "runs/results/r1", "runs/results/r2"})
      fs::create_directories(path(d));
    script_tree::copy_in(path(""), {"pipelines/threshold_study.py", "pipelines/compare_replicas.py", "pipelines/results_page.py",
                                    "pipelines/omori_confirm.py", "pipelines/ratio_confirm.py",
                                    "pipelines/compare_dt_segment.py",
                                    "configs/analysis/shuffle.toml", "configs/analysis/stats.toml"});
    write_beds(0.0);
    std::ofstream(path("results/base/parts/live.segments")) << "r1 1 2\nr2 1 2\n";
  }
  // The two beds' series and segment catalogs; `floor` W added to every sample.
  void write_beds(double floor) const {
    synthetic::SeriesAttrs attrs;
    attrs.sample_interval = kDt;
    for (int r = 1; r <= 2; ++r) {
      fs::create_directories(keep(r));
      std::vector<double> power(2 * kSegment, floor);
      for (const Pulse& p : pulses(r))
        for (int d = -kHalfWidth + 1; d < kHalfWidth; ++d)
          power[p.centre + d] = floor + p.height * (1.0 - std::abs(d) / double(kHalfWidth));
      for (int k = 1; k <= 2; ++k) {
        synthetic::write_series(series(r, k), k * kSegment, [&](int i, std::vector<double>& row) {
          row[synthetic::kT] = kDt * i;
          row[synthetic::kPower] = power[i];
        }, attrs, (k - 1) * kSegment);
        ASSERT_EQ(events("-i " + series(r, k) + " -o " + keep(r) + "/seg-00" + std::to_string(k) + ".catalog.h5"), 0);
      }
    }
  }
};

TEST_F(ThresholdStudy, CountsTheEventsAndTimeAboveEachThresholdThatThePulsesGive) {
  const std::string all = series(1, 1) + " " + series(1, 2) + " " + series(2, 1) + " " + series(2, 2);
  ASSERT_EQ(events("-i " + all + " --segments 2,2 --threshold 3e-5 -o " + path("results/base/parts/live.catalog.h5")), 0);
  std::string err;
  ASSERT_EQ(study(&err), 0) << err;
  const std::string table = slurp(path("results/base/threshold-study.md"));
  const auto counted = row(table, "events");
  const auto above = row(table, "time above Udot_c [%]");
  ASSERT_EQ(counted.size(), 4u) << table;
  ASSERT_EQ(above.size(), 4u) << table;
  // Each bed's two segments are one run: 2 x 10000 samples, spanning 199.99 s.
  const double span = 2 * (2 * kSegment - 1) * kDt;
  for (int i = 0; i < 4; ++i) {
    int n = 0;
    double inside = 0;
    for (int r = 1; r <= 2; ++r)
      for (const Pulse& p : pulses(r))
        if (p.height > kThresholds[i]) {
          ++n;
          inside += 2 * kHalfWidth * kDt * (1 - kThresholds[i] / p.height);
        }
    EXPECT_EQ(counted[i], n) << "Udot_c = " << kThresholds[i] << "\n" << table;
    EXPECT_NEAR(above[i], 100 * inside / span, 0.051) << "Udot_c = " << kThresholds[i] << "\n" << table;
  }
  EXPECT_LT(counted[3], 50) << "fewer than gs-stats' fits need";
  // The least-squares slope of log T on log S, from the pulses: above Udot_c a pulse of height
  // h is a triangle of duration T = 2 w (1 - c/h) and size S = w h (1 - c/h)^2 (w = its half-width).
  const auto slope = row(table, "1/γ by least squares, all events");
  ASSERT_EQ(slope.size(), 4u) << table;
  for (int i = 0; i < 3; ++i) {
    const double c = kThresholds[i], w = kHalfWidth * kDt;
    std::vector<double> x, y;
    for (int r = 1; r <= 2; ++r)
      for (const Pulse& p : pulses(r))
        if (p.height > c) {
          x.push_back(std::log10(w * p.height * (1 - c / p.height) * (1 - c / p.height)));
          y.push_back(std::log10(2 * w * (1 - c / p.height)));
        }
    double mx = 0, my = 0, sxx = 0, sxy = 0;
    for (std::size_t j = 0; j < x.size(); ++j) mx += x[j] / x.size(), my += y[j] / x.size();
    for (std::size_t j = 0; j < x.size(); ++j) sxx += (x[j] - mx) * (x[j] - mx), sxy += (x[j] - mx) * (y[j] - my);
    EXPECT_NEAR(slope[i], sxy / sxx, 0.006) << "Udot_c = " << c << "\n" << table;  // printed to 2 decimals
  }
  EXPECT_NE(table.find("| β | "), std::string::npos);
  const auto beta = row(table, "β");
  ASSERT_EQ(beta.size(), 4u) << table;
  EXPECT_TRUE(std::isfinite(beta[0]) && std::isfinite(beta[2])) << table;
  EXPECT_NE(table.find("| too few events |"), std::string::npos) << table;
  EXPECT_NE(table.find("The catalog's Udot_c is 3e-05 W"), std::string::npos) << "read from the live catalog\n" << table;
  EXPECT_GT(counted[0], counted[2] + 100) << "the thresholds must cut different catalogs for the test to mean anything";
}

// --shuffle-blocks adds a column per block for each Udot_c: the same events, the block named
// in its own row (whole runs for 0); a negative block is refused before any work.
TEST_F(ThresholdStudy, ShuffleBlocksAreColumnsOfTheirOwn) {
  const std::string all = series(1, 1) + " " + series(1, 2) + " " + series(2, 1) + " " + series(2, 2);
  ASSERT_EQ(events("-i " + all + " --segments 2,2 --threshold 3e-5 -o " + path("results/base/parts/live.catalog.h5")), 0);
  const auto run = [&](const std::string& flag, const std::string& out) {
    return script_tree::run_in(path(""), "python3 pipelines/threshold_study.py --bin " + script_tree::bin() +
                                             " --thresholds 1.5e-5,3e-5 --shuffles 20 --out " + out + " " + flag);
  };
  ASSERT_EQ(run("", "whole.md").exit_code, 0);
  const ToolResult r = run("--shuffle-blocks 0,50", "blocks.md");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string whole = slurp(path("whole.md")), blocks = slurp(path("blocks.md"));
  const auto n = row(whole, "events"), nb = row(blocks, "events");
  ASSERT_EQ(n.size(), 2u) << whole;
  EXPECT_EQ(nb, (std::vector<double>{n[0], n[0], n[1], n[1]})) << blocks;
  EXPECT_NE(blocks.find("| shuffled within blocks of [s] (rate kept above) | whole runs | 50 | whole runs | 50 |"),
            std::string::npos) << blocks;
  EXPECT_EQ(whole.find("shuffled within blocks"), std::string::npos) << whole;
  const ToolResult bad = run("--shuffle-blocks 0,-5", "bad.md");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--shuffle-blocks must be lengths >= 0"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(path("bad.md")));
}

TEST_F(ThresholdStudy, RefusesSeriesThatAreNotTheLivePartsOwn) {
  // The live catalog made from bed 1 alone: at its Udot_c the study counts both beds.
  ASSERT_EQ(events("-i " + series(1, 1) + " " + series(1, 2) + " --segments 2 --threshold 3e-5 -o " +
                   path("results/base/parts/live.catalog.h5")),
            0);
  std::string err;
  EXPECT_NE(study(&err), 0);
  EXPECT_NE(err.find("not the part's series"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(path("results/base/threshold-study.md")));
}

TEST_F(ThresholdStudy, BridgesJoinAcrossRestsAboveTheBridgeOnlyAndReadTheNamedPart) {
  // Every rest now sits on a 1e-6 W floor: a bridge below it joins each run into one event
  // (its first onset to its last end), one above it changes nothing. Part "p" is the beds'.
  write_beds(1e-6);
  const std::string all = series(1, 1) + " " + series(1, 2) + " " + series(2, 1) + " " + series(2, 2);
  ASSERT_EQ(events("-i " + all + " --segments 2,2 --threshold 3e-5 -o " + path("results/base/parts/p.catalog.h5")), 0);
  std::ofstream(path("results/base/parts/p.segments")) << "r1 1 2\nr2 1 2\n";
  const ToolResult r = script_tree::run_in(path(""), "python3 pipelines/threshold_study.py --bin " + script_tree::bin() +
                                                         " --part p --thresholds catalog --bridges 0,5e-7,2e-6 --shuffles 20 --out b.md");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string table = slurp(path("b.md"));
  const auto counted = row(table, "events"), inside = row(table, "time inside events [%]");
  ASSERT_EQ(counted.size(), 3u) << table;
  ASSERT_EQ(inside.size(), 3u) << table;
  int n = 0;
  for (int bed = 1; bed <= 2; ++bed)
    for (const Pulse& p : pulses(bed)) n += p.height + 1e-6 > 3e-5;
  EXPECT_EQ(counted[0], n) << table;
  EXPECT_EQ(counted[1], 2) << table;
  EXPECT_EQ(counted[2], n) << table;
  EXPECT_GT(inside[1], 90) << "each run is one event from its first pulse to its last\n" << table;
  EXPECT_DOUBLE_EQ(inside[2], inside[0]) << table;
  EXPECT_NE(table.find("| rests bridged above [W] | none | 5e-07 | 2e-06 |"), std::string::npos) << table;
  const ToolResult bad = script_tree::run_in(path(""), "python3 pipelines/threshold_study.py --bin " + script_tree::bin() +
                                                           " --part p --bridges 0,-1 --out c.md");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--bridges must be powers >= 0"), std::string::npos) << bad.err;
}

// pipelines/omori_confirm.py on the same tree: bed 1's two segments frozen as part-2 (the data
// already looked at), bed 2's as the live part (run after). The one look reads the live part
// alone, only once it spans --min-span, and only once; until it is taken the threshold study
// holds the Omori rank p of the live part back.
TEST_F(ThresholdStudy, TheOmoriConfirmationLooksOnceAtTheDataAfterPartTwo) {
  const std::string parts = path("results/base/parts/");
  ASSERT_EQ(events("-i " + series(1, 1) + " " + series(1, 2) + " --segments 2 --threshold 3e-5 -o " + parts + "part-2.catalog.h5"), 0);
  std::ofstream(parts + "part-2.segments") << "r1 1 2\n";
  auto confirm = [&](const std::string& flags) {
    return script_tree::run_in(path(""), "python3 pipelines/omori_confirm.py --bin " + script_tree::bin() + " " + flags);
  };
  auto r = confirm("--min-span 150");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("nothing run after part-2 yet"), std::string::npos) << r.err;

  ASSERT_EQ(events("-i " + series(2, 1) + " " + series(2, 2) + " --segments 2 --threshold 3e-5 -o " + parts + "live.catalog.h5"), 0);
  std::ofstream(parts + "live.segments") << "r2 1 2\n";
  std::string err;
  ASSERT_EQ(study(&err), 0) << err;  // (its own check: the live part at 3e-5 W is bed 2's alone here)
  const std::string table = slurp(path("results/base/threshold-study.md"));
  EXPECT_NE(table.find("| Omori rank p | held back (omori_confirm.py) |"), std::string::npos) << table;
  EXPECT_TRUE(std::isfinite(row(table, "productivity rank p")[0])) << "only the Omori row is held back\n" << table;
  // Bed 1's segments are part-2's, looked at already: a study of them alone shows the row.
  const ToolResult old = script_tree::run_in(path(""), "python3 pipelines/threshold_study.py --bin " + script_tree::bin() +
                                                           " --runs 'r1 1 2' --thresholds 3e-5 --shuffles 20 --out old.md");
  ASSERT_EQ(old.exit_code, 0) << old.err;
  EXPECT_TRUE(std::isfinite(row(slurp(path("old.md")), "Omori rank p")[0])) << slurp(path("old.md"));

  r = confirm("--min-span 1000");  // the live part spans 199.99 s
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("200 of 1000 s run after part-2 (r2 1 2): the look waits"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("results/base/omori-confirmation.md")));

  r = confirm("--min-span 201");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("200 of 201 s run after part-2"), std::string::npos) << r.err;
  // Two segments' 199.99 s are their nominal 200 s (part-2's 28 segments span 2 799.9997 s).
  r = confirm("--min-span 200");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string look = slurp(path("results/base/omori-confirmation.md"));
  int bed2 = 0;
  for (const Pulse& p : pulses(2)) bed2 += p.height > 3e-5;
  EXPECT_NE(look.find("| events | " + std::to_string(bed2) + " |"), std::string::npos) << "bed 2's events alone\n" << look;
  EXPECT_NE(look.find("| runs | r2 1 2 |"), std::string::npos) << look;
  EXPECT_NE(look.find("**Omori rates, all classes: rank p** (tested at 0.05) | **"), std::string::npos) << look;
  // Beside it, untested, the block shuffles' reading (the live part's 200 s are two 100 s blocks).
  const auto secondary = row(look, "not tested: all classes against shuffles within 100 s blocks (a drifting rate kept)");
  ASSERT_EQ(secondary.size(), 1u) << look;
  EXPECT_GT(secondary[0], 0.0) << look;
  EXPECT_LE(secondary[0], 1.0) << look;

  r = confirm("--min-span 150");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("the one look has been taken"), std::string::npos) << r.err;
  ASSERT_EQ(study(&err), 0) << err;
  const std::string after = slurp(path("results/base/threshold-study.md"));
  EXPECT_EQ(after.find("held back"), std::string::npos) << after;
  EXPECT_TRUE(std::isfinite(row(after, "Omori rank p")[0])) << "shown once the look is taken\n" << after;

  // The second look (the replication, LOOKS in omori_confirm.py) reads what was run after part-3
  // alone. Here part-3 is the sample just looked at (bed 2's segments 1-2), and the live part
  // bed 1's series again, standing in for its segments 3-4.
  fs::rename(parts + "live.catalog.h5", parts + "part-3.catalog.h5");
  fs::rename(parts + "live.segments", parts + "part-3.segments");
  ASSERT_EQ(events("-i " + series(1, 1) + " " + series(1, 2) + " --segments 2 --threshold 3e-5 -o " + parts + "live.catalog.h5"), 0);
  std::ofstream(parts + "live.segments") << "r1 3 4\n";
  fs::copy_file(series(1, 1), series(1, 3));
  fs::copy_file(series(1, 2), series(1, 4));
  fs::copy_file(keep(1) + "/seg-001.catalog.h5", keep(1) + "/seg-003.catalog.h5");
  fs::copy_file(keep(1) + "/seg-002.catalog.h5", keep(1) + "/seg-004.catalog.h5");
  auto study_of = [&](const std::string& runs) {
    const ToolResult t = script_tree::run_in(path(""), "python3 pipelines/threshold_study.py --bin " + script_tree::bin() +
                                                         " --runs '" + runs + "' --thresholds 3e-5 --shuffles 20 --out s.md");
    EXPECT_EQ(t.exit_code, 0) << t.err;
    return slurp(path("s.md"));
  };
  EXPECT_NE(study_of("r1 3 4").find("held back"), std::string::npos) << "the replication's sample";
  EXPECT_EQ(study_of("r2 1 2").find("held back"), std::string::npos) << "part-3, looked at already";
  const std::string replicate = "--after 3 --out results/base/omori-replication.md";
  r = confirm(replicate + " --min-span 201");
  EXPECT_NE(r.err.find("200 of 201 s run after part-3 (r1 3 4): the look waits"), std::string::npos) << r.err;
  r = confirm(replicate + " --min-span 200");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(path("results/base/omori-replication.md")).find("| runs | r1 3 4 |"), std::string::npos);
  EXPECT_NE(confirm(replicate + " --min-span 200").err.find("the one look has been taken"), std::string::npos);
  EXPECT_EQ(study_of("r1 3 4").find("held back"), std::string::npos) << "shown once the second look is taken";
}

// pipelines/ratio_confirm.py: the same protocol for the ratio test, after part-6. Bed 1's
// segments frozen as part-6, the live part a bed of pulses at random gaps (the pulse trains
// above are so regular that every rank p is the smallest, 1/1001): the tested number is
// gs-stats' P(R) rank p of the live catalog alone against 1 000 whole-event shuffles of seed
// 2 within 100 s blocks, computed here directly, and P(R_w)'s (a different number) is the
// first untested row.
// Until the look, the threshold studies hold back the ratio rows of runs past part-6.
TEST_F(ThresholdStudy, TheRatioConfirmationLooksOnceAtTheDataAfterPartSix) {
  const std::string parts = path("results/base/parts/");
  auto confirm = [&](const std::string& flags) {
    return script_tree::run_in(path(""), "python3 pipelines/ratio_confirm.py --bin " + script_tree::bin() + " " + flags);
  };
  auto r = confirm("");
  EXPECT_NE(r.err.find("part-6.catalog.h5 is missing: the looked-at data end there"), std::string::npos) << r.err;
  ASSERT_EQ(events("-i " + series(1, 1) + " " + series(1, 2) + " --segments 2 --threshold 3e-5 -o " + parts + "part-6.catalog.h5"), 0);
  std::ofstream(parts + "part-6.segments") << "r1 1 2\n";
  auto study_of = [&](const std::string& runs) {
    const ToolResult t = script_tree::run_in(path(""), "python3 pipelines/threshold_study.py --bin " + script_tree::bin() +
                                                         " --runs '" + runs + "' --thresholds 3e-5 --shuffles 20 --out s.md");
    EXPECT_EQ(t.exit_code, 0) << t.err;
    return slurp(path("s.md"));
  };
  r = confirm("");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("nothing run after part-6 yet: 0 of 5600 s"), std::string::npos) << r.err;
  const std::string live = parts + "live.catalog.h5", random_bed = path("runs/results/r3/seg-001.series.h5");
  fs::create_directories(path("runs/results/r3"));
  std::vector<double> power(2 * kSegment, 0.0);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.01, 1.0);
  for (int c = 20 + kHalfWidth; c + kHalfWidth < 2 * kSegment; c += 2 * kHalfWidth + static_cast<int>(20 * -std::log(u(rng)))) {
    const double h = 1e-5 / u(rng);
    for (int d = -kHalfWidth + 1; d < kHalfWidth; ++d) power[c + d] = h * (1.0 - std::abs(d) / double(kHalfWidth));
  }
  synthetic::SeriesAttrs attrs;
  attrs.sample_interval = kDt;
  synthetic::write_series(random_bed, 2 * kSegment, [&](int i, std::vector<double>& row) {
    row[synthetic::kT] = kDt * i;
    row[synthetic::kPower] = power[i];
  }, attrs);
  ASSERT_EQ(events("-i " + random_bed + " --threshold 3e-5 -o " + live), 0);
  std::ofstream(parts + "live.segments") << "r3 1 1\n";
  // While the look waits, the studies hold back the ratio rows of runs past part-6 alone.
  const std::string pending = study_of("r2 1 2");
  EXPECT_NE(pending.find("| P(R) rank p | held back (ratio_confirm.py) |"), std::string::npos) << pending;
  EXPECT_NE(pending.find("| P(R_w) rank p | held back (ratio_confirm.py) |"), std::string::npos) << pending;
  EXPECT_TRUE(std::isfinite(row(pending, "Omori rank p")[0])) << pending;
  const std::string looked_at = study_of("r1 1 2");
  EXPECT_EQ(looked_at.find("held back"), std::string::npos) << "part-6's own runs\n" << looked_at;
  EXPECT_TRUE(std::isfinite(row(looked_at, "P(R) rank p")[0])) << looked_at;
  r = confirm("");
  EXPECT_NE(r.err.find("200 of 5600 s run after part-6 (r3 1 1): the look waits"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("results/base/ratio-confirmation.md")));

  r = confirm("--min-span 200");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string look = slurp(path("results/base/ratio-confirmation.md"));
  EXPECT_NE(look.find("| runs | r3 1 1 |"), std::string::npos) << look;
  ASSERT_EQ(run_tool("gs-shuffle", "--config configs/analysis/shuffle.toml --count 1000 --model whole-event --seed 2 --block 100 -q -i " +
                                       live + " -o " + path("sh.h5"), path("")).exit_code, 0);
  ASSERT_EQ(run_tool("gs-stats", "--config configs/analysis/stats.toml --seed 1 -q -i " + live + " --shuffles " + path("sh.h5") +
                                     " -o " + path("st.h5") + " --tables " + path("tables"), path("")).exit_code, 0);
  double want = NAN, want_w = NAN;
  std::istringstream summary(slurp(path("tables/summary.txt")));
  for (std::string name; summary >> name;) {
    if (name == "ratio_R_ks_rank_p") summary >> want;
    if (name == "ratio_Rw_ks_rank_p") summary >> want_w;
    summary.ignore(1 << 20, '\n');
  }
  ASSERT_TRUE(want > 0 && want <= 1) << slurp(path("tables/summary.txt"));
  ASSERT_NE(want, want_w) << "the two ratios must tell apart which one is tested";
  char verdict[64];
  std::snprintf(verdict, sizeof verdict, "**%.3g: %s**", want, want <= 0.05 ? "confirmed" : "not confirmed");
  EXPECT_NE(look.find(verdict), std::string::npos) << verdict << "\n" << look;
  const auto rest = row(look, "not tested: P(R_w), rank p against whole events within 100 s blocks");
  ASSERT_EQ(rest.size(), 1u) << look;
  EXPECT_NEAR(rest[0], want_w, 1e-3 * want_w) << look;  // the table prints 3 digits
  for (const char* untested : {"not tested: P(R), rank p against the paper's shuffle",
                               "not tested: P(R), rank p against whole events, whole runs (a drifting rate counts)"}) {
    const auto v = row(look, untested);
    ASSERT_EQ(v.size(), 1u) << untested << "\n" << look;
    EXPECT_TRUE(v[0] > 0 && v[0] <= 1) << untested;
  }
  EXPECT_NE(confirm("--min-span 200").err.find("the one look has been taken"), std::string::npos);
  EXPECT_EQ(study_of("r2 1 2").find("held back"), std::string::npos) << "shown once the look is taken";
}

}  // namespace
