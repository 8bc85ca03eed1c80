// std::lower_bound on a sorted vector of doubles, with a bucket index in front of it.
//
// gs-stats looks up ~10^6 values per ensemble member in ~10^6 sorted values (the pooled
// sizes' CDF, the actual ratios of the KS test); a plain binary search misses the cache at
// nearly every step. For values ≥ 0 the IEEE bit pattern orders like the value, so its top
// bits (key) cut the range into up to 2^18 buckets: start[k] = first position whose key is
// ≥ k. Every value of a lower bucket is < v and every value of a higher one > v, so
// std::lower_bound within v's bucket gives exactly the position std::lower_bound on the
// whole vector gives (NaN included: 0), with one or two cache misses. A vector with a
// negative (or −0.0) first value gets no index: plain std::lower_bound.
//
// lower_bound must be given the vector the index was built on, unchanged. Memory: 8 bytes per bucket,
// buckets = the power of 2 ≥ the vector's size, at most 2^18 (2 MB).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gs::seismic {

// std::sort(v.begin(), v.end()), the same result bit for bit, by an LSD radix sort of the
// IEEE bit patterns when every value is ≥ +0 and not NaN (their patterns order like the
// values, and equal values have equal patterns; about 5x faster than std::sort at 10^6);
// std::sort itself otherwise (negative values, −0.0, NaN) or for short vectors.
void sort_ascending(std::vector<double>& v);

// For every i, #{j : v[j] < v[i]} (== lower_bound of v[i] in v sorted), and v sorted (as
// sort_ascending) in `sorted`: one radix argsort where a sort and then a search of every value
// would sort twice.
std::vector<std::size_t> ranks_below(const std::vector<double>& v, std::vector<double>& sorted);

class SortedSearch {
 public:
  SortedSearch() = default;
  explicit SortedSearch(const std::vector<double>& sorted);
  // == std::lower_bound(sorted.begin(), sorted.end(), v) − sorted.begin()
  std::size_t lower_bound(const std::vector<double>& sorted, double v) const;
  // lower_bound(sorted, v) of every v of values, in their order. Values all ≥ +0 and not NaN
  // are visited in ascending order (a radix sort of their bit patterns with their indices)
  // and merged with `sorted`: no search per value (~3x faster at 10^6 random values);
  // others are searched one by one.
  std::vector<std::size_t> lower_bounds(const std::vector<double>& sorted, const std::vector<double>& values) const;
  // of[lower_bound(sorted, v)] for every v of values (npos where that position has no entry of
  // `of`): a table lookup per value done in the ascending visit, where its reads are in order.
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  std::vector<std::size_t> lower_bounds(const std::vector<double>& sorted, const std::vector<double>& values,
                                        const std::vector<std::size_t>& of) const;

 private:
  std::size_t key(double v) const;
  std::uint64_t base_ = 0;
  unsigned shift_ = 0;
  std::vector<std::size_t> start_;  // size buckets + 1; empty: no index
};

}  // namespace gs::seismic
