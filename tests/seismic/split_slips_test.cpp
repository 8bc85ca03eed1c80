// Slips that a threshold splits (synth_series.hpp, docs/null-models.md "Slips the threshold
// splits"). A slip whose power dips under Udot_c mid-slip is detected as an event and a second
// one a dip later: no triggering, yet a short rest bound to a long slip, which the whole-event
// null model (rests drawn apart from sizes) cannot keep. Here, on series of independent slips:
//   - the detector's counts are the known answer: one event per slip plus one per dip without
//     bridging, exactly one per slip with the bridge between the floor and the dip's power;
//   - the whole-event Omori test (all classes) rejects independence far more often than its
//     5 % on the split catalogs, and holds its 5 % once the pieces are bridged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "seismic/events.hpp"
#include "seismic/shuffle.hpp"
#include "seismic/stats_ensemble.hpp"
#include "seismic/synth_series.hpp"

namespace gs::seismic {
namespace {

// Power scales of the full bed, in its proportions: floor ≪ bridge < dip < threshold < every
// slip's power on either side of its dip (the sine's amplitude A ≥ 1.6e-4 W, the dip within
// [T/8, 7T/8], where A sin(pi/8) = 6e-5 W).
constexpr double kFloor = 1e-6, kBridge = 3e-6, kDip = 1e-5, kThreshold = 3e-5;

SlipSeriesParams split_slips(std::size_t n, double dip_scale) {
  SlipSeriesParams p;
  p.slips.n_events = n;
  p.slips.size = {1.6, 1e-5, 1e-1};  // beta, s_min, s_max [J]
  p.slips.duration = {0.1, 1.9, 0.0};  // T = 0.1 s (S/s_min)^(1/1.9): up to 13 s
  p.slips.rest.mean = 1.0;
  p.dt = 0.01;
  p.floor = kFloor;
  p.dip_power = kDip;
  p.dip_duration = 0.05;
  p.dip_scale = dip_scale;
  return p;
}

Catalog detect(const SlipSeries& s, double bridge) {
  EventOptions o;
  o.threshold = kThreshold;
  o.bridge_power = bridge;
  return to_catalog(detect_events(s.t, s.udot, o));
}

TEST(SplitSlips, TheDetectorCountsOneEventPerSlipAndOneMorePerDip) {
  const SlipSeries s = synth_slip_series(split_slips(400, 1.0), 5);
  std::size_t dips = 0;
  for (bool d : s.dipped) dips += d;
  ASSERT_GT(dips, 40u);  // the test needs dips to mean something
  ASSERT_LT(dips, 360u);
  const Catalog plain = detect(s, 0), bridged = detect(s, kBridge);
  EXPECT_EQ(plain.count(), s.slips.count() + dips);
  ASSERT_EQ(bridged.count(), s.slips.count());
  // Bridged, each event is its slip: the onset within the sine's rise to the threshold, the
  // peak that of the sampled sine (at most the slip's), the size below the slip's (the part
  // above the threshold, less a dip).
  for (std::size_t i = 0; i < bridged.count(); ++i) {
    SCOPED_TRACE("slip " + std::to_string(i));
    EXPECT_GE(bridged.onset[i], s.slips.onset[i]);
    EXPECT_LT(bridged.onset[i], s.slips.onset[i] + 0.5 * s.slips.duration[i]);
    EXPECT_LE(bridged.onset[i] + bridged.duration[i], s.slips.onset[i] + s.slips.duration[i]);
    EXPECT_LE(bridged.peak[i], s.slips.peak[i] * (1 + 1e-12));
    EXPECT_LT(bridged.size[i], s.slips.size[i]);
    EXPECT_GT(bridged.size[i], 0.0);
  }
  // Without dips the two detections are the same events, bit for bit.
  const SlipSeries clean = synth_slip_series(split_slips(400, INFINITY), 5);
  const Catalog a = detect(clean, 0), b = detect(clean, kBridge);
  EXPECT_EQ(a.count(), clean.slips.count());
  EXPECT_EQ(a.onset, b.onset);
  EXPECT_EQ(a.size, b.size);
  // ... and the slips are those of the same seed with dips (the dips draw from their own stream).
  EXPECT_EQ(clean.slips.onset, s.slips.onset);
}

TEST(SplitSlips, RefusesParametersThatCannotMakeASeries) {
  SlipSeriesParams p = split_slips(10, 1.0);
  p.dip_power = 0.5 * p.floor;
  EXPECT_THROW(synth_slip_series(p, 1), UsageError);
  p = split_slips(10, 1.0);
  p.slips.duration.t0 = 0;
  EXPECT_THROW(synth_slip_series(p, 1), UsageError);
  p = split_slips(10, 1.0);
  p.dt = 0;
  EXPECT_THROW(synth_slip_series(p, 1), UsageError);
}

constexpr int kSeries = 24;
constexpr std::size_t kMembers = 100;  // p_rank = j/101: P(p_rank < 0.05) = 5/101

// All-classes whole-event Omori rank p < 0.05 in how many of kSeries split series.
// Whole-event shuffles within blocks of `block` seconds (0: whole series).
int rejections(double bridge, double block, int* tests) {
  int below = 0;
  *tests = 0;
  for (int i = 0; i < kSeries; ++i) {
    const Catalog c = detect(synth_slip_series(split_slips(1500, 1.0), 3000 + i), bridge);
    const auto members = shuffle_ensemble(c, 41 + i, kMembers, NullModel::whole_event, block);
    const OmoriComparison oc = omori_vs_shuffled(c, 0.0, members);
    if (oc.classes_tested == 0) continue;
    ++*tests;
    if (oc.p_rank_all < 0.05) ++below;
  }
  return below;
}

// P(X ≥ k) < 1e-3 for X ~ Binomial(n, q): the smallest such k.
int binomial_upper(int n, double q) {
  double term = std::pow(1 - q, n), cdf = 0;
  for (int k = 0; k <= n; ++k) {
    cdf += term;
    if (1 - cdf < 1e-3) return k + 1;
    term *= static_cast<double>(n - k) / (k + 1) * q / (1 - q);
  }
  return n + 1;
}

// Block shuffles (100 s: ~50 slips a block) keep a drifting rate, not a rest bound to its
// slip: they do not rescue the split catalogs.
TEST(SplitSlips, SplitSlipsLookTriggeredUntilTheyAreJoined) {
  const double q = 5.0 / (kMembers + 1);
  int split_tests = 0, blocks_tests = 0, joined_tests = 0;
  const int split = rejections(0, 0, &split_tests);
  const int blocks = rejections(0, 100.0, &blocks_tests);
  const int joined = rejections(kBridge, 0, &joined_tests);
  RecordProperty("split", std::to_string(split) + " of " + std::to_string(split_tests));
  RecordProperty("split, 100 s blocks", std::to_string(blocks) + " of " + std::to_string(blocks_tests));
  RecordProperty("joined", std::to_string(joined) + " of " + std::to_string(joined_tests));
  ASSERT_EQ(split_tests, kSeries);
  ASSERT_EQ(blocks_tests, kSeries);
  ASSERT_EQ(joined_tests, kSeries);
  const int hi = binomial_upper(kSeries, q);
  EXPECT_GE(split, hi) << split << " of " << kSeries << " split series rejected";
  EXPECT_GE(blocks, hi) << blocks << " of " << kSeries << " split series rejected against 100 s blocks";
  EXPECT_LT(joined, hi) << joined << " of " << kSeries << " joined series rejected";
}

}  // namespace
}  // namespace gs::seismic
