// Synthetic catalogs; the models and their parameters are documented in synth.hpp.
#include "seismic/synth.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/error.hpp"
#include "seismic/random.hpp"

namespace gs::seismic {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const UsageCheck require{"synth"};

void check(const SizeLaw& s) {
  require(std::isfinite(s.beta) && s.beta > 1, "size beta must be > 1");
  require(std::isfinite(s.s_min) && s.s_min > 0, "size s_min must be > 0");
  require(s.s_max > s.s_min, "size s_max must be > s_min");
}

void check(const DurationLaw& d) {
  require(std::isfinite(d.t0) && d.t0 >= 0, "duration t0 must be >= 0");
  require(std::isfinite(d.gamma) && d.gamma > 0, "duration gamma must be > 0");
  require(std::isfinite(d.sigma) && d.sigma >= 0, "duration sigma must be >= 0");
}

void check(const RestLaw& r) {
  if (r.kind == Renewal::exponential) {
    require(std::isfinite(r.mean) && r.mean > 0, "rest mean must be > 0");
  } else {
    require(std::isfinite(r.exponent) && r.exponent > 0, "rest exponent must be > 0");
    require(std::isfinite(r.x_min) && r.x_min > 0, "rest x_min must be > 0");
  }
}

// Poisson(lambda) by Knuth's product of uniforms, in slices of at most 16 so that e^−lambda
// never underflows (a sum of independent Poisson variables is Poisson).
std::uint64_t draw_poisson(Rng& rng, double lambda) {
  std::uint64_t n = 0;
  while (lambda > 0) {
    const double l = std::min(lambda, 16.0);
    lambda -= l;
    const double floor = std::exp(-l);
    double prod = rng.uniform_pos();
    while (prod > floor) {
      ++n;
      prod *= rng.uniform_pos();
    }
  }
  return n;
}

struct Raw {
  double t, size, duration;
  std::int64_t parent;
  std::uint32_t offspring, generation;
};

}  // namespace

double draw_size(Rng& rng, const SizeLaw& law) {
  const double r = std::isfinite(law.s_max) ? std::pow(law.s_min / law.s_max, law.beta - 1) : 0.0;
  return law.s_min * std::pow(1.0 - rng.uniform() * (1.0 - r), -1.0 / (law.beta - 1));
}

double draw_duration(Rng& rng, const DurationLaw& law, double size, double s_min) {
  if (law.t0 == 0) return 0.0;
  double T = law.t0 * std::pow(size / s_min, 1.0 / law.gamma);
  if (law.sigma > 0) T *= std::exp(law.sigma * rng.normal());
  return T;
}

double draw_rest(Rng& rng, const RestLaw& law) {
  if (law.kind == Renewal::exponential) return -law.mean * std::log(rng.uniform_pos());
  return law.x_min * std::pow(rng.uniform_pos(), -1.0 / law.exponent);
}

double mean_rest(const RestLaw& law) {
  if (law.kind == Renewal::exponential) return law.mean;
  return law.exponent > 1 ? law.exponent * law.x_min / (law.exponent - 1) : kInf;
}

double productivity_moment(const SizeLaw& law, double alpha) {
  check(law);
  const double b1 = law.beta - 1;
  if (!std::isfinite(law.s_max)) return alpha < b1 ? b1 / (b1 - alpha) : kInf;
  const double X = law.s_max / law.s_min;
  const double r = std::pow(X, -b1);
  const double k = alpha - b1;
  if (std::abs(k) < 1e-12) return b1 / (1 - r) * std::log(X);
  return b1 / (1 - r) * (std::pow(X, k) - 1) / k;
}

double branching_ratio(const EtasParams& p) { return p.K * productivity_moment(p.size, p.alpha); }

Catalog synth_independent(const IndependentParams& params, std::uint64_t seed,
                          std::int32_t replica) {
  check(params.size);
  check(params.duration);
  check(params.rest);
  const RateDrift& drift = params.drift;
  require(std::isfinite(drift.block) && drift.block >= 0, "drift block must be finite and >= 0");
  require(std::isfinite(drift.sigma) && drift.sigma >= 0, "drift sigma must be finite and >= 0");
  const bool drifts = drift.block > 0 && drift.sigma > 0;
  Rng rng(seed);
  Catalog c;
  double t = 0, slowdown = 1, block = -1;  // slowdown = 1/m_k of the current block
  for (std::size_t i = 0; i < params.n_events; ++i) {
    if (drifts && std::floor(t / drift.block) != block) {
      block = std::floor(t / drift.block);
      slowdown = std::exp(-drift.sigma * rng.normal());
    }
    if (i > 0) t += c.duration.back() + slowdown * draw_rest(rng, params.rest);
    const double S = draw_size(rng, params.size);
    const double T = draw_duration(rng, params.duration, S, params.size.s_min);
    c.push_back(t, T, S, 0.0, replica);
  }
  // No power series behind a synthetic event: its "peak" is its mean power S/T (S if T = 0).
  for (std::size_t i = 0; i < c.count(); ++i)
    c.peak[i] = c.duration[i] > 0 ? c.size[i] / c.duration[i] : c.size[i];
  return c;
}

EtasCatalog synth_etas(const EtasParams& params, std::uint64_t seed, std::int32_t replica) {
  check(params.size);
  check(params.duration);
  require(std::isfinite(params.mu) && params.mu > 0, "etas mu must be > 0");
  require(std::isfinite(params.t_end) && params.t_end > 0, "etas t_end must be > 0");
  require(std::isfinite(params.K) && params.K >= 0, "etas K must be >= 0");
  require(std::isfinite(params.alpha), "etas alpha must be finite");
  require(std::isfinite(params.c) && params.c > 0, "etas c must be > 0");
  require(std::isfinite(params.p) && params.p > 1, "etas p must be > 1");
  const double n_branch = branching_ratio(params);
  require(n_branch < 1, "etas branching ratio K·E[(S/s_min)^alpha] = " + std::to_string(n_branch) +
                            " must be < 1 (subcritical)");

  Rng rng(seed);
  std::vector<Raw> ev;
  auto add = [&](double t, std::int64_t parent, std::uint32_t gen) {
    require(ev.size() < params.max_events,
            "etas produced more than max_events = " + std::to_string(params.max_events));
    const double S = draw_size(rng, params.size);
    ev.push_back({t, S, draw_duration(rng, params.duration, S, params.size.s_min), parent, 0, gen});
  };
  for (double t = -std::log(rng.uniform_pos()) / params.mu; t < params.t_end;
       t += -std::log(rng.uniform_pos()) / params.mu)
    add(t, -1, 0);
  const double inv_p1 = -1.0 / (params.p - 1);
  for (std::size_t i = 0; i < ev.size(); ++i) {  // ev grows: breadth-first over generations
    const double lambda = params.K * std::pow(ev[i].size / params.size.s_min, params.alpha);
    const std::uint64_t n = draw_poisson(rng, lambda);
    ev[i].offspring = static_cast<std::uint32_t>(n);
    for (std::uint64_t j = 0; j < n; ++j) {
      const double dt = params.c * (std::pow(1.0 - rng.uniform(), inv_p1) - 1.0);
      const double tc = ev[i].t + dt;
      if (tc < params.t_end) add(tc, static_cast<std::int64_t>(i), ev[i].generation + 1);
    }
  }

  std::vector<std::size_t> order(ev.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&ev](std::size_t a, std::size_t b) { return ev[a].t < ev[b].t; });
  std::vector<std::int64_t> rank(ev.size());
  for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<std::int64_t>(k);

  EtasCatalog out;
  out.parent.reserve(ev.size());
  out.offspring.reserve(ev.size());
  out.generation.reserve(ev.size());
  for (std::size_t k : order) {
    const Raw& e = ev[k];
    const double peak = e.duration > 0 ? e.size / e.duration : e.size;
    out.catalog.push_back(e.t, e.duration, e.size, peak, replica);
    out.parent.push_back(e.parent < 0 ? -1 : rank[static_cast<std::size_t>(e.parent)]);
    out.offspring.push_back(e.offspring);
    out.generation.push_back(e.generation);
  }
  return out;
}

}  // namespace gs::seismic
