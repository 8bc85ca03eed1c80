// Actual against shuffled: independent catalogs look like their shuffles; ETAS catalogs
// (genuine triggering) do not in their Omori rates — but they do in productivity.
//
// Why ETAS productivity equals its shuffle's: with the paper's definition (aftershocks =
// the following events up to the first larger one) N_as counts events in *index*, not time.
// In ETAS every size is drawn independently of its own occurrence time and of all earlier
// events, so, given the history up to event k, the size of event k+1 is a fresh draw from
// P(S): the size sequence in time order is iid, exactly as after shuffling. N_as | S_ms is
// then geometric with mean F/(1−F) for both. Triggering shows in the delays (Omori rates)
// and in size–time correlations (c(n)), not in this productivity (nor in Båth's ratio).
#include "seismic/stats_ensemble.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "seismic/shuffle.hpp"
#include "seismic/stats_significance.hpp"
#include "seismic/synth.hpp"

namespace gs::seismic {
namespace {

TEST(CompareWithEnsemble, ChiSquareOfKnownNumbers) {
  // Members 0 and 2 in every bin: mean 1, sd sqrt(2), variance used 2 · 1.5 = 3.
  const std::vector<std::vector<double>> m = {{0, 0, 0}, {2, 2, 2}};
  const EnsembleComparison c = compare_with_ensemble({1, 4, std::nan("")}, m);
  EXPECT_EQ(c.dof, 2u);
  EXPECT_NEAR(c.chi2, 9.0 / 3.0, 1e-12);
  EXPECT_NEAR(c.p, chi2_survival(3.0, 2), 1e-12);
  EXPECT_THROW(compare_with_ensemble({1, 2}, m), InputError);
}

Catalog independent_catalog() {
  IndependentParams p;
  p.n_events = 20000;
  p.size = {1.5, 1e-6, 1e-1};
  p.rest.kind = Renewal::pareto;
  p.rest.exponent = 0.8;
  return synth_independent(p, 61);
}

Catalog etas_catalog() {
  EtasParams p;
  p.mu = 1.0;
  p.t_end = 1e4;
  p.alpha = 0.4;
  p.K = 0.12;  // branching ratio 0.6
  p.c = 1e-3;
  p.p = 1.3;
  return synth_etas(p, 62).catalog;
}

OmoriOptions omori_options() {
  OmoriOptions o;
  o.classes_per_decade = 1;
  return o;
}

double smallest_p(const OmoriComparison& c) {
  double p = 1;
  for (const EnsembleComparison& e : c.shuffled)
    if (e.dof > 0) p = std::min(p, e.p);
  return p;
}

TEST(NullModelStats, IndependentCatalogMatchesShuffled) {
  const Catalog c = independent_catalog();
  const auto ens = shuffle_ensemble(c, 7, 12);
  ProductivityOptions po;
  po.fit_lo = 1e-5;
  const ProductivityComparison pc = productivity_vs_shuffled(c, 1e-6, ens, po);
  EXPECT_GT(pc.shuffled.dof, 3u);
  EXPECT_GT(pc.shuffled.p, 1e-3);
  EXPECT_NEAR(pc.actual.alpha.value, pc.member_alpha.value, 4 * pc.member_alpha.error);
  const OmoriComparison oc = omori_vs_shuffled(c, 1e-6, ens, omori_options());
  // Several classes are tested; with a 1e-3 threshold each, a Bonferroni-safe bound.
  EXPECT_GT(smallest_p(oc), 1e-4);
}

TEST(NullModelStats, EtasOmoriRatesDifferFromShuffled) {
  const Catalog c = etas_catalog();
  const auto ens = shuffle_ensemble(c, 8, 12);
  const OmoriComparison oc = omori_vs_shuffled(c, 1e-6, ens, omori_options());
  EXPECT_LT(smallest_p(oc), 1e-10);
}

TEST(NullModelStats, EtasProductivityEqualsShuffled) {
  const Catalog c = etas_catalog();
  const ProductivityComparison pc =
      productivity_vs_shuffled(c, 1e-6, shuffle_ensemble(c, 8, 12), {});
  EXPECT_GT(pc.shuffled.dof, 3u);
  EXPECT_GT(pc.shuffled.p, 1e-3);
}

TEST(NullModelStats, NeedsAnEnsemble) {
  const Catalog c = independent_catalog();
  EXPECT_THROW(productivity_vs_shuffled(c, 0.0, {}, {}), InputError);
  EXPECT_THROW(omori_vs_shuffled(c, 0.0, {c}, {}), InputError);
}

}  // namespace
}  // namespace gs::seismic
