// The distribution of the power samples Udot_k of a series, streamed, so that a user can see
// where the quiet floor lies before choosing Udot_c (paper, "Avalanche Statistics": "a noise
// floor Udot_c ≃ 1e-6 that is intermittently interrupted by ... avalanches").
//
// Samples are counted, not time-weighted (gs-shear samples uniformly). Positive samples go
// into LogBins::per_decade(kLowest, kHighest, kPerDecade); samples ≤ 0 (the slider moving
// against the force) are counted apart, and samples outside [kLowest, kHighest] are clamped
// into the end bins. quantile(q) is the lower q-quantile, the smallest x with
// #{Udot_k ≤ x} ≥ q·n, reported as the geometric centre of its bin: within a factor
// 10^(0.5/kPerDecade) (1.2 %) of the exact sample quantile; 0 when it falls among the
// non-positive samples. Same counts however the series is chunked.
#pragma once

#include <cstdint>
#include <vector>

#include "seismic/binning.hpp"

namespace gs::seismic {

class PowerDistribution {
 public:
  static constexpr double kLowest = 1e-30;   // W
  static constexpr double kHighest = 1e10;   // W
  static constexpr std::size_t kPerDecade = 100;

  PowerDistribution();

  void add(const double* udot, std::size_t n);  // non-finite samples are the caller's error
  void merge(const PowerDistribution& other);

  std::uint64_t samples() const { return samples_; }
  std::uint64_t non_positive() const { return non_positive_; }
  // q in [0, 1]; NaN when no sample was added. Throws gs::UsageError for q outside [0, 1].
  double quantile(double q) const;
  // Fraction of the samples above x (whole bins: those whose centre lies above x), i.e. of the
  // time for a uniformly sampled series; NaN when no sample was added.
  double fraction_above(double x) const;

 private:
  LogBins bins_;
  std::vector<std::uint64_t> counts_;
  std::uint64_t samples_ = 0, non_positive_ = 0;
};

}  // namespace gs::seismic
