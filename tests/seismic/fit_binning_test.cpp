// fit.hpp and binning.hpp against exact answers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "seismic/binning.hpp"
#include "seismic/fit.hpp"

namespace gs::seismic {
namespace {

TEST(FitLine, ExactLineHasZeroError) {
  const std::vector<double> x{0, 1, 2, 3, 4}, y{1, 3, 5, 7, 9};
  const LineFit f = fit_line(x, y);
  EXPECT_NEAR(f.slope, 2.0, 1e-14);
  EXPECT_NEAR(f.intercept, 1.0, 1e-14);
  EXPECT_NEAR(f.slope_se, 0.0, 1e-14);
  EXPECT_EQ(f.n, 5u);
}

TEST(FitLine, StandardErrorsMatchHandComputation) {
  // x = 0,1,2, y = 0,2,1: b = 0.5, a = 0.5, RSS = 1.5, s² = 1.5, Sxx = 2.
  const LineFit f = fit_line({0, 1, 2}, {0, 2, 1});
  EXPECT_NEAR(f.slope, 0.5, 1e-14);
  EXPECT_NEAR(f.intercept, 0.5, 1e-14);
  EXPECT_NEAR(f.slope_se, std::sqrt(1.5 / 2.0), 1e-14);
  EXPECT_NEAR(f.intercept_se, std::sqrt(1.5 * (1.0 / 3 + 1.0 / 2)), 1e-14);
}

TEST(FitLine, WeightedWithEqualSigmaMatchesOls) {
  const std::vector<double> x{0, 1, 2, 3}, y{0.1, 0.9, 2.2, 2.8};
  const LineFit a = fit_line(x, y), b = fit_line(x, y, {0.5, 0.5, 0.5, 0.5});
  EXPECT_NEAR(a.slope, b.slope, 1e-13);
  EXPECT_NEAR(a.intercept, b.intercept, 1e-13);
  EXPECT_NEAR(b.slope_se, 0.5 / std::sqrt(5.0), 1e-14);  // sigma/sqrt(Sxx), Sxx = 5
}

TEST(FitLine, BadInputThrows) {
  EXPECT_THROW(fit_line({1}, {1}), InputError);
  EXPECT_THROW(fit_line({1, 1, 1}, {1, 2, 3}), InputError);
  EXPECT_THROW(fit_line({1, 2}, {1, NAN}), InputError);
}

TEST(FitPowerLaw, RecoversExponentInRange) {
  std::vector<double> x, y;
  for (int i = 1; i <= 100; ++i) {
    x.push_back(i);
    y.push_back(i < 50 ? 3.0 * std::pow(i, -1.5) : 1.0);  // range 1..49 is a power law
  }
  const LineFit f = fit_power_law(x, y, 1.0, 49.0);
  EXPECT_NEAR(f.slope, -1.5, 1e-12);
  EXPECT_NEAR(f.intercept, std::log10(3.0), 1e-12);
  EXPECT_EQ(f.n, 49u);
}

// index_upward walks non-decreasing values (and restarts on a smaller one) to index()'s bins.
TEST(LogBins, IndexUpwardEqualsIndex) {
  const gs::seismic::LogBins b = gs::seismic::LogBins::per_decade(1e-3, 1e2, 5);
  std::vector<double> v = {0.0, 1e-4, 1e-3, 1e-3, 2e-3, b.upper(3), b.upper(3), 0.5, 1e2, b.lower(b.size() - 1), 1e2,
                           1e3, 5.0, 5.0, 7.0, NAN, 8.0};
  for (int i = 0; i < 2000; ++i) v.push_back(1e-3 * std::pow(10.0, 5.0 * i / 2000.0));
  for (double x = 1e-3; x <= 1e2; x *= 3.1) v.push_back(x);  // ~2.5 bins a step: the jumps
  for (std::size_t i = 0; i < b.size(); ++i) v.push_back(b.lower(i));  // every edge exactly
  std::size_t cursor = 0;
  for (double x : v) EXPECT_EQ(b.index_upward(x, cursor), b.index(x)) << x;
}

TEST(LogBins, EdgesAndIndex) {
  const LogBins b(1.0, 1000.0, 3);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_NEAR(b.upper(0), 10.0, 1e-12);
  EXPECT_EQ(b.index(1.0), 0u);
  EXPECT_EQ(b.index(b.upper(0)), 1u);  // left-closed
  EXPECT_EQ(b.index(1000.0), 2u);      // last bin closed
  EXPECT_EQ(b.index(0.5), LogBins::npos);
  EXPECT_EQ(b.index(1001.0), LogBins::npos);
  EXPECT_EQ(b.index(NAN), LogBins::npos);
  EXPECT_NEAR(b.center(1), 100.0 / std::sqrt(10.0), 1e-12);
  EXPECT_EQ(LogBins::per_decade(1.0, 1000.0, 5).size(), 15u);
}

TEST(LogHistogram, DensityIntegratesToInsideFraction) {
  const LogBins b(1.0, 100.0, 4);
  const std::vector<double> v{1, 2, 5, 10, 50, 99, 200, 0.1};
  const Histogram h = log_histogram(b, v);
  double integral = 0;
  std::size_t total = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    integral += h.density[k] * b.width(k);
    total += h.count[k];
  }
  EXPECT_EQ(total, 6u);
  EXPECT_NEAR(integral, 6.0 / 8.0, 1e-12);
}

TEST(BinMeans, MeansAndStandardErrors) {
  const LogBins b(1.0, 100.0, 2);
  const BinnedMeans m = bin_means(b, {2, 3, 4, 50}, {1, 2, 3, 7});
  EXPECT_EQ(m.count[0], 3u);
  EXPECT_NEAR(m.y_mean[0], 2.0, 1e-14);
  EXPECT_NEAR(m.y_sem[0], 1.0 / std::sqrt(3.0), 1e-14);
  EXPECT_NEAR(m.x_mean[0], 3.0, 1e-14);
  EXPECT_EQ(m.count[1], 1u);
  EXPECT_TRUE(std::isnan(m.y_sem[1]));
  EXPECT_EQ(m.nonempty(2).size(), 1u);
}

}  // namespace
}  // namespace gs::seismic

// pow() rounding once put the last edge one ulp below hi and silently dropped the largest
// value (found by the statistics work): hi must always be binned.
TEST(LogBinsPerDecade, AlwaysContainsHi) {
  // lo = m 10^e and hi = m 10^(e+d) computed independently, as data extremes are: about one
  // case in ten put lo·10^(n/per) one ulp below hi before the fix.
  int cases = 0;
  for (int e = -9; e < 3; ++e)
    for (int m = 1; m < 10; ++m)
      for (std::size_t per : {1u, 3u, 5u, 10u})
        for (int d = 1; d < 5; ++d) {
          const double lo = m * std::pow(10.0, e), hi = m * std::pow(10.0, e + d);
          const auto b = gs::seismic::LogBins::per_decade(lo, hi, per);
          ASSERT_NE(b.index(hi), gs::seismic::LogBins::npos) << lo << " " << hi << " " << per;
          ASSERT_NE(b.index(lo), gs::seismic::LogBins::npos);
          ++cases;
        }
  EXPECT_EQ(cases, 12 * 9 * 4 * 4);
}
