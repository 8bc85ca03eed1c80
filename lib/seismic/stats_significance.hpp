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

#include "seismic/sorted_search.hpp"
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

// ks_two_sample(a, b) with b arriving in batches and never held: b's empirical CDF is only
// needed just at and just below each distinct value of a (between two values of a, F_a is
// constant and F_b monotone, so |F_a − F_b| peaks at an end), so b is counted into the gaps
// and ties of the sorted a. Same D and p, bit for bit; memory O(size of a).
class KsTwoSampleAccumulator {
 public:
  explicit KsTwoSampleAccumulator(std::vector<double> a);
  void add(const std::vector<double>& b);
  KsTest finish() const;  // throws like ks_two_sample for an empty sample

 private:
  std::vector<double> a_;                  // distinct values of a, ascending
  SortedSearch search_;                    // lower_bound in a_
  std::vector<std::size_t> a_le_;          // #a <= a_[j]
  std::vector<std::size_t> below_, equal_;  // #b in (a_[j−1], a_[j]), #b == a_[j]; below_ has
                                            // one more entry: #b > a_.back()
  std::size_t na_ = 0, nb_ = 0;
};

// ks_uniform of a sample arriving in batches, exactly, in two passes over the same batches:
// count() in pass 1 histograms the values on 2^18 equal bins of (0, 1) (v·2^18 is exact);
// bounds on D per bin leave only the few bins that can hold the supremum, whose values
// collect() keeps in pass 2; finish() evaluates D there as ks_uniform does. Same D and p,
// bit for bit; memory 2 MB plus the candidate bins' values.
class KsUniformAccumulator {
 public:
  KsUniformAccumulator();
  void count(const std::vector<double>& v);  // values in (0, 1); others throw
  std::size_t size() const { return n_; }
  void start_collecting();
  void collect(const std::vector<double>& v);
  KsTest finish() const;  // throws like ks_uniform for no values

 private:
  std::vector<std::size_t> count_;
  std::vector<std::size_t> before_;      // values in lower bins, for candidate bins
  std::vector<long> slot_;               // bin -> index into kept_, or −1
  std::vector<std::vector<double>> kept_;
  std::vector<std::size_t> kept_bin_;
  std::size_t n_ = 0;
};

}  // namespace gs::seismic
