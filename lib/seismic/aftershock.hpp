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
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "seismic/binning.hpp"
#include "seismic/catalog.hpp"
#include "seismic/sorted_search.hpp"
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
// The same without the 2-event minimum (one member of a pooled ensemble may hold fewer).
AftershockSequences find_sequences(Selection events);

// t_j − t_k for the aftershocks j of mainshock k (empty when censored or N_as = 0).
std::vector<double> aftershock_delays(const AftershockSequences& seq, std::size_t k);

struct ProductivityOptions {
  std::size_t bins_per_decade = 5;
  double fit_lo = 0, fit_hi = kInf;  // range of S_ms
  std::size_t min_count = 2;
  Estimate beta;  // optional: gives alpha_independent = beta − 1
  std::size_t min_mainshocks = 10;  // actual-vs-shuffled only: fewer is "too few" (stats_ensemble.hpp)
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
// productivity() without `predicted` (left empty), the only part that needs each size's CDF:
// the bin means and alpha, bit for bit, without sorting the sizes. What a member's curve in
// an actual-vs-shuffled comparison uses.
Productivity productivity_bins(const AftershockSequences& seq, const ProductivityOptions& options = {});
std::vector<double> sorted_sizes(const AftershockSequences& seq);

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
  std::size_t min_mainshocks = 10;    // actual-vs-shuffled only: a class with fewer is "too
                                      // few" instead of a p-value (stats_ensemble.hpp)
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

// ---------------------------------------------------------------------------------------
// The same three statistics over a pooled ensemble, member by member, without holding the
// pool: each accumulator is fed the sequences of every member, in member order, once per
// pass (pass 1 to `add`, pass 2 to `add2`, pass 3 to `add3` where there is one); between
// passes `start*` fixes what the next pass needs (bins, ranges, the CDF). The result equals,
// bit for bit, the function above on the pooled sequences (the members' blocks one after
// another, never connected: find_sequences of each member), because every sum runs over the
// same values in the same order and every order statistic is found exactly. Memory: the
// distinct sizes (productivity's CDF; for shuffles, one catalog's worth) and the bins.
// productivity(), omori_rates() and bath_relation() run these with a single member.

class ProductivityAccumulator {
 public:
  explicit ProductivityAccumulator(const ProductivityOptions& options);
  void add(const AftershockSequences& member);   // pass 1: sizes (for F and the bins)
  // The same with sorted = sorted_sizes(member).
  void add(const AftershockSequences& member, const std::vector<double>& sorted);
  void start();                                  // throws as productivity() does
  // Pass 1 for the bin means alone (productivity_bins): the size range, not the sizes; then
  // add2 skips `predicted`. Not to be mixed with add().
  void add_range(const AftershockSequences& member);
  void add2(const AftershockSequences& member);  // pass 2: the bin means
  // The same with below[k] = #{pooled sizes < size k} known already.
  void add2(const AftershockSequences& member, const std::vector<std::size_t>& below);
  Productivity finish() const;

 private:
  // Pass 2's bin loop; `predicted` too where below is given (not after add_range).
  void accumulate(const AftershockSequences& member, const std::vector<std::size_t>* below);
  ProductivityOptions o_;
  std::vector<double> sizes_;                // distinct selected sizes, ascending
  std::vector<std::size_t> below_;           // below_[i] = pooled sizes < sizes_[i]
  std::vector<std::size_t> multiplicity_;    // during pass 1
  double s_lo_ = kInf, s_hi_ = 0;            // the size range, from add_range()
  bool range_only_ = false;
  std::optional<SortedSearch> search_;       // lower_bound in sizes_, from the first add2()
  std::size_t n_ = 0, closed_ = 0, censored_ = 0;
  std::optional<LogBins> bins_;
  std::optional<BinMeansAccumulator> y_, pred_;
};

class OmoriAccumulator {
 public:
  explicit OmoriAccumulator(const OmoriOptions& options);
  void add(const AftershockSequences& member);   // pass 1: size and delay ranges
  void start();                                  // throws as omori_rates() does
  void add2(const AftershockSequences& member);  // pass 2: counts
  OmoriRates finish() const;

 private:
  std::size_t class_of(double s) const;
  OmoriOptions o_;
  std::vector<double> edges_;
  double s_lo_ = kInf, s_hi_ = 0, d_lo_ = kInf, d_hi_ = 0;
  std::size_t n_ = 0;
  std::optional<LogBins> dbins_;
  OmoriRates out_;
};

// Order statistics of a stream of values in [lo, hi], exactly, in two passes of the same
// values: count() each in pass A, want() the ranks needed, collect() each in pass B, then
// at(rank). Pass A histograms an order-preserving key (the top bits of the IEEE pattern), so
// pass B keeps only the values of the buckets holding the wanted ranks.
class RankSelector {
 public:
  RankSelector(double lo, double hi, std::size_t buckets = 4096);
  void count(double v);
  std::size_t size() const { return n_; }
  void want(std::size_t rank);  // rank < size(), after pass A
  void collect(double v);
  double at(std::size_t rank) const;  // a wanted rank, after pass B

 private:
  std::size_t key(double v) const;
  std::uint64_t base_ = 0;
  unsigned shift_ = 0;
  std::vector<std::size_t> count_;
  std::size_t n_ = 0;
  std::vector<std::size_t> wanted_;               // bucket per wanted rank, sorted
  std::vector<std::vector<double>> kept_;         // values of the wanted buckets
  std::vector<std::size_t> kept_bucket_, kept_before_;
};

class BathAccumulator {
 public:
  explicit BathAccumulator(const BathOptions& options);
  void add(const AftershockSequences& member);   // pass 1: the S_ms range
  void start();                                  // throws as bath_relation() does
  void add2(const AftershockSequences& member);  // pass 2: sums, median histograms
  void start3();
  void add3(const AftershockSequences& member);  // pass 3: spread about the ratio of means,
                                                 // median values
  Bath finish() const;

 private:
  struct BinSums {
    double sum_d = 0, sum_d2 = 0, sum_r = 0, sum_r2 = 0, sum_ms = 0, sum_as = 0;
    double sum_ed = 0, sum_ms_escaled = 0, rom_var = 0, rom = kNaN;
    std::size_t count = 0;
  };
  template <class F>
  void each_pair(const AftershockSequences& member, F&& f) const;
  BathOptions o_;
  double lo_ = kInf, hi_ = 0, as_lo_ = kInf;
  std::size_t pairs_ = 0;
  std::optional<LogBins> bins_;
  std::vector<BinSums> sums_;
  std::vector<RankSelector> ratios_;
};

}  // namespace gs::seismic
