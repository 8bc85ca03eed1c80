// Aftershock sequences (monotonic stack), productivity, Omori–Utsu rates, Båth's relation;
// definitions and derivations in aftershock.hpp.
#include "seismic/aftershock.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/error.hpp"

namespace gs::seismic {
namespace {

LogBins bins_over(const std::vector<double>& v, std::size_t per_decade, const char* who) {
  if (per_decade == 0) throw InputError(std::string(who) + ": bins per decade must be >= 1");
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return covering_bins(*lo, *hi, per_decade);
}

double median_of(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const std::size_t h = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + h, v.end());
  const double upper = v[h];
  if (v.size() % 2) return upper;
  return (*std::max_element(v.begin(), v.begin() + h) + upper) / 2;
}

}  // namespace

AftershockSequences find_aftershocks(const Catalog& catalog, double s_c) {
  return find_aftershocks(select_events(catalog, s_c));
}

AftershockSequences find_aftershocks(Selection events) {
  const std::size_t n = events.count();
  if (n < 2)
    throw InputError("find_aftershocks: " + std::to_string(n) +
                     " event(s) with S > S_c, need at least 2");
  AftershockSequences s;
  s.closer.assign(n, AftershockSequences::npos);
  s.n_aftershocks.assign(n, 0);
  s.max_aftershock.assign(n, kNaN);
  const std::vector<double>& size = events.size;
  std::vector<std::size_t> open;  // open sequences; sizes non-increasing bottom to top
  auto censor_open = [&](std::size_t end) {
    for (std::size_t k : open) s.n_aftershocks[k] = end - k - 1;
    s.n_censored += open.size();
    open.clear();
  };
  for (std::size_t j = 0; j < n; ++j) {
    if (j > 0 && events.replica[j] != events.replica[j - 1]) censor_open(j);
    std::size_t above = AftershockSequences::npos;  // the entry just above the one popped
    while (!open.empty() && size[open.back()] < size[j]) {
      const std::size_t k = open.back();
      open.pop_back();
      s.closer[k] = j;
      s.n_aftershocks[k] = j - k - 1;
      if (above != AftershockSequences::npos) s.max_aftershock[k] = size[above];
      above = k;
    }
    open.push_back(j);
  }
  censor_open(n);
  s.events = std::move(events);
  return s;
}

std::vector<double> aftershock_delays(const AftershockSequences& seq, std::size_t k) {
  std::vector<double> d;
  if (k >= seq.count() || seq.censored(k)) return d;
  const std::vector<double>& t = seq.events.onset;
  for (std::size_t j = k + 1; j < seq.closer[k]; ++j) d.push_back(t[j] - t[k]);
  return d;
}

std::vector<double> empirical_cdf_below(const std::vector<double>& sizes) {
  std::vector<double> sorted = sizes;
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> f(sizes.size());
  const double n = static_cast<double>(sizes.size());
  for (std::size_t i = 0; i < sizes.size(); ++i)
    f[i] = static_cast<double>(std::lower_bound(sorted.begin(), sorted.end(), sizes[i]) -
                               sorted.begin()) /
           n;
  return f;
}

Productivity productivity(const AftershockSequences& seq, const ProductivityOptions& o) {
  const std::vector<double>& size = seq.events.size;
  const std::vector<double> F = empirical_cdf_below(size);
  std::vector<double> x, y, pred;
  for (std::size_t k = 0; k < seq.count(); ++k) {
    if (seq.censored(k)) continue;
    x.push_back(size[k]);
    y.push_back(static_cast<double>(seq.n_aftershocks[k]));
    pred.push_back(F[k] / (1.0 - F[k]));
  }
  if (x.size() < 2)
    throw InputError("productivity: " + std::to_string(x.size()) +
                     " closed (non-censored) sequences, need at least 2");
  const LogBins bins = bins_over(size, o.bins_per_decade, "productivity");
  Productivity p;
  p.mainshocks = x.size();
  p.censored = seq.n_censored;
  p.bins = bin_means(bins, x, y);
  p.predicted = bin_means(bins, x, pred).y_mean;
  std::vector<double> fx, fy, fe;
  for (std::size_t k : p.bins.nonempty(std::max<std::size_t>(2, o.min_count))) {
    fx.push_back(p.bins.center[k]);
    fy.push_back(p.bins.y_mean[k]);
    fe.push_back(p.bins.y_sem[k]);
  }
  p.fit = fit_exponent(fx, fy, fe, o.fit_lo, o.fit_hi, "productivity (N_as ~ S_ms^alpha)");
  p.alpha = {p.fit.slope, p.fit.slope_error};
  if (std::isfinite(o.beta.value)) p.alpha_independent = {o.beta.value - 1.0, o.beta.error};
  return p;
}

OmoriRates omori_rates(const AftershockSequences& seq, const OmoriOptions& o) {
  const std::vector<double>& size = seq.events.size;
  const std::vector<double>& t = seq.events.onset;
  std::vector<double> edges = o.class_edges;
  if (edges.empty()) {
    edges = bins_over(size, o.classes_per_decade, "omori_rates").edges();
  } else {
    if (edges.size() < 2 || !std::is_sorted(edges.begin(), edges.end()) ||
        std::adjacent_find(edges.begin(), edges.end()) != edges.end())
      throw InputError("omori_rates: class_edges must be at least 2 strictly increasing values");
  }
  if (o.delay_bins_per_decade == 0)
    throw InputError("omori_rates: delay_bins_per_decade must be >= 1");
  const std::size_t n_cls = edges.size() - 1;
  auto class_of = [&](double s) -> std::size_t {
    if (!(s >= edges.front()) || s > edges.back()) return AftershockSequences::npos;
    if (s == edges.back()) return n_cls - 1;
    return static_cast<std::size_t>(std::upper_bound(edges.begin(), edges.end(), s) -
                                    edges.begin()) -
           1;
  };
  // Pass 1: the range of positive delays, mainshocks and aftershock counts per class.
  OmoriRates out;
  out.classes.resize(n_cls);
  double d_lo = kInf, d_hi = 0;
  for (std::size_t k = 0; k < seq.count(); ++k) {
    const std::size_t c = class_of(size[k]);
    if (c == AftershockSequences::npos || seq.censored(k)) continue;
    OmoriClass& cl = out.classes[c];
    ++cl.mainshocks;
    cl.aftershocks += seq.n_aftershocks[k];
    for (std::size_t j = k + 1; j < seq.closer[k]; ++j) {
      const double d = t[j] - t[k];
      if (d > 0) {
        d_lo = std::min(d_lo, d);
        d_hi = std::max(d_hi, d);
      } else {
        ++cl.zero_delays;
      }
    }
  }
  if (o.delay_lo > 0 || o.delay_hi > 0) {
    if (!(o.delay_lo > 0) || !(o.delay_hi > o.delay_lo))
      throw InputError("omori_rates: need 0 < delay_lo < delay_hi when fixing the delay range");
    d_lo = o.delay_lo;
    d_hi = o.delay_hi;
  } else if (!(d_hi > 0)) {
    throw InputError("omori_rates: no aftershock with a positive delay in any class");
  }
  const LogBins dbins = covering_bins(d_lo, d_hi, o.delay_bins_per_decade);
  out.delay_edges = dbins.edges();
  const std::size_t nb = dbins.size();
  for (std::size_t c = 0; c < n_cls; ++c) {
    out.classes[c].s_lo = edges[c];
    out.classes[c].s_hi = edges[c + 1];
    out.classes[c].count.assign(nb, 0);
  }
  // Pass 2: bin the delays.
  for (std::size_t k = 0; k < seq.count(); ++k) {
    const std::size_t c = class_of(size[k]);
    if (c == AftershockSequences::npos || seq.censored(k)) continue;
    std::vector<std::size_t>& cnt = out.classes[c].count;
    for (std::size_t j = k + 1; j < seq.closer[k]; ++j) {
      const std::size_t b = dbins.index(t[j] - t[k]);
      if (b != LogBins::npos) ++cnt[b];
    }
  }
  for (OmoriClass& cl : out.classes) {
    cl.center.resize(nb);
    cl.rate.assign(nb, kNaN);
    cl.rate_error.assign(nb, kNaN);
    cl.normalised.assign(nb, kNaN);
    cl.normalised_error.assign(nb, kNaN);
    for (std::size_t b = 0; b < nb; ++b) cl.center[b] = dbins.center(b);
    if (cl.mainshocks == 0) continue;
    const double m = static_cast<double>(cl.mainshocks);
    cl.mean_n_as = static_cast<double>(cl.aftershocks) / m;
    std::vector<double> fx, fy, fe;
    for (std::size_t b = 0; b < nb; ++b) {
      const double norm = m * dbins.width(b);
      cl.rate[b] = static_cast<double>(cl.count[b]) / norm;
      cl.rate_error[b] = std::sqrt(static_cast<double>(cl.count[b])) / norm;
      if (cl.mean_n_as > 0) {
        cl.normalised[b] = cl.rate[b] / cl.mean_n_as;
        cl.normalised_error[b] = cl.rate_error[b] / cl.mean_n_as;
      }
      if (cl.count[b] >= std::max<std::size_t>(1, o.min_count) && cl.center[b] >= o.fit_lo &&
          cl.center[b] <= o.fit_hi) {
        fx.push_back(cl.center[b]);
        fy.push_back(cl.rate[b]);
        fe.push_back(cl.rate_error[b]);
      }
    }
    cl.fit.lo = o.fit_lo;
    cl.fit.hi = o.fit_hi;
    if (fx.size() < 2) continue;
    cl.fit = fit_exponent(fx, fy, fe, o.fit_lo, o.fit_hi, "omori_rates (lambda ~ t^-p)");
    cl.p = {-cl.fit.slope, cl.fit.slope_error};
  }
  return out;
}

Bath bath_relation(const AftershockSequences& seq, const BathOptions& o) {
  std::vector<double> s_ms, s_as;
  for (std::size_t k = 0; k < seq.count(); ++k) {
    if (seq.censored(k) || seq.n_aftershocks[k] == 0) continue;
    s_ms.push_back(seq.events.size[k]);
    s_as.push_back(seq.max_aftershock[k]);
  }
  if (s_ms.empty())
    throw InputError("bath_relation: no closed sequence with at least one aftershock");
  const LogBins bins = bins_over(s_ms, o.bins_per_decade, "bath_relation");
  const std::size_t nb = bins.size();
  std::vector<std::vector<std::size_t>> members(nb);
  for (std::size_t i = 0; i < s_ms.size(); ++i) {
    const std::size_t k = bins.index(s_ms[i]);  // covering_bins: never npos
    if (k != LogBins::npos) members[k].push_back(i);
  }

  const double beta = o.beta.value;
  const bool predict = std::isfinite(beta) && beta > 1;
  const bool finite_size = predict && std::isfinite(o.s_min) && o.s_min > 0;
  const double lambda = beta - 1.0;
  Bath b;
  b.edges = bins.edges();
  if (predict) {
    const double e = std::exp(1.0 / lambda);
    b.predicted_asymptotic = {e, e / (lambda * lambda) * o.beta.error};
    b.predicted_median = std::pow(2.0, 1.0 / lambda);
    b.predicted_ratio_of_means_asymptotic = beta / lambda;
  }
  for (std::size_t k = 0; k < nb; ++k) {
    const std::vector<std::size_t>& mem = members[k];
    const double c = static_cast<double>(mem.size());
    b.center.push_back(bins.center(k));
    b.count.push_back(mem.size());
    double sum_d = 0, sum_d2 = 0, sum_r = 0, sum_r2 = 0, sum_ms = 0, sum_as = 0;
    double sum_ed = 0, sum_ms_escaled = 0;
    std::vector<double> ratios;
    for (std::size_t i : mem) {
      const double r = s_ms[i] / s_as[i], d = std::log(r);
      ratios.push_back(r);
      sum_d += d;
      sum_d2 += d * d;
      sum_r += r;
      sum_r2 += r * r;
      sum_ms += s_ms[i];
      sum_as += s_as[i];
      if (finite_size) {
        const double L = std::max(0.0, std::log(s_ms[i] / o.s_min));
        // D | S_ms ~ Exp(lambda) truncated to [0, L] (see aftershock.hpp).
        const double mean_d = L > 0 ? 1.0 / lambda - L / std::expm1(lambda * L) : 0.0;
        const double mean_e =
            L > 0 ? lambda / (lambda + 1) * std::expm1(-(lambda + 1) * L) / std::expm1(-lambda * L)
                  : 1.0;
        sum_ed += mean_d;
        sum_ms_escaled += s_ms[i] * mean_e;
      }
    }
    const bool any = !mem.empty(), two = mem.size() >= 2;
    const double mean_d = any ? sum_d / c : kNaN;
    const double sem_d =
        two ? std::sqrt(std::max(0.0, (sum_d2 - sum_d * mean_d) / (c - 1)) / c) : kNaN;
    const double mean_r = any ? sum_r / c : kNaN;
    b.mean_log_ratio.push_back(mean_d);
    b.mean_log_ratio_error.push_back(sem_d);
    b.geometric_ratio.push_back(std::exp(mean_d));
    b.geometric_ratio_error.push_back(std::exp(mean_d) * sem_d);
    b.median_ratio.push_back(median_of(ratios));
    b.mean_ratio.push_back(mean_r);
    b.mean_ratio_error.push_back(
        two ? std::sqrt(std::max(0.0, (sum_r2 - sum_r * mean_r) / (c - 1)) / c) : kNaN);
    const double rom = any ? sum_ms / sum_as : kNaN;
    b.ratio_of_means.push_back(rom);
    double rom_var = 0;
    for (std::size_t i : mem) rom_var += std::pow(s_ms[i] - rom * s_as[i], 2);
    b.ratio_of_means_error.push_back(two ? std::sqrt(rom_var / (c - 1) / c) / (sum_as / c) : kNaN);
    b.predicted_geometric.push_back(finite_size && any ? std::exp(sum_ed / c) : kNaN);
    b.predicted_ratio_of_means.push_back(finite_size && any ? sum_ms / sum_ms_escaled : kNaN);
  }
  return b;
}

}  // namespace gs::seismic
