// Actual against shuffled: a binned statistic of the catalog compared bin by bin with the
// same statistic over the shuffled ensemble (the paper's null model, shuffle.hpp).
//
// compare_with_ensemble(actual, members): per bin, the mean and sample sd over the members
// whose value there is finite; then
//   chi2 = Σ_k (a_k − mean_k)² / (sd_k² (1 + 1/K_k)),
// over bins where a_k is finite, K_k ≥ 2 members have a value and sd_k > 0; dof = number of
// such bins, p = P(X² ≥ chi2). Under the null hypothesis the actual catalog is one more
// draw of the ensemble, whence the variance sd²(1 + 1/K) of a − mean. Neighbouring bins are
// not independent (overlapping sequences) and small counts are not Gaussian, so p is
// indicative: read 1e−10 as "clearly different", 0.01 as "not clearly" (on iid catalogs
// against whole-event shuffles, p < 0.05 in about 13 % of Omori classes, not 5 %).
//
// p_rank is the exact Monte Carlo p-value of the same statistic: the chi2 of each of the
// K+1 curves (actual and members) against the other K, and p_rank = (1 + #{members whose
// chi2 ≥ the actual's}) / (K + 1) (a member with no usable bin counts as less extreme).
// When the actual catalog is exchangeable with its members — one more draw of the null
// model — P(p_rank ≤ j/(K+1)) ≤ j/(K+1) exactly, whatever the bins' correlations; its
// resolution is 1/(K+1), so an effect is "flagged below 1e−3" only with K ≥ 1000.
// Cost O(K² · bins).
//
// Too few mainshocks: a comparison of fewer than min_mainshocks (Productivity/OmoriOptions)
// non-censored mainshocks — a class of one mainshock, say — is not a test: it is marked
// too_few, with chi2, p and p_rank NaN and dof 0 (mark_too_few).
//
// productivity_vs_shuffled / omori_vs_shuffled run productivity() / omori_rates() on the
// catalog and on every member with the same options and the same bins (sizes are
// permuted, so the size bins coincide; the delay range of the Omori bins is fixed to the
// actual catalog's), and compare N̄_as per size bin, respectively lambda(t) per class.
// member_alpha / member_p: mean ± sd of the members' fitted exponents (members whose fit
// fails are left out). Fewer than 2 members throw gs::InputError.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "seismic/aftershock.hpp"
#include "seismic/catalog.hpp"
#include "seismic/stats_common.hpp"

namespace gs::seismic {

struct EnsembleComparison {
  std::vector<double> mean, sd;
  std::vector<std::size_t> members;  // per bin
  double chi2 = kNaN, p = kNaN, p_rank = kNaN;
  std::size_t dof = 0;
  std::vector<double> member_chi2;  // each member's chi2 against the other K (NaN: no usable bin)
  std::size_t mainshocks = 0;      // of the actual catalog in the compared class (mark_too_few)
  std::size_t min_mainshocks = 0;  // the minimum it was held to
  bool too_few = false;            // mainshocks < min_mainshocks: no p-value
};

EnsembleComparison compare_with_ensemble(const std::vector<double>& actual,
                                         const std::vector<std::vector<double>>& members);
void mark_too_few(EnsembleComparison& c, std::size_t mainshocks, std::size_t min_mainshocks);

struct ProductivityComparison {
  Productivity actual;
  EnsembleComparison shuffled;  // of bins.y_mean
  Estimate member_alpha;
};

ProductivityComparison productivity_vs_shuffled(const Catalog& catalog, double s_c,
                                                const std::vector<Catalog>& shuffled,
                                                const ProductivityOptions& options = {});

// p_rank_all: one test for "the Omori rates differ in any class", without a correction for
// testing several: the rank p-value of the sum of the classes' chi2 (over the classes that
// are not too_few and have a usable bin), the same sum taken for every member against the
// others — calibrated like p_rank, whatever the classes' correlations.
struct OmoriComparison {
  OmoriRates actual;
  std::vector<EnsembleComparison> shuffled;  // per class, of rate
  std::vector<Estimate> member_p;            // per class
  double p_rank_all = kNaN;
  std::size_t classes_tested = 0;
};

OmoriComparison omori_vs_shuffled(const Catalog& catalog, double s_c,
                                  const std::vector<Catalog>& shuffled,
                                  const OmoriOptions& options = {});

// The same two comparisons with the members streamed: add() each member's sequences
// (find_sequences of its selection), in member order; finish() returns what the functions
// above return for those members, bit for bit, and throws what they would throw (the first
// error: too few members, the actual catalog's, else the first failing member's). What is
// kept per member is its binned curve (a few dozen numbers), not the member.
//
// add(seq) is add_curve(curve(seq)): curve() reads only the options, so members' curves may
// be computed in parallel and then added in member order (the same result, bit for bit).
struct ProductivityMemberCurve {
  std::vector<double> y_mean;
  double alpha = kNaN;
  bool has_alpha = false;
  std::string error;  // the member cannot give a curve: finish() throws this
};

struct OmoriMemberCurve {
  OmoriRates rates;
  std::string error;
};

class ProductivitySignificanceStream {
 public:
  ProductivitySignificanceStream(const Catalog& catalog, double s_c, std::size_t members,
                                 const ProductivityOptions& options = {});
  void add(const AftershockSequences& member);
  ProductivityMemberCurve curve(const AftershockSequences& member) const;
  void add_curve(const ProductivityMemberCurve& curve);
  void member_error(const std::string& what);
  ProductivityComparison finish() const;

 private:
  ProductivityOptions o_;
  std::string error_;
  ProductivityComparison r_;
  std::vector<std::vector<double>> members_;
  std::vector<double> alphas_;
};

class OmoriSignificanceStream {
 public:
  OmoriSignificanceStream(const Catalog& catalog, double s_c, std::size_t members,
                          const OmoriOptions& options = {});
  void add(const AftershockSequences& member);
  OmoriMemberCurve curve(const AftershockSequences& member) const;
  void add_curve(const OmoriMemberCurve& curve);
  void member_error(const std::string& what);
  OmoriComparison finish() const;

 private:
  OmoriOptions same_;
  std::string error_;
  OmoriComparison r_;
  std::vector<std::vector<std::vector<double>>> members_;  // per class, per member
  std::vector<std::vector<double>> ps_;
};

}  // namespace gs::seismic
