// Mainshock–aftershock sequences and the aftershock statistics of the paper ("Aftershocks
// Analysis", after Baró et al. 2013, and the appendix "Revisiting Båth's relation").
//
// Sequences. Among the events with S > S_c (stats_select.hpp), the aftershocks of event k
// are the events that follow it, in the same replica, up to (not including) the first event
// *strictly* larger than S_k, its `closer`:
//   {S_k; S_{k+1} ≤ S_k, …, S_{k+N} ≤ S_k, S_{k+N+1} > S_k},   N_as = N.
// Ties: an event of equal size continues the sequence ("larger" means strictly larger).
// Censoring: an event with no larger later event in its replica (the replica ends first)
// has an unclosed sequence whose N_as is only a lower bound; it is marked censored and left
// out of productivity, Omori rates and Båth's ratio (every replica's largest event is
// censored, and so is any event that the replica's end cuts off). This biases N_as low by
// about N̄_as/n for the mainshocks kept, negligible while N̄_as ≪ replica length.
// find_aftershocks is O(n): one pass with a monotonic stack of open sequences (sizes
// non-increasing from bottom to top); an arriving event closes every open sequence on top
// whose size is strictly smaller. The event directly above a closed one on the stack is the
// maximum of the closed sequence's aftershocks (stack entries above k are the running
// suffix maxima of k's aftershocks), so S_as^max comes out of the same pass.
// Delays are onset differences t_j − t_k.
//
// Productivity (paper eq. for N̄_as): bin means of N_as over log bins of S_ms (mainshocks
// with no aftershock included, censored ones not), standard errors sd/sqrt(c); alpha from
// the weighted fit N̄_as ∝ S_ms^alpha over bins with centre in [fit_lo, fit_hi]. The
// independence prediction N̄_as = F(S)/(1 − F(S)), F(S) = P(size < S) the empirical CDF of
// all selected events (censored ones included), is averaged over each bin's mainshocks,
// like the data. alpha_independent = beta − 1 from options.beta (N̄_as ∝ S^(beta−1) for a
// pure power law).
//
// What this productivity can and cannot see: N_as counts events in index, not in time, so it
// depends only on the order of sizes. Any process whose size sequence is iid gives exactly
// N̄_as = F/(1−F) — independent events, but also ETAS with independent magnitudes (each size
// is drawn independently of its own time and of the past, so the time-ordered sizes are
// iid). Productivity and Båth's ratio therefore agree with the shuffled catalogs even for
// genuine triggering (tests/seismic/stats_ensemble_test.cpp); the Omori rates and the
// size–rest-time correlation c(n) are where triggering shows.
//
// Omori–Utsu rates: for each class of mainshock sizes [s_lo, s_hi), the aftershock rate
// lambda(t) = c_k / (M · width_k) over log bins of the delay t (M = non-censored mainshocks
// in the class, c_k = their aftershocks with delay in bin k), error sqrt(c_k)/(M width_k);
// Σ lambda_k width_k = N̄_as of the class when the delay bins span all delays (the default;
// delays of 0 cannot be log-binned: counted in zero_delays and left out). normalised = lambda /
// N̄_as. p from the weighted fit lambda ∝ t^−p over delays in [fit_lo, fit_hi]; a class with fewer
// than 2 usable bins keeps p = NaN and fit.points = 0 (no exception: other classes may still fit).
// Cost: O(Σ N_as) over the mainshocks in the classes (≈ n ln n for independent sizes).
//
// Båth's relation: over the non-censored mainshocks with N_as ≥ 1, per log bin of S_ms:
// the mean of ln(S_ms/S_as^max) with its standard error (geometric_ratio = its exp), the
// median ratio, the mean ratio and the ratio of means R = Σ S_ms / Σ S_as^max (error by the
// delta method, se(R)² = var(S_ms − R S_as^max) / (c · mean(S_as^max)²)).
// For independent sizes with a pure power law P(S) ∝ S^−beta above s_min one can show
// exactly (the appendix's extreme-value argument, with the aftershocks' law truncated at
// S_ms): given S_ms and N_as ≥ 1,
//   P(max ≤ M) = ((M/s_min)^(beta−1) − 1) / ((S_ms/s_min)^(beta−1) − 1),
// i.e. D = ln(S_ms/S_as^max) is exponential with rate lambda = beta − 1, truncated to
// [0, L], L = ln(S_ms/s_min). Hence
//   E[D] = 1/lambda − L e^(−lambda L)/(1 − e^(−lambda L))  → 1/(beta−1) for L → ∞,
// and the appendix's e^(1/(beta−1)) is the limit of the *geometric mean* ratio exp<D>.
// Other averages give other constants: the median ratio → 2^(1/(beta−1)), the ratio of
// means Σ S_ms / Σ S_as^max → beta/(beta−1), and the mean ratio <S_ms/S_as^max> diverges
// as (S_ms/s_min)^(2−beta) for beta < 2. For beta = 1.5: 7.39, 4 and 3; the factor ≈ 2 by
// which the paper finds the formula to overestimate its data is that of the median or the
// ratio of bin means. predicted_geometric (per bin, needs s_min and beta) = exp of the bin
// average of E[D | S_ms]; predicted_ratio_of_means likewise from
// E[e^−D] = lambda/(lambda+1) · (1 − e^−(lambda+1)L)/(1 − e^−lambda L).
//
// Errors: fewer than 2 selected events, or a fit range holding fewer than 2 usable bins
// (productivity), throw gs::InputError.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "seismic/binning.hpp"
#include "seismic/catalog.hpp"
#include "seismic/stats_common.hpp"
#include "seismic/stats_select.hpp"

namespace gs::seismic {

struct AftershockSequences {
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  Selection events;                        // the selected events, in catalog order
  std::vector<std::size_t> closer;         // position of the first strictly larger later event
                                           // of the same replica; npos: censored
  std::vector<std::size_t> n_aftershocks;  // closer − k − 1; for censored: events up to the
                                           // replica's end (a lower bound)
  std::vector<double> max_aftershock;      // S_as^max; NaN when N_as = 0 or censored
  std::size_t n_censored = 0;

  std::size_t count() const { return closer.size(); }
  bool censored(std::size_t k) const { return closer[k] == npos; }
};

AftershockSequences find_aftershocks(const Catalog& catalog, double s_c);
AftershockSequences find_aftershocks(Selection events);

// t_j − t_k for the aftershocks j of mainshock k (empty when censored or N_as = 0).
std::vector<double> aftershock_delays(const AftershockSequences& seq, std::size_t k);

struct ProductivityOptions {
  std::size_t bins_per_decade = 5;
  double fit_lo = 0, fit_hi = kInf;  // range of S_ms
  std::size_t min_count = 2;
  Estimate beta;  // optional: gives alpha_independent = beta − 1
};

struct Productivity {
  BinnedMeans bins;               // x = S_ms, y = N_as
  std::vector<double> predicted;  // bin mean of F/(1 − F), NaN for empty bins
  ExponentFit fit;
  Estimate alpha;
  Estimate alpha_independent;
  std::size_t mainshocks = 0, censored = 0;
};

Productivity productivity(const AftershockSequences& seq, const ProductivityOptions& options = {});

// F(S) = #{selected events with size < S} / n, for each selected event.
std::vector<double> empirical_cdf_below(const std::vector<double>& sizes);

struct OmoriOptions {
  std::vector<double> class_edges;     // ascending mainshock-size class edges; empty: decades
  std::size_t classes_per_decade = 1;  // … from the smallest selected size, this many per decade
  std::size_t delay_bins_per_decade = 5;
  double delay_lo = 0, delay_hi = 0;  // delay bin range; 0: from the data (smallest positive
                                      // and largest delay). Fix it to compare catalogs.
  double fit_lo = 0, fit_hi = kInf;   // range of delays t
  std::size_t min_count = 1;          // bins with fewer aftershocks are not fitted
};

struct OmoriClass {
  double s_lo = 0, s_hi = 0;
  std::size_t mainshocks = 0, aftershocks = 0, zero_delays = 0;
  double mean_n_as = kNaN;
  std::vector<double> center;  // delay bin centres (geometric)
  std::vector<std::size_t> count;
  std::vector<double> rate, rate_error;              // lambda(t)
  std::vector<double> normalised, normalised_error;  // lambda(t) / N̄_as
  ExponentFit fit;                                   // slope = −p
  Estimate p;
};

struct OmoriRates {
  std::vector<double> delay_edges;  // shared by all classes
  std::vector<OmoriClass> classes;
};

OmoriRates omori_rates(const AftershockSequences& seq, const OmoriOptions& options = {});

struct BathOptions {
  std::size_t bins_per_decade = 5;
  Estimate beta;        // for the predictions (NaN: none)
  double s_min = kNaN;  // lower cut-off of the power law, for the finite-size predictions
};

struct Bath {
  std::vector<double> edges, center;
  std::vector<std::size_t> count;  // mainshocks with N_as ≥ 1, not censored
  std::vector<double> mean_log_ratio, mean_log_ratio_error;    // <ln(S_ms/S_as^max)>
  std::vector<double> geometric_ratio, geometric_ratio_error;  // exp of the above
  std::vector<double> median_ratio, mean_ratio, mean_ratio_error;
  std::vector<double> ratio_of_means, ratio_of_means_error;           // delta-method error
  std::vector<double> predicted_geometric, predicted_ratio_of_means;  // finite-size, per bin
  Estimate predicted_asymptotic;   // e^(1/(beta−1)), error propagated from beta
  double predicted_median = kNaN;  // 2^(1/(beta−1))
  double predicted_ratio_of_means_asymptotic = kNaN;  // beta/(beta−1)
};

Bath bath_relation(const AftershockSequences& seq, const BathOptions& options = {});

}  // namespace gs::seismic
