// Size / rest-time cross-correlation c(n); see correlation.hpp.
#include "seismic/correlation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "seismic/stats_common.hpp"
#include "seismic/stats_select.hpp"

namespace gs::seismic {
namespace {

// Standardise in place over the finite entries; NaN stays NaN.
void standardise(std::vector<double>& v, const char* name) {
  double sum = 0, n = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      sum += x;
      n += 1;
    }
  if (n < 2) throw InputError(std::string("cross_correlation: fewer than 2 values of ") + name);
  const double mean = sum / n;
  double ss = 0;
  for (double x : v)
    if (std::isfinite(x)) ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / n);
  if (!(sd > 0)) throw InputError(std::string("cross_correlation: ") + name + " has zero variance");
  for (double& x : v)
    if (std::isfinite(x)) x = (x - mean) / sd;
}

struct Lags {
  std::vector<double> c, error;
  std::vector<std::size_t> pairs;
  std::size_t nonpositive = 0;
};

Lags correlate(const Selection& s, int max_lag) {
  const std::size_t n = s.count();
  std::vector<double> x(n), y(n, kNaN);
  Lags out;
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = std::log10(s.size[k]);
    if (std::isnan(s.tau_w[k])) continue;
    if (s.tau_w[k] > 0)
      y[k] = std::log10(s.tau_w[k]);
    else
      ++out.nonpositive;
  }
  standardise(x, "log10 S");
  standardise(y, "log10 tau_w");
  for (int lag = -max_lag; lag <= max_lag; ++lag) {
    const long shift = 1L + lag;  // y index = k + shift
    double sum = 0, sum2 = 0;
    std::size_t m = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const long j = static_cast<long>(k) + shift;
      if (j < 0 || j >= static_cast<long>(n)) continue;
      const auto ju = static_cast<std::size_t>(j);
      if (s.replica[ju] != s.replica[k] || !std::isfinite(y[ju])) continue;
      const double p = x[k] * y[ju];
      sum += p;
      sum2 += p * p;
      ++m;
    }
    if (m < 2)
      throw InputError("cross_correlation: " + std::to_string(m) +
                       " pairs at lag n = " + std::to_string(lag) + ", need at least 2");
    const double md = static_cast<double>(m), mean = sum / md;
    const double var = std::max(0.0, (sum2 - sum * mean) / (md - 1));
    out.c.push_back(mean);
    out.error.push_back(std::sqrt(var / md));
    out.pairs.push_back(m);
  }
  return out;
}

}  // namespace

CrossCorrelation cross_correlation(const Catalog& catalog, double s_c, int max_lag,
                                   const std::vector<Catalog>& shuffled) {
  if (max_lag < 0) throw InputError("cross_correlation: max_lag must be >= 0");
  const Selection sel = select_events(catalog, s_c);
  Lags a = correlate(sel, max_lag);
  CrossCorrelation cc;
  cc.s_c = s_c;
  for (int lag = -max_lag; lag <= max_lag; ++lag) cc.lag.push_back(lag);
  cc.c = std::move(a.c);
  cc.error = std::move(a.error);
  cc.pairs = std::move(a.pairs);
  cc.n_nonpositive = a.nonpositive;
  if (shuffled.empty()) return cc;
  const std::size_t L = cc.lag.size();
  std::vector<double> sum(L, 0.0), sum2(L, 0.0);
  for (const Catalog& sc : shuffled) {
    const Lags b = correlate(select_events(sc, s_c), max_lag);
    for (std::size_t k = 0; k < L; ++k) {
      sum[k] += b.c[k];
      sum2[k] += b.c[k] * b.c[k];
    }
    ++cc.members;
  }
  const double m = static_cast<double>(cc.members);
  for (std::size_t k = 0; k < L; ++k) {
    cc.shuffled_mean.push_back(sum[k] / m);
    cc.shuffled_sd.push_back(
        cc.members > 1 ? std::sqrt(std::max(0.0, (sum2[k] - sum[k] * sum[k] / m) / (m - 1)))
                       : kNaN);
  }
  return cc;
}

SizeRestBinned rest_after_size(const Catalog& catalog, double s_c, std::size_t bins_per_decade) {
  const Selection sel = select_events(catalog, s_c);
  std::vector<double> x, y;
  for (std::size_t k = 0; k + 1 < sel.count(); ++k) {
    if (sel.replica[k + 1] != sel.replica[k] || !(sel.tau_w[k + 1] > 0)) continue;
    x.push_back(sel.size[k]);
    y.push_back(std::log10(sel.tau_w[k + 1]));
  }
  if (x.size() < 2)
    throw InputError("rest_after_size: " + std::to_string(x.size()) +
                     " (size, next positive rest time) pairs, need at least 2");
  const auto [lo, hi] = std::minmax_element(sel.size.begin(), sel.size.end());
  SizeRestBinned r;
  r.s_c = s_c;
  r.pairs = x.size();
  r.bins = bin_means(covering_bins(*lo, *hi, bins_per_decade), x, y);
  return r;
}

CorrelationStream::CorrelationStream(const Catalog& catalog, double s_c, int max_lag)
    : max_lag_(max_lag) {
  try {
    cc_ = cross_correlation(catalog, s_c, max_lag);
  } catch (const InputError& e) {
    error_ = e.what();
    return;
  }
  sum_.assign(cc_.lag.size(), 0.0);
  sum2_.assign(cc_.lag.size(), 0.0);
}

void CorrelationStream::member_error(const std::string& what) {
  if (error_.empty()) error_ = what;
}

void CorrelationStream::add(const Selection& member) {
  if (!error_.empty()) return;
  try {
    const Lags b = correlate(member, max_lag_);
    for (std::size_t k = 0; k < sum_.size(); ++k) {
      sum_[k] += b.c[k];
      sum2_[k] += b.c[k] * b.c[k];
    }
    ++cc_.members;
  } catch (const InputError& e) {
    error_ = e.what();
  }
}

CrossCorrelation CorrelationStream::finish() const {
  if (!error_.empty()) throw InputError(error_);
  CrossCorrelation cc = cc_;
  if (cc.members == 0) return cc;
  const double m = static_cast<double>(cc.members);
  for (std::size_t k = 0; k < sum_.size(); ++k) {
    cc.shuffled_mean.push_back(sum_[k] / m);
    cc.shuffled_sd.push_back(
        cc.members > 1 ? std::sqrt(std::max(0.0, (sum2_[k] - sum_[k] * sum_[k] / m) / (m - 1)))
                       : kNaN);
  }
  return cc;
}

}  // namespace gs::seismic
