// Synthetic catalogs reproduce the laws they were built from.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/error.hpp"
#include "seismic/random.hpp"
#include "seismic/synth.hpp"

namespace gs::seismic {
namespace {

struct MeanSe {
  double mean, se;
};
MeanSe mean_se(const std::vector<double>& v) {
  double m = 0, m2 = 0;
  std::size_t n = 0;
  for (double x : v) {
    if (std::isnan(x)) continue;
    ++n;
    const double d = x - m;
    m += d / static_cast<double>(n);
    m2 += d * (x - m);
  }
  return {m, std::sqrt(m2 / static_cast<double>(n - 1) / static_cast<double>(n))};
}

// Continuous power-law MLE (Clauset et al. 2009, eq. 3.1) and its standard error.
MeanSe beta_mle(const std::vector<double>& s, double s_min) {
  double sum = 0;
  for (double x : s) sum += std::log(x / s_min);
  const double n = static_cast<double>(s.size()), b = 1 + n / sum;
  return {b, (b - 1) / std::sqrt(n)};
}

TEST(SynthIndependent, ReproducesBetaAndMeanRestTime) {
  IndependentParams p;
  p.n_events = 50000;
  p.size.beta = 1.5;
  p.rest.mean = 2.0;
  const Catalog c = synth_independent(p, 1);
  ASSERT_EQ(c.count(), p.n_events);
  const MeanSe b = beta_mle(c.size, p.size.s_min);
  EXPECT_NEAR(b.mean, 1.5, 4 * b.se);
  EXPECT_GE(*std::min_element(c.size.begin(), c.size.end()), p.size.s_min);
  const MeanSe tau = mean_se(c.inter_occurrence());  // point events: tau = tau_w
  EXPECT_NEAR(tau.mean, 2.0, 4 * tau.se);
}

TEST(SynthIndependent, ParetoRestTimesAndDurations) {
  IndependentParams p;
  p.n_events = 50000;
  p.size = {1.7, 1e-6, 1e-3};
  p.duration = {0.01, 1.2, 0.3};
  p.rest = {Renewal::pareto, 0.0, 2.5, 0.1};
  const Catalog c = synth_independent(p, 2);
  EXPECT_LE(*std::max_element(c.size.begin(), c.size.end()), 1e-3);
  const auto tw = c.rest_time();
  double log_sum = 0, tw_min = 1e300;
  std::size_t n = 0;
  for (double x : tw)
    if (!std::isnan(x)) {
      log_sum += std::log(x / 0.1);
      tw_min = std::min(tw_min, x);
      ++n;
    }
  EXPECT_GE(tw_min, 0.1 * (1 - 1e-12));  // events never overlap
  const double a = n / log_sum;           // Pareto exponent MLE, se a/sqrt(n)
  EXPECT_NEAR(a, 2.5, 4 * a / std::sqrt(static_cast<double>(n)));
  // E[tau] = E[T] + E[tau_w], E[T] = t0 E[(S/s_min)^(1/gamma)] e^(sigma²/2).
  const double mean_T = 0.01 * productivity_moment(p.size, 1 / 1.2) * std::exp(0.045);
  const MeanSe T = mean_se(c.duration);
  EXPECT_NEAR(T.mean, mean_T, 4 * T.se);
  const MeanSe tau = mean_se(c.inter_occurrence());
  EXPECT_NEAR(tau.mean, mean_T + mean_rest(p.rest), 4 * tau.se);
}

TEST(SynthIndependent, SameSeedSameBits) {
  IndependentParams p;
  p.duration.t0 = 1e-3;
  p.duration.sigma = 0.5;
  const Catalog a = synth_independent(p, 77), b = synth_independent(p, 77),
                d = synth_independent(p, 78);
  EXPECT_EQ(std::memcmp(a.onset.data(), b.onset.data(), a.count() * sizeof(double)), 0);
  EXPECT_EQ(a.size, b.size);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_NE(a.size, d.size);
}

EtasParams etas_params() {
  EtasParams p;
  p.mu = 1.0;
  p.t_end = 2e4;
  p.alpha = 0.2;  // E[(S/s_min)^0.2] = 0.5/0.3, and a finite variance of lambda(S)
  p.K = 0.36;     // n = 0.6
  p.c = 1e-3;
  p.p = 1.5;
  return p;
}

TEST(SynthEtas, MeanDirectOffspringIsTheBranchingRatio) {
  const EtasParams p = etas_params();
  ASSERT_NEAR(branching_ratio(p), 0.6, 1e-12);
  const EtasCatalog e = synth_etas(p, 3);
  const std::size_t N = e.catalog.count();
  ASSERT_GT(N, 30000u);
  // Drawn offspring, including those past t_end.
  std::vector<double> off(e.offspring.begin(), e.offspring.end());
  const MeanSe m = mean_se(off);
  EXPECT_NEAR(m.mean, 0.6, 4 * m.se);
  // Offspring found through the parent links, for parents in the first half (truncation of
  // the Omori tail beyond 10^4 s is (c/10^4)^(p−1) ≈ 3e-4).
  std::vector<double> kids(N, 0.0);
  for (std::size_t i = 0; i < N; ++i) {
    if (e.parent[i] < 0) continue;
    const auto q = static_cast<std::size_t>(e.parent[i]);
    ASSERT_LT(q, i);  // parents come first
    ASSERT_LE(e.catalog.onset[q], e.catalog.onset[i]);
    EXPECT_EQ(e.generation[i], e.generation[q] + 1);
    kids[q] += 1;
  }
  std::vector<double> early;
  for (std::size_t i = 0; i < N; ++i)
    if (e.catalog.onset[i] < p.t_end / 2) early.push_back(kids[i]);
  const MeanSe k = mean_se(early);
  EXPECT_NEAR(k.mean, 0.6, 4 * k.se + 0.003);
  // Stationary fraction of aftershocks is n, total rate mu/(1−n).
  std::size_t late = 0, late_triggered = 0;
  for (std::size_t i = 0; i < N; ++i)
    if (e.catalog.onset[i] >= p.t_end / 2) {
      ++late;
      late_triggered += e.parent[i] >= 0;
    }
  EXPECT_NEAR(static_cast<double>(late_triggered) / late, 0.6, 0.02);
  EXPECT_NEAR(late / (p.t_end / 2), 1.0 / 0.4, 0.15);
}

TEST(SynthEtas, OmoriDelaysAndBeta) {
  const EtasParams p = etas_params();
  const EtasCatalog e = synth_etas(p, 4);
  std::vector<double> dt;
  for (std::size_t i = 0; i < e.catalog.count(); ++i)
    if (e.parent[i] >= 0)
      dt.push_back(e.catalog.onset[i] - e.catalog.onset[static_cast<std::size_t>(e.parent[i])]);
  std::sort(dt.begin(), dt.end());
  // Median of g: c (2^(1/(p−1)) − 1) = 3c for p = 1.5; rank error ~ 1/sqrt(n).
  const double median = dt[dt.size() / 2];
  EXPECT_NEAR(median / (3 * p.c), 1.0, 0.05);
  const MeanSe b = beta_mle(e.catalog.size, p.size.s_min);
  EXPECT_NEAR(b.mean, 1.5, 4 * b.se);
  EXPECT_NO_THROW(e.catalog.validate());
}

TEST(SynthEtas, DeterministicAndRefusesSupercritical) {
  EtasParams p = etas_params();
  p.t_end = 2000;
  const EtasCatalog a = synth_etas(p, 9), b = synth_etas(p, 9);
  EXPECT_EQ(a.catalog.onset, b.catalog.onset);
  EXPECT_EQ(a.catalog.size, b.catalog.size);
  EXPECT_EQ(a.parent, b.parent);
  p.K = 0.6;  // n = 1
  EXPECT_THROW(synth_etas(p, 1), UsageError);
  p.K = 0.1;
  p.alpha = 0.5;  // = beta − 1 with no upper cutoff: E diverges
  EXPECT_THROW(synth_etas(p, 1), UsageError);
  p.size.s_max = 1e-2;  // finite cutoff: n = K·0.5/(1−r)·ln(1e4)
  EXPECT_NEAR(branching_ratio(p), 0.1 * 0.5 / (1 - 1e-2) * std::log(1e4), 1e-9);
}

TEST(SynthLaws, BadParametersAreUsageErrors) {
  IndependentParams p;
  p.size.beta = 1.0;
  EXPECT_THROW(synth_independent(p, 1), UsageError);
  p.size.beta = 1.5;
  p.rest.mean = 0;
  EXPECT_THROW(synth_independent(p, 1), UsageError);
}

}  // namespace
}  // namespace gs::seismic
