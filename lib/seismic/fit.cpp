// Straight-line least squares; formulas in fit.hpp.
#include "seismic/fit.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace gs::seismic {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_inputs(const std::vector<double>& x, const std::vector<double>& y, const char* who) {
  if (x.size() != y.size())
    throw InputError(std::string(who) + ": x has " + std::to_string(x.size()) +
                     " points, y has " + std::to_string(y.size()));
  if (x.size() < 2)
    throw InputError(std::string(who) + ": need at least 2 points, got " +
                     std::to_string(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw InputError(std::string(who) + ": non-finite value at point " + std::to_string(i));
}

void set_range(LineFit& f, const std::vector<double>& x) {
  f.x_min = x[0];
  f.x_max = x[0];
  for (double v : x) {
    if (v < f.x_min) f.x_min = v;
    if (v > f.x_max) f.x_max = v;
  }
}

}  // namespace

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  check_inputs(x, y, "fit_line");
  const std::size_t n = x.size();
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0)) throw InputError("fit_line: all " + std::to_string(n) + " x values are equal");
  LineFit f;
  f.n = n;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  double rss = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = y[i] - f.intercept - f.slope * x[i];
    rss += r * r;
  }
  f.chi2 = rss;
  if (n > 2) {
    const double s2 = rss / static_cast<double>(n - 2);
    f.slope_se = std::sqrt(s2 / sxx);
    f.intercept_se = std::sqrt(s2 * (1.0 / static_cast<double>(n) + mx * mx / sxx));
  } else {
    f.slope_se = kNaN;
    f.intercept_se = kNaN;
  }
  set_range(f, x);
  return f;
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y,
                 const std::vector<double>& sigma) {
  check_inputs(x, y, "fit_line");
  if (sigma.size() != x.size())
    throw InputError("fit_line: sigma has " + std::to_string(sigma.size()) + " points, x has " +
                     std::to_string(x.size()));
  const std::size_t n = x.size();
  // Centre on the weighted mean of x for accuracy, then shift the intercept back.
  double w_sum = 0, wx = 0, wy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(sigma[i] > 0) || !std::isfinite(sigma[i]))
      throw InputError("fit_line: sigma must be positive and finite, point " + std::to_string(i));
    const double w = 1.0 / (sigma[i] * sigma[i]);
    w_sum += w;
    wx += w * x[i];
    wy += w * y[i];
  }
  const double mx = wx / w_sum, my = wy / w_sum;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = 1.0 / (sigma[i] * sigma[i]);
    sxx += w * (x[i] - mx) * (x[i] - mx);
    sxy += w * (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0)) throw InputError("fit_line: all " + std::to_string(n) + " x values are equal");
  LineFit f;
  f.n = n;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  // With centred sums, Δ/W = sxx: se(b)² = 1/sxx, se(a)² = 1/W + mx²/sxx.
  f.slope_se = std::sqrt(1.0 / sxx);
  f.intercept_se = std::sqrt(1.0 / w_sum + mx * mx / sxx);
  double chi2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = (y[i] - f.intercept - f.slope * x[i]) / sigma[i];
    chi2 += r * r;
  }
  f.chi2 = chi2;
  set_range(f, x);
  return f;
}

LineFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y, double lo,
                      double hi) {
  if (x.size() != y.size())
    throw InputError("fit_power_law: x has " + std::to_string(x.size()) + " points, y has " +
                     std::to_string(y.size()));
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0) || !(y[i] > 0) || !std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    if (x[i] < lo || x[i] > hi) continue;
    lx.push_back(std::log10(x[i]));
    ly.push_back(std::log10(y[i]));
  }
  if (lx.size() < 2)
    throw InputError("fit_power_law: only " + std::to_string(lx.size()) +
                     " positive points in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], need at least 2");
  return fit_line(lx, ly);
}

}  // namespace gs::seismic
