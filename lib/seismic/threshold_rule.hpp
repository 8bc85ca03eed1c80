// Udot_c from the series itself (issue 15: "a threshold rule, not a guess").
//
// The paper's signal is a quiet floor "intermittently interrupted" by avalanches, and it puts
// Udot_c ≃ 1e-6 W just above that floor. Our floor's level depends on the slider, the bed and
// the table, so a fixed 1e-6 W can cut into it (events that are creep noise) or sit far above
// it (small slips lost). The floor rule places Udot_c above the floor by a fixed number of the
// floor's own upper widths, measured in log10 Udot from the power distribution of the samples:
//
//   m  = log10 of the median sample,  u = log10 of the 75th percentile,
//   σ₊ = (u − m) / 0.6745             (the upper half-width of a log-normal floor),
//   Udot_c = 10^(m + k σ₊),           k = 3 by default.
//
// Why these quantiles: a stick-slip series spends most of its time creeping, so its median
// and upper quartile lie on the floor as long as slips fill less than a quarter of the time,
// and the floor's lower tail (creep slowing before a slip) does not enter. For a log-normal
// floor, k = 3 leaves 0.13 % of the floor's samples above Udot_c. The rule refuses a series
// whose median is not positive or whose quartiles coincide (no floor to measure).
#pragma once

#include <string>

#include "seismic/power_distribution.hpp"

namespace gs::seismic {

struct FloorThreshold {
  double median = 0;              // W
  double upper_quartile = 0;      // W
  double sigma_log10 = 0;         // σ₊ [decades]
  double sigmas = 0;              // k
  double threshold = 0;           // Udot_c [W]
};

constexpr double kFloorSigmas = 3.0;
constexpr double kPaperThreshold = 1e-6;  // W, the paper's Udot_c

// Throws gs::InputError (with `what` in the message) when the distribution has no floor.
FloorThreshold floor_threshold(const PowerDistribution& power, double sigmas, const std::string& what);

// "floor: 10^(m + 3 sigma+) of log10 Udot (median 2.6e-07 W, sigma+ 0.185 decades)".
std::string describe(const FloorThreshold& f);

}  // namespace gs::seismic
