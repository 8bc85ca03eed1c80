// The IEEE bit pattern of a double, as an unsigned integer and back.
//
// For values ≥ +0 (NaN apart) the patterns order like the values, and equal values have equal
// patterns: sorted_search.cpp radix-sorts them and buckets them by their top bits, and
// aftershock.cpp's RankSelector does the same for its order statistics.
#pragma once

#include <cstdint>
#include <cstring>

namespace gs::seismic {

inline std::uint64_t float_bits(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

inline double from_float_bits(std::uint64_t u) {
  double v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

}  // namespace gs::seismic
