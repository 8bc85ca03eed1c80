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
    x.push_back(d.bins.x_mean[k]);
    y.push_back(d.bins.y_mean[k]);
    e.push_back(d.bins.y_sem[k]);
  }
  d.fit = fit_exponent(x, y, e, o.fit_lo, o.fit_hi, "duration_vs_size (T ~ S^(1/gamma))");
  d.gamma.value = 1.0 / d.fit.slope;
  d.gamma.error = d.fit.slope_error / (d.fit.slope * d.fit.slope);
  return d;
}

RescaledAccumulator::RescaledAccumulator(const RescaledOptions& o) : o_(o) {
  if (o.bins_per_decade == 0)
    throw InputError("rescaled_distribution: bins_per_decade must be >= 1");
}

void RescaledAccumulator::add(const std::vector<double>& values) {
  for (double v : values) {
    if (std::isnan(v)) continue;
    if (!std::isfinite(v)) throw InputError("rescaled_distribution: infinite value");
    if (v > 0) {
      sum_ += v;
      ++n_;
      lo_ = std::min(lo_, v);
      hi_ = std::max(hi_, v);
    } else {
      ++nonpositive_;
    }
  }
}

void RescaledAccumulator::start_binning() {
  if (n_ < 2)
    throw InputError("rescaled_distribution: " + std::to_string(n_) +
                     " positive values, need at least 2");
  mean_ = sum_ / static_cast<double>(n_);
  // Division by the positive mean is monotone, so the range of v / mean is (lo, hi) / mean.
  bins_ = covering_bins(lo_ / mean_, hi_ / mean_, o_.bins_per_decade);
  count_.assign(bins_->size(), 0);
}

void RescaledAccumulator::bin(const std::vector<double>& values) {
  for (double v : values) {
    if (!(v > 0) || !std::isfinite(v)) continue;
    const std::size_t k = bins_->index(v / mean_);
    if (k != LogBins::npos) ++count_[k];
  }
}

RescaledDistribution RescaledAccumulator::finish() const {
  const LogBins& bins = *bins_;
  RescaledDistribution r;
  r.mean = mean_;
  r.n = n_;
  r.n_nonpositive = nonpositive_;
  r.edges = bins.edges();
  Histogram& h = r.histogram;
  const std::size_t nb = bins.size();
  h.center.resize(nb);
  h.count = count_;
  h.density.resize(nb);
  h.error.resize(nb);
  const double total = static_cast<double>(n_);  // log_histogram's normalisation
  for (std::size_t k = 0; k < nb; ++k) {
    h.center[k] = bins.center(k);
    const double norm = total * bins.width(k);
    h.density[k] = static_cast<double>(h.count[k]) / norm;
    h.error[k] = std::sqrt(static_cast<double>(h.count[k])) / norm;
  }
  std::vector<double> x, y, e;
  for (std::size_t k = 0; k < nb; ++k) {
    if (h.count[k] < std::max<std::size_t>(1, o_.min_count)) continue;
    x.push_back(h.center[k]);
    y.push_back(h.density[k]);
    e.push_back(h.error[k]);
  }
  r.fit = fit_exponent(x, y, e, o_.fit_lo, o_.fit_hi, "rescaled_distribution (P(u) ~ u^-a)");
  r.exponent.value = -r.fit.slope;
  r.exponent.error = r.fit.slope_error;
  return r;
}

RescaledDistribution rescaled_distribution(const std::vector<double>& values,
                                           const RescaledOptions& o) {
  RescaledAccumulator acc(o);
  acc.add(values);
  acc.start_binning();
  acc.bin(values);
  return acc.finish();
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
