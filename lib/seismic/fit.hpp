// Generic straight-line least squares, with standard errors. SHARED HELPER: every fit in
// lib/seismic (spectrum's delta, stats' gamma, alpha, p, ...) goes through here; do not
// duplicate it elsewhere.
//
// Model y = a + b x.
//   fit_line(x, y)            ordinary least squares; the standard errors come from the
//                              residuals, s² = RSS/(n−2):  se(b)² = s²/Sxx,
//                              se(a)² = s² (1/n + x̄²/Sxx), Sxx = Σ(x−x̄)².
//   fit_line(x, y, sigma)     weighted least squares with w_i = 1/sigma_i² (sigma_i > 0, the
//                              one-standard-error bars of y_i). Standard errors are the
//                              textbook ones for known sigma: se(b)² = W/Δ, se(a)² = Σwx²/Δ,
//                              Δ = W Σwx² − (Σwx)², W = Σw. chi2 = Σ w (y − a − b x)² is
//                              returned so a caller can rescale by sqrt(chi2/(n−2)) if the bars
//                              are not trusted.
//   fit_power_law(x, y, lo, hi) y ∝ x^b: the OLS line through (log10 x, log10 y) over the
//                              points with lo ≤ x ≤ hi and x, y > 0 (others skipped). The
//                              returned slope is the exponent b (negative for a decay), the
//                              intercept is log10 of the prefactor.
//
// Needs at least 2 points (3 for residual-based errors; with exactly 2 the errors are NaN).
// Fewer points, mismatched lengths or a degenerate x (all equal) throw gs::InputError with
// the offending count. Non-finite inputs throw gs::InputError naming the index.
#pragma once

#include <cstddef>
#include <vector>

namespace gs::seismic {

struct LineFit {
  double slope = 0;         // b
  double intercept = 0;     // a
  double slope_se = 0;      // one standard error of b
  double intercept_se = 0;  // one standard error of a
  double chi2 = 0;          // Σ w r² (w = 1 for OLS, so chi2 = RSS)
  std::size_t n = 0;        // points used
  double x_min = 0;         // range of x actually fitted (log10 x for fit_power_law)
  double x_max = 0;
};

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y,
                 const std::vector<double>& sigma);

// y ∝ x^slope over lo ≤ x ≤ hi (pass lo = 0, hi = inf for all positive points).
LineFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y, double lo,
                      double hi);

}  // namespace gs::seismic
