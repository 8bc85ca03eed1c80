// Ratio test R = tau_{i+1}/(tau_{i+1}+tau_i); see ratio.hpp.
#include "seismic/ratio.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "seismic/stats_select.hpp"

namespace gs::seismic {
namespace {

std::vector<std::size_t> histogram01(const std::vector<double>& r, std::size_t bins) {
  std::vector<std::size_t> c(bins, 0);
  for (double v : r) {
    auto k = static_cast<std::size_t>(v * static_cast<double>(bins));
    c[std::min(k, bins - 1)] += 1;
  }
  return c;
}

std::vector<double> open_interval(const std::vector<double>& r) {
  std::vector<double> o;
  o.reserve(r.size());
  for (double v : r)
    if (v > 0 && v < 1) o.push_back(v);
  return o;
}

void densities(const std::vector<std::size_t>& c, double n, std::size_t bins,
               std::vector<double>& density, std::vector<double>& error) {
  const double norm = n / static_cast<double>(bins);  // n · width
  density.resize(bins);
  error.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    density[k] = n > 0 ? static_cast<double>(c[k]) / norm : kNaN;
    error[k] = n > 0 ? std::sqrt(static_cast<double>(c[k])) / norm : kNaN;
  }
}

enum class Lag { tau, tau_w };

RatioDistribution analyse(const Selection& actual, const std::vector<Selection>& shuffled,
                          Lag which, const RatioOptions& o, const char* name) {
  auto lag = [which](const Selection& s) -> const std::vector<double>& {
    return which == Lag::tau ? s.tau : s.tau_w;
  };
  const std::size_t bins = o.bins;
  RatioDistribution d;
  const std::vector<double> r = successive_ratios(lag(actual), &d.n_skipped);
  if (r.size() < std::max<std::size_t>(1, o.min_ratios))
    throw InputError(std::string("ratio_test: ") + std::to_string(r.size()) + " ratios " + name +
                     " for S_c = " + format_number(actual.s_c) + ", need at least " +
                     std::to_string(o.min_ratios));
  d.n = r.size();
  for (std::size_t k = 0; k <= bins; ++k)
    d.edges.push_back(static_cast<double>(k) / static_cast<double>(bins));
  for (std::size_t k = 0; k < bins; ++k) d.center.push_back((d.edges[k] + d.edges[k + 1]) / 2);
  d.count = histogram01(r, bins);
  densities(d.count, static_cast<double>(d.n), bins, d.density, d.error);
  const std::vector<double> r_open = open_interval(r);
  if (!r_open.empty()) d.ks_uniform = ks_uniform(r_open);

  if (shuffled.empty()) return d;
  std::vector<double> pooled;
  std::vector<double> sum(bins, 0.0), sum2(bins, 0.0);
  for (const Selection& s : shuffled) {
    std::size_t skipped = 0;
    const std::vector<double> rs = successive_ratios(lag(s), &skipped);
    if (rs.empty()) continue;
    ++d.members;
    const std::vector<std::size_t> c = histogram01(rs, bins);
    std::vector<double> dens, err;
    densities(c, static_cast<double>(rs.size()), bins, dens, err);
    for (std::size_t k = 0; k < bins; ++k) {
      sum[k] += dens[k];
      sum2[k] += dens[k] * dens[k];
    }
    pooled.insert(pooled.end(), rs.begin(), rs.end());
  }
  if (d.members == 0) return d;
  const double m = static_cast<double>(d.members);
  d.shuffled_mean.resize(bins);
  d.shuffled_sd.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    d.shuffled_mean[k] = sum[k] / m;
    d.shuffled_sd[k] =
        d.members > 1 ? std::sqrt(std::max(0.0, (sum2[k] - sum[k] * sum[k] / m) / (m - 1))) : kNaN;
  }
  d.pooled_count = histogram01(pooled, bins);
  densities(d.pooled_count, static_cast<double>(pooled.size()), bins, d.pooled_density,
            d.pooled_error);
  const std::vector<double> pooled_open = open_interval(pooled);
  if (!pooled_open.empty()) d.ks_uniform_shuffled = ks_uniform(pooled_open);
  d.ks_shuffled = ks_two_sample(r, pooled);
  d.chi2_shuffled = chi2_two_sample(d.count, d.pooled_count);
  return d;
}

}  // namespace

std::vector<double> successive_ratios(const std::vector<double>& lag, std::size_t* n_skipped) {
  std::vector<double> r;
  std::size_t skipped = 0;
  for (std::size_t i = 1; i < lag.size(); ++i) {
    const double a = lag[i - 1], b = lag[i];
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    if (a < 0 || b < 0 || a + b == 0) {
      ++skipped;
      continue;
    }
    r.push_back(b / (a + b));
  }
  if (n_skipped) *n_skipped = skipped;
  return r;
}

RatioTest ratio_test(const Catalog& catalog, double s_c, const std::vector<Catalog>& shuffled,
                     const RatioOptions& o) {
  if (o.bins == 0) throw InputError("ratio_test: bins must be >= 1");
  const Selection actual = select_events(catalog, s_c);
  std::vector<Selection> sh;
  sh.reserve(shuffled.size());
  for (const Catalog& c : shuffled) sh.push_back(select_events(c, s_c));
  RatioTest t;
  t.s_c = s_c;
  t.r = analyse(actual, sh, Lag::tau, o, "of inter-occurrence times");
  t.r_w = analyse(actual, sh, Lag::tau_w, o, "of rest times");
  return t;
}

}  // namespace gs::seismic
