// Duration–size scaling and the inter-occurrence / rest-time distributions (paper,
// "Avalanche Statistics" and "Avalanche Inter-occurrence Time and Slider Rest Time
// Statistics"). Events are those with S > S_c, times re-derived among them (stats_select.hpp).
//
// duration_vs_size: bin means T̄ of the duration over log bins of S (bins_per_decade from
// the smallest selected size) with standard errors sd/sqrt(c) (bin_means of binning.hpp);
// the fit T̄ ∝ S^(1/gamma) is weighted least squares of log10 T̄ on log10 S̄, the bin's mean
// size x_mean (not its geometric centre: in a bin of a steep P(S) the events crowd the lower
// edge, and the centre biases gamma, 1.292 for 1.3 at beta 1.6), over the bins with S̄ in
// [fit_lo, fit_hi] and at least min_count events (fit_exponent of stats_common.hpp);
// gamma = 1/slope, error slope_error/slope² (first-order propagation).
//
// rescaled_distribution(values): u = v / v̄ with v̄ the mean over the positive values; the
// density v̄·P(v) = P(u), log-binned in u (bins_per_decade from the smallest u) and
// normalised by the number of positive values, errors Poisson per bin. Non-positive values
// (a rest time can be 0 when events touch) cannot sit on a log axis: they are counted in
// n_nonpositive and left out (also of v̄). The power law P(u) ∝ u^−exponent is fitted over u
// in [fit_lo, fit_hi] on bins with at least min_count values, weighted by the Poisson errors;
// the fit's slope is −exponent.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "seismic/binning.hpp"
#include "seismic/catalog.hpp"
#include "seismic/stats_common.hpp"

namespace gs::seismic {

struct DurationOptions {
  std::size_t bins_per_decade = 5;
  double fit_lo = 0, fit_hi = kInf;  // range of S
  std::size_t min_count = 2;
};

struct DurationScaling {
  double s_c = 0;
  BinnedMeans bins;  // x = S, y = T
  ExponentFit fit;   // slope = 1/gamma
  Estimate gamma;
};

DurationScaling duration_vs_size(const Catalog& catalog, double s_c,
                                 const DurationOptions& options = {});

struct RescaledOptions {
  std::size_t bins_per_decade = 5;
  double fit_lo = 0, fit_hi = kInf;  // range of u = v / v̄
  std::size_t min_count = 1;
};

struct RescaledDistribution {
  double mean = kNaN;  // v̄
  std::size_t n = 0, n_nonpositive = 0;
  std::vector<double> edges;  // in u
  Histogram histogram;        // center = u, density = v̄ P(v)
  ExponentFit fit;            // slope = −exponent
  Estimate exponent;
};

RescaledDistribution rescaled_distribution(const std::vector<double>& values,
                                           const RescaledOptions& options = {});

// rescaled_distribution over values that arrive in batches (one per ensemble member), in two
// passes over the same batches in the same order: add() gathers the mean and range, bin()
// the histogram after start_binning(). Same values in the same order, same bits as
// rescaled_distribution (which runs this with one batch); memory O(bins).
class RescaledAccumulator {
 public:
  explicit RescaledAccumulator(const RescaledOptions& options);
  void add(const std::vector<double>& values);  // pass 1
  void start_binning();                         // throws for fewer than 2 positive values
  void bin(const std::vector<double>& values);  // pass 2
  RescaledDistribution finish() const;          // the fit; throws as fit_exponent does

 private:
  RescaledOptions o_;
  double sum_ = 0, lo_ = kInf, hi_ = 0, mean_ = kNaN;
  std::size_t n_ = 0, nonpositive_ = 0;
  std::optional<LogBins> bins_;
  std::vector<std::size_t> count_;
};

struct IntereventStatistics {
  double s_c = 0;
  std::size_t events = 0;
  RescaledDistribution tau, tau_w;
};

// One entry per threshold. Throws gs::InputError if a threshold leaves fewer than 3 events
// (2 intervals) or a fit range holds fewer than 2 usable bins.
std::vector<IntereventStatistics> interevent_statistics(const Catalog& catalog,
                                                        const std::vector<double>& s_c,
                                                        const RescaledOptions& options = {});

}  // namespace gs::seismic
