// Avalanche size statistics: P(S), the exponent beta, the Gutenberg–Richter b-value and the
// magnitude–frequency relation (paper, "Avalanche Statistics").
//
// fit_power_law_mle — continuous power law P(S) = (beta−1)/x_min · (S/x_min)^−beta, S ≥ x_min,
// fitted as in Clauset, Shalizi & Newman (2009), SIAM Rev. 51, 661:
//   betâ = 1 + n / Σ_{S_i ≥ x_min} ln(S_i/x_min)           (their eq. 3.1; n = tail count)
//   D(x_min) = sup_{S ≥ x_min} |F_emp(S) − (1 − (S/x_min)^(1−betâ))|   (KS distance)
// x_min is the candidate minimising D (ties: the smaller x_min). Candidates (cost control):
// the distinct sizes that leave at least min_tail events in the tail; if there are more than
// max_candidates of them, max_candidates/2 at evenly spaced ranks plus max_candidates/2 evenly
// spaced in log S (snapped to distinct sizes), so both dense data and a long tail are
// resolved. D is evaluated at every distinct size of the tail when there are at most
// max_ks_points of them, otherwise at every s-th one (s = ceil(count / max_ks_points)); this
// underestimates D by at most s·(largest multiplicity)/n_tail, far below the KS noise
// ~1/sqrt(n_tail) for the defaults. With the data sorted once, a scan costs
// O(max_candidates · max_ks_points) plus O(n log n) for the sort.
//
// Uncertainty: a non-parametric bootstrap (CSN §3.3) of `bootstrap` resamples, each redoing
// the x_min scan over the same candidate values; beta.error is the sample standard deviation
// of the bootstrap betâ's, log10_x_min_error that of log10 x_min. A resample is drawn as
// multiplicities of the sorted distinct values (O(n), no re-sort); resample b draws from
// Rng(derive_seed(seed, b)) of random.hpp, so results are identical on every platform and for
// any number of OpenMP threads (resamples run in parallel). About 30 ms per resample at 10^6
// events on one core: the default 100 resamples take ~3 s there.
// beta_error_asymptotic = (betâ − 1)/sqrt(n_tail)
// (CSN eq. 3.2) is returned as well. With options.x_min set, the scan is skipped and the
// bootstrap keeps x_min fixed (then log10_x_min_error = 0).
//
// Not done: CSN's goodness-of-fit p-value (semi-parametric bootstrap) and an upper cut-off.
//
// Input: sizes finite and > 0, at least min_tail of them (else gs::InputError).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "seismic/binning.hpp"
#include "seismic/catalog.hpp"
#include "seismic/stats_common.hpp"

namespace gs::seismic {

struct PowerLawOptions {
  std::optional<double> x_min;       // fixed x_min: no KS scan
  std::size_t min_tail = 50;         // fewest events a candidate x_min must leave above it
  std::size_t max_candidates = 256;  // x_min candidates scanned
  std::size_t max_ks_points = 4096;  // points at which D is evaluated per candidate
  std::size_t bootstrap = 100;       // resamples (0: no bootstrap, beta.error stays NaN)
  std::uint64_t seed = 1;
};

struct PowerLawFit {
  Estimate beta;                        // value ± bootstrap standard deviation
  double beta_error_asymptotic = kNaN;  // (beta − 1)/sqrt(n_tail)
  double x_min = kNaN;
  double x_max = kNaN;              // the largest size: the fitted tail is [x_min, x_max]
  double log10_x_min_error = kNaN;  // bootstrap sd of log10 x_min
  double ks_distance = kNaN;        // D at the chosen x_min
  std::size_t n_tail = 0, n_total = 0;
  std::size_t candidates = 0;                           // x_min values scanned
  std::vector<double> bootstrap_beta, bootstrap_x_min;  // one per successful resample
};

PowerLawFit fit_power_law_mle(const std::vector<double>& sizes,
                              const PowerLawOptions& options = {});

// Log-binned, normalised density P(S) of all sizes given: bins_per_decade bins from the
// smallest size up, density c_k / (n · width_k) with the Poisson error sqrt(c_k)/(n · width_k)
// (log_histogram of binning.hpp), so Σ density·width = 1.
struct SizeDistribution {
  std::vector<double> edges;
  Histogram histogram;
  std::size_t n = 0;
};
SizeDistribution size_distribution(const std::vector<double>& sizes,
                                   std::size_t bins_per_decade = 5);

// Magnitude m = c0 log10 S − c1 (paper, after Kagan 2013); b = (beta − 1)/c0 with
// error beta.error/c0 (c0 exact). The magnitude–frequency relation is tabulated on the grid
// m_j = m_lo + j·dm (m_lo = the smallest magnitude rounded down to a multiple of dm) up to
// the largest magnitude: n_greater[j] = #{events with m > m_j}. predicted[j] is the
// Gutenberg–Richter line fitted by `fit`: n_tail · 10^(−b (m_j − m_c)) for m_j ≥ m_c, the
// magnitude of completeness m_c = c0 log10 x_min − c1 (NaN below m_c).
struct GutenbergRichter {
  double c0 = 2.0 / 3.0, c1 = 0;
  Estimate b;
  double m_c = kNaN;
  std::vector<double> magnitude;
  std::vector<std::size_t> n_greater;
  std::vector<double> predicted;
};
inline double magnitude_of(double size, double c0, double c1) { return c0 * std::log10(size) - c1; }
GutenbergRichter gutenberg_richter(const std::vector<double>& sizes, const PowerLawFit& fit,
                                   double c0 = 2.0 / 3.0, double c1 = 0, double dm = 0.1);

// Everything above for the events of `catalog` with S > s_c.
struct SizeStatistics {
  double s_c = 0;
  SizeDistribution distribution;
  PowerLawFit fit;
  GutenbergRichter gutenberg_richter;
};
SizeStatistics size_statistics(const Catalog& catalog, double s_c,
                               const PowerLawOptions& options = {}, std::size_t bins_per_decade = 5,
                               double c0 = 2.0 / 3.0, double c1 = 0);

}  // namespace gs::seismic
