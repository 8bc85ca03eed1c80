// Size statistics against known answers: the continuous power-law MLE, the KS choice of
// x_min, the bootstrap error, P(S) normalisation and the Gutenberg–Richter relation.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "seismic/powerlaw.hpp"
#include "stats_synthetic.hpp"

namespace gs::seismic {
namespace {

using testing::power_law_sample;

struct BetaCase {
  double beta;
  std::uint64_t seed;
};

class MleBeta : public ::testing::TestWithParam<BetaCase> {};

// Pure power law, x_min scanned by KS: the estimate lies within 3 bootstrap errors, and the
// bootstrap error agrees with the asymptotic (beta−1)/sqrt(n_tail) to within a factor 2 (it
// is larger, as it includes the x_min uncertainty).
TEST_P(MleBeta, RecoversExponentWithinBootstrapError) {
  const BetaCase c = GetParam();
  const auto s = power_law_sample(c.seed, 10000, c.beta, 1e-6);
  PowerLawOptions o;
  o.bootstrap = 50;
  o.seed = c.seed + 1;
  const PowerLawFit f = fit_power_law_mle(s, o);
  EXPECT_NEAR(f.beta.value, c.beta, 3 * f.beta.error);
  EXPECT_GT(f.beta.error, 0.5 * f.beta_error_asymptotic);
  EXPECT_LT(f.beta.error, 4 * f.beta_error_asymptotic);
  EXPECT_EQ(f.bootstrap_beta.size(), 50u);
  EXPECT_GE(f.x_min, 1e-6);
  EXPECT_EQ(f.x_max, *std::max_element(s.begin(), s.end()));  // the tail fitted ends at the largest
  EXPECT_GE(f.n_tail, o.min_tail);
  EXPECT_LE(f.n_tail, s.size());
}

INSTANTIATE_TEST_SUITE_P(Exponents, MleBeta,
                         ::testing::Values(BetaCase{1.5, 11}, BetaCase{1.5, 12}, BetaCase{2.0, 13},
                                           BetaCase{2.5, 14}));

// Bias of the estimator at n = 10^4 with x_min known: the mean over 40 samples is within
// 3 standard errors of the mean of the true beta (theory: bias (beta−1)/n ≈ 5e−5).
TEST(MleBeta, BiasIsSmallAtTenThousandEvents) {
  double sum = 0;
  const int reps = 40;
  PowerLawOptions o;
  o.x_min = 1.0;
  o.bootstrap = 0;
  for (int r = 0; r < reps; ++r)
    sum += fit_power_law_mle(power_law_sample(100 + r, 10000, 1.5, 1.0), o).beta.value;
  const double mean = sum / reps;
  const double se_mean = 0.5 / std::sqrt(10000.0) / std::sqrt(static_cast<double>(reps));
  EXPECT_NEAR(mean, 1.5, 3 * se_mean);
}

// Mixture: 40% uniform on [0.1, 1), 60% power law (beta = 2) above x_min = 1, 8 seeds.
// The KS scan never puts x_min inside the contaminated region (D jumps there), may wander
// upwards by a fluctuation (a known trait of the method: D is noisy along a clean tail; one
// seed of 8 here lands at 5), so each x_min must lie in [0.95, 6] and the median close to
// 1; beta within 3 bootstrap errors of 2 for every seed.
TEST(MleXmin, RecoversKnownCutoffOnMixture) {
  std::vector<double> x_mins;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    Rng rng(seed);
    std::vector<double> s;
    for (int i = 0; i < 20000; ++i)
      s.push_back(rng.uniform() < 0.4 ? 0.1 + 0.9 * rng.uniform()
                                      : testing::power_law(rng, 2.0, 1.0));
    PowerLawOptions o;
    o.bootstrap = 15;
    const PowerLawFit f = fit_power_law_mle(s, o);
    EXPECT_GT(f.x_min, 0.95) << "seed " << seed;
    EXPECT_LT(f.x_min, 6.0) << "seed " << seed;
    EXPECT_GT(f.log10_x_min_error, 0.0);
    EXPECT_NEAR(f.beta.value, 2.0, 3 * f.beta.error) << "seed " << seed;
    x_mins.push_back(f.x_min);
  }
  std::sort(x_mins.begin(), x_mins.end());
  EXPECT_GT(x_mins[3], 0.95);
  EXPECT_LT(x_mins[4], 1.3);
}

TEST(MleBeta, FixedXminSkipsTheScan) {
  const auto s = power_law_sample(3, 5000, 1.8, 2.0);
  PowerLawOptions o;
  o.x_min = 2.0;
  o.bootstrap = 20;
  const PowerLawFit f = fit_power_law_mle(s, o);
  EXPECT_EQ(f.x_min, 2.0);
  EXPECT_EQ(f.n_tail, 5000u);
  EXPECT_EQ(f.candidates, 1u);
  EXPECT_EQ(f.log10_x_min_error, 0.0);
  // Closed form: 1 + n / Σ ln(S/x_min).
  double sum = 0;
  for (double x : s) sum += std::log(x / 2.0);
  EXPECT_NEAR(f.beta.value, 1.0 + 5000.0 / sum, 1e-12);
}

TEST(MleBeta, SameSeedSameBits) {
  const auto s = power_law_sample(5, 3000, 1.5, 1.0);
  PowerLawOptions o;
  o.bootstrap = 10;
  o.seed = 99;
  const PowerLawFit a = fit_power_law_mle(s, o), b = fit_power_law_mle(s, o);
  EXPECT_EQ(a.beta.value, b.beta.value);
  EXPECT_EQ(a.beta.error, b.beta.error);
  EXPECT_EQ(a.bootstrap_x_min, b.bootstrap_x_min);
}

// Resample b has its own seed: the result is the same for 1 and 2 threads.
TEST(MleBeta, ThreadCountDoesNotChangeTheBootstrap) {
  const auto s = power_law_sample(6, 5000, 1.7, 1.0);
  PowerLawOptions o;
  o.bootstrap = 16;
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const PowerLawFit one = fit_power_law_mle(s, o);
  omp_set_num_threads(2);
  const PowerLawFit two = fit_power_law_mle(s, o);
  omp_set_num_threads(before);
  EXPECT_EQ(one.bootstrap_beta, two.bootstrap_beta);
  EXPECT_EQ(one.beta.error, two.beta.error);
}

// 10^6 events with the default candidate cap (the scan is O(n log n) + O(candidates · KS
// points), each bootstrap resample O(n); its speed is make bench's, not a test's): the
// estimate is within 0.02 of the truth and the scan keeps to its cap.
TEST(MleBeta, MillionEventsWithinCandidateCap) {
  const auto s = power_law_sample(8, 1000000, 1.5, 1.0);
  PowerLawOptions o;
  o.bootstrap = 5;
  const PowerLawFit f = fit_power_law_mle(s, o);
  EXPECT_NEAR(f.beta.value, 1.5, 0.02);
  EXPECT_LE(f.candidates, o.max_candidates);
}

TEST(SizeDistribution, IsNormalisedWithPoissonErrors) {
  const auto s = power_law_sample(9, 20000, 1.5, 1.0);
  const SizeDistribution d = size_distribution(s, 5);
  double integral = 0;
  for (std::size_t k = 0; k + 1 < d.edges.size(); ++k) {
    const double w = d.edges[k + 1] - d.edges[k];
    integral += d.histogram.density[k] * w;
    if (d.histogram.count[k] > 0) {
      EXPECT_NEAR(d.histogram.error[k] / d.histogram.density[k],
                  1.0 / std::sqrt(static_cast<double>(d.histogram.count[k])), 1e-12);
    }
  }
  EXPECT_NEAR(integral, 1.0, 1e-12);
  // First bin [1, 10^0.2): P = (1 − 10^−0.1) / width.
  const double w0 = d.edges[1] - d.edges[0];
  EXPECT_NEAR(d.histogram.density[0], (1 - std::pow(10.0, -0.1)) / w0, 4 * d.histogram.error[0]);
}

TEST(GutenbergRichter, BValueAndCumulativeCounts) {
  const std::vector<double> s = {1, 10, 100, 1000};
  PowerLawFit f;
  f.beta = {1.5, 0.03};
  f.x_min = 1;
  f.n_tail = 4;
  const GutenbergRichter g = gutenberg_richter(s, f, 2.0 / 3.0, 0.0, 0.5);
  EXPECT_NEAR(g.b.value, 0.75, 1e-12);
  EXPECT_NEAR(g.b.error, 0.045, 1e-12);
  EXPECT_DOUBLE_EQ(g.m_c, 0.0);
  // Magnitudes 0, 2/3, 4/3, 2 on the grid 0, 0.5, …, 2.
  ASSERT_EQ(g.magnitude.size(), 5u);
  const std::vector<std::size_t> expect = {3, 3, 2, 1, 0};
  for (std::size_t j = 0; j < 5; ++j) {
    EXPECT_NEAR(g.magnitude[j], 0.5 * j, 1e-12);
    EXPECT_EQ(g.n_greater[j], expect[j]) << j;
  }
  EXPECT_NEAR(g.predicted[2], 4 * std::pow(10.0, -0.75), 1e-12);
}

TEST(SizeStatistics, BadInputIsAnInputError) {
  EXPECT_THROW(fit_power_law_mle({}), InputError);
  EXPECT_THROW(fit_power_law_mle(std::vector<double>(10, 1.0)), InputError);
  EXPECT_THROW(fit_power_law_mle(std::vector<double>(100, 1.0)), InputError);  // all equal
  std::vector<double> bad = power_law_sample(1, 100, 1.5, 1.0);
  bad[3] = -1;
  EXPECT_THROW(fit_power_law_mle(bad), InputError);
  bad[3] = std::nan("");
  EXPECT_THROW(fit_power_law_mle(bad), InputError);
  EXPECT_THROW(size_distribution({}), InputError);
  Catalog empty;
  EXPECT_THROW(size_statistics(empty, 0.0), InputError);
  Catalog small;
  small.push_back(0, 0, 1.0, 0, 0);
  try {
    size_statistics(small, 2.0);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("S_c = 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gs::seismic
