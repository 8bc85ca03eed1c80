#include "seismic/threshold_rule.hpp"

#include <cmath>
#include <cstdio>

#include "core/error.hpp"

namespace gs::seismic {

FloorThreshold floor_threshold(const PowerDistribution& power, double sigmas, const std::string& what) {
  if (!(sigmas > 0 && std::isfinite(sigmas))) throw UsageError("the floor rule's sigmas must be positive");
  FloorThreshold f;
  f.sigmas = sigmas;
  f.median = power.quantile(0.5);
  f.upper_quartile = power.quantile(0.75);
  if (!(f.median > 0)) {
    throw InputError(what + ": the floor rule needs a positive median power (median " + std::to_string(f.median) +
                     " W): the slider moves against the spring more than half of the time");
  }
  f.sigma_log10 = (std::log10(f.upper_quartile) - std::log10(f.median)) / 0.6745;
  if (!(f.sigma_log10 > 0)) {
    throw InputError(what + ": the floor rule cannot measure the floor: the median and upper quartile of Udot "
                     "coincide");
  }
  f.threshold = std::pow(10.0, std::log10(f.median) + sigmas * f.sigma_log10);
  return f;
}

std::string describe(const FloorThreshold& f) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "floor: 10^(m + %g sigma+) of log10 Udot (median %.3g W, sigma+ %.3g decades)",
                f.sigmas, f.median, f.sigma_log10);
  return buf;
}

}  // namespace gs::seismic
