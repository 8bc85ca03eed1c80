// The ratio test for temporal correlations (paper, "Correlation Analysis"; van der Elst &
// Brodsky 2010): for successive intervals of the events with S > S_c,
//   R_i = tau_{i+1} / (tau_{i+1} + tau_i)    and likewise R_w from the rest times tau_w.
// Any Poisson process, homogeneous or not, gives P(R) = 1 on (0, 1); a renewal process with
// a broad interval law gives peaks at 0 and 1 without any correlation, which the shuffled
// catalogs (same intervals, random order) reproduce; only a difference actual − shuffled
// indicates correlated intervals.
//
// Pairs are consecutive intervals within one replica (never across a seam). A pair with
// tau_i + tau_{i+1} = 0, or with a negative interval (overlapping events give negative rest
// times), has no ratio in [0, 1] and is skipped (n_skipped); R = 0 or 1 exactly (one zero
// rest time) is kept in the histogram but left out of the KS test against uniform, which
// needs the open interval.
//
// Histogram: `bins` equal bins on [0, 1], density c_k / (n · width), error sqrt(c_k)/(n·width).
// Shuffled ensemble: each member's density per bin; shuffled_mean and shuffled_sd are the
// mean and sample sd over members (the null model's spread), pooled_* the histogram of all
// members' ratios together.
// Significance: ks_uniform (actual vs U(0,1)), ks_uniform_shuffled (pooled shuffled vs U),
// ks_shuffled (two-sample, actual vs pooled shuffled) and chi2_shuffled (two-histogram
// chi-square, actual vs pooled shuffled) — see stats_significance.hpp for the caveat that the
// R_i are not independent: on independent catalogs the KS p is conservative
// (docs/null-models.md). ks_rank_p is calibrated instead: the Monte Carlo rank p-value of the
// KS distance of each of the K+1 curves (actual and members) to the pool of all K+1 curves'
// ratios, p = (1 + #{members at least as far as the actual}) / (K + 1) (ks_rank_d is the
// actual's distance). The distances are taken with the ratios on kRankGrid equal bins of
// [0, 1] (the exact KS of ratios rounded down to the grid, R = 1 in the last bin), so that the
// pool is a histogram, not held. Whenever the actual catalog is exchangeable with its members
// (one more draw of the null model), P(p ≤ j/(K+1)) ≤ j/(K+1) whatever the ratios'
// dependence; its resolution is 1/(K+1). Without an ensemble the shuffled fields stay
// empty/NaN.
//
// Fewer than `min_ratios` (default 10) ratios in the actual catalog throw gs::InputError.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "seismic/catalog.hpp"
#include "seismic/stats_select.hpp"
#include "seismic/stats_significance.hpp"

namespace gs::seismic {

struct RatioOptions {
  std::size_t bins = 20;
  std::size_t min_ratios = 10;
};

inline constexpr std::size_t kRankGrid = std::size_t{1} << 14;

struct RatioDistribution {
  std::vector<double> edges, center;
  std::vector<std::size_t> count;
  std::vector<double> density, error;
  std::size_t n = 0, n_skipped = 0;
  std::size_t members = 0;  // shuffled catalogs used
  std::vector<double> shuffled_mean, shuffled_sd;
  std::vector<std::size_t> pooled_count;
  std::vector<double> pooled_density, pooled_error;
  KsTest ks_uniform, ks_uniform_shuffled, ks_shuffled;
  Chi2Test chi2_shuffled;
  double ks_rank_d = kNaN, ks_rank_p = kNaN;
};

struct RatioTest {
  double s_c = 0;
  RatioDistribution r;    // from tau
  RatioDistribution r_w;  // from tau_w
};

// R_i for successive finite entries of `lag` (NaN marks a replica's first event, so no pair
// spans a seam). n_skipped counts pairs with a negative member or a zero sum.
std::vector<double> successive_ratios(const std::vector<double>& lag, std::size_t* n_skipped);

// The ratio test of `catalog` against members held in memory (a RatioStream fed them).
RatioTest ratio_test(const Catalog& catalog, double s_c, const std::vector<Catalog>& shuffled,
                     const RatioOptions& options = {});

// The ratio test against an ensemble streamed member by member (the members' selections with
// S > S_c, in member order), in two passes: add() in pass 1 (member densities, pooled
// histograms, two-sample KS counts, the KS-vs-uniform histogram), add2() in pass 2 (the
// values the exact KS-vs-uniform needs, each member's distance to the pool of all), between
// them start2(). finish() throws the actual
// catalog's errors first (deferred to it), then the first member's. Memory O(catalog), not
// O(members).
class RatioStream {
 public:
  RatioStream(const Catalog& catalog, double s_c, const RatioOptions& options = {});
  ~RatioStream();
  void add(const Selection& member);
  void start2();
  void add2(const Selection& member);
  RatioTest finish() const;
  // A member whose selection failed: ratio_test would throw this (after the actual
  // catalog's own selection error, before anything else).
  void member_error(const std::string& what);

 private:
  struct Lag;
  double s_c_;
  RatioOptions o_;
  std::string error_;  // of the actual catalog's selection, else the first member's
  std::unique_ptr<Lag> tau_, tau_w_;
};

}  // namespace gs::seismic
