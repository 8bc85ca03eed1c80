// Shared pieces of the statistics: bins that always contain their largest value, and the
// weighted power-law fit with its Birge-ratio error scaling.
#include "seismic/stats_common.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"

namespace gs::seismic {
namespace {

TEST(CoveringBins, ContainTheLargestValue) {
  // 3e−7 · 10^3 rounds above the last edge LogBins::per_decade computes.
  const double lo = 3e-7, hi = lo * 10 * 10 * 10;
  for (std::size_t pd : {1, 2, 5, 10}) {
    const LogBins b = covering_bins(lo, hi, pd);
    EXPECT_NE(b.index(hi), LogBins::npos) << pd;
    EXPECT_NE(b.index(lo), LogBins::npos) << pd;
    EXPECT_EQ(b.size(), 3 * pd);
  }
  EXPECT_EQ(covering_bins(2.0, 2.0, 5).size(), 1u);
  EXPECT_THROW(covering_bins(0.0, 1.0, 5), InputError);
  EXPECT_THROW(covering_bins(1.0, 2.0, 0), InputError);
}

TEST(FitExponent, ExactPowerLawAndRange) {
  std::vector<double> x, y, e;
  for (int k = 0; k < 10; ++k) {
    x.push_back(std::pow(10.0, 0.5 * k));
    y.push_back(3.0 * std::pow(x.back(), -1.5));
    e.push_back(0.1 * y.back());
  }
  const ExponentFit f = fit_exponent(x, y, e, 10.0, 1e3, "test");
  EXPECT_NEAR(f.slope, -1.5, 1e-12);
  EXPECT_NEAR(f.log10_prefactor, std::log10(3.0), 1e-12);
  EXPECT_EQ(f.points, 5u);  // x = 10, 31.6, 100, 316, 1000
  EXPECT_NEAR(f.used_lo, 10.0, 1e-9);
  EXPECT_NEAR(f.used_hi, 1e3, 1e-6);
  EXPECT_EQ(f.lo, 10.0);
  // Unscaled error of a slope from points with equal sigma_log10 = 0.1/ln10.
  const double s = 0.1 / std::log(10.0);
  double sxx = 0;
  for (double lx : {1.0, 1.5, 2.0, 2.5, 3.0}) sxx += (lx - 2.0) * (lx - 2.0);
  EXPECT_NEAR(f.slope_error, s / std::sqrt(sxx), 1e-12);
  EXPECT_THROW(fit_exponent(x, y, e, 1e6, 1e7, "empty range"), InputError);
}

TEST(FitExponent, ScatterBeyondTheErrorBarsWidensTheError) {
  std::vector<double> x, y, e;
  for (int k = 0; k < 20; ++k) {
    x.push_back(std::pow(10.0, 0.2 * k));
    y.push_back(std::pow(x.back(), 2.0) * (k % 2 ? 1.5 : 1 / 1.5));  // ±0.18 dex
    e.push_back(0.01 * y.back());                                    // bars claim 0.004 dex
  }
  const ExponentFit f = fit_exponent(x, y, e, 0, kInf, "test");
  EXPECT_GT(f.chi2_per_dof, 100.0);
  const double unscaled = f.slope_error / std::sqrt(f.chi2_per_dof);
  EXPECT_NEAR(f.slope, 2.0, 5 * f.slope_error);
  EXPECT_GT(f.slope_error, 10 * unscaled);
}

}  // namespace
}  // namespace gs::seismic
