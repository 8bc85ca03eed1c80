// A synthetic power series Udot(t) of independent slips whose power can dip under the
// threshold mid-slip: the known answer for event detection (events.hpp) and for the null
// models on thresholded series (docs/null-models.md, "Slips the threshold splits").
//
// Slips. The slips of synth_independent(params.slips, seed) (sizes S, durations
// T ∝ S^(1/gamma), renewal rest times; no triggering), shifted to start at lead_in, with
// min_gap added to every rest so that the floor is sampled between any two slips (a shifted
// renewal law: still no correlation). Between slips the power is the creep floor; during
// slip i, on [t_i, t_i + T_i],
//   Udot(t) = floor + A_i sin(pi (t − t_i)/T_i),  A_i = pi S_i / (2 T_i)   [W]
// so the power above the floor integrates to S_i.
//
// Dips. A slip longer than 4 dip_duration holds one dip with probability
// 1 − exp(−T_i/dip_scale) (long slips dip, short ones rarely): Udot = dip_power on an interval
// of length dip_duration centred at a uniform fraction f ∈ [0.25, 0.75] of the slip, so the
// dip lies within [T_i/8, 7 T_i/8], a piece of slip on either side. A threshold between
// dip_power and the slip's power around the dip cuts the slip in two: an event and a second
// one a rest of ~dip_duration later, though nothing triggered it. A bridge power between
// floor and dip_power joins them again (EventOptions::bridge_power).
//
// Sampling. Udot is sampled at t_k = k dt, k = 0 … until lead_in past the last slip's end.
// Every sample depends only on the slip it falls in (exact: no accumulated phase).
//
// Randomness: the slips from Rng(seed) as synth_independent draws them, the dips from
// Rng(derive_seed(seed, 1)): with dip_scale = inf (no dips) the slips are those of the same
// seed with dips. Parameter errors throw gs::UsageError naming the parameter.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "seismic/catalog.hpp"
#include "seismic/synth.hpp"

namespace gs::seismic {

struct SlipSeriesParams {
  IndependentParams slips;  // duration.t0 must be > 0: a slip spans samples
  double dt = 0.01;          // sample interval [s]
  double lead_in = 1.0;      // creep before the first slip and after the last [s]
  double min_gap = 0.05;     // added to every rest [s]
  double floor = 1e-7;       // creep power between slips [W]
  double dip_power = 1e-6;   // power inside a dip [W], >= floor
  double dip_duration = 0.05;  // [s]
  double dip_scale = std::numeric_limits<double>::infinity();  // [s]; inf: no dips
};

struct SlipSeries {
  std::vector<double> t, udot;  // samples [s], [W]
  Catalog slips;                // the truth: one row per slip (peak = floor + A_i) [s, s, J, W]
  std::vector<bool> dipped;     // per slip: does it hold a dip
  std::vector<double> dip_at;   // per slip: centre of its dip [s] (NaN without)
};

SlipSeries synth_slip_series(const SlipSeriesParams& params, std::uint64_t seed);

}  // namespace gs::seismic
