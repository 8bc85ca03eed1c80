// Result types and small helpers shared by the gs-stats statistics (powerlaw, interevent,
// ratio, correlation, aftershock).
//
// Every fitted number is an Estimate (value ± one standard error) inside an ExponentFit that
// also records the range it was fitted over: the range asked for (lo, hi) and the x-span of
// the points that were actually used (used_lo, used_hi), and how many points those were.
//
// fit_exponent(x, y, y_err, lo, hi): y ∝ x^slope by weighted least squares on
// (log10 x, log10 y) with sigma_log10 = y_err / (y ln 10), over the points with lo ≤ x ≤ hi,
// y > 0 and y_err > 0 (others skipped), through fit_line() of fit.hpp. The slope's standard
// error is scaled up by the Birge ratio sqrt(chi2/(n−2)) when that exceeds 1 (error bars that
// underestimate the scatter around the line, e.g. curvature, must not give a spuriously tight
// exponent); it is never scaled down. Fewer than 2 usable points in [lo, hi] throw
// gs::InputError naming `what` and the range.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "seismic/binning.hpp"

namespace gs::seismic {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct Estimate {
  double value = kNaN;
  double error = kNaN;  // one standard error
};

struct ExponentFit {
  double slope = kNaN;        // exponent of y ∝ x^slope (negative for a decay)
  double slope_error = kNaN;  // one standard error (Birge-scaled, see above)
  double log10_prefactor = kNaN;
  double lo = 0, hi = kInf;               // range of x asked for
  double used_lo = kNaN, used_hi = kNaN;  // x-span of the points used
  std::size_t points = 0;
  double chi2_per_dof = kNaN;
};

// Log bins of 1/per_decade decades from lo that are sure to contain hi: LogBins::per_decade
// rounds its last edge, which can fall an ulp below hi (then the largest value would be
// dropped silently); in that case the same number of bins is stretched to end at hi exactly.
// hi == lo gets one bin of 1/per_decade decades. Needs 0 < lo ≤ hi and per_decade ≥ 1.
LogBins covering_bins(double lo, double hi, std::size_t per_decade);

// %.6g of v, for error messages (std::to_string prints 1e-6 as 0.000001).
std::string format_number(double v);

ExponentFit fit_exponent(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& y_err, double lo, double hi,
                         const std::string& what);

}  // namespace gs::seismic
