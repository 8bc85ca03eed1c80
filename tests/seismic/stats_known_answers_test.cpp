// gs-stats on catalogs with known answers, for the defects of issue 14 (each test failed
// before its fix): Båth's prediction cut at S_c, gamma fitted against the bins' mean size,
// and zero inter-event times warned about.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "seismic/stats_report.hpp"
#include "seismic/synth.hpp"

namespace gs::seismic {
namespace {

Catalog iid(std::size_t n, double beta, double gamma, std::uint64_t seed) {
  IndependentParams p;
  p.n_events = n;
  p.size = {beta, 1e-6, std::numeric_limits<double>::infinity()};
  p.duration = {0.02, gamma, 0.0};
  p.rest.kind = Renewal::exponential;
  return synth_independent(p, seed);
}

StatsOptions quick() {
  StatsOptions o;
  o.s_c = {1e-6};
  o.powerlaw.bootstrap = 0;
  return o;
}

// Independent sizes above S_c = s_min: the aftershocks' law is truncated at S_c, and the
// geometric Båth ratio per bin is exp E[D | S_ms] with L = ln(S_ms/S_c) (aftershock.hpp).
// With the beta fit's x_min forced to 4 S_c, a prediction cut at x_min falls well below.
TEST(StatsKnownAnswers, BathPredictionIsCutAtSc) {
  const Catalog c = iid(40000, 1.6, 1.2, 5);
  StatsOptions o = quick();
  o.powerlaw.x_min = 4e-6;
  const StatsReport r = compute_stats(c, EnsembleView({}), o);
  ASSERT_TRUE(r.aftershocks);
  const Bath& b = r.aftershocks->bath;
  int checked = 0;
  for (std::size_t k = 0; k < b.center.size(); ++k) {
    if (b.count[k] < 300 || b.center[k] < 1e-5) continue;
    ++checked;
    EXPECT_NEAR(b.geometric_ratio[k], b.predicted_geometric[k], 4 * b.geometric_ratio_error[k])
        << "S_ms " << b.center[k] << " count " << b.count[k];
  }
  EXPECT_GE(checked, 3);
}

// T = t0 (S/s_min)^(1/gamma) exactly: the bin means of T and S obey it closely, the bins'
// geometric centres (for beta = 1.6 the events crowd a bin's lower edge) do not.
TEST(StatsKnownAnswers, GammaIsFittedAgainstTheMeanSize) {
  const Catalog c = iid(60000, 1.6, 1.3, 6);
  const StatsReport r = compute_stats(c, EnsembleView({}), quick());
  ASSERT_TRUE(r.duration);
  EXPECT_NEAR(r.duration->gamma.value, 1.3, 0.002) << "+- " << r.duration->gamma.error;
}

TEST(StatsKnownAnswers, ZeroInterEventTimesAreWarnedAbout) {
  Catalog c = iid(3000, 1.5, 1.2, 7);
  EXPECT_EQ(compute_stats(c, EnsembleView({}), quick()).warnings.size(), 0u);
  for (std::size_t i = 1; i < c.count(); i += 3) {  // every third event at its predecessor's onset
    c.onset[i] = c.onset[i - 1];
    c.duration[i - 1] = 0;
  }
  const StatsReport r = compute_stats(c, EnsembleView({}), quick());
  EXPECT_EQ(r.zero_inter_event, 1000u);
  EXPECT_EQ(r.inter_event, 2999u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("1000 of 2999 inter-event times are 0"), std::string::npos) << r.warnings[0];
  EXPECT_NE(stats_summary(r).find("# warning: 1000 of 2999"), std::string::npos);
}

}  // namespace
}  // namespace gs::seismic
