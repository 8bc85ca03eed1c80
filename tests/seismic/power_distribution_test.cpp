// The power distribution against exact sample quantiles (sorted samples), and the threshold
// diagnostic gs-events prints.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "seismic/power_distribution.hpp"
#include "seismic/random.hpp"
#include "seismic/series_events.hpp"
#include "seismic/threshold_rule.hpp"

namespace gs::seismic {
namespace {

// The lower q-quantile of the samples, by sorting: the value of rank max(1, ceil(q·n)).
double exact_quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto rank = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(q * v.size())));
  return v[rank - 1];
}

// One bin is 1/kPerDecade decades wide; its centre is within half a bin of any member.
const double kHalfBin = std::pow(10.0, 0.5 / PowerDistribution::kPerDecade) * (1 + 1e-12);

TEST(PowerDistribution, QuantilesMatchTheSortedSamplesToHalfABin) {
  Rng rng(3);
  std::vector<double> v(20000);
  // Log-normal around 1e-6 W with a decade of spread, the shape of a quiet floor.
  for (auto& x : v) x = 1e-6 * std::pow(10.0, rng.normal());
  PowerDistribution d;
  d.add(v.data(), v.size());
  ASSERT_EQ(d.samples(), v.size());
  for (double q : {0.0, 0.01, 0.1, 0.5, 0.9, 0.999, 1.0}) {
    const double exact = exact_quantile(v, q), got = d.quantile(q);
    EXPECT_LE(got / exact, kHalfBin) << "q = " << q;
    EXPECT_GE(got / exact, 1 / kHalfBin) << "q = " << q;
  }
}

TEST(PowerDistribution, NonPositiveSamplesAreTheBottomOfTheDistribution) {
  std::vector<double> v;
  v.insert(v.end(), 30, 0.0);
  v.insert(v.end(), 10, -2e-5);  // the slider moving against the force
  v.insert(v.end(), 60, 1e-3);
  PowerDistribution d;
  d.add(v.data(), v.size());
  EXPECT_EQ(d.non_positive(), 40u);
  EXPECT_EQ(d.quantile(0.4), 0.0);
  EXPECT_NEAR(d.quantile(0.41), 1e-3, 1e-3 * (kHalfBin - 1));
}

TEST(PowerDistribution, ChunksCountTheSameAsTheWholeSeries) {
  Rng rng(5);
  std::vector<double> v(5000);
  for (auto& x : v) x = rng.uniform() * 1e-4 - 1e-5;
  PowerDistribution whole, chunked;
  whole.add(v.data(), v.size());
  for (std::size_t off = 0; off < v.size(); off += 7) chunked.add(v.data() + off, std::min<std::size_t>(7, v.size() - off));
  for (double q = 0; q <= 1; q += 0.05) EXPECT_EQ(chunked.quantile(q), whole.quantile(q));
}

TEST(PowerDistribution, OutOfRangeSamplesAreClampedIntoTheEndBins) {
  const std::vector<double> v = {1e-40, 1e20};
  PowerDistribution d;
  d.add(v.data(), v.size());
  EXPECT_LE(d.quantile(0.5) / PowerDistribution::kLowest, kHalfBin);
  EXPECT_GE(d.quantile(1.0) * kHalfBin, PowerDistribution::kHighest);
}

TEST(PowerDistribution, EmptyIsNaNAndABadQuantileIsRefused) {
  PowerDistribution d;
  EXPECT_TRUE(std::isnan(d.quantile(0.5)));
  EXPECT_THROW(d.quantile(1.5), UsageError);
  EXPECT_THROW(d.quantile(std::nan("")), UsageError);
}

TEST(PowerDistribution, FractionAboveCountsWholeBinsAndMergeAddsCounts) {
  std::vector<double> v = {-1.0, 0.0, 1e-7, 2e-7, 1e-6, 1e-5};
  PowerDistribution a, b;
  a.add(v.data(), 3);
  b.add(v.data() + 3, 3);
  a.merge(b);
  EXPECT_EQ(a.samples(), 6u);
  EXPECT_EQ(a.non_positive(), 2u);
  EXPECT_DOUBLE_EQ(a.fraction_above(5e-7), 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(a.fraction_above(0.0), 4.0 / 6.0);
}

TEST(FloorThreshold, RecoversALogNormalFloorsMedianAndWidth) {
  Rng rng(11);
  std::vector<double> v(100000);
  for (auto& x : v) x = 3e-7 * std::pow(10.0, 0.25 * rng.normal());
  PowerDistribution d;
  d.add(v.data(), v.size());
  const auto f = floor_threshold(d, 3.0, "test");
  EXPECT_NEAR(std::log10(f.median), std::log10(3e-7), 0.01);
  EXPECT_NEAR(f.sigma_log10, 0.25, 0.01);
  EXPECT_NEAR(std::log10(f.threshold), std::log10(3e-7) + 0.75, 0.04);
  // Above Udot_c: the normal tail beyond 3 sigma, 0.135 %.
  EXPECT_NEAR(d.fraction_above(f.threshold), 0.00135, 0.0004);
}

TEST(FloorThreshold, RefusesASeriesWithoutAFloor) {
  std::vector<double> v(100, 0.0);
  v.insert(v.end(), 10, 1e-3);
  PowerDistribution zero;
  zero.add(v.data(), v.size());
  EXPECT_THROW(floor_threshold(zero, 3.0, "s.h5"), InputError);
  const std::vector<double> flat(100, 1e-6);
  PowerDistribution one_bin;
  one_bin.add(flat.data(), flat.size());
  EXPECT_THROW(floor_threshold(one_bin, 3.0, "s.h5"), InputError);
  EXPECT_THROW(floor_threshold(one_bin, -1.0, "s.h5"), UsageError);
}

SeriesEventsSummary summary_with(double active, double span, std::uint64_t events) {
  SeriesEventsSummary s;
  s.samples = 1000;
  s.events = events;
  s.active_time = active;
  s.span = span;
  s.max_power = 2e-5;
  std::vector<double> floor(1000, 1.2e-5);
  s.power.add(floor.data(), floor.size());
  return s;
}

TEST(ThresholdWarning, BelowTheFloorSaysSoWithTheFloor) {
  const auto w = threshold_warning(summary_with(90, 100, 2), 1e-6);
  EXPECT_NE(w.find("90.0 %"), std::string::npos) << w;
  EXPECT_NE(w.find("below the quiet floor"), std::string::npos) << w;
  EXPECT_NE(w.find("1.2e-05"), std::string::npos) << w;  // the median, to half a bin
}

TEST(ThresholdWarning, NeverCrossedNamesTheLargestPower) {
  const auto w = threshold_warning(summary_with(0, 100, 0), 1e-3);
  EXPECT_NE(w.find("never crossed"), std::string::npos) << w;
  EXPECT_NE(w.find("2e-05"), std::string::npos) << w;
}

TEST(ThresholdWarning, IntermittentSignalIsFine) {
  EXPECT_EQ(threshold_warning(summary_with(30, 100, 40), 1e-6), "");
  // Exactly at the limit is still intermittent.
  EXPECT_EQ(threshold_warning(summary_with(100 * kFloorActiveFraction, 100, 40), 1e-6), "");
}

}  // namespace
}  // namespace gs::seismic
