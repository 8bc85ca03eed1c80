// Synthetic inputs with known answers for the statistics tests, built in the tests from the
// shared seeded Rng (never std:: distributions).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "seismic/catalog.hpp"
#include "seismic/random.hpp"

namespace gs::seismic::testing {

// Inverse CDF of P(S) = (beta−1)/x_min (S/x_min)^−beta, S ≥ x_min.
inline double power_law(Rng& rng, double beta, double x_min) {
  return x_min * std::pow(rng.uniform_pos(), -1.0 / (beta - 1.0));
}

inline std::vector<double> power_law_sample(std::uint64_t seed, std::size_t n, double beta,
                                            double x_min) {
  Rng rng(seed);
  std::vector<double> v(n);
  for (double& x : v) x = power_law(rng, beta, x_min);
  return v;
}

inline double exponential(Rng& rng, double mean) { return -mean * std::log(rng.uniform_pos()); }

// Point events (T = 0) of a homogeneous Poisson process of the given rate with iid power-law
// sizes, split into `replicas` contiguous runs each starting at t = 0.
inline Catalog poisson_catalog(std::uint64_t seed, std::size_t n, double rate, double beta,
                               double x_min, int replicas = 1) {
  Rng rng(seed);
  Catalog c;
  const std::size_t per = n / static_cast<std::size_t>(replicas);
  for (int r = 0; r < replicas; ++r) {
    double t = 0;
    for (std::size_t i = 0; i < per; ++i) {
      t += exponential(rng, 1.0 / rate);
      c.push_back(t, 0.0, power_law(rng, beta, x_min), 0.0, r);
    }
  }
  return c;
}

// A catalog from its intervals: onset_0 = 0, onset_i = onset_{i−1} + T_{i−1} + tau_w[i]
// (tau_w[0] ignored), one replica.
inline Catalog catalog_from_rest_times(const std::vector<double>& tau_w,
                                       const std::vector<double>& duration,
                                       const std::vector<double>& size) {
  Catalog c;
  double t = 0;
  for (std::size_t i = 0; i < size.size(); ++i) {
    if (i > 0) t += duration[i - 1] + tau_w[i];
    c.push_back(t, duration[i], size[i], 0.0, 0);
  }
  return c;
}

}  // namespace gs::seismic::testing
