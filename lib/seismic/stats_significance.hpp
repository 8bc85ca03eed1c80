// Significance measures for the ratio test and the actual-vs-shuffled comparisons.
//
//   ks_uniform(v)        one-sample Kolmogorov–Smirnov statistic D = sup|F_n(x) − x| of values
//                        in (0, 1) against the uniform law, and its asymptotic p-value.
//   ks_two_sample(a, b)  D = sup|F_a − F_b| (ties handled by stepping over equal values
//                        together), p-value with n_e = n_a n_b / (n_a + n_b).
//   Both p-values are Q_KS((sqrt(n_e) + 0.12 + 0.11/sqrt(n_e)) D) (Stephens 1970; Numerical
//   Recipes §14.3), Q_KS(λ) = 2 Σ_{j≥1} (−1)^{j−1} exp(−2 j² λ²). They assume independent
//   samples: successive ratios R_i share a tau, and a shuffled ensemble reuses the actual
//   values, so treat p as indicative (a p of 1e−30 is a clear difference, 0.03 is not).
//   chi2_two_sample(a, b) for two histograms on the same bins with totals A, B:
//   chi2 = Σ_k (sqrt(B/A) a_k − sqrt(A/B) b_k)² / (a_k + b_k) over bins with a_k + b_k > 0,
//   dof = (number of such bins) − 1 (Numerical Recipes §14.3, unequal totals); p = Q(dof/2,
//   chi2/2), the regularised upper incomplete gamma function.
// Too few values (fewer than 1 per sample, or fewer than 2 non-empty bins) throw
// gs::InputError; values outside (0, 1) in ks_uniform likewise.
#pragma once

#include <cstddef>
#include <vector>

#include "seismic/stats_common.hpp"

namespace gs::seismic {

struct KsTest {
  double d = kNaN;
  double p = kNaN;
  std::size_t n1 = 0, n2 = 0;  // n2 = 0 for the one-sample test
};

struct Chi2Test {
  double chi2 = kNaN;
  double p = kNaN;
  std::size_t dof = 0;
};

double kolmogorov_survival(double lambda);      // Q_KS(λ), in [0, 1]
double chi2_survival(double chi2, double dof);  // P(X² ≥ chi2) for dof degrees of freedom

KsTest ks_uniform(std::vector<double> v);
KsTest ks_two_sample(std::vector<double> a, std::vector<double> b);
Chi2Test chi2_two_sample(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b);

}  // namespace gs::seismic
