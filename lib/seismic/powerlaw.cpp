// Power-law MLE with KS-chosen x_min, bootstrap, P(S), Gutenberg–Richter; see powerlaw.hpp.
#include "seismic/powerlaw.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "seismic/random.hpp"
#include "seismic/sorted_search.hpp"
#include "seismic/stats_select.hpp"

namespace gs::seismic {
namespace {

// The sorted sizes as distinct values with their log, and for each sorted event the index of
// its distinct value (so a bootstrap resample is a vector of multiplicities).
struct Distinct {
  std::vector<double> value, log_value, count;
  std::vector<std::uint32_t> of_sorted;
};

Distinct make_distinct(const std::vector<double>& sorted) {
  Distinct d;
  d.of_sorted.resize(sorted.size());
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (i == 0 || sorted[i] != sorted[i - 1]) {
      d.value.push_back(sorted[i]);
      d.log_value.push_back(std::log(sorted[i]));
      d.count.push_back(0);
    }
    d.count.back() += 1;
    d.of_sorted[i] = static_cast<std::uint32_t>(d.value.size() - 1);
  }
  return d;
}

// A candidate lower cut-off: the tail starts at distinct index `first`, x_min = exp(log_x_min)
// (a data value when scanning, the user's value when fixed).
struct Candidate {
  std::size_t first;
  double log_x_min;
};

struct ScanResult {
  bool ok = false;
  double beta = kNaN, d = kInf, log_x_min = kNaN, n_tail = 0;
};

ScanResult scan(const Distinct& u, const std::vector<double>& w,
                const std::vector<Candidate>& candidates, const PowerLawOptions& o,
                std::vector<double>& prefix, std::vector<double>& suffix_log) {
  const std::size_t n_u = u.value.size();
  prefix.resize(n_u + 1);  // scratch, reused across resamples
  suffix_log.resize(n_u + 1);
  prefix[0] = 0;
  suffix_log[n_u] = 0;
  for (std::size_t j = 0; j < n_u; ++j) prefix[j + 1] = prefix[j] + w[j];
  for (std::size_t j = n_u; j-- > 0;) suffix_log[j] = suffix_log[j + 1] + w[j] * u.log_value[j];
  const double total = prefix[n_u];
  ScanResult best;
  for (const Candidate& c : candidates) {
    const double m = total - prefix[c.first];
    if (m < static_cast<double>(o.min_tail) || m <= 0) continue;
    const double log_sum = suffix_log[c.first] - m * c.log_x_min;  // Σ ln(S_i/x_min)
    if (!(log_sum > 0)) continue;
    const double a = m / log_sum;  // beta − 1
    const std::size_t span = n_u - c.first;
    const std::size_t stride =
        std::max<std::size_t>(1, (span + o.max_ks_points - 1) / o.max_ks_points);
    double d = 0;
    auto eval = [&](std::size_t j) {
      const double model = 1.0 - std::exp(-a * (u.log_value[j] - c.log_x_min));
      const double below = (prefix[j] - prefix[c.first]) / m;
      const double above = (prefix[j + 1] - prefix[c.first]) / m;
      d = std::max(d, std::max(std::fabs(below - model), std::fabs(above - model)));
    };
    for (std::size_t j = c.first; j < n_u; j += stride) eval(j);
    eval(n_u - 1);
    if (d < best.d) {
      best.ok = true;
      best.d = d;
      best.beta = 1.0 + a;
      best.log_x_min = c.log_x_min;
      best.n_tail = m;
    }
  }
  return best;
}

std::vector<Candidate> scan_candidates(const Distinct& u, const std::vector<double>& sorted,
                                       const PowerLawOptions& o) {
  // Largest distinct index that still leaves min_tail events at or above it.
  double above = 0;
  std::size_t last = u.value.size();
  for (std::size_t j = u.value.size(); j-- > 0;) {
    above += u.count[j];
    if (above >= static_cast<double>(o.min_tail)) {
      last = j;
      break;
    }
  }
  std::vector<std::size_t> idx;
  if (last == u.value.size()) return {};
  if (last + 1 <= o.max_candidates) {
    for (std::size_t j = 0; j <= last; ++j) idx.push_back(j);
  } else {
    const std::size_t half = std::max<std::size_t>(1, o.max_candidates / 2);
    // Evenly spaced ranks among the events whose distinct value is ≤ u[last].
    const std::size_t n_ranks = static_cast<std::size_t>(
        std::upper_bound(sorted.begin(), sorted.end(), u.value[last]) - sorted.begin());
    for (std::size_t h = 0; h < half; ++h) {
      const std::size_t r = h * (n_ranks - 1) / std::max<std::size_t>(1, half - 1);
      idx.push_back(u.of_sorted[std::min(r, n_ranks - 1)]);
    }
    // Evenly spaced in log S between the smallest size and u[last].
    const double l0 = u.log_value[0], l1 = u.log_value[last];
    for (std::size_t h = 0; h < half; ++h) {
      const double l =
          l0 + (l1 - l0) * static_cast<double>(h) / static_cast<double>(half - 1 ? half - 1 : 1);
      auto it = std::lower_bound(u.log_value.begin(), u.log_value.begin() + last + 1, l);
      idx.push_back(
          std::min<std::size_t>(static_cast<std::size_t>(it - u.log_value.begin()), last));
    }
    std::sort(idx.begin(), idx.end());
    idx.erase(std::unique(idx.begin(), idx.end()), idx.end());
  }
  std::vector<Candidate> c;
  c.reserve(idx.size());
  for (std::size_t j : idx) c.push_back({j, u.log_value[j]});
  return c;
}

double sample_sd(const std::vector<double>& v) {
  if (v.size() < 2) return kNaN;
  double mean = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

void check_sizes(const std::vector<double>& sizes, const char* who) {
  for (std::size_t i = 0; i < sizes.size(); ++i)
    if (!std::isfinite(sizes[i]) || !(sizes[i] > 0))
      throw InputError(std::string(who) + ": size " + std::to_string(i) +
                       " is not finite and positive");
}

}  // namespace

PowerLawFit fit_power_law_mle(const std::vector<double>& sizes, const PowerLawOptions& o) {
  check_sizes(sizes, "fit_power_law_mle");
  if (o.min_tail < 2 || o.max_candidates < 2 || o.max_ks_points < 1)
    throw InputError(
        "fit_power_law_mle: need min_tail >= 2, max_candidates >= 2, "
        "max_ks_points >= 1");
  if (sizes.size() < o.min_tail)
    throw InputError("fit_power_law_mle: " + std::to_string(sizes.size()) +
                     " sizes, need at least min_tail = " + std::to_string(o.min_tail));
  std::vector<double> sorted = sizes;
  sort_ascending(sorted);
  const Distinct u = make_distinct(sorted);

  std::vector<Candidate> candidates;
  if (o.x_min) {
    if (!(*o.x_min > 0) || !std::isfinite(*o.x_min))
      throw InputError("fit_power_law_mle: fixed x_min must be finite and > 0");
    const auto first = static_cast<std::size_t>(
        std::lower_bound(u.value.begin(), u.value.end(), *o.x_min) - u.value.begin());
    if (first == u.value.size())
      throw InputError("fit_power_law_mle: no size at or above x_min = " + format_number(*o.x_min));
    candidates.push_back({first, std::log(*o.x_min)});
  } else {
    candidates = scan_candidates(u, sorted, o);
  }
  std::vector<double> prefix, suffix_log;
  const ScanResult best = scan(u, u.count, candidates, o, prefix, suffix_log);
  if (!best.ok)
    throw InputError("fit_power_law_mle: no x_min leaves " + std::to_string(o.min_tail) +
                     " or more events with distinct sizes above it (" +
                     std::to_string(sizes.size()) + " sizes, " + std::to_string(u.value.size()) +
                     " distinct)");
  PowerLawFit f;
  f.beta.value = best.beta;
  f.x_min = std::exp(best.log_x_min);
  if (o.x_min) f.x_min = *o.x_min;
  f.x_max = sorted.back();
  f.ks_distance = best.d;
  f.n_tail = static_cast<std::size_t>(best.n_tail);
  f.n_total = sizes.size();
  f.candidates = candidates.size();
  f.beta_error_asymptotic = (best.beta - 1.0) / std::sqrt(best.n_tail);

  // Resample b uses its own Rng(derive_seed(seed, b)), so the result does not depend on the
  // number of threads or their scheduling.
  const std::uint64_t n = sorted.size();
  const auto n_boot = static_cast<long>(o.bootstrap);
  std::vector<double> beta_b(o.bootstrap, kNaN), log_x_b(o.bootstrap, kNaN);
#pragma omp parallel
  {
    std::vector<double> w(u.value.size()), pre, suf;
    std::vector<std::uint32_t> hits(n);
#pragma omp for schedule(dynamic)
    for (long b = 0; b < n_boot; ++b) {
      if (interrupt_requested()) continue;  // a signal: finish the loop at once (no throwing in OpenMP)
      Rng rng(derive_seed(o.seed, static_cast<std::uint64_t>(b)));
      // The draws counted per sorted rank (one random access each, not two), then summed per
      // distinct value in rank order: the same whole numbers w as counting per value directly.
      std::fill(hits.begin(), hits.end(), 0u);
      for (std::uint64_t i = 0; i < n; ++i) ++hits[rng.below(n)];
      std::fill(w.begin(), w.end(), 0.0);
      for (std::uint64_t r = 0; r < n; ++r) w[u.of_sorted[r]] += hits[r];
      const ScanResult r = scan(u, w, candidates, o, pre, suf);
      if (!r.ok) continue;
      beta_b[static_cast<std::size_t>(b)] = r.beta;
      log_x_b[static_cast<std::size_t>(b)] = r.log_x_min;
    }
  }
  throw_if_interrupted("bootstrap");
  std::vector<double> log_x;
  for (std::size_t b = 0; b < o.bootstrap; ++b) {
    if (std::isnan(beta_b[b])) continue;
    f.bootstrap_beta.push_back(beta_b[b]);
    f.bootstrap_x_min.push_back(std::exp(log_x_b[b]));
    log_x.push_back(log_x_b[b] / std::log(10.0));
  }
  f.beta.error = sample_sd(f.bootstrap_beta);
  f.log10_x_min_error = o.x_min ? 0.0 : sample_sd(log_x);
  return f;
}

SizeDistribution size_distribution(const std::vector<double>& sizes, std::size_t bins_per_decade) {
  check_sizes(sizes, "size_distribution");
  if (sizes.empty()) throw InputError("size_distribution: no sizes");
  if (bins_per_decade == 0) throw InputError("size_distribution: bins_per_decade must be >= 1");
  const auto [lo_it, hi_it] = std::minmax_element(sizes.begin(), sizes.end());
  const double lo = *lo_it;
  const LogBins bins = covering_bins(lo, *hi_it, bins_per_decade);
  SizeDistribution s;
  s.edges = bins.edges();
  s.histogram = log_histogram(bins, sizes);
  s.n = sizes.size();
  return s;
}

GutenbergRichter gutenberg_richter(const std::vector<double>& sizes, const PowerLawFit& fit,
                                   double c0, double c1, double dm) {
  check_sizes(sizes, "gutenberg_richter");
  if (sizes.empty()) throw InputError("gutenberg_richter: no sizes");
  if (!(c0 > 0) || !(dm > 0)) throw InputError("gutenberg_richter: need c0 > 0 and dm > 0");
  GutenbergRichter g;
  g.c0 = c0;
  g.c1 = c1;
  g.b.value = (fit.beta.value - 1.0) / c0;
  g.b.error = fit.beta.error / c0;
  g.m_c = magnitude_of(fit.x_min, c0, c1);
  std::vector<double> m(sizes.size());
  for (std::size_t i = 0; i < sizes.size(); ++i) m[i] = magnitude_of(sizes[i], c0, c1);
  std::sort(m.begin(), m.end());
  const double m_lo = std::floor(m.front() / dm) * dm;
  const auto steps = static_cast<std::size_t>(std::floor((m.back() - m_lo) / dm)) + 1;
  for (std::size_t j = 0; j < steps; ++j) {
    const double mj = m_lo + static_cast<double>(j) * dm;
    g.magnitude.push_back(mj);
    g.n_greater.push_back(
        static_cast<std::size_t>(m.end() - std::upper_bound(m.begin(), m.end(), mj)));
    g.predicted.push_back(mj >= g.m_c ? static_cast<double>(fit.n_tail) *
                                            std::pow(10.0, -g.b.value * (mj - g.m_c))
                                      : kNaN);
  }
  return g;
}

SizeStatistics size_statistics(const Catalog& catalog, double s_c, const PowerLawOptions& options,
                               std::size_t bins_per_decade, double c0, double c1) {
  const Selection sel = select_events(catalog, s_c);
  SizeStatistics s;
  s.s_c = s_c;
  s.distribution = size_distribution(sel.size, bins_per_decade);
  s.fit = fit_power_law_mle(sel.size, options);
  s.gutenberg_richter = gutenberg_richter(sel.size, s.fit, c0, c1);
  return s;
}

}  // namespace gs::seismic
