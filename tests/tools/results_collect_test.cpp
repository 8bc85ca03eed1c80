// scripts/results-collect.sh on a made-up results tree: the base case's catalog kept in parts
// (docs/results-runs.md). Two beds of five 500-sample segments, ten pulses each (no pulse
// crosses a seam); part-1 is frozen from segments 1-2 of both, whose series are then gone.
// The joined catalog must be gs-events of the same series grouped the same way, computed
// here before the series are removed; a segment whose series vanished before it was joined is
// listed, not silently skipped; a live part whose series are gone is frozen as part-2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/hdf5.hpp"
#include "run_tool.hpp"
#include "script_tree.hpp"
#include "seismic/catalog_file.hpp"
#include "synthetic_series.hpp"

namespace fs = std::filesystem;

namespace {

using script_tree::slurp;

constexpr int kSegment = 500;  // samples per segment: ten pulses

// Replica r's segment k (1-based): samples [(k-1) S, k S) of one pulse train (a pulse of
// height 2 W every 50 samples, phase 10-20), so consecutive segments continue each other.
void write_segment(const std::string& path, int k) {
  synthetic::SeriesAttrs attrs;
  attrs.sample_interval = 0.01;
  attrs.chunk_rows = 64;
  synthetic::write_series(path, k * kSegment, [](int i, std::vector<double>& row) {
    const int phase = i % 50;
    row[synthetic::kT] = 0.01 * i;
    row[synthetic::kPower] = phase > 10 && phase < 20 ? 2.0 - 0.4 * std::abs(phase - 15) : 0.0;
  }, attrs, (k - 1) * kSegment);
}

class ResultsCollect : public ScratchDir {
 protected:
  std::string series(int r, int k) const { return path("runs/results/r" + std::to_string(r) + "/seg-00" + std::to_string(k) + ".series.h5"); }
  std::string keep(int r) const { return path("results/base/r" + std::to_string(r)); }
  // What results-run.sh keeps of bed r after its segment k: the state's time, which ends
  // segment k (segments of 5 s from t = 0), is all compare_replicas reads of it.
  void write_latest_state(int r, int k) const {
    auto f = gs::io::File::open(keep(r) + "/latest.state.h5", gs::io::Mode::write);
    f.set_attr("/run", "time", 5.0 * k, "s");
    f.close();
  }
  int events(const std::string& args) const { return run_tool("gs-events", "-q " + args, path("")).exit_code; }
  ToolResult run_collect(const std::string& flags = "") const {
    return script_tree::run_in(path(""), "SEGMENT_S=5 BIN=" + script_tree::bin() + " scripts/results-collect.sh " + flags);
  }

  void SetUp() override {
    ScratchDir::SetUp();
    for (const char* d : {"scripts", "pipelines", "results/base/parts", "runs/results/r1", "runs/results/r2"})
      fs::create_directories(path(d));
    script_tree::copy_in(path(""), {"scripts/results-collect.sh", "pipelines/compare_replicas.py"});
    for (int r = 1; r <= 2; ++r) {
      fs::create_directories(keep(r));
      std::ofstream(keep(r) + "/protocol") << (r == 1 ? "standard\n" : "fast\n");
      std::ofstream(keep(r) + "/analysed-from") << "1\n";
      for (int k = 1; k <= 6; ++k) {
        write_segment(series(r, k), k);
        ASSERT_EQ(events("-i " + series(r, k) + " -o " + keep(r) + "/seg-00" + std::to_string(k) + ".catalog.h5"), 0);
      }
    }
  }
};

TEST_F(ResultsCollect, JoinsFrozenAndLivePartsAsGsEventsWouldTheirSeries) {
  // The reference: the same series, grouped as the parts will be, at the same Udot_c.
  ASSERT_EQ(events("-i " + series(1, 1) + " " + series(1, 2) + " " + series(2, 1) + " " + series(2, 2) + " " +
                   series(1, 3) + " " + series(1, 4) + " " + series(2, 4) + " --segments 2,2,2,1 --threshold 1 -o " +
                   path("want.h5")),
            0);
  // part-1: segments 1-2 of both beds, then their series are gone (an earlier machine).
  const std::string p1 = series(1, 1) + " " + series(1, 2) + " " + series(2, 1) + " " + series(2, 2);
  ASSERT_EQ(events("-i " + p1 + " --segments 2,2 --threshold 1 -o " + path("results/base/parts/part-1.catalog.h5")), 0);
  ASSERT_EQ(events("-i " + p1 + " --segments 2,2 --threshold 1e-6 -o " + path("results/base/parts/part-1.catalog-paper.h5")), 0);
  std::ofstream(path("results/base/parts/part-1.segments")) << "r1 1 2\nr2 1 2\n";
  for (int r = 1; r <= 2; ++r)
    for (int k = 1; k <= 2; ++k) fs::remove(series(r, k));
  fs::remove(series(2, 3));  // vanished before it was joined
  for (int r = 1; r <= 2; ++r)
    for (int k : {5, 6}) {  // not finished yet: no series, no catalog
      fs::remove(series(r, k));
      fs::remove(keep(r) + "/seg-00" + std::to_string(k) + ".catalog.h5");
    }
  for (int r = 1; r <= 2; ++r) write_latest_state(r, 4);

  auto r = run_collect();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto want = gs::seismic::load_catalog(path("want.h5"));
  const auto got = gs::seismic::load_catalog(path("results/base/catalog.h5"));
  ASSERT_EQ(want.count(), 70u);
  EXPECT_EQ(got.onset, want.onset);
  EXPECT_EQ(got.size, want.size);
  EXPECT_EQ(got.replica, want.replica);
  EXPECT_EQ(slurp(path("results/base/parts/live.segments")), "r1 3 4\nr2 4 4\n");
  EXPECT_NE(slurp(path("results/base/parts/not-joined")).find("r2 3 "), std::string::npos);
  const std::string table = slurp(path("results/base/replicas.md"));
  EXPECT_NE(table.find("| segments analysed | 1-2, 3-4 | 1-2, 4-4 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| events above Udot_c | 40 | 30 |"), std::string::npos) << table;
  // Ten pulses in every segment, each counted in the segment it starts in.
  EXPECT_NE(table.find("| events per segment: mean ± se (sd; Poisson's) | 10.0 ± 0.0 (0.0; 3.2) | 10.0 ± 0.0 (0.0; 3.2) |"),
            std::string::npos) << table;

  // Segment 5 of bed 1 finishes after the publication: --parts-only takes it into the live
  // part and leaves the published catalog as it was.
  write_segment(series(1, 5), 5);
  ASSERT_EQ(events("-i " + series(1, 5) + " -o " + keep(1) + "/seg-005.catalog.h5"), 0);
  write_latest_state(1, 5);
  const std::string published = slurp(path("results/base/catalog.h5"));
  r = run_collect("--parts-only");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(path("results/base/catalog.h5")), published);
  EXPECT_EQ(slurp(path("results/base/catalog.segments")), "r1 1 2\nr2 1 2\nr1 3 4\nr2 4 4\n")
      << "the published catalog's runs, not the refreshed live part's";
  EXPECT_EQ(slurp(path("results/base/parts/live.segments")), "r1 3 5\nr2 4 4\n");

  // A new machine: the live part's series are gone; segment 6 of bed 1 is new.
  for (int k : {3, 4, 5}) fs::remove(series(1, k));
  fs::remove(series(2, 4));
  write_segment(series(1, 6), 6);
  ASSERT_EQ(events("-i " + series(1, 6) + " -o " + keep(1) + "/seg-006.catalog.h5"), 0);
  write_latest_state(1, 6);
  r = run_collect();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(path("results/base/parts/part-2.catalog.h5")));
  EXPECT_EQ(slurp(path("results/base/parts/part-2.segments")), "r1 3 5\nr2 4 4\n");
  EXPECT_EQ(slurp(path("results/base/parts/live.segments")), "r1 6 6\n");
  EXPECT_EQ(slurp(path("results/base/parts/not-joined")), "r2 3 (series gone before it was joined)\n")
      << "a gap stays listed when a later part covers the segments after it";
  const auto f = gs::io::File::open(path("results/base/catalog.h5"), gs::io::Mode::read);
  EXPECT_EQ(f.attr_int("/events", "replicas"), 5);
  EXPECT_EQ(f.attr_int("/events", "count"), 90);
  // Runs of 1000, 1000, 1500, 500 and 500 samples 0.01 s apart.
  EXPECT_NEAR(f.attr_double("/events", "span"), 2 * 9.99 + 14.99 + 2 * 4.99, 1e-9);

  // A state that does not end the bed's last finished segment puts events outside the
  // segments' times: refused, not binned wrong.
  write_latest_state(2, 7);
  r = run_collect();
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("inside the segments' times"), std::string::npos) << r.err;
}

// --freeze: the live part becomes part-2 with its series still here; what finishes after it
// is a live part of its own, and the published catalog joins all three.
TEST_F(ResultsCollect, FreezeStartsANewLivePartAfterTheFrozenOne) {
  const std::string p1 = series(1, 1) + " " + series(1, 2) + " " + series(2, 1) + " " + series(2, 2);
  ASSERT_EQ(events("-i " + p1 + " --segments 2,2 --threshold 1 -o " + path("results/base/parts/part-1.catalog.h5")), 0);
  ASSERT_EQ(events("-i " + p1 + " --segments 2,2 --threshold 1e-6 -o " + path("results/base/parts/part-1.catalog-paper.h5")), 0);
  std::ofstream(path("results/base/parts/part-1.segments")) << "r1 1 2\nr2 1 2\n";
  for (int r = 1; r <= 2; ++r)
    for (int k = 1; k <= 2; ++k) fs::remove(series(r, k));  // part-1's machine is gone
  for (int r = 1; r <= 2; ++r)
    for (int k : {5, 6}) {  // not finished yet
      fs::remove(series(r, k));
      fs::remove(keep(r) + "/seg-00" + std::to_string(k) + ".catalog.h5");
    }
  for (int r = 1; r <= 2; ++r) write_latest_state(r, 4);
  EXPECT_NE(run_collect("--freeze").exit_code, 0) << "no live part yet: nothing to freeze";
  EXPECT_NE(run_collect("--freeze 1").err.find("--freeze takes nothing else"), std::string::npos);
  auto r = run_collect();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(path("results/base/parts/live.segments")), "r1 3 4\nr2 3 4\n");

  r = run_collect("--freeze");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(path("results/base/parts/part-2.segments")), "r1 3 4\nr2 3 4\n");
  EXPECT_FALSE(fs::exists(path("results/base/parts/live.catalog.h5")));

  write_segment(series(1, 5), 5);
  ASSERT_EQ(events("-i " + series(1, 5) + " -o " + keep(1) + "/seg-005.catalog.h5"), 0);
  write_latest_state(1, 5);
  r = run_collect();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(path("results/base/parts/live.segments")), "r1 5 5\n") << "only what finished after the freeze";
  EXPECT_EQ(slurp(path("results/base/catalog.segments")), "r1 1 2\nr2 1 2\nr1 3 4\nr2 3 4\nr1 5 5\n");
  const auto f = gs::io::File::open(path("results/base/catalog.h5"), gs::io::Mode::read);
  EXPECT_EQ(f.attr_int("/events", "replicas"), 5);
  EXPECT_EQ(f.attr_int("/events", "count"), 90) << "ten pulses in each of nine segments";
}

}  // namespace
