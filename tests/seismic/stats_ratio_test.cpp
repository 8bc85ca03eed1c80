// The ratio test and the significance measures behind it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "seismic/ratio.hpp"
#include "seismic/shuffle.hpp"
#include "seismic/stats_significance.hpp"
#include "stats_synthetic.hpp"

namespace gs::seismic {
namespace {

// Reference values of the Kolmogorov and chi-square tails (standard tables).
TEST(Significance, KnownTailProbabilities) {
  EXPECT_NEAR(kolmogorov_survival(1.358), 0.050, 5e-4);
  EXPECT_NEAR(kolmogorov_survival(1.628), 0.010, 2e-4);
  EXPECT_NEAR(kolmogorov_survival(0.5), 0.9639, 1e-4);
  EXPECT_NEAR(kolmogorov_survival(1.0), 0.2700, 1e-4);
  EXPECT_DOUBLE_EQ(kolmogorov_survival(0.0), 1.0);
  EXPECT_NEAR(chi2_survival(3.841, 1), 0.05, 1e-4);
  EXPECT_NEAR(chi2_survival(18.307, 10), 0.05, 1e-4);
  EXPECT_NEAR(chi2_survival(2.0, 2), std::exp(-1.0), 1e-12);
  EXPECT_NEAR(chi2_survival(63.69, 40), 0.01, 2e-4);
}

TEST(Significance, KsStatistics) {
  std::vector<double> grid;
  for (int i = 0; i < 100; ++i) grid.push_back((i + 0.5) / 100);
  const KsTest u = ks_uniform(grid);
  EXPECT_NEAR(u.d, 0.005, 1e-12);
  EXPECT_GT(u.p, 0.999);
  const KsTest same = ks_two_sample(grid, grid);
  EXPECT_EQ(same.d, 0.0);
  const KsTest apart = ks_two_sample({0.1, 0.2}, {0.3, 0.4, 0.5});
  EXPECT_EQ(apart.d, 1.0);
  const Chi2Test c = chi2_two_sample({10, 20, 30}, {20, 40, 60});
  EXPECT_NEAR(c.chi2, 0.0, 1e-12);
  EXPECT_EQ(c.dof, 2u);
  EXPECT_THROW(ks_uniform({}), InputError);
  EXPECT_THROW(ks_uniform({0.5, 1.0}), InputError);
  EXPECT_THROW(chi2_two_sample({1, 0}, {0, 0}), InputError);
}

// Poisson events (homogeneous, or thinned by S_c): P(R) = P(R_w) = 1 on (0, 1).
TEST(RatioTest, FlatForPoissonEvents) {
  const Catalog c = testing::poisson_catalog(31, 20000, 2.0, 1.5, 1.0, 2);
  for (double s_c : {0.0, 9.0}) {
    const RatioTest t = ratio_test(c, s_c, {});
    for (const RatioDistribution* d : {&t.r, &t.r_w}) {
      EXPECT_GT(d->ks_uniform.p, 1e-3) << "S_c " << s_c;
      for (std::size_t k = 0; k < d->density.size(); ++k)
        EXPECT_NEAR(d->density[k], 1.0, 4 * d->error[k]) << "bin " << k;
      EXPECT_EQ(d->members, 0u);
      EXPECT_TRUE(d->shuffled_mean.empty());
      EXPECT_TRUE(std::isnan(d->ks_rank_p));
    }
  }
}

// Bursts: 5 events 0.01 apart on average, bursts 10 apart: R piles up near 0 and 1, and the
// order matters (shuffling breaks up the bursts).
TEST(RatioTest, StronglyNonFlatForClusteredEvents) {
  Rng rng(4);
  std::vector<double> tw(10000), T(10000, 0.0), S(10000, 1.0);
  for (std::size_t i = 0; i < tw.size(); ++i)
    tw[i] = testing::exponential(rng, i % 5 ? 0.01 : 10.0);
  const Catalog c = testing::catalog_from_rest_times(tw, T, S);
  const RatioTest t = ratio_test(c, 0.0, shuffle_ensemble(c, 77, 8));
  EXPECT_LT(t.r.ks_uniform.p, 1e-10);
  EXPECT_GT(t.r.density.front(), 3.0);
  EXPECT_GT(t.r.density.back(), 3.0);
  // Pairs inside a burst (3 in 5) are two exponentials of one mean: uniform R, density 0.6.
  EXPECT_NEAR(t.r.density[t.r.density.size() / 2], 0.6, 0.1);
  EXPECT_EQ(t.r.members, 8u);
  EXPECT_LT(t.r.chi2_shuffled.p, 1e-6);
  EXPECT_DOUBLE_EQ(t.r.ks_rank_p, 1.0 / 9);  // farther from the pool than every member
}

// ks_rank_p recomputed the long way: every curve's ratios rounded down to the grid, the exact
// two-sample KS distance of each to all K+1 curves' together, the actual's rank among them.
TEST(RatioTest, RankPIsTheActualsRankAmongAllCurvesDistances) {
  const Catalog c = testing::poisson_catalog(12, 3000, 1.0, 1.5, 1.0, 2);
  const std::vector<Catalog> members = shuffle_ensemble(c, 3, 30);
  const RatioTest t = ratio_test(c, 0.0, members);
  auto rounded = [](const Catalog& k, bool rest) {
    const Selection s = select_events(k, 0.0);
    std::vector<double> r = successive_ratios(rest ? s.tau_w : s.tau, nullptr);
    const double g = static_cast<double>(kRankGrid);
    for (double& v : r) v = std::min(std::floor(v * g), g - 1) / g;
    return r;
  };
  for (bool rest : {false, true}) {
    std::vector<std::vector<double>> curves{rounded(c, rest)};
    for (const Catalog& m : members) curves.push_back(rounded(m, rest));
    std::vector<double> pool;
    for (const auto& r : curves) pool.insert(pool.end(), r.begin(), r.end());
    const double d0 = ks_two_sample(curves[0], pool).d;
    int surely = 0, maybe = 0;  // members at least as far, beyond and within round-off
    for (std::size_t j = 1; j < curves.size(); ++j) {
      const double d = ks_two_sample(curves[j], pool).d;
      surely += d > d0 + 1e-12;
      maybe += d >= d0 - 1e-12;
    }
    const RatioDistribution& got = rest ? t.r_w : t.r;
    SCOPED_TRACE(rest ? "R_w" : "R");
    EXPECT_NEAR(got.ks_rank_d, d0, 1e-12);
    EXPECT_GE(got.ks_rank_p, (1.0 + surely) / 31);
    EXPECT_LE(got.ks_rank_p, (1.0 + maybe) / 31);
    EXPECT_GT(got.ks_rank_p, 1.0 / 31);  // a Poisson catalog is not the most extreme of 31
  }
}

// A renewal process with a broad (Pareto) law: far from uniform, yet no correlation — the
// shuffled ensemble reproduces it (the paper's Fig. "Rthresholds" situation).
TEST(RatioTest, RenewalProcessMatchesShuffled) {
  Rng rng(9);
  const std::size_t n = 10000;
  std::vector<double> tw(n), T(n), S(n);
  for (std::size_t i = 0; i < n; ++i) {
    tw[i] = std::pow(rng.uniform_pos(), -1.0 / 0.5);
    T[i] = 0.1 * rng.uniform_pos();
    S[i] = testing::power_law(rng, 1.5, 1.0);
  }
  const Catalog c = testing::catalog_from_rest_times(tw, T, S);
  const RatioTest t = ratio_test(c, 0.0, shuffle_ensemble(c, 5, 10));
  for (const RatioDistribution* d : {&t.r, &t.r_w}) {
    EXPECT_LT(d->ks_uniform.p, 1e-10);
    EXPECT_LT(d->ks_uniform_shuffled.p, 1e-10);
    EXPECT_GT(d->ks_shuffled.p, 1e-3);
    EXPECT_GT(d->chi2_shuffled.p, 1e-3);
    for (std::size_t k = 0; k < d->density.size(); ++k)
      EXPECT_NEAR(d->density[k], d->shuffled_mean[k], 5 * d->error[k] + 5 * d->shuffled_sd[k]);
  }
}

TEST(RatioTest, SuccessiveRatiosNeverSpanASeam) {
  std::size_t skipped = 0;
  const std::vector<double> r =
      successive_ratios({std::nan(""), 1, 3, std::nan(""), 2, 2, 0, 0, -1, 4}, &skipped);
  EXPECT_EQ(r, (std::vector<double>{0.75, 0.5, 0.0}));
  EXPECT_EQ(skipped, 3u);  // (0, 0), (0, −1), (−1, 4)
}

TEST(RatioTest, TooFewEventsIsAnInputError) {
  const Catalog c = testing::poisson_catalog(1, 8, 1.0, 1.5, 1.0);
  EXPECT_THROW(ratio_test(c, 0.0, {}), InputError);
  EXPECT_THROW(ratio_test(Catalog{}, 0.0, {}), InputError);
}

}  // namespace
}  // namespace gs::seismic
