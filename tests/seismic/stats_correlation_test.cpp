// Size / rest-time cross-correlation c(n) against known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "seismic/correlation.hpp"
#include "seismic/shuffle.hpp"
#include "stats_synthetic.hpp"

namespace gs::seismic {
namespace {

// Independent sizes and rest times: c(n) ≈ 0 within errors, errors ≈ 1/sqrt(pairs).
TEST(CrossCorrelation, VanishesForIndependentEvents) {
  Rng rng(12);
  const std::size_t n = 20000;
  std::vector<double> tw(n), T(n), S(n);
  for (std::size_t i = 0; i < n; ++i) {
    tw[i] = testing::exponential(rng, 1.0);
    T[i] = 0.01 * rng.uniform_pos();
    S[i] = testing::power_law(rng, 1.5, 1.0);
  }
  const CrossCorrelation cc = cross_correlation(testing::catalog_from_rest_times(tw, T, S), 0.0, 5);
  ASSERT_EQ(cc.lag.size(), 11u);
  EXPECT_EQ(cc.lag.front(), -5);
  for (std::size_t k = 0; k < cc.lag.size(); ++k) {
    EXPECT_NEAR(cc.c[k], 0.0, 4 * cc.error[k]) << "n = " << cc.lag[k];
    const double floor = 1.0 / std::sqrt(static_cast<double>(cc.pairs[k]));
    EXPECT_NEAR(cc.error[k], floor, 0.5 * floor);
  }
}

// tau_w,i+1 = S_i^−k · e^(sigma z): log10 tau_w,i+1 = −k log10 S_i + noise, so at n = 0
//   c = −k sd_x / sqrt(k² sd_x² + (sigma/ln10)²),  sd_x = 1/((beta−1) ln10),
// and zero at every other lag; the shuffled ensemble sits at zero.
TEST(CrossCorrelation, DetectsInjectedCorrelationAtLagZero) {
  Rng rng(13);
  const std::size_t n = 20000;
  const double k = 0.5, sigma = 1.0, beta = 2.0;
  std::vector<double> tw(n, 1.0), T(n, 0.0), S(n);
  for (std::size_t i = 0; i < n; ++i) {
    S[i] = testing::power_law(rng, beta, 1.0);
    if (i > 0) tw[i] = std::pow(S[i - 1], -k) * std::exp(sigma * rng.normal());
  }
  const Catalog c = testing::catalog_from_rest_times(tw, T, S);
  const CrossCorrelation cc = cross_correlation(c, 0.0, 3, shuffle_ensemble(c, 3, 10));
  const double sd_x = 1.0 / ((beta - 1) * std::log(10.0));
  const double expect =
      -k * sd_x / std::sqrt(k * k * sd_x * sd_x + std::pow(sigma / std::log(10.0), 2));
  ASSERT_EQ(cc.lag[3], 0);
  EXPECT_NEAR(cc.c[3], expect, 4 * cc.error[3] + 0.02);
  EXPECT_LT(cc.c[3], -10 * cc.error[3]);
  EXPECT_EQ(cc.members, 10u);
  for (std::size_t j = 0; j < cc.lag.size(); ++j) {
    EXPECT_NEAR(cc.shuffled_mean[j], 0.0, 4 * cc.shuffled_sd[j] / std::sqrt(10.0) + 0.01);
    if (cc.lag[j] != 0) {
      EXPECT_NEAR(cc.c[j], 0.0, 4 * cc.error[j]) << "n = " << cc.lag[j];
    }
  }
  EXPECT_LT(cc.c[3], cc.shuffled_mean[3] - 10 * cc.shuffled_sd[3]);
}

TEST(CrossCorrelation, NeverPairsAcrossReplicasAndSkipsZeroRestTimes) {
  // Two replicas of 3 events: within each, lag 0 pairs (0,1), (1,2) → 4 pairs in all; a
  // cross-seam pair would make 5.
  Catalog c;
  for (int r = 0; r < 2; ++r) {
    c.push_back(0.0, 0.0, 1.0 + r, 0, r);
    c.push_back(1.0, 0.0, 10.0, 0, r);
    c.push_back(3.0 + r, 0.0, 5.0, 0, r);
  }
  const CrossCorrelation cc = cross_correlation(c, 0.0, 0);
  EXPECT_EQ(cc.pairs[0], 4u);
  Catalog touching = c;
  touching.duration[0] = 1.0;  // rest time before event 1 becomes 0
  EXPECT_EQ(cross_correlation(touching, 0.0, 0).n_nonpositive, 1u);
}

TEST(CrossCorrelation, BadInputIsAnInputError) {
  EXPECT_THROW(cross_correlation(Catalog{}, 0.0, 2), InputError);
  const Catalog c = testing::poisson_catalog(2, 100, 1.0, 1.5, 1.0);
  EXPECT_THROW(cross_correlation(c, 0.0, -1), InputError);
  EXPECT_THROW(cross_correlation(c, 0.0, 200), InputError);  // no pairs at that lag
  Catalog same;
  for (int i = 0; i < 10; ++i) same.push_back(i, 0.0, 2.0, 0, 0);  // zero variance in S
  EXPECT_THROW(cross_correlation(same, 0.0, 1), InputError);
}

// The binned scatter of fig. crltnFunction a): the next rest time is a known function of the
// size (tau_w,i+1 = 10^4 S_i 10^(±0.1)), so each decade bin's mean of log10 tau_w is known:
// 4 + the mean of log10 S over its pairs ± 0.1 (sizes 1e-6, 1e-5, 1e-4 always get +0.1, the
// others −0.1: the size cycle has period 6, the sign period 2).
TEST(RestAfterSize, BinMeansOfTheNextRestTime) {
  const std::vector<double> sizes = {1e-6, 3e-6, 1e-5, 2e-5, 1e-4, 5e-4};
  std::vector<double> S, T, tw;
  for (int i = 0; i < 600; ++i) S.push_back(sizes[static_cast<std::size_t>(i) % sizes.size()]);
  tw.push_back(0.0);
  for (std::size_t i = 1; i < S.size(); ++i) tw.push_back(1e4 * S[i - 1] * std::pow(10.0, i % 2 ? 0.1 : -0.1));
  T.assign(S.size(), 0.0);
  const SizeRestBinned r = rest_after_size(testing::catalog_from_rest_times(tw, T, S), 0.0, 1);
  EXPECT_EQ(r.pairs, S.size() - 1);
  ASSERT_EQ(r.bins.center.size(), 3u);  // decades from 1e-6: [1e-6, 1e-5), [1e-5, 1e-4), [1e-4, 1e-3]
  // bin k: 100 pairs of the +0.1 size 10^(k−6) and 100 (bin 2: 99, the last event has no
  // successor) of the −0.1 size 3e-6, 2e-5, 5e-4.
  const double other[3] = {3e-6, 2e-5, 5e-4};
  for (std::size_t k = 0; k < 3; ++k) {
    const double n_other = k == 2 ? 99 : 100;
    const double expect = 4.0 + (100 * (k - 6.0 + 0.1) + n_other * (std::log10(other[k]) - 0.1)) / (100 + n_other);
    EXPECT_EQ(r.bins.count[k], static_cast<std::size_t>(100 + n_other)) << k;
    EXPECT_NEAR(r.bins.y_mean[k], expect, 1e-12) << k;
    EXPECT_GT(r.bins.y_sem[k], 0.0);
  }
}

TEST(RestAfterSize, LeavesOutTouchingEventsAndSeams) {
  Catalog c;
  // replica 0: rest times 1, 0 (touching), 2; replica 1: 4
  c.push_back(0.0, 0.0, 1e-6, 0, 0);
  c.push_back(1.0, 0.0, 2e-6, 0, 0);
  c.push_back(1.0, 0.0, 3e-6, 0, 0);
  c.push_back(3.0, 0.0, 4e-6, 0, 0);
  c.push_back(0.0, 0.0, 5e-6, 0, 1);
  c.push_back(4.0, 0.0, 6e-6, 0, 1);
  const SizeRestBinned r = rest_after_size(c, 0.0, 5);
  EXPECT_EQ(r.pairs, 3u);  // (1e-6, 1), (3e-6, 2), (5e-6, 4): no pair over the seam, no zero
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < r.bins.count.size(); ++k)
    if (r.bins.count[k] > 0) {
      sum += r.bins.y_mean[k] * static_cast<double>(r.bins.count[k]);
      n += r.bins.count[k];
    }
  EXPECT_EQ(n, 3u);
  EXPECT_NEAR(sum, std::log10(1.0) + std::log10(2.0) + std::log10(4.0), 1e-12);
  Catalog two;
  two.push_back(0.0, 0.0, 1e-6, 0, 0);
  two.push_back(1.0, 0.0, 2e-6, 0, 0);
  EXPECT_THROW(rest_after_size(two, 0.0, 5), InputError);  // one pair
}

}  // namespace
}  // namespace gs::seismic
