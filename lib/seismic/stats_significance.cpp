// KS and chi-square tests; formulas in stats_significance.hpp.
#include "seismic/stats_significance.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace gs::seismic {
namespace {

constexpr double kPi = 3.14159265358979323846;

double ks_p(double d, double n_eff) {
  const double s = std::sqrt(n_eff);
  return kolmogorov_survival((s + 0.12 + 0.11 / s) * d);
}

// Regularised lower incomplete gamma P(a, x) by its series (x < a + 1) and the upper one
// Q(a, x) by the Lentz continued fraction (x ≥ a + 1); Numerical Recipes §6.2.
double gamma_p_series(double a, double x) {
  double ap = a, sum = 1.0 / a, del = sum;
  for (int i = 0; i < 10000; ++i) {
    ap += 1;
    del *= x / ap;
    sum += del;
    if (std::fabs(del) < std::fabs(sum) * 1e-16) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

double gamma_q_fraction(double a, double x) {
  constexpr double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1) < 1e-16) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double kolmogorov_survival(double lambda) {
  if (!(lambda > 0)) return 1.0;
  if (lambda < 1.18) {
    // 1 − Q = sqrt(2π)/λ Σ_j exp(−(2j−1)² π² / (8 λ²)), fast for small λ.
    const double y = std::exp(-kPi * kPi / (8 * lambda * lambda));
    const double cdf =
        std::sqrt(2 * kPi) / lambda * (y + std::pow(y, 9) + std::pow(y, 25) + std::pow(y, 49));
    return std::clamp(1.0 - cdf, 0.0, 1.0);
  }
  const double x = std::exp(-2 * lambda * lambda);
  const double q = 2 * (x - std::pow(x, 4) + std::pow(x, 9) - std::pow(x, 16));
  return std::clamp(q, 0.0, 1.0);
}

double chi2_survival(double chi2, double dof) {
  if (!(dof > 0)) throw InputError("chi2_survival: degrees of freedom must be > 0");
  if (!(chi2 > 0)) return 1.0;
  const double a = dof / 2, x = chi2 / 2;
  return x < a + 1 ? 1.0 - gamma_p_series(a, x) : gamma_q_fraction(a, x);
}

KsTest ks_uniform(std::vector<double> v) {
  if (v.empty()) throw InputError("ks_uniform: no values");
  std::sort(v.begin(), v.end());
  if (!(v.front() > 0) || !(v.back() < 1))
    throw InputError("ks_uniform: values must lie in the open interval (0, 1)");
  const double n = static_cast<double>(v.size());
  double d = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    d = std::max(d, static_cast<double>(i + 1) / n - v[i]);
    d = std::max(d, v[i] - static_cast<double>(i) / n);
  }
  KsTest t;
  t.d = d;
  t.n1 = v.size();
  t.p = ks_p(d, n);
  return t;
}

KsTest ks_two_sample(std::vector<double> a, std::vector<double> b) {
  if (a.empty() || b.empty())
    throw InputError("ks_two_sample: need values in both samples (got " + std::to_string(a.size()) +
                     " and " + std::to_string(b.size()) + ")");
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  std::size_t i = 0, j = 0;
  double d = 0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] == x) ++i;
    while (j < b.size() && b[j] == x) ++j;
    d = std::max(d, std::fabs(static_cast<double>(i) / na - static_cast<double>(j) / nb));
  }
  KsTest t;
  t.d = d;
  t.n1 = a.size();
  t.n2 = b.size();
  t.p = ks_p(d, na * nb / (na + nb));
  return t;
}

Chi2Test chi2_two_sample(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
  if (a.size() != b.size()) throw InputError("chi2_two_sample: histograms have different bins");
  double ta = 0, tb = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ta += static_cast<double>(a[k]);
    tb += static_cast<double>(b[k]);
  }
  if (!(ta > 0) || !(tb > 0)) throw InputError("chi2_two_sample: a histogram is empty");
  const double ra = std::sqrt(tb / ta), rb = std::sqrt(ta / tb);
  Chi2Test t;
  t.chi2 = 0;
  std::size_t used = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double ak = static_cast<double>(a[k]), bk = static_cast<double>(b[k]);
    if (ak + bk == 0) continue;
    ++used;
    const double diff = ra * ak - rb * bk;
    t.chi2 += diff * diff / (ak + bk);
  }
  if (used < 2) throw InputError("chi2_two_sample: fewer than 2 non-empty bins");
  t.dof = used - 1;
  t.p = chi2_survival(t.chi2, static_cast<double>(t.dof));
  return t;
}

}  // namespace gs::seismic
