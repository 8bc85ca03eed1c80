// Aftershock sequences, productivity, Omori rates and Båth's relation against known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "seismic/aftershock.hpp"
#include "stats_synthetic.hpp"

namespace gs::seismic {
namespace {

constexpr std::size_t npos = AftershockSequences::npos;

TEST(Aftershocks, HandExampleWithTiesAndSeam) {
  Catalog c;
  const std::vector<double> s0 = {3, 1, 3, 2, 4, 1};  // replica 0
  for (std::size_t i = 0; i < s0.size(); ++i) c.push_back(i, 0.0, s0[i], 0, 0);
  c.push_back(0, 0.0, 1, 0, 1);  // replica 1: 1, 2
  c.push_back(5, 0.0, 2, 0, 1);
  const AftershockSequences a = find_aftershocks(c, 0.0);
  // Event 0 (3): 1, 3 (a tie continues), 2, closed by 4 → N = 3, max 3.
  EXPECT_EQ(a.closer, (std::vector<std::size_t>{4, 2, 4, 4, npos, npos, 7, npos}));
  EXPECT_EQ(a.n_aftershocks[0], 3u);
  EXPECT_EQ(a.max_aftershock[0], 3.0);
  EXPECT_EQ(a.n_aftershocks[1], 0u);
  EXPECT_TRUE(std::isnan(a.max_aftershock[1]));
  EXPECT_EQ(a.max_aftershock[2], 2.0);
  EXPECT_TRUE(a.censored(4));
  EXPECT_EQ(a.n_aftershocks[4], 1u);  // lower bound: the replica ends
  EXPECT_TRUE(a.censored(5));         // the seam censors, replica 1 does not close it
  EXPECT_EQ(a.n_censored, 3u);
  EXPECT_EQ(aftershock_delays(a, 0), (std::vector<double>{1, 2, 3}));
  EXPECT_TRUE(aftershock_delays(a, 4).empty());
}

// The O(n) stack against the definition, on small random catalogs full of ties.
TEST(Aftershocks, StackMatchesBruteForceDoubleLoop) {
  Rng rng(17);
  for (int trial = 0; trial < 300; ++trial) {
    Catalog c;
    const int reps = 1 + static_cast<int>(rng.below(3));
    for (int r = 0; r < reps; ++r) {
      const auto m = rng.below(25);
      for (std::uint64_t i = 0; i < m; ++i)
        c.push_back(static_cast<double>(i), 0.0, 1.0 + static_cast<double>(rng.below(4)), 0, r);
    }
    if (c.count() < 2) continue;
    const AftershockSequences a = find_aftershocks(c, 0.0);
    for (std::size_t k = 0; k < c.count(); ++k) {
      std::size_t closer = npos;
      double mx = std::nan("");
      std::size_t j = k + 1;
      for (; j < c.count() && c.replica[j] == c.replica[k]; ++j) {
        if (c.size[j] > c.size[k]) {
          closer = j;
          break;
        }
        mx = std::isnan(mx) ? c.size[j] : std::max(mx, c.size[j]);
      }
      ASSERT_EQ(a.closer[k], closer) << "trial " << trial << " event " << k;
      ASSERT_EQ(a.n_aftershocks[k], j - k - 1) << "trial " << trial << " event " << k;
      if (closer == npos || j == k + 1) {
        ASSERT_TRUE(std::isnan(a.max_aftershock[k]));
      } else {
        ASSERT_EQ(a.max_aftershock[k], mx) << "trial " << trial << " event " << k;
      }
    }
  }
}

// Independent events: N_as given S is geometric with mean F/(1 − F), so the bin means match
// the bin-averaged prediction, and alpha → beta − 1 at large S.
TEST(Productivity, MatchesIndependencePrediction) {
  const Catalog c = testing::poisson_catalog(41, 200000, 1.0, 1.5, 1.0, 2);
  ProductivityOptions o;
  o.fit_lo = 1e3;
  o.fit_hi = 1e6;
  o.beta = {1.5, 0.0};
  const Productivity p = productivity(find_aftershocks(c, 0.0), o);
  int compared = 0;
  for (std::size_t k : p.bins.nonempty(30)) {
    if (p.predicted[k] < 0.5 || p.predicted[k] > 300) continue;
    EXPECT_NEAR(p.bins.y_mean[k], p.predicted[k], 4 * p.bins.y_sem[k]) << "S " << p.bins.center[k];
    ++compared;
  }
  EXPECT_GE(compared, 8);
  EXPECT_NEAR(p.alpha.value, p.alpha_independent.value, 3 * p.alpha.error + 0.03);
  EXPECT_LT(p.alpha.error, 0.05);
  EXPECT_EQ(p.fit.lo, 1e3);
  EXPECT_GE(p.fit.used_lo, 1e3);
  EXPECT_GT(p.censored, 0u);
  EXPECT_EQ(p.mainshocks + p.censored, c.count());
}

// productivity_bins (the ensemble members' curves) is productivity without `predicted`: the
// same bins, counts, means and alpha, bit for bit, from the size range alone.
TEST(Productivity, BinsAloneAreProductivitysBins) {
  const Catalog c = testing::poisson_catalog(47, 50000, 1.0, 1.5, 1.0, 2);
  ProductivityOptions o;
  o.fit_lo = 1e2;
  o.fit_hi = 1e5;
  const AftershockSequences seq = find_aftershocks(c, 0.0);
  const Productivity full = productivity(seq, o), bins = productivity_bins(seq, o);
  EXPECT_EQ(bins.bins.center, full.bins.center);
  EXPECT_EQ(bins.bins.count, full.bins.count);
  for (std::size_t k = 0; k < full.bins.count.size(); ++k) {
    if (full.bins.count[k] == 0) continue;
    EXPECT_EQ(bins.bins.x_mean[k], full.bins.x_mean[k]) << k;
    EXPECT_EQ(bins.bins.y_mean[k], full.bins.y_mean[k]) << k;
  }
  EXPECT_EQ(bins.alpha.value, full.alpha.value);
  EXPECT_EQ(bins.alpha.error, full.alpha.error);
  EXPECT_EQ(bins.mainshocks, full.mainshocks);
  EXPECT_EQ(bins.censored, full.censored);
  EXPECT_TRUE(bins.predicted.empty());
  EXPECT_FALSE(full.predicted.empty());
}

// Ranks belong to pooled sizes, which add_range does not keep: mixing them is refused.
TEST(Productivity, RanksAfterRangeOnlyAreRefused) {
  const AftershockSequences seq = find_aftershocks(testing::poisson_catalog(47, 2000, 1.0, 1.5, 1.0, 2), 0.0);
  ProductivityAccumulator acc(ProductivityOptions{});
  acc.add_range(seq);
  acc.start();
  EXPECT_THROW(acc.add2(seq, std::vector<std::size_t>(seq.count(), 0)), std::logic_error);
}

TEST(Productivity, EmpiricalCdfIsStrictlyBelow) {
  EXPECT_EQ(empirical_cdf_below({2, 1, 2, 3}), (std::vector<double>{0.25, 0, 0.25, 0.75}));
}

// Poisson times, iid sizes: the aftershock rate of a mainshock of size S is
// r F e^(−r (1−F) t), flat for t ≪ 1/(r(1 − F)): p ≈ 0; Σ lambda·width = N̄_as exactly.
TEST(Omori, PoissonCatalogIsFlat) {
  const Catalog c = testing::poisson_catalog(43, 100000, 1.0, 1.5, 1.0);
  OmoriOptions o;
  o.class_edges = {1e3, 1e5};
  o.fit_lo = 0.01;
  o.fit_hi = 1.0;
  const OmoriRates om = omori_rates(find_aftershocks(c, 0.0), o);
  ASSERT_EQ(om.classes.size(), 1u);
  const OmoriClass& cl = om.classes[0];
  EXPECT_GT(cl.mainshocks, 1000u);
  EXPECT_NEAR(cl.p.value, 0.0, 3 * cl.p.error + 0.01);
  EXPECT_LT(cl.p.error, 0.1);
  EXPECT_GE(cl.fit.points, 8u);
  double integral = 0;
  for (std::size_t b = 0; b < cl.rate.size(); ++b)
    integral += cl.rate[b] * (om.delay_edges[b + 1] - om.delay_edges[b]);
  EXPECT_NEAR(integral, cl.mean_n_as, 1e-9 * cl.mean_n_as);
  // Rate ≈ r F ≈ 1 at short delays.
  for (std::size_t b = 0; b < cl.rate.size(); ++b)
    if (cl.center[b] > 0.01 && cl.center[b] < 1 && cl.count[b] > 50) {
      EXPECT_NEAR(cl.rate[b], 1.0, 4 * cl.rate_error[b] + 0.02);
    }
}

// The counts per delay bin equal a visit of every (mainshock, aftershock) pair binned by
// LogBins::index — what omori_rates did before it searched long sequences for each bin's end
// and took the delay range from each sequence's first positive and last delay: onsets on a
// coarse grid (many equal onsets: zero delays, delays on bin edges, the largest delay on the
// last edge), two replicas, and the delay range from the data and fixed.
TEST(Omori, CountsEqualTheBinningOfEveryPair) {
  Catalog c = testing::poisson_catalog(47, 20000, 1.0, 1.5, 1.0);
  for (std::size_t i = 0; i < c.count(); ++i) {
    c.onset[i] = std::floor(c.onset[i] * 4) / 4;  // a grid of 0.25 s: ties
    c.duration[i] = 0;
    c.replica[i] = i < c.count() / 2 ? 0 : 1;
  }
  const AftershockSequences seq = find_aftershocks(c, 0.0);
  for (bool fixed : {false, true}) {
    OmoriOptions o;
    o.classes_per_decade = 1;
    if (fixed) {
      o.delay_lo = 0.25;
      o.delay_hi = 64.0;
    }
    const OmoriRates om = omori_rates(seq, o);
    const LogBins bins(om.delay_edges.front(), om.delay_edges.back(), om.delay_edges.size() - 1);
    ASSERT_EQ(bins.edges(), om.delay_edges);
    double d_lo = kInf, d_hi = 0;
    std::size_t longest = 0;
    for (const OmoriClass& cl : om.classes) {
      std::vector<std::size_t> count(bins.size(), 0);
      std::size_t zero = 0;
      for (std::size_t k = 0; k < seq.count(); ++k) {
        const double s = seq.events.size[k];
        const bool last = &cl == &om.classes.back();
        if (seq.censored(k) || !(s >= cl.s_lo) || (last ? s > cl.s_hi : s >= cl.s_hi)) continue;
        longest = std::max(longest, seq.n_aftershocks[k]);
        for (std::size_t j = k + 1; j < seq.closer[k]; ++j) {
          const double d = seq.events.onset[j] - seq.events.onset[k];
          if (!(d > 0)) ++zero;
          if (d > 0) d_lo = std::min(d_lo, d), d_hi = std::max(d_hi, d);
          const std::size_t b = bins.index(d);
          if (b != LogBins::npos) ++count[b];
        }
      }
      EXPECT_EQ(cl.count, count) << "fixed " << fixed << ", class [" << cl.s_lo << ", " << cl.s_hi << ")";
      EXPECT_EQ(cl.zero_delays, zero);
    }
    EXPECT_GT(longest, 1000u);  // the search path is taken
    if (!fixed) {
      EXPECT_EQ(om.delay_edges.front(), d_lo);
      EXPECT_GE(om.delay_edges.back(), d_hi);
    }
  }
}

TEST(Omori, DefaultClassesAreDecadesAndEmptyClassesStayUnfitted) {
  const Catalog c = testing::poisson_catalog(44, 5000, 1.0, 1.5, 1.0);
  const OmoriRates om = omori_rates(find_aftershocks(c, 0.0));
  ASSERT_GE(om.classes.size(), 4u);
  EXPECT_NEAR(om.classes[0].s_hi / om.classes[0].s_lo, 10.0, 1e-9);
  const OmoriClass& top = om.classes.back();
  if (top.fit.points == 0) {
    EXPECT_TRUE(std::isnan(top.p.value));
  }
}

struct BathCase {
  double beta;
  std::uint64_t seed;
};
class BathIid : public ::testing::TestWithParam<BathCase> {};

// iid power-law sizes: D = ln(S_ms/S_as^max) | S_ms is Exp(beta − 1) truncated at
// ln(S_ms/s_min) (aftershock.hpp). The bin means of D match the exact finite-size
// expectation, approach the appendix's 1/(beta−1) at large S_ms, and the median and the
// ratio of means approach 2^(1/(beta−1)) and beta/(beta−1), not e^(1/(beta−1)).
TEST_P(BathIid, GeometricMeanRatioIsTheAppendixFormula) {
  const BathCase bc = GetParam();
  const Catalog c = testing::poisson_catalog(bc.seed, 200000, 1.0, bc.beta, 1.0);
  BathOptions o;
  o.beta = {bc.beta, 0.0};
  o.s_min = 1.0;
  o.bins_per_decade = 2;
  const Bath b = bath_relation(find_aftershocks(c, 0.0), o);
  const double lambda = bc.beta - 1;
  EXPECT_NEAR(b.predicted_asymptotic.value, std::exp(1 / lambda), 1e-12);
  int compared = 0;
  for (std::size_t k = 0; k < b.count.size(); ++k) {
    if (b.count[k] < 100) continue;
    ++compared;
    EXPECT_NEAR(b.mean_log_ratio[k], std::log(b.predicted_geometric[k]),
                4 * b.mean_log_ratio_error[k])
        << "S_ms " << b.center[k];
    EXPECT_NEAR(b.ratio_of_means[k], b.predicted_ratio_of_means[k], 4 * b.ratio_of_means_error[k])
        << "S_ms " << b.center[k];
    if (b.center[k] * std::exp(-1.0) > std::pow(10.0, 3.0 / lambda)) {  // far from s_min
      EXPECT_NEAR(b.predicted_geometric[k], b.predicted_asymptotic.value,
                  0.05 * b.predicted_asymptotic.value);
      EXPECT_NEAR(b.geometric_ratio[k], b.predicted_asymptotic.value,
                  4 * b.geometric_ratio_error[k] + 0.05 * b.predicted_asymptotic.value);
      EXPECT_NEAR(b.median_ratio[k], b.predicted_median, 0.2 * b.predicted_median);
    }
  }
  EXPECT_GE(compared, 3);
}

INSTANTIATE_TEST_SUITE_P(Exponents, BathIid,
                         ::testing::Values(BathCase{1.5, 51}, BathCase{2.5, 52}));

TEST(Bath, AsymptoticConstantsForBetaThreeHalves) {
  const Catalog c = testing::poisson_catalog(3, 1000, 1.0, 1.5, 1.0);
  BathOptions o;
  o.beta = {1.5, 0.1};
  const Bath b = bath_relation(find_aftershocks(c, 0.0), o);
  EXPECT_NEAR(b.predicted_asymptotic.value, std::exp(2.0), 1e-12);
  EXPECT_NEAR(b.predicted_asymptotic.error, std::exp(2.0) * 4 * 0.1, 1e-12);
  EXPECT_NEAR(b.predicted_median, 4.0, 1e-12);
  EXPECT_NEAR(b.predicted_ratio_of_means_asymptotic, 3.0, 1e-12);
  EXPECT_TRUE(std::isnan(b.predicted_geometric[0]));  // no s_min given
}

TEST(Aftershocks, BadInputIsAnInputError) {
  EXPECT_THROW(find_aftershocks(Catalog{}, 0.0), InputError);
  Catalog one;
  one.push_back(0, 0, 1.0, 0, 0);
  EXPECT_THROW(find_aftershocks(one, 0.0), InputError);
  Catalog rising;  // every sequence closes at once: no aftershocks at all
  for (int i = 0; i < 20; ++i) rising.push_back(i, 0, 1.0 + i, 0, 0);
  const AftershockSequences a = find_aftershocks(rising, 0.0);
  EXPECT_THROW(productivity(a), InputError);
  EXPECT_THROW(bath_relation(a), InputError);
  EXPECT_THROW(omori_rates(a), InputError);
  OmoriOptions bad;
  bad.class_edges = {10, 1};
  EXPECT_THROW(omori_rates(a, bad), InputError);
}

}  // namespace
}  // namespace gs::seismic
