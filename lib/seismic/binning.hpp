// Logarithmic binning. SHARED HELPER: spectrum (PSD binning), stats (P(S), T vs S, P(tau),
// productivity, Omori rates) all use these; do not duplicate them elsewhere.
//
// LogBins: edges e_k = lo·r^k, k = 0..n, r = (hi/lo)^(1/n); bin k is [e_k, e_{k+1}) except
// the last, which is closed [e_{n−1}, e_n] so that hi itself is counted. Bin centre is the
// geometric mean sqrt(e_k e_{k+1}). Values outside [lo, hi] (and non-positive or NaN values)
// fall in no bin: index() returns npos.
//
// log_histogram(bins, v, total): counts per bin and the normalised density
//   p_k = c_k / (total · (e_{k+1} − e_k)),   error  sqrt(c_k) / (total · width_k)
// (Poisson error on the count). `total` is the normalising count, normally v.size() (then
// Σ p_k width_k = fraction of values inside [lo, hi]); pass another total to normalise by
// a larger population.
//
// bin_means(bins, x, y): for each bin of x, the count, the mean of x, the mean of y and the
// standard error of that mean, sd(y)/sqrt(c) with the n−1 sample sd (NaN when c < 2).
// Empty bins are kept (count 0, means NaN) so indices line up with the bins; use
// nonempty() or check count before plotting/fitting.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace gs::seismic {

class LogBins {
 public:
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  // n bins between lo and hi (0 < lo < hi, n ≥ 1); throws gs::InputError otherwise.
  LogBins(double lo, double hi, std::size_t n);
  // Bins per decade, covering [lo, hi] with a whole number of bins of exactly
  // 1/per_decade decades starting at lo (the last edge is ≥ hi).
  static LogBins per_decade(double lo, double hi, std::size_t per_decade);

  std::size_t size() const { return edges_.size() - 1; }
  const std::vector<double>& edges() const { return edges_; }
  double lower(std::size_t k) const { return edges_[k]; }
  double upper(std::size_t k) const { return edges_[k + 1]; }
  double width(std::size_t k) const { return edges_[k + 1] - edges_[k]; }
  double center(std::size_t k) const;  // geometric mean of the edges
  std::size_t index(double v) const;   // bin of v, or npos
  // index(v) for values met in non-decreasing order (the delays of one mainshock's
  // aftershocks): `cursor` (0 before the first value) counts edges known to be ≤ v and only
  // moves up, so a run costs O(values + bins) comparisons; its first value (and a smaller
  // value than the last) is placed by index(). The same result as index(v) for any order.
  std::size_t index_upward(double v, std::size_t& cursor) const {
    if (!(v >= edges_.front()) || !(v <= edges_.back())) return npos;  // also NaN
    const std::size_t n = size();
    if (v == edges_.back()) return n - 1;
    if (cursor == 0 || !(edges_[cursor - 1] <= v)) {
      // A run's first value (or a smaller one): index()'s bucket look-up, not a walk up
      // from the lowest edge, which cost ~half the bins per mainshock.
      const std::size_t k = index(v);
      cursor = k + 1;
      return k;
    }
    while (cursor <= n && edges_[cursor] <= v) ++cursor;
    return cursor - 1;  // the last edge ≤ v (front ≤ v < back: 0 ≤ cursor − 1 < n)
  }

 private:
  static constexpr std::uint64_t kBucketsPerBin = 8;
  std::vector<double> edges_;
  double log_lo_ = 0, log_step_ = 0;
  std::uint64_t base_ = 0;             // bit pattern of lo
  unsigned shift_ = 0;                 // bucket = (bits(v) − base_) >> shift_
  std::vector<std::uint32_t> first_;   // per bucket: first edge in it or above
};

struct Histogram {
  std::vector<double> center;   // geometric bin centre
  std::vector<std::size_t> count;
  std::vector<double> density;  // c / (total · width)
  std::vector<double> error;    // sqrt(c) / (total · width)
};

Histogram log_histogram(const LogBins& bins, const std::vector<double>& v, double total);
inline Histogram log_histogram(const LogBins& bins, const std::vector<double>& v) {
  return log_histogram(bins, v, static_cast<double>(v.size()));
}

struct BinnedMeans {
  std::vector<double> center;  // geometric bin centre
  std::vector<std::size_t> count;
  std::vector<double> x_mean;  // mean of x in the bin
  std::vector<double> y_mean;
  std::vector<double> y_sem;   // standard error of y_mean

  // Indices of bins with at least min_count entries (sem finite needs min_count ≥ 2).
  std::vector<std::size_t> nonempty(std::size_t min_count = 1) const;
};

BinnedMeans bin_means(const LogBins& bins, const std::vector<double>& x,
                      const std::vector<double>& y);

// bin_means one point at a time (what bin_means runs): points added in the same order give
// the same bits, however they are split into batches.
class BinMeansAccumulator {
 public:
  explicit BinMeansAccumulator(const LogBins& bins);
  void add(double x, double y);
  // add(x, y) with k = the bins' index(x), found once by a caller with several accumulators
  // on the same bins.
  void add_in(std::size_t k, double x, double y);
  BinnedMeans finish() const;

 private:
  LogBins bins_;
  BinnedMeans b_;
  std::vector<double> m2_;  // Welford: running sum of squared deviations of y
};

}  // namespace gs::seismic
