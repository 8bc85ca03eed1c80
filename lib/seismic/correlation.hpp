// Cross-correlation of avalanche size and the following rest time (paper, "Correlation
// Analysis", after Mäkinen et al. 2015):
//   c(n) = < x̂_k ŷ_{k+1+n} >_k,   x = log10 S,  y = log10 tau_w,  n = −N..N,
// over the events with S > S_c; x̂ = (x − x̄)/sd(x), ŷ likewise, with means and (population)
// standard deviations over all selected events that have the value (y needs tau_w > 0).
// y_k is the rest time *before* selected event k (tau_w,k of stats_select.hpp), so c(0)
// pairs a size with the rest time that follows it. The average runs over pairs (k, k+1+n)
// of the same replica where both values exist; pairs never cross a replica seam.
// error(n) = sd of the products / sqrt(pairs), from the product samples; it assumes the
// products are independent (for iid x, y it is ≈ 1/sqrt(pairs), the familiar noise floor).
//
// Shuffled ensemble: c(n) of every member; shuffled_mean and shuffled_sd per lag are their
// mean and sample sd (the null model's noise floor). Rest times ≤ 0 (touching or overlapping
// events) have no logarithm and are left out: n_nonpositive counts them.
// Throws gs::InputError for max_lag < 0, or when a lag has fewer than 2 pairs, or x or y has
// zero variance.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "seismic/binning.hpp"
#include "seismic/catalog.hpp"
#include "seismic/stats_select.hpp"

namespace gs::seismic {

struct CrossCorrelation {
  double s_c = 0;
  std::vector<int> lag;  // n = −N..N
  std::vector<double> c, error;
  std::vector<std::size_t> pairs;
  std::size_t n_nonpositive = 0;
  std::size_t members = 0;
  std::vector<double> shuffled_mean, shuffled_sd;
};

CrossCorrelation cross_correlation(const Catalog& catalog, double s_c, int max_lag,
                                   const std::vector<Catalog>& shuffled = {});

// The scatter of the paper's fig. crltnFunction a), binned (its "binning average"): for
// consecutive selected events k, k+1 (S > S_c, same replica) the rest time tau_w,k+1 that
// follows event k, against its size S_k, averaged on a log scale over log bins of S
// (bins_per_decade from the smallest selected size): per bin the mean of log10 tau_w,k+1 and
// its standard error (bin_means of binning.hpp; the geometric mean is 10^mean). Pairs with
// tau_w,k+1 <= 0 (touching events) have no logarithm and are left out. Throws InputError
// for fewer than 2 pairs.
struct SizeRestBinned {
  double s_c = 0;
  BinnedMeans bins;  // x = S_k [J], y = log10(tau_w,k+1 / 1 s)
  std::size_t pairs = 0;
};
SizeRestBinned rest_after_size(const Catalog& catalog, double s_c, std::size_t bins_per_decade);

// cross_correlation against an ensemble streamed member by member (each member's selection
// with S > S_c, in member order): the same sums in the same order, so the same bits; the
// first error (the actual catalog's, else the first failing member's) is thrown by finish().
class CorrelationStream {
 public:
  CorrelationStream(const Catalog& catalog, double s_c, int max_lag);
  void add(const Selection& member);
  void member_error(const std::string& what);
  CrossCorrelation finish() const;

 private:
  int max_lag_;
  std::string error_;
  CrossCorrelation cc_;
  std::vector<double> sum_, sum2_;
};

}  // namespace gs::seismic
