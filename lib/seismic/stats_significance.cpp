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

KsTwoSampleAccumulator::KsTwoSampleAccumulator(std::vector<double> a) : na_(a.size()) {
  sort_ascending(a);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a_.empty() || a_.back() != a[i]) {
      a_.push_back(a[i]);
      a_le_.push_back(0);
    }
    a_le_.back() = i + 1;
  }
  below_.assign(a_.size() + 1, 0);
  equal_.assign(a_.size(), 0);
  search_ = SortedSearch(a_);
}

void KsTwoSampleAccumulator::add(const std::vector<double>& b) {
  nb_ += b.size();
  auto count = [this](double v, std::size_t j) {
    if (j < a_.size() && a_[j] == v)
      ++equal_[j];
    else
      ++below_[j];
  };
  if (std::any_of(b.begin(), b.end(), [](double v) { return std::isnan(v); })) {
    for (double v : b) count(v, search_.lower_bound(a_, v));
    return;
  }
  // Only counts are kept, so b may be visited in ascending order: then lower_bound in a_ only
  // moves up, a merge instead of a search per value (a cache miss or two each at 10^6).
  std::vector<double> s = b;
  sort_ascending(s);
  std::size_t j = 0;
  for (double v : s) {
    while (j < a_.size() && a_[j] < v) ++j;
    count(v, j);
  }
}

KsTest KsTwoSampleAccumulator::finish() const {
  if (na_ == 0 || nb_ == 0)
    throw InputError("ks_two_sample: need values in both samples (got " + std::to_string(na_) +
                     " and " + std::to_string(nb_) + ")");
  const double na = static_cast<double>(na_), nb = static_cast<double>(nb_);
  // ks_two_sample evaluates |i/na − j/nb| at every distinct value of the union (i, j: counts
  // <= it) until one sample is used up; the largest of those is reached at a value of a, or
  // at the largest b below a value of a (F_a is constant between values of a and F_b
  // monotone; division and subtraction are monotone in floating point too), and values
  // after one sample is used up only shrink the difference.
  double d = 0;
  std::size_t a_prev = 0, b_le = 0;
  for (std::size_t j = 0; j < a_.size(); ++j) {
    const std::size_t b_lt = b_le + below_[j];
    d = std::max(d, std::fabs(static_cast<double>(a_prev) / na - static_cast<double>(b_lt) / nb));
    b_le = b_lt + equal_[j];
    d = std::max(d, std::fabs(static_cast<double>(a_le_[j]) / na - static_cast<double>(b_le) / nb));
    a_prev = a_le_[j];
  }
  KsTest t;
  t.d = d;
  t.n1 = na_;
  t.n2 = nb_;
  t.p = ks_p(d, na * nb / (na + nb));
  return t;
}

namespace {
constexpr std::size_t kUniformBins = std::size_t{1} << 18;
constexpr double kUniformScale = static_cast<double>(kUniformBins);
std::size_t uniform_bin(double v) {
  if (!(v > 0) || !(v < 1)) throw InputError("ks_uniform: values must lie in the open interval (0, 1)");
  return std::min(kUniformBins - 1, static_cast<std::size_t>(v * kUniformScale));
}
}  // namespace

KsUniformAccumulator::KsUniformAccumulator() : count_(kUniformBins, 0) {}

void KsUniformAccumulator::count(const std::vector<double>& v) {
  for (double x : v) ++count_[uniform_bin(x)];
  n_ += v.size();
}

void KsUniformAccumulator::start_collecting() {
  if (n_ == 0) return;
  const double n = static_cast<double>(n_);
  // Bin k = [k, k+1)/2^18 holds the values of ranks C..C+c−1 (0-based). ks_uniform's terms
  // (i+1)/n − v_i and v_i − i/n are there at most U = max((C+c)/n − lo, hi − C/n) and, for
  // i = C+c−1 and i = C, at least L = max((C+c)/n − hi, lo − C/n). The supremum D >= max L,
  // so only bins with U >= max L can hold it (a margin of 1e−9 covers the rounding here).
  std::vector<double> upper(kUniformBins, -1.0);
  double lower = 0;
  std::size_t c_before = 0;
  before_.assign(kUniformBins, 0);
  for (std::size_t k = 0; k < kUniformBins; ++k) {
    const std::size_t c = count_[k];
    before_[k] = c_before;
    if (c > 0) {
      const double lo = static_cast<double>(k) / kUniformScale, hi = static_cast<double>(k + 1) / kUniformScale;
      const double top = static_cast<double>(c_before + c) / n, bottom = static_cast<double>(c_before) / n;
      upper[k] = std::max(top - lo, hi - bottom);
      lower = std::max(lower, std::max(top - hi, lo - bottom));
    }
    c_before += c;
  }
  slot_.assign(kUniformBins, -1);
  for (std::size_t k = 0; k < kUniformBins; ++k) {
    if (count_[k] == 0 || upper[k] < lower - 1e-9) continue;
    slot_[k] = static_cast<long>(kept_.size());
    kept_.emplace_back();
    kept_.back().reserve(count_[k]);
    kept_bin_.push_back(k);
  }
}

void KsUniformAccumulator::collect(const std::vector<double>& v) {
  for (double x : v) {
    const long s = slot_[uniform_bin(x)];
    if (s >= 0) kept_[static_cast<std::size_t>(s)].push_back(x);
  }
}

KsTest KsUniformAccumulator::finish() const {
  if (n_ == 0) throw InputError("ks_uniform: no values");
  const double n = static_cast<double>(n_);
  double d = 0;
  for (std::size_t s = 0; s < kept_.size(); ++s) {
    std::vector<double> v = kept_[s];
    std::sort(v.begin(), v.end());
    const std::size_t c0 = before_[kept_bin_[s]];
    for (std::size_t j = 0; j < v.size(); ++j) {
      const std::size_t i = c0 + j;
      d = std::max(d, static_cast<double>(i + 1) / n - v[j]);
      d = std::max(d, v[j] - static_cast<double>(i) / n);
    }
  }
  KsTest t;
  t.d = d;
  t.n1 = n_;
  t.p = ks_p(d, n);
  return t;
}

}  // namespace gs::seismic
