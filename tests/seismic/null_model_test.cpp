// End to end on synthetic catalogs: the shuffle null model sees no correlation in
// independent events and a clear one in ETAS (large events are followed by short rest
// times). The statistic is the paper's c(0) = <x̂_i ŷ_{i+1}>, x = log10 S, y = log10 tau_w,
// computed here directly so this test depends only on synth and shuffle.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "seismic/shuffle.hpp"
#include "seismic/synth.hpp"

namespace gs::seismic {
namespace {

double c0(const Catalog& c) {
  const auto tw = c.rest_time();
  std::vector<double> x, y;
  for (std::size_t i = 0; i + 1 < c.count(); ++i)
    if (!std::isnan(tw[i + 1]) && tw[i + 1] > 0) {
      x.push_back(std::log10(c.size[i]));
      y.push_back(std::log10(tw[i + 1]));
    }
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i] / n;
    my += y[i] / n;
  }
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxy / std::sqrt(sxx * syy);
}

// z-score of the actual c(0) against a shuffled ensemble of 20.
double z_against_shuffles(const Catalog& c) {
  std::vector<double> v;
  shuffle_ensemble(c, 2024, 20, [&v](std::size_t, const Catalog& s) { v.push_back(c0(s)); });
  double m = 0, s2 = 0;
  for (double x : v) m += x / v.size();
  for (double x : v) s2 += (x - m) * (x - m) / (v.size() - 1);
  return (c0(c) - m) / std::sqrt(s2);
}

TEST(NullModel, IndependentEventsLookLikeTheirShuffles) {
  IndependentParams p;
  p.n_events = 20000;
  p.duration = {1e-3, 1.2, 0.3};
  p.size.s_max = 1e-2;
  const Catalog c = synth_independent(p, 10);
  EXPECT_LT(std::abs(z_against_shuffles(c)), 4.0);
}

TEST(NullModel, EtasDiffersClearlyFromItsShuffles) {
  EtasParams p;
  p.mu = 1.0;
  p.t_end = 1e4;
  p.alpha = 0.4;
  p.K = 0.12;  // n = 0.12 · 0.5/0.1 = 0.6
  p.c = 1e-3;
  p.p = 1.3;
  const Catalog c = synth_etas(p, 11).catalog;
  const double z = z_against_shuffles(c);
  EXPECT_LT(c0(c), -0.05);
  EXPECT_LT(z, -5.0);
}

}  // namespace
}  // namespace gs::seismic
