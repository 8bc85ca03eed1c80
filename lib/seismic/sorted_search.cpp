// Bucket-indexed lower_bound; see sorted_search.hpp.
#include "seismic/sorted_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace gs::seismic {
namespace {
std::uint64_t bits_of(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
constexpr std::size_t kMaxBuckets = std::size_t{1} << 18;
}  // namespace

SortedSearch::SortedSearch(const std::vector<double>& sorted) {
  if (sorted.size() < 16 || std::signbit(sorted.front()) || !(sorted.back() > sorted.front())) return;
  std::size_t buckets = 1;
  while (buckets < sorted.size() && buckets < kMaxBuckets) buckets *= 2;
  base_ = bits_of(sorted.front());
  const std::uint64_t range = bits_of(sorted.back()) - base_;
  while ((range >> shift_) >= buckets) ++shift_;
  const std::size_t n_keys = static_cast<std::size_t>(range >> shift_) + 1;
  start_.assign(n_keys + 1, sorted.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const std::size_t ki = key(sorted[i]);
    while (k <= ki) start_[k++] = i;
  }
}

std::size_t SortedSearch::key(double v) const { return static_cast<std::size_t>((bits_of(v) - base_) >> shift_); }

std::size_t SortedSearch::lower_bound(const std::vector<double>& a, double v) const {
  if (start_.empty()) return static_cast<std::size_t>(std::lower_bound(a.begin(), a.end(), v) - a.begin());
  if (!(v > a.front())) return 0;  // v ≤ front, or NaN (std::lower_bound gives begin for both)
  if (v > a.back()) return a.size();
  const std::size_t k = key(v);
  const auto lo = a.begin() + static_cast<long>(start_[k]), hi = a.begin() + static_cast<long>(start_[k + 1]);
  return static_cast<std::size_t>(std::lower_bound(lo, hi, v) - a.begin());
}

}  // namespace gs::seismic
