// Duration–size scaling and rescaled inter-event distributions; see interevent.hpp.
#include "seismic/interevent.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "seismic/stats_select.hpp"

namespace gs::seismic {

DurationScaling duration_vs_size(const Catalog& catalog, double s_c, const DurationOptions& o) {
  const Selection sel = select_events(catalog, s_c);
  if (sel.count() < 3)
    throw InputError("duration_vs_size: " + std::to_string(sel.count()) +
                     " events with S > S_c, need at least 3");
  if (o.bins_per_decade == 0) throw InputError("duration_vs_size: bins_per_decade must be >= 1");
  const auto [lo, hi] = std::minmax_element(sel.size.begin(), sel.size.end());
  if (!(*hi > *lo)) throw InputError("duration_vs_size: all selected sizes are equal");
  const LogBins bins = covering_bins(*lo, *hi, o.bins_per_decade);
  DurationScaling d;
  d.s_c = s_c;
  d.bins = bin_means(bins, sel.size, sel.duration);
  std::vector<double> x, y, e;
  for (std::size_t k : d.bins.nonempty(std::max<std::size_t>(2, o.min_count))) {
    x.push_back(d.bins.center[k]);
    y.push_back(d.bins.y_mean[k]);
    e.push_back(d.bins.y_sem[k]);
  }
  d.fit = fit_exponent(x, y, e, o.fit_lo, o.fit_hi, "duration_vs_size (T ~ S^(1/gamma))");
  d.gamma.value = 1.0 / d.fit.slope;
  d.gamma.error = d.fit.slope_error / (d.fit.slope * d.fit.slope);
  return d;
}

RescaledDistribution rescaled_distribution(const std::vector<double>& values,
                                           const RescaledOptions& o) {
  if (o.bins_per_decade == 0)
    throw InputError("rescaled_distribution: bins_per_decade must be >= 1");
  RescaledDistribution r;
  std::vector<double> u;
  for (double v : values) {
    if (std::isnan(v)) continue;
    if (!std::isfinite(v)) throw InputError("rescaled_distribution: infinite value");
    if (v > 0)
      u.push_back(v);
    else
      ++r.n_nonpositive;
  }
  if (u.size() < 2)
    throw InputError("rescaled_distribution: " + std::to_string(u.size()) +
                     " positive values, need at least 2");
  double mean = 0;
  for (double v : u) mean += v;
  mean /= static_cast<double>(u.size());
  for (double& v : u) v /= mean;
  r.mean = mean;
  r.n = u.size();
  const auto [lo, hi] = std::minmax_element(u.begin(), u.end());
  const LogBins bins = covering_bins(*lo, *hi, o.bins_per_decade);
  r.edges = bins.edges();
  r.histogram = log_histogram(bins, u);
  std::vector<double> x, y, e;
  for (std::size_t k = 0; k < bins.size(); ++k) {
    if (r.histogram.count[k] < std::max<std::size_t>(1, o.min_count)) continue;
    x.push_back(r.histogram.center[k]);
    y.push_back(r.histogram.density[k]);
    e.push_back(r.histogram.error[k]);
  }
  r.fit = fit_exponent(x, y, e, o.fit_lo, o.fit_hi, "rescaled_distribution (P(u) ~ u^-a)");
  r.exponent.value = -r.fit.slope;
  r.exponent.error = r.fit.slope_error;
  return r;
}

std::vector<IntereventStatistics> interevent_statistics(const Catalog& catalog,
                                                        const std::vector<double>& s_c,
                                                        const RescaledOptions& o) {
  if (s_c.empty()) throw InputError("interevent_statistics: no size threshold given");
  std::vector<IntereventStatistics> out;
  for (double threshold : s_c) {
    const Selection sel = select_events(catalog, threshold);
    if (sel.count() < 3)
      throw InputError("interevent_statistics: " + std::to_string(sel.count()) +
                       " events with S > S_c = " + format_number(threshold) + ", need at least 3");
    IntereventStatistics st;
    st.s_c = threshold;
    st.events = sel.count();
    st.tau = rescaled_distribution(sel.tau, o);
    st.tau_w = rescaled_distribution(sel.tau_w, o);
    out.push_back(std::move(st));
  }
  return out;
}

}  // namespace gs::seismic
