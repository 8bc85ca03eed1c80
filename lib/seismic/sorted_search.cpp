// Bucket-indexed lower_bound; see sorted_search.hpp.
#include "seismic/sorted_search.hpp"
#include "seismic/float_bits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace gs::seismic {
namespace {
constexpr std::size_t kMaxBuckets = std::size_t{1} << 18;
constexpr unsigned kRadixBits = 11;  // 6 passes cover 64 bits; 2^11 counters stay in L1
constexpr std::size_t kRadix = std::size_t{1} << kRadixBits;
constexpr std::size_t kRadixPasses = (64 + kRadixBits - 1) / kRadixBits;
constexpr std::size_t kRadixMin = 4096;  // below this std::sort is as fast

// Every pass's digit counts, pass after pass (kRadix counters each), in one sweep of the keys.
std::vector<std::size_t> digit_counts(const std::vector<std::uint64_t>& keys) {
  std::vector<std::size_t> count(kRadixPasses * kRadix, 0);
  for (const std::uint64_t u : keys)
    for (std::size_t p = 0; p < kRadixPasses; ++p) ++count[p * kRadix + ((u >> (p * kRadixBits)) & (kRadix - 1))];
  return count;
}

// One pass's counts become each digit's first position in the pass's output. False where
// one digit holds all n keys: that pass would keep the order, so it is skipped.
bool to_offsets(std::size_t* c, std::size_t n) {
  if (std::any_of(c, c + kRadix, [n](std::size_t x) { return x == n; })) return false;
  std::size_t sum = 0;
  for (std::size_t d = 0; d < kRadix; ++d) {
    const std::size_t here = c[d];
    c[d] = sum;
    sum += here;
  }
  return true;
}
}  // namespace

void sort_ascending(std::vector<double>& v) {
  const std::size_t n = v.size();
  const bool plain = std::all_of(v.begin(), v.end(), [](double x) { return !std::signbit(x) && !std::isnan(x); });
  if (n < kRadixMin || !plain) {
    std::sort(v.begin(), v.end());
    return;
  }
  std::vector<std::uint64_t> a(n), b(n);
  std::memcpy(a.data(), v.data(), n * sizeof(double));
  std::vector<std::size_t> count = digit_counts(a);
  for (std::size_t p = 0; p < kRadixPasses; ++p) {
    std::size_t* c = count.data() + p * kRadix;
    if (!to_offsets(c, n)) continue;
    const unsigned shift = static_cast<unsigned>(p * kRadixBits);
    for (const std::uint64_t u : a) b[c[(u >> shift) & (kRadix - 1)]++] = u;
    a.swap(b);
  }
  std::memcpy(v.data(), a.data(), n * sizeof(double));
}

SortedSearch::SortedSearch(const std::vector<double>& sorted) {
  if (sorted.size() < 16 || std::signbit(sorted.front()) || !(sorted.back() > sorted.front())) return;
  std::size_t buckets = 1;
  while (buckets < sorted.size() && buckets < kMaxBuckets) buckets *= 2;
  base_ = float_bits(sorted.front());
  const std::uint64_t range = float_bits(sorted.back()) - base_;
  while ((range >> shift_) >= buckets) ++shift_;
  const std::size_t n_keys = static_cast<std::size_t>(range >> shift_) + 1;
  start_.assign(n_keys + 1, sorted.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const std::size_t ki = key(sorted[i]);
    while (k <= ki) start_[k++] = i;
  }
}

std::size_t SortedSearch::key(double v) const { return static_cast<std::size_t>((float_bits(v) - base_) >> shift_); }

namespace {
bool radix_sortable(const std::vector<double>& v) {
  return v.size() >= kRadixMin && v.size() <= UINT32_MAX &&
         std::all_of(v.begin(), v.end(), [](double x) { return !std::signbit(x) && !std::isnan(x); });
}

// LSD radix sort of (bit pattern, index) pairs, as sort_ascending: key = the sorted bit
// patterns, idx = where each came from (stable: equal values keep their order).
void radix_argsort(const std::vector<double>& v, std::vector<std::uint64_t>& key, std::vector<std::uint32_t>& idx) {
  const std::size_t n = v.size();
  key.resize(n);
  idx.resize(n);
  std::vector<std::uint64_t> key2(n);
  std::vector<std::uint32_t> idx2(n);
  std::memcpy(key.data(), v.data(), n * sizeof(double));
  for (std::size_t i = 0; i < n; ++i) idx[i] = static_cast<std::uint32_t>(i);
  std::vector<std::size_t> count = digit_counts(key);
  for (std::size_t p = 0; p < kRadixPasses; ++p) {
    std::size_t* c = count.data() + p * kRadix;
    if (!to_offsets(c, n)) continue;
    const unsigned shift = static_cast<unsigned>(p * kRadixBits);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = c[(key[i] >> shift) & (kRadix - 1)]++;
      key2[at] = key[i];
      idx2[at] = idx[i];
    }
    key.swap(key2);
    idx.swap(idx2);
  }
}

// lower_bounds with each position j mapped through map(j).
template <class Map>
std::vector<std::size_t> bulk_lower_bounds(const SortedSearch& s, const std::vector<double>& a,
                                           const std::vector<double>& v, Map map) {
  const std::size_t n = v.size();
  std::vector<std::size_t> out(n);
  if (!radix_sortable(v)) {
    for (std::size_t i = 0; i < n; ++i) out[i] = map(s.lower_bound(a, v[i]));
    return out;
  }
  std::vector<std::uint64_t> key;
  std::vector<std::uint32_t> idx;
  radix_argsort(v, key, idx);
  // Ascending values: std::lower_bound's position only moves up.
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = from_float_bits(key[i]);
    while (j < a.size() && a[j] < x) ++j;
    out[idx[i]] = map(j);
  }
  return out;
}
}  // namespace

std::vector<std::size_t> SortedSearch::lower_bounds(const std::vector<double>& a, const std::vector<double>& v) const {
  return bulk_lower_bounds(*this, a, v, [](std::size_t j) { return j; });
}

std::vector<std::size_t> SortedSearch::lower_bounds(const std::vector<double>& a, const std::vector<double>& v,
                                                    const std::vector<std::size_t>& of) const {
  return bulk_lower_bounds(*this, a, v, [&of](std::size_t j) { return j < of.size() ? of[j] : npos; });
}

std::vector<std::size_t> ranks_below(const std::vector<double>& v, std::vector<double>& sorted) {
  const std::size_t n = v.size();
  std::vector<std::size_t> below(n);
  if (!radix_sortable(v)) {
    sorted = v;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < n; ++i)
      below[i] = static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), v[i]) - sorted.begin());
    return below;
  }
  std::vector<std::uint64_t> key;
  std::vector<std::uint32_t> idx;
  radix_argsort(v, key, idx);
  // Equal values ≥ +0 have equal bit patterns: a run of equal keys shares its first position.
  sorted.resize(n);
  std::memcpy(sorted.data(), key.data(), n * sizeof(double));
  std::size_t first = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (key[i] != key[first]) first = i;
    below[idx[i]] = first;
  }
  return below;
}

std::size_t SortedSearch::lower_bound(const std::vector<double>& a, double v) const {
  if (start_.empty()) return static_cast<std::size_t>(std::lower_bound(a.begin(), a.end(), v) - a.begin());
  if (!(v > a.front())) return 0;  // v ≤ front, or NaN (std::lower_bound gives begin for both)
  if (v > a.back()) return a.size();
  const std::size_t k = key(v);
  const auto lo = a.begin() + static_cast<long>(start_[k]), hi = a.begin() + static_cast<long>(start_[k + 1]);
  return static_cast<std::size_t>(std::lower_bound(lo, hi, v) - a.begin());
}

}  // namespace gs::seismic
