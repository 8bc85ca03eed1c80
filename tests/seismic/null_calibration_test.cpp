// False-positive rate of the actual-vs-shuffled tests (issue 14). Independent catalogs whose
// durations grow with size, T = t0 (S/s_min)^(1/gamma), as in every stick-slip catalog:
//   - against the whole-event null model (events permuted whole, rest times apart) the
//     Monte Carlo p-value p_rank is below 0.05 in about 5 % of the tests, as it claims
//     (binomial bounds below);
//   - against the paper's shuffle (sizes apart from durations) the Omori comparison flags
//     "triggering" in nearly every catalog: a big event's long duration, inside which no
//     later event starts, is handed to small events;
//   - an ETAS catalog (genuine triggering) is still flagged against whole events.
// Small catalogs (2000 events, K = 100) keep this at a few seconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstddef>
#include <vector>

#include "seismic/ratio.hpp"
#include "seismic/shuffle.hpp"
#include "seismic/stats_ensemble.hpp"
#include "seismic/synth.hpp"

namespace gs::seismic {
namespace {

constexpr int kCatalogs = 24;
constexpr std::size_t kMembers = 100;  // p_rank = j/101: P(p_rank < 0.05) = 5/101 exactly

Catalog iid_catalog(std::uint64_t seed) {
  IndependentParams p;
  p.n_events = 2000;
  p.size = {1.5, 1e-6, std::numeric_limits<double>::infinity()};
  p.duration = {0.02, 1.2, 0.0};  // T ∝ S^(1/1.2), as gs-synth --t0 0.02 --gamma 1.2
  p.rest.kind = Renewal::exponential;
  p.rest.mean = 1.0;
  return synth_independent(p, seed);
}

// P(X ≤ k) for X ~ Binomial(n, q).
double binomial_cdf(int k, int n, double q) {
  double term = std::pow(1 - q, n), sum = 0;
  for (int j = 0; j <= k; ++j) {
    sum += term;
    term *= static_cast<double>(n - j) / (j + 1) * q / (1 - q);
  }
  return sum;
}

// The largest count of n tests at false-positive rate q that is not in the upper 1e-3 tail.
int binomial_upper_bound(int n, double q) {
  int hi = n;
  while (hi > 0 && 1 - binomial_cdf(hi - 1, n, q) < 1e-3) --hi;
  return hi;
}

// The smallest count of n tests at rate q that is not in the lower 1e-3 tail.
int binomial_lower_bound(int n, double q) {
  int lo = 0;
  while (lo < n && binomial_cdf(lo, n, q) < 1e-3) ++lo;
  return lo;
}

struct Rate {
  int tests = 0, below = 0, too_few = 0;
  void add(const EnsembleComparison& c) {
    if (c.too_few) {
      ++too_few;
      return;
    }
    if (c.dof == 0) return;
    ++tests;
    if (c.p_rank < 0.05) ++below;
  }
};

Rate false_positives(NullModel model, bool omori, Rate* all_classes = nullptr) {
  Rate r;
  for (int i = 0; i < kCatalogs; ++i) {
    const Catalog c = iid_catalog(1000 + i);
    const auto members = shuffle_ensemble(c, 77 + i, kMembers, model);
    if (omori) {
      const OmoriComparison oc = omori_vs_shuffled(c, 1e-6, members);
      for (const EnsembleComparison& e : oc.shuffled) r.add(e);
      if (all_classes && oc.classes_tested > 0) {
        ++all_classes->tests;
        if (oc.p_rank_all < 0.05) ++all_classes->below;
      }
    } else {
      r.add(productivity_vs_shuffled(c, 1e-6, members).shuffled);
    }
  }
  return r;
}

TEST(NullCalibration, WholeEventTestsHaveTheirNominalFalsePositiveRate) {
  const double q = 5.0 / (kMembers + 1);
  Rate all;
  const Rate per_class = false_positives(NullModel::whole_event, true, &all);
  const Rate productivity = false_positives(NullModel::whole_event, false);
  for (const auto& [what, r] : {std::pair{"omori per class", per_class}, std::pair{"omori, all classes", all},
                                std::pair{"productivity", productivity}}) {
    SCOPED_TRACE(what);
    RecordProperty(what, std::to_string(r.below) + " of " + std::to_string(r.tests) + " below 0.05");
    ASSERT_GE(r.tests, kCatalogs);  // every catalog gives at least one test
    // Two-sided binomial bounds at 1e-3 each side (tests within a catalog share events, so
    // this is a little generous; the paper shuffle below is far outside it).
    const int lo = binomial_lower_bound(r.tests, q);
    const int hi = binomial_upper_bound(r.tests, q);
    EXPECT_GE(r.below, lo) << r.below << " of " << r.tests;
    EXPECT_LE(r.below, hi) << r.below << " of " << r.tests;
  }
}

// Independent events at a rate that drifts from one 100 s block to the next by a factor ~e
// (sigma = 1: strong, to show the effect plainly; the full bed's segment rates drift by about
// e^0.26-0.40, where it is small — docs/results-runs.md): no triggering. Shuffled whole within each
// replica, the actual catalog's events crowd where the rate is high and the shuffles spread
// them evenly, so the Omori test reports triggering far more often than 5 %; shuffled within
// the drift's blocks it is back at its nominal rate.
Catalog drifting_catalog(std::uint64_t seed) {
  IndependentParams p;
  p.n_events = 2000;
  p.size = {1.5, 1e-6, std::numeric_limits<double>::infinity()};
  p.duration = {0.02, 1.2, 0.0};
  p.rest.mean = 1.0;
  p.drift = {100.0, 1.0};
  return synth_independent(p, seed);
}

Rate omori_all_classes(double block) {
  Rate all;
  for (int i = 0; i < kCatalogs; ++i) {
    const Catalog c = drifting_catalog(2000 + i);
    const OmoriComparison oc = omori_vs_shuffled(c, 1e-6, shuffle_ensemble(c, 91 + i, kMembers, NullModel::whole_event, block));
    if (oc.classes_tested == 0) continue;
    ++all.tests;
    if (oc.p_rank_all < 0.05) ++all.below;
  }
  return all;
}

TEST(NullCalibration, ADriftingRateLooksLikeTriggeringUnlessTheShufflesKeepIt) {
  const double q = 5.0 / (kMembers + 1);
  const Rate whole = omori_all_classes(0), blocks = omori_all_classes(100.0);
  RecordProperty("whole replicas", std::to_string(whole.below) + " of " + std::to_string(whole.tests));
  RecordProperty("100 s blocks", std::to_string(blocks.below) + " of " + std::to_string(blocks.tests));
  ASSERT_EQ(whole.tests, kCatalogs);
  ASSERT_EQ(blocks.tests, kCatalogs);
  const int hi = binomial_upper_bound(blocks.tests, q);
  EXPECT_GT(whole.below, hi) << whole.below << " of " << whole.tests << " against whole replicas";
  EXPECT_LE(blocks.below, hi) << blocks.below << " of " << blocks.tests << " against 100 s blocks";
}

// The same for the ratio test's calibrated rank p: a drifting rate makes successive
// inter-event times alike (both from one block's rate) more often than in a whole-replica
// shuffle. Measured on 100 catalogs of 2000 events, 100 shuffles each (2026-12-25): with the
// drift of the test above (sigma 1 per 100 s) P(R) and P(R_w) below 0.05 in 100 and 100 of 100
// against whole replicas, 4 and 2 against 100 s blocks; with sigma 0.35 (about the full bed's
// drift from segment to segment) 31 and 44 of 100, and 4 and 3.
TEST(NullCalibration, RatioTestSeesADriftingRateUnlessTheShufflesKeepIt) {
  const int hi = binomial_upper_bound(kCatalogs, 5.0 / (kMembers + 1));
  int whole[2] = {0, 0}, blocks[2] = {0, 0};
  for (int i = 0; i < kCatalogs; ++i) {
    const Catalog c = drifting_catalog(4000 + i);
    const RatioTest w = ratio_test(c, 0.0, shuffle_ensemble(c, 400 + i, kMembers, NullModel::whole_event));
    const RatioTest b = ratio_test(c, 0.0, shuffle_ensemble(c, 400 + i, kMembers, NullModel::whole_event, 100.0));
    whole[0] += w.r.ks_rank_p < 0.05;
    whole[1] += w.r_w.ks_rank_p < 0.05;
    blocks[0] += b.r.ks_rank_p < 0.05;
    blocks[1] += b.r_w.ks_rank_p < 0.05;
  }
  for (int j = 0; j < 2; ++j) {
    SCOPED_TRACE(j == 0 ? "P(R)" : "P(R_w)");
    EXPECT_GT(whole[j], hi) << whole[j] << " of " << kCatalogs << " against whole replicas";
    EXPECT_LE(blocks[j], hi) << blocks[j] << " of " << kCatalogs << " against 100 s blocks";
  }
}

TEST(NullCalibration, PaperShuffleCriesWolfOnIidCatalogsWithDurations) {
  Rate all;
  const Rate r = false_positives(NullModel::paper, true, &all);
  ASSERT_GE(r.tests, kCatalogs);
  EXPECT_GT(r.below, r.tests / 2) << r.below << " of " << r.tests;
  EXPECT_EQ(all.below, all.tests);  // every catalog "triggered"
}

// The ratio test's two p-values for P(R) and P(R_w) against the shuffles.
// - The KS p against the pooled shuffles is conservative: the shuffles are permutations of the
//   actual catalog's own events and rests, so the two samples share their values, where the KS
//   law assumes independent samples. On independent catalogs it falls below 0.05 far less often
//   than 5 %: never more false positives than it claims.
// - The rank p of the KS distance to the pool of all curves is calibrated: the actual catalog
//   is one more draw of either null model here (whose shuffles permute what an independent
//   catalog holds in random order anyway), so P(p_rank < 0.05) = 5/101 and P(p_rank <= 0.5)
//   = 50/101, within binomial bounds; the conservative KS p fails the second.
// Measured on 400 catalogs of 2000 events, 100 shuffles each (2026-12-25): KS p below 0.05 in
// 0 of 400 for either ratio and either model (10th percentile 0.46 with 20 shuffles); rank p
// below 0.05 in 18 and 19 (whole events, R and R_w), 17 and 19 (paper's shuffle) of 400, where
// 19.8 are expected; at most 0.5 in 189-199, where 198 are expected.
TEST(NullCalibration, RatioTestKsIsConservativeAndItsRankPCalibrated) {
  const double q05 = 5.0 / (kMembers + 1), q50 = 50.0 / (kMembers + 1);
  int rank_half[2] = {0, 0}, tests = 0;
  for (NullModel model : {NullModel::whole_event, NullModel::paper}) {
    SCOPED_TRACE(model == NullModel::paper ? "paper's shuffle" : "whole events");
    int ks_below[2] = {0, 0}, rank_below[2] = {0, 0};
    for (int i = 0; i < kCatalogs; ++i) {
      const Catalog c = iid_catalog(3000 + i);
      const RatioTest t = ratio_test(c, 0.0, shuffle_ensemble(c, 300 + i, kMembers, model));
      const RatioDistribution* d[2] = {&t.r, &t.r_w};
      for (int j = 0; j < 2; ++j) {
        ks_below[j] += d[j]->ks_shuffled.p < 0.05;
        rank_below[j] += d[j]->ks_rank_p < 0.05;
        rank_half[j] += d[j]->ks_rank_p <= 0.5;
      }
      ++tests;
    }
    for (int j = 0; j < 2; ++j) {
      const char* ratio = j == 0 ? "P(R)" : "P(R_w)";
      EXPECT_LE(ks_below[j], binomial_upper_bound(kCatalogs, 0.05)) << ks_below[j] << " KS for " << ratio;
      EXPECT_LE(rank_below[j], binomial_upper_bound(kCatalogs, q05)) << rank_below[j] << " rank for " << ratio;
    }
  }
  for (int j = 0; j < 2; ++j) {
    const char* ratio = j == 0 ? "P(R)" : "P(R_w)";
    EXPECT_LE(rank_half[j], binomial_upper_bound(tests, q50)) << rank_half[j] << " of " << tests << " for " << ratio;
    EXPECT_GE(rank_half[j], binomial_lower_bound(tests, q50)) << rank_half[j] << " of " << tests << " for " << ratio;
  }
}

TEST(NullCalibration, SmallClassesSayTooFew) {
  // The largest-size classes of 2000 events hold a handful of mainshocks: no p-value there.
  const Catalog c = iid_catalog(1000);
  const OmoriComparison oc = omori_vs_shuffled(c, 1e-6, shuffle_ensemble(c, 1, 10, NullModel::whole_event));
  bool some = false;
  for (std::size_t k = 0; k < oc.shuffled.size(); ++k) {
    const EnsembleComparison& e = oc.shuffled[k];
    EXPECT_EQ(e.mainshocks, oc.actual.classes[k].mainshocks);
    EXPECT_EQ(e.too_few, e.mainshocks < OmoriOptions{}.min_mainshocks);
    if (e.too_few) {
      some = true;
      EXPECT_TRUE(std::isnan(e.p) && std::isnan(e.p_rank));
      EXPECT_EQ(e.dof, 0u);
    }
  }
  EXPECT_TRUE(some);
  OmoriOptions one;
  one.min_mainshocks = 1;  // the old behaviour: every class with a mainshock gets a p
  for (const EnsembleComparison& e : omori_vs_shuffled(c, 1e-6, shuffle_ensemble(c, 1, 10), one).shuffled)
    EXPECT_EQ(e.too_few, e.mainshocks == 0);
}

TEST(NullCalibration, EtasIsStillFlaggedAgainstWholeEvents) {
  EtasParams p;
  p.mu = 1.0;
  p.t_end = 800;
  p.alpha = 0.4;
  p.K = 0.12;  // branching ratio 0.6
  p.c = 1e-3;
  p.p = 1.3;
  const Catalog c = synth_etas(p, 62).catalog;
  const std::size_t K = 1000;  // p_rank resolves 1/1001 < 1e-3
  const std::vector<Catalog> members = shuffle_ensemble(c, 5, K, NullModel::whole_event);
  const OmoriComparison oc = omori_vs_shuffled(c, 1e-6, members);
  double p_rank = 1, p_chi2 = 1;
  for (const EnsembleComparison& e : oc.shuffled)
    if (!e.too_few && e.dof > 0) {
      p_rank = std::min(p_rank, e.p_rank);
      p_chi2 = std::min(p_chi2, e.p);
    }
  EXPECT_LT(p_rank, 1e-3);
  EXPECT_LT(p_chi2, 1e-3);
  EXPECT_LT(oc.p_rank_all, 1e-3);
  // Shuffles that keep the rate on scales above 100 s still see the triggering (its delays
  // are mostly far shorter than the blocks).
  const OmoriComparison blocks = omori_vs_shuffled(c, 1e-6, shuffle_ensemble(c, 5, K, NullModel::whole_event, 100.0));
  EXPECT_LT(blocks.p_rank_all, 1e-3);
  const RatioTest rt = ratio_test(c, 0.0, members);
  // The conservative ratio test (above) still sees it, and so does its rank p.
  EXPECT_LT(rt.r.ks_shuffled.p, 1e-3);
  EXPECT_LT(rt.r_w.ks_shuffled.p, 1e-3);
  EXPECT_LT(rt.r.ks_rank_p, 1e-3);
  EXPECT_LT(rt.r_w.ks_rank_p, 1e-3);
}

}  // namespace
}  // namespace gs::seismic
