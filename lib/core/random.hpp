// Seeded, platform-independent random numbers for all of granseis: packing, shuffle, synth
// and any bootstrap use these; never std::uniform_int_distribution, std::shuffle or the
// other <random> distributions, whose algorithms are implementation-defined.
//
//   Rng            xoshiro256** 1.0 (Blackman & Vigna 2018), 256-bit state, period 2^256 − 1,
//                  seeded from one 64-bit seed by four SplitMix64 outputs (Vigna's
//                  recommendation; never all-zero state). Same seed, same 64-bit stream on
//                  every platform and compiler.
//   below(n)       an unbiased integer in [0, n) by Lemire's multiply-and-reject method
//                  (Lemire 2019, "Fast random integer generation in an interval").
//   uniform()      a double in [0, 1): the top 53 bits times 2^−53 (exact, platform-free).
//   uniform_pos()  a double in (0, 1]: 1 − uniform(), for logs and negative powers.
//   normal()       standard normal by Box–Muller (two uniforms per draw, no cached spare, so
//                  the stream position never depends on call history).
//   shuffle(v)     Fisher–Yates: for i = n−1 … 1 swap v[i] with v[below(i+1)].
//   derive_seed(master, k)  the k-th seed of an ensemble: SplitMix64 output k of a generator
//                  started at `master` (k = 0, 1, …); distinct, well-mixed seeds.
//
// Integer draws and permutations are bit-exact everywhere. normal() and any real-valued
// transform a caller applies (log, pow, exp) go through libm, whose last-bit results may
// differ between C libraries; with one glibc version they are reproducible.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace gs {

__extension__ using uint128_t = unsigned __int128;  // GCC/Clang; silences -Wpedantic

inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

inline std::uint64_t derive_seed(std::uint64_t master, std::uint64_t k) {
  std::uint64_t state = master + k * 0x9E3779B97F4A7C15ULL;
  return splitmix64(state);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    std::uint64_t sm = seed;
    for (auto& w : s_) w = splitmix64(sm);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Unbiased integer in [0, n), n ≥ 1.
  std::uint64_t below(std::uint64_t n) {
    std::uint64_t x = next();
    uint128_t m = static_cast<uint128_t>(x) * n;
    auto low = static_cast<std::uint64_t>(m);
    if (low < n) {
      const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
      while (low < threshold) {
        x = next();
        m = static_cast<uint128_t>(x) * n;
        low = static_cast<std::uint64_t>(m);
      }
    }
    return static_cast<std::uint64_t>(m >> 64);
  }

  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform_pos() { return 1.0 - uniform(); }

  double normal() {
    constexpr double two_pi = 6.283185307179586476925286766559;
    const double r = std::sqrt(-2.0 * std::log(uniform_pos()));
    return r * std::cos(two_pi * uniform());
  }

  template <class T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) {
      const auto j = static_cast<std::size_t>(below(i));
      std::swap(v[i - 1], v[j]);
    }
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace gs
