// Event selection by S_c, duration–size scaling and the rescaled inter-event distributions.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "seismic/interevent.hpp"
#include "seismic/stats_select.hpp"
#include "stats_synthetic.hpp"

namespace gs::seismic {
namespace {

// Two replicas; S_c = 1.5 keeps rows 0, 2, 3 of replica 0 and rows 5, 6 of replica 1.
Catalog two_replicas() {
  Catalog c;
  c.push_back(0.0, 0.5, 2.0, 0, 0);
  c.push_back(1.0, 0.2, 1.0, 0, 0);
  c.push_back(2.0, 0.3, 3.0, 0, 0);
  c.push_back(4.0, 0.1, 2.5, 0, 0);
  c.push_back(0.0, 0.1, 1.0, 0, 1);
  c.push_back(1.0, 0.4, 5.0, 0, 1);
  c.push_back(3.0, 0.2, 2.0, 0, 1);
  return c;
}

TEST(SelectEvents, RederivesIntervalsAmongSelectedEventsWithinReplicas) {
  const Selection s = select_events(two_replicas(), 1.5);
  ASSERT_EQ(s.count(), 5u);
  EXPECT_EQ(s.row, (std::vector<std::size_t>{0, 2, 3, 5, 6}));
  EXPECT_TRUE(std::isnan(s.tau[0]));
  EXPECT_DOUBLE_EQ(s.tau[1], 2.0);    // 2 − 0: the unselected row 1 is skipped
  EXPECT_DOUBLE_EQ(s.tau_w[1], 1.5);  // 2 − (0 + 0.5)
  EXPECT_DOUBLE_EQ(s.tau[2], 2.0);
  EXPECT_DOUBLE_EQ(s.tau_w[2], 1.7);
  EXPECT_TRUE(std::isnan(s.tau[3]));  // replica seam: nothing paired across it
  EXPECT_TRUE(std::isnan(s.tau_w[3]));
  EXPECT_DOUBLE_EQ(s.tau[4], 2.0);
  EXPECT_DOUBLE_EQ(s.tau_w[4], 1.6);
}

TEST(SelectEvents, AllEventsReproduceTheCatalogIntervals) {
  const Catalog c = two_replicas();
  const Selection s = select_events(c, 0.0);
  const auto tau = c.inter_occurrence(), tw = c.rest_time();
  for (std::size_t i = 0; i < c.count(); ++i) {
    if (std::isnan(tau[i])) {
      EXPECT_TRUE(std::isnan(s.tau[i]));
      continue;
    }
    EXPECT_DOUBLE_EQ(s.tau[i], tau[i]);
    EXPECT_NEAR(s.tau_w[i], tw[i], 1e-12);
  }
}

TEST(SelectEvents, BadInputIsAnInputError) {
  EXPECT_THROW(select_events(Catalog{}, 0.0), InputError);
  EXPECT_THROW(select_events(two_replicas(), 10.0), InputError);
  EXPECT_THROW(select_events(two_replicas(), std::nan("")), InputError);
  Catalog bad = two_replicas();
  bad.size[2] = std::nan("");
  EXPECT_THROW(select_events(bad, 0.0), InputError);
  Catalog zero = two_replicas();
  zero.size[1] = 0.0;
  EXPECT_THROW(select_events(zero, -1.0), InputError);
  EXPECT_NO_THROW(select_events(zero, 0.0));
}

// T = S^(1/gamma) · lognormal scatter: the bin means follow S^(1/gamma) up to the constant
// E[e^(sigma z)], so the fitted gamma is the true one.
TEST(DurationVsSize, RecoversGamma) {
  Rng rng(21);
  Catalog c;
  double t = 0;
  for (int i = 0; i < 20000; ++i) {
    const double s = testing::power_law(rng, 1.5, 1.0);
    const double T = std::pow(s, 1.0 / 1.2) * std::exp(0.3 * rng.normal());
    c.push_back(t, T, s, 0, 0);
    t += T + 1.0;
  }
  DurationOptions o;
  o.fit_lo = 1;
  o.fit_hi = 1e4;
  const DurationScaling d = duration_vs_size(c, 0.0, o);
  EXPECT_NEAR(d.gamma.value, 1.2, 3 * d.gamma.error);
  EXPECT_LT(d.gamma.error, 0.02);
  EXPECT_GE(d.fit.used_lo, 1.0);
  EXPECT_LE(d.fit.used_hi, 1e4);
  EXPECT_EQ(d.fit.lo, 1.0);
  EXPECT_EQ(d.fit.hi, 1e4);
  EXPECT_GE(d.fit.points, 10u);
}

// Poisson events: tau/τ̄ is Exp(1), so τ̄·P(τ) = e^−u in every bin (within errors).
TEST(RescaledDistribution, PoissonIsExponential) {
  const Catalog c = testing::poisson_catalog(5, 50000, 3.0, 1.5, 1.0, 4);
  const std::vector<IntereventStatistics> st = interevent_statistics(c, {0.0, 4.0});
  ASSERT_EQ(st.size(), 2u);
  for (const IntereventStatistics& s : st) {
    const RescaledDistribution& r = s.tau;
    EXPECT_EQ(r.n, s.events - 4);  // one interval less per replica
    for (std::size_t k = 0; k + 1 < r.edges.size(); ++k) {
      if (r.histogram.count[k] < 30) continue;
      const double lo = r.edges[k], hi = r.edges[k + 1];
      const double expect = (std::exp(-lo) - std::exp(-hi)) / (hi - lo);
      EXPECT_NEAR(r.histogram.density[k], expect, 4 * r.histogram.error[k]) << "u " << lo;
    }
  }
  // Thresholding a Poisson process thins it: still Poisson, rate × P(S > S_c).
  EXPECT_NEAR(st[1].tau.mean, 1.0 / (3.0 * 0.5), 0.05);
}

// Pareto rest times P(tau_w) ∝ tau_w^−(1+a): the fitted exponent is 1 + a.
TEST(RescaledDistribution, FitsPowerLawExponentOverGivenRange) {
  Rng rng(8);
  std::vector<double> tw;
  for (int i = 0; i < 50000; ++i) tw.push_back(std::pow(rng.uniform_pos(), -1.0 / 0.1));
  RescaledOptions o;
  double mean = 0;
  for (double v : tw) mean += v;
  mean /= static_cast<double>(tw.size());
  o.fit_lo = 2.0 / mean;  // above the cut-off x_m = 1
  o.fit_hi = 1e4 / mean;
  const RescaledDistribution r = rescaled_distribution(tw, o);
  EXPECT_NEAR(r.exponent.value, 1.1, 3 * r.exponent.error);
  EXPECT_LT(r.exponent.error, 0.03);
  EXPECT_EQ(r.fit.lo, o.fit_lo);
  EXPECT_GE(r.fit.used_lo, o.fit_lo);
}

TEST(RescaledDistribution, CountsNonPositiveValuesAndRejectsTooFew) {
  const RescaledDistribution r = rescaled_distribution({0.0, 1.0, 2.0, 3.0, 0.0, 5.0, 9.0});
  EXPECT_EQ(r.n_nonpositive, 2u);
  EXPECT_EQ(r.n, 5u);
  EXPECT_DOUBLE_EQ(r.mean, 4.0);
  EXPECT_THROW(rescaled_distribution({0.0, 1.0}), InputError);
  EXPECT_THROW(interevent_statistics(two_replicas(), {4.0}), InputError);
  EXPECT_THROW(interevent_statistics(two_replicas(), {}), InputError);
  EXPECT_THROW(duration_vs_size(Catalog{}, 0.0), InputError);
}

}  // namespace
}  // namespace gs::seismic
