#include "seismic/series_events.hpp"

#include <cstdio>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "io/hdf5.hpp"
#include "io/schemas.hpp"

namespace gs::seismic {

std::string threshold_warning(const SeriesEventsSummary& summary, double threshold) {
  char buf[400];
  if (summary.samples > 0 && summary.events == 0) {
    std::snprintf(buf, sizeof buf, "Udot_c = %.3g W is never crossed (largest Udot %.3g W)", threshold,
                  summary.max_power);
    return buf;
  }
  if (summary.active_fraction() > kFloorActiveFraction) {
    std::snprintf(buf, sizeof buf,
                  "Udot > Udot_c = %.3g W for %.1f %% of the series' time: the threshold lies below "
                  "the quiet floor (Udot percentiles 10/50/90: %.2g, %.2g, %.2g W), so events are "
                  "few and long; choose Udot_c above the floor",
                  threshold, 100 * summary.active_fraction(), summary.power.quantile(0.1),
                  summary.power.quantile(0.5), summary.power.quantile(0.9));
    return buf;
  }
  return {};
}

Catalog extract_catalog(const std::vector<std::string>& series_files, const EventOptions& options,
                        std::size_t chunk, SeriesEventsSummary* summary) {
  if (chunk == 0) throw UsageError("chunk size must be positive");
  Catalog catalog;
  SeriesEventsSummary sum;
  for (std::size_t r = 0; r < series_files.size(); ++r) {
    const auto file = io::File::open(series_files[r], io::Mode::read);
    io::require_schema(file, io::kSeriesSchema);
    if (file.unit("/series/power") != "W") {
      throw InputError(file.path() + ": /series/power: unit is not W");
    }
    const io::ColumnReader t(file, "/series/t"), power(file, "/series/power");
    if (t.size() != power.size()) {
      throw InputError(file.path() + ": /series/power: length differs from /series/t");
    }
    std::vector<Event> events;
    EventDetector detector(options, [&](const Event& e) { events.push_back(e); });
    std::vector<double> tb, pb;
    double first_t = 0, last_t = 0;
    for (std::size_t off = 0; off < t.size(); off += chunk) {
      tick("series", off, t.size());
      t.read(off, chunk, tb);
      power.read(off, chunk, pb);
      try {
        detector.feed(tb, pb);
      } catch (const InputError& e) {
        throw InputError(file.path() + ": /series: " + e.what());
      }
      sum.power.add(pb.data(), pb.size());
      if (off == 0 && !tb.empty()) first_t = tb.front();
      if (!tb.empty()) last_t = tb.back();
    }
    detector.finish();
    sum.samples += detector.samples();
    sum.events += events.size();
    sum.span += last_t - first_t;
    for (const auto& e : events) {
      sum.censored += e.censored();
      sum.active_time += e.duration;
    }
    if (detector.samples() > 0) sum.max_power = std::max(sum.max_power, detector.max_power());
    append_events(catalog, events, static_cast<std::int32_t>(r));
  }
  if (summary) *summary = sum;
  return catalog;
}

}  // namespace gs::seismic
