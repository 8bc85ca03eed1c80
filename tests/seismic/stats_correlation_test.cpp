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

}  // namespace
}  // namespace gs::seismic
