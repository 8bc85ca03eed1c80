#include "seismic/power_distribution.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace gs::seismic {

PowerDistribution::PowerDistribution()
    : bins_(LogBins::per_decade(kLowest, kHighest, kPerDecade)), counts_(bins_.size(), 0) {}

void PowerDistribution::add(const double* udot, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    const double p = udot[k];
    if (!(p > 0)) {
      ++non_positive_;
    } else if (p < kLowest) {
      ++counts_.front();
    } else if (p > kHighest) {
      ++counts_.back();
    } else {
      ++counts_[bins_.index(p)];
    }
  }
  samples_ += n;
}

void PowerDistribution::merge(const PowerDistribution& other) {
  for (std::size_t k = 0; k < counts_.size(); ++k) counts_[k] += other.counts_[k];
  samples_ += other.samples_;
  non_positive_ += other.non_positive_;
}

double PowerDistribution::quantile(double q) const {
  if (!(q >= 0 && q <= 1)) throw UsageError("power quantile must be in [0, 1]");
  if (samples_ == 0) return std::numeric_limits<double>::quiet_NaN();
  // Rank of the lower q-quantile, 1-based: the smallest r with r ≥ q·n.
  const auto rank = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(q * samples_)));
  if (rank <= non_positive_) return 0.0;
  std::uint64_t seen = non_positive_;
  for (std::size_t k = 0; k < counts_.size(); ++k) {
    seen += counts_[k];
    if (seen >= rank) return bins_.center(k);
  }
  return bins_.center(counts_.size() - 1);
}

double PowerDistribution::fraction_above(double x) const {
  if (samples_ == 0) return std::numeric_limits<double>::quiet_NaN();
  std::uint64_t above = 0;
  for (std::size_t k = 0; k < counts_.size(); ++k) {
    if (bins_.center(k) > x) above += counts_[k];
  }
  return static_cast<double>(above) / static_cast<double>(samples_);
}

}  // namespace gs::seismic
