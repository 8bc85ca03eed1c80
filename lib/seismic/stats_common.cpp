// Weighted power-law fit on log-log axes; contract in stats_common.hpp.
#include "seismic/stats_common.hpp"

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "seismic/fit.hpp"

namespace gs::seismic {

LogBins covering_bins(double lo, double hi, std::size_t per_decade) {
  if (per_decade == 0) throw InputError("covering_bins: bins per decade must be >= 1");
  if (!(lo > 0) || !(hi >= lo) || !std::isfinite(hi))
    throw InputError("covering_bins: need 0 < lo <= hi, got lo=" + format_number(lo) +
                     " hi=" + format_number(hi));
  const double top = hi > lo ? hi : lo * std::pow(10.0, 1.0 / static_cast<double>(per_decade));
  return LogBins::per_decade(lo, top, per_decade);
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

ExponentFit fit_exponent(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& y_err, double lo, double hi,
                         const std::string& what) {
  if (x.size() != y.size() || y.size() != y_err.size())
    throw InputError(what + ": x, y and y_err lengths differ");
  std::vector<double> lx, ly, ls;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] >= lo && x[i] <= hi) || !(x[i] > 0) || !(y[i] > 0) || !(y_err[i] > 0) ||
        !std::isfinite(y[i]) || !std::isfinite(y_err[i]))
      continue;
    lx.push_back(std::log10(x[i]));
    ly.push_back(std::log10(y[i]));
    ls.push_back(y_err[i] / (y[i] * std::log(10.0)));
  }
  if (lx.size() < 2)
    throw InputError(what + ": only " + std::to_string(lx.size()) +
                     " usable point(s) in the fit range [" + format_number(lo) + ", " +
                     format_number(hi) + "], need at least 2");
  const LineFit f = fit_line(lx, ly, ls);
  ExponentFit e;
  e.slope = f.slope;
  e.log10_prefactor = f.intercept;
  e.lo = lo;
  e.hi = hi;
  e.used_lo = std::pow(10.0, f.x_min);
  e.used_hi = std::pow(10.0, f.x_max);
  e.points = f.n;
  e.slope_error = f.slope_se;
  if (f.n > 2) {
    e.chi2_per_dof = f.chi2 / static_cast<double>(f.n - 2);
    if (e.chi2_per_dof > 1) e.slope_error *= std::sqrt(e.chi2_per_dof);
  }
  return e;
}

}  // namespace gs::seismic
