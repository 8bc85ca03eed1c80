// Synthetic catalogs with known answers, for tests and for calibrating the statistics.
//
// Sizes (both models): a continuous power law on [s_min, s_max] (s_max = inf allowed),
//   P(S) = (beta−1)/s_min · (S/s_min)^−beta / (1 − r),  r = (s_min/s_max)^(beta−1),  beta > 1,
// drawn by inverse CDF: S = s_min · (1 − u (1 − r))^(−1/(beta−1)), u uniform in [0, 1).
//
// Durations (both models): T = t0 · (S/s_min)^(1/gamma) · exp(sigma · z), z standard normal
// (drawn only when sigma > 0); t0 = 0 gives point events (T = 0).
//
// (a) synth_independent: n events, sizes and durations iid as above, rest times tau_w iid
//   from a renewal law, independent of everything else:
//     exponential  P(tau_w) = e^(−tau_w/mean)/mean                          (mean = `mean`)
//     pareto       P(tau_w) = a x_m^a / tau_w^(a+1), tau_w ≥ x_m            (a = `exponent`,
//                  x_m = `x_min`; mean a x_m/(a−1) for a > 1, infinite otherwise)
//   Onsets t_0 = 0, t_i = t_{i−1} + T_{i−1} + tau_w,i: events never overlap, and the onsets
//   form a renewal process with inter-event times tau_i = T_{i−1} + tau_w,i (with t0 = 0,
//   tau = tau_w exactly). Every correlation is absent by construction, so the shuffled
//   catalog is statistically identical to the original.
//   A drifting rate (drift.block > 0, drift.sigma > 0): time is cut into blocks [k B, (k+1) B)
//   and in block k every rest time is divided by m_k = exp(sigma · z_k), z_k iid standard
//   normal drawn as the catalog enters the block (a rest is scaled by the block of the event
//   it follows). Events stay independent of each other — no triggering — but the rate wanders
//   by a factor e^sigma from block to block, as the full bed's does from segment to segment
//   (docs/results-runs.md, "Is each bed stationary?"): a whole-replica shuffle does not keep
//   that, a block shuffle does (shuffle.hpp).
//
// (b) synth_etas: a temporal ETAS branching process (Ogata 1988) with genuine triggering.
//   Background events: homogeneous Poisson, rate mu [1/s], on [0, t_end). Every event of size
//   S (background or not) triggers a Poisson number of direct aftershocks with mean
//     lambda(S) = K · (S/s_min)^alpha                                   (productivity),
//   each at delay dt from its parent drawn from the normalised Omori–Utsu kernel
//     g(dt) = (p−1) c^(p−1) / (dt + c)^p,  p > 1, c > 0   (dt = c((1−u)^(−1/(p−1)) − 1)),
//   with its own size from the size law. Offspring beyond t_end are counted in their parent's
//   `offspring` but not kept. The branching ratio (mean number of direct offspring per
//   event) is
//     n = K · E[(S/s_min)^alpha] = K (beta−1)/(1−r) · (X^(alpha−beta+1) − 1)/(alpha−beta+1),
//   X = s_max/s_min (the limit K (beta−1) ln X /(1−r) when alpha = beta − 1; for s_max = inf
//   it is finite only when alpha < beta − 1, n = K (beta−1)/(beta−1−alpha)). The process is
//   subcritical, and the catalog finite, iff n < 1; synth_etas refuses n ≥ 1 (UsageError).
//   In the stationary state a fraction n of all events are aftershocks and the total rate
//   is mu/(1−n). Durations do not delay offspring, so with t0 > 0 events may overlap (rest
//   times < 0); use t0 = 0 (the default) for a clean point process.
//
// A synthetic event has no power series behind it: its `peak` is its mean power S/T (S when
// T = 0).
//
// Randomness: one Rng(seed); same parameters and seed, same catalog (see random.hpp for the
// libm caveat on real-valued draws). Parameter errors throw gs::UsageError naming the
// parameter. Every event has replica id `replica`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "seismic/catalog.hpp"
#include "seismic/random.hpp"

namespace gs::seismic {


struct SizeLaw {
  double beta = 1.5;
  double s_min = 1e-6;
  double s_max = std::numeric_limits<double>::infinity();
};

struct DurationLaw {
  double t0 = 0.0;     // duration of an event of size s_min [s]; 0: point events
  double gamma = 1.2;  // T ∝ S^(1/gamma)
  double sigma = 0.0;  // log-normal scatter of T (standard deviation of ln T)
};

enum class Renewal { exponential, pareto };

struct RestLaw {
  Renewal kind = Renewal::exponential;
  double mean = 1.0;      // exponential: mean rest time [s]
  double exponent = 1.5;  // pareto: a in P ∝ tau_w^−(1+a)
  double x_min = 1e-3;    // pareto: lower cutoff x_m [s]
};

struct RateDrift {
  double block = 0;  // [s]; 0: a steady rate
  double sigma = 0;  // standard deviation of the log rate from block to block
};

struct IndependentParams {
  std::size_t n_events = 1000;
  SizeLaw size;
  DurationLaw duration;
  RestLaw rest;
  RateDrift drift;
};

struct EtasParams {
  double mu = 1.0;        // background rate [1/s]
  double t_end = 1000.0;  // catalog covers [0, t_end) [s]
  double K = 0.3;         // productivity prefactor
  double alpha = 0.3;     // productivity exponent
  double c = 1e-3;        // Omori offset [s]
  double p = 1.2;         // Omori exponent, > 1
  SizeLaw size;
  DurationLaw duration;
  std::size_t max_events = 10000000;  // UsageError beyond this (guards near-critical runs)
};

struct EtasCatalog {
  Catalog catalog;                     // time-ordered
  std::vector<std::int64_t> parent;    // index (in catalog) of the direct parent; −1: background
  std::vector<std::uint32_t> offspring;   // direct offspring drawn, incl. those past t_end
  std::vector<std::uint32_t> generation;  // 0 background, 1 their aftershocks, ...
};

// Draws (exposed so tests and other models share the exact same laws).
double draw_size(Rng& rng, const SizeLaw& law);
double draw_duration(Rng& rng, const DurationLaw& law, double size, double s_min);
double draw_rest(Rng& rng, const RestLaw& law);

double mean_rest(const RestLaw& law);  // inf for pareto with exponent ≤ 1
// E[(S/s_min)^alpha] under the size law (inf if divergent).
double productivity_moment(const SizeLaw& law, double alpha);
double branching_ratio(const EtasParams& params);  // n, as above

Catalog synth_independent(const IndependentParams& params, std::uint64_t seed,
                          std::int32_t replica = 0);
EtasCatalog synth_etas(const EtasParams& params, std::uint64_t seed, std::int32_t replica = 0);

}  // namespace gs::seismic
