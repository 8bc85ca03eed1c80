// Synthetic slip series; the model is documented in synth_series.hpp.
#include "seismic/synth_series.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "seismic/random.hpp"

namespace gs::seismic {
namespace {

const UsageCheck require{"synth_slip_series"};

}  // namespace

SlipSeries synth_slip_series(const SlipSeriesParams& p, std::uint64_t seed) {
  require(std::isfinite(p.dt) && p.dt > 0, "dt must be > 0");
  require(std::isfinite(p.lead_in) && p.lead_in >= 0, "lead_in must be >= 0");
  require(std::isfinite(p.min_gap) && p.min_gap >= 0, "min_gap must be >= 0");
  require(std::isfinite(p.floor) && p.floor >= 0, "floor must be >= 0");
  require(std::isfinite(p.dip_power) && p.dip_power >= p.floor, "dip_power must be >= floor");
  require(std::isfinite(p.dip_duration) && p.dip_duration > 0, "dip_duration must be > 0");
  require(p.dip_scale > 0, "dip_scale must be > 0");
  require(p.slips.duration.t0 > 0, "slips.duration.t0 must be > 0 (a slip spans samples)");

  SlipSeries out;
  out.slips = synth_independent(p.slips, seed);
  Catalog& c = out.slips;
  const std::size_t n = c.count();
  std::vector<double> amplitude(n);
  out.dipped.assign(n, false);
  out.dip_at.assign(n, std::numeric_limits<double>::quiet_NaN());
  Rng rng(derive_seed(seed, 1));
  for (std::size_t i = 0; i < n; ++i) {
    c.onset[i] += p.lead_in + static_cast<double>(i) * p.min_gap;
    amplitude[i] = M_PI * c.size[i] / (2 * c.duration[i]);
    c.peak[i] = p.floor + amplitude[i];
    const double u = rng.uniform(), f = 0.25 + 0.5 * rng.uniform();  // both drawn for every slip
    if (c.duration[i] > 4 * p.dip_duration && u < -std::expm1(-c.duration[i] / p.dip_scale)) {
      out.dipped[i] = true;
      out.dip_at[i] = c.onset[i] + f * c.duration[i];
    }
  }

  const double t_end = (n ? c.onset[n - 1] + c.duration[n - 1] : 0.0) + p.lead_in;
  const auto samples = static_cast<std::size_t>(std::floor(t_end / p.dt)) + 1;
  out.t.resize(samples);
  out.udot.resize(samples);
  std::size_t j = 0;  // the first slip not yet over at t
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * p.dt;
    while (j < n && t > c.onset[j] + c.duration[j]) ++j;
    double u = p.floor;
    if (j < n && t >= c.onset[j]) {
      if (out.dipped[j] && std::abs(t - out.dip_at[j]) <= 0.5 * p.dip_duration)
        u = p.dip_power;
      else
        u = p.floor + amplitude[j] * std::sin(M_PI * (t - c.onset[j]) / c.duration[j]);
    }
    out.t[k] = t;
    out.udot[k] = u;
  }
  return out;
}

}  // namespace gs::seismic
