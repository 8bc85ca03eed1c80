// Logarithmic bins, histograms and bin means; definitions in binning.hpp.
#include "seismic/binning.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "seismic/float_bits.hpp"

namespace gs::seismic {

LogBins::LogBins(double lo, double hi, std::size_t n) {
  if (!(lo > 0) || !(hi > lo) || !std::isfinite(hi) || n == 0)
    throw InputError("LogBins: need 0 < lo < hi and n >= 1, got lo=" + std::to_string(lo) +
                     " hi=" + std::to_string(hi) + " n=" + std::to_string(n));
  log_lo_ = std::log(lo);
  log_step_ = (std::log(hi) - log_lo_) / static_cast<double>(n);
  edges_.resize(n + 1);
  for (std::size_t k = 0; k <= n; ++k) edges_[k] = std::exp(log_lo_ + log_step_ * k);
  edges_.front() = lo;  // exact end points
  edges_.back() = hi;
  // index(): positive doubles order like their IEEE bit patterns; kBucketsPerBin buckets per
  // bin over [lo, hi] by the top bits, first_[b] = the first edge whose bucket is >= b.
  base_ = float_bits(lo);
  const std::uint64_t range = float_bits(hi) - base_;
  const std::uint64_t buckets = kBucketsPerBin * n;
  while ((range >> shift_) >= buckets) ++shift_;
  first_.assign(static_cast<std::size_t>(range >> shift_) + 2, static_cast<std::uint32_t>(n + 1));
  std::size_t b = 0;
  for (std::size_t k = 0; k <= n; ++k) {
    const std::size_t bk = static_cast<std::size_t>((float_bits(edges_[k]) - base_) >> shift_);
    while (b <= bk) first_[b++] = static_cast<std::uint32_t>(k);
  }
}

LogBins LogBins::per_decade(double lo, double hi, std::size_t per_decade) {
  if (!(lo > 0) || !(hi > lo) || !std::isfinite(hi) || per_decade == 0)
    throw InputError("LogBins::per_decade: need 0 < lo < hi and per_decade >= 1, got lo=" +
                     std::to_string(lo) + " hi=" + std::to_string(hi));
  const double decades = std::log10(hi / lo);
  // The small tolerance keeps an exact number of decades from gaining an extra bin.
  auto n = static_cast<std::size_t>(std::ceil(decades * per_decade - 1e-9));
  if (n == 0) n = 1;
  // Rounding of pow() can leave the top edge one ulp below hi; hi must stay inside.
  const double top = std::max(hi, lo * std::pow(10.0, static_cast<double>(n) / per_decade));
  return LogBins(lo, top, n);
}

double LogBins::center(std::size_t k) const { return std::sqrt(edges_[k] * edges_[k + 1]); }

std::size_t LogBins::index(double v) const {
  if (!(v >= edges_.front()) || !(v <= edges_.back())) return npos;  // also NaN
  const std::size_t n = size();
  if (v == edges_.back()) return n - 1;
  // The edges decide: the last edge ≤ v. Edges of a lower bucket than v's are < v, those of
  // a higher one > v, so it is found from the first edge of v's bucket (no log(), never off
  // by one; usually zero or one step).
  std::size_t k = first_[static_cast<std::size_t>((float_bits(v) - base_) >> shift_)];
  while (k <= n && edges_[k] <= v) ++k;
  return k - 1;
}

Histogram log_histogram(const LogBins& bins, const std::vector<double>& v, double total) {
  if (!(total > 0)) throw InputError("log_histogram: normalising total must be positive");
  const std::size_t n = bins.size();
  Histogram h;
  h.center.resize(n);
  h.count.assign(n, 0);
  h.density.resize(n);
  h.error.resize(n);
  for (double x : v) {
    const std::size_t k = bins.index(x);
    if (k != LogBins::npos) ++h.count[k];
  }
  for (std::size_t k = 0; k < n; ++k) {
    h.center[k] = bins.center(k);
    const double norm = total * bins.width(k);
    h.density[k] = static_cast<double>(h.count[k]) / norm;
    h.error[k] = std::sqrt(static_cast<double>(h.count[k])) / norm;
  }
  return h;
}

std::vector<std::size_t> BinnedMeans::nonempty(std::size_t min_count) const {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < count.size(); ++k)
    if (count[k] >= min_count && count[k] > 0) out.push_back(k);
  return out;
}

BinMeansAccumulator::BinMeansAccumulator(const LogBins& bins) : bins_(bins) {
  const std::size_t n = bins.size();
  b_.center.resize(n);
  b_.count.assign(n, 0);
  b_.x_mean.assign(n, 0.0);
  b_.y_mean.assign(n, 0.0);
  b_.y_sem.assign(n, 0.0);
  m2_.assign(n, 0.0);
}

void BinMeansAccumulator::add(double x, double y) { add_in(bins_.index(x), x, y); }

void BinMeansAccumulator::add_in(std::size_t k, double x, double y) {
  if (k == LogBins::npos || !std::isfinite(y)) return;
  const double c = static_cast<double>(++b_.count[k]);
  b_.x_mean[k] += (x - b_.x_mean[k]) / c;
  const double d = y - b_.y_mean[k];
  b_.y_mean[k] += d / c;
  m2_[k] += d * (y - b_.y_mean[k]);
}

BinnedMeans BinMeansAccumulator::finish() const {
  const double nan = std::nan("");
  BinnedMeans b = b_;
  for (std::size_t k = 0; k < bins_.size(); ++k) {
    b.center[k] = bins_.center(k);
    const std::size_t c = b.count[k];
    if (c == 0) {
      b.x_mean[k] = b.y_mean[k] = nan;
    }
    b.y_sem[k] = c >= 2 ? std::sqrt(m2_[k] / static_cast<double>(c - 1) / static_cast<double>(c))
                        : nan;
  }
  return b;
}

BinnedMeans bin_means(const LogBins& bins, const std::vector<double>& x,
                      const std::vector<double>& y) {
  if (x.size() != y.size())
    throw InputError("bin_means: x has " + std::to_string(x.size()) + " points, y has " +
                     std::to_string(y.size()));
  BinMeansAccumulator acc(bins);
  for (std::size_t i = 0; i < x.size(); ++i) acc.add(x[i], y[i]);
  return acc.finish();
}

}  // namespace gs::seismic
