// A small, fully specified random generator for the statistics (bootstrap) and for tests that
// build synthetic catalogs. std:: distributions are implementation-defined, so results seeded
// the same way could differ between standard libraries; this one gives the same bits on every
// platform.
//
// Generator: SplitMix64 (Steele, Lea & Flood 2014; the seeding generator of xoshiro),
//   state += 0x9e3779b97f4a7c15; z = state; z = (z ^ z>>30)·0xbf58476d1ce4e5b9;
//   z = (z ^ z>>27)·0x94d049bb133111eb; return z ^ z>>31.
// Period 2^64, passes BigCrush; plenty for bootstraps of 10^6 events.
//   uniform()   in the open interval (0, 1): (top 53 bits + 0.5)·2^−53, never 0 or 1, so
//               inverse-CDF sampling may take log() of it safely.
//   below(n)    uniform integer in [0, n), unbiased (rejection of the short last block).
#pragma once

#include <cstdint>

namespace gs::seismic {

class StatsRng {
 public:
  explicit StatsRng(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  double uniform() {
    constexpr double kTwoPowMinus53 = 1.0 / 9007199254740992.0;  // 2^−53
    return (static_cast<double>(next() >> 11) + 0.5) * kTwoPowMinus53;
  }

  // n ≥ 1.
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = (~std::uint64_t{0}) - ((~std::uint64_t{0}) % n + 1) % n;
    std::uint64_t x = next();
    while (x > limit) x = next();
    return x % n;
  }

 private:
  std::uint64_t state_;
};

}  // namespace gs::seismic
