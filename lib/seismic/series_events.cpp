#include "seismic/series_events.hpp"

#include <cmath>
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

namespace {

// Walks the segments of one run in order, chunk by chunk, checking each seam.
template <class Visit>
void for_each_chunk(const SeriesRun& run, std::size_t chunk, Visit&& visit) {
  if (chunk == 0) throw UsageError("chunk size must be positive");
  if (run.empty()) throw UsageError("a replica needs at least one series file");
  double prev_last = 0, prev_interval = 0;
  std::string prev_path;
  std::vector<double> tb, pb;
  for (const auto& path : run) {
    const auto file = io::File::open(path, io::Mode::read);
    io::require_schema(file, io::kSeriesSchema);
    if (file.unit("/series/power") != "W") throw InputError(file.path() + ": /series/power: unit is not W");
    const io::ColumnReader t(file, "/series/t"), power(file, "/series/power");
    if (t.size() != power.size()) throw InputError(file.path() + ": /series/power: length differs from /series/t");
    const double interval = run.size() > 1 ? file.attr_double("/series", "sample_interval") : 0.0;
    for (std::size_t off = 0; off < t.size(); off += chunk) {
      tick("series", off, t.size());
      t.read(off, chunk, tb);
      power.read(off, chunk, pb);
      if (off == 0 && !prev_path.empty() && !tb.empty()) {
        const double gap = tb.front() - prev_last;
        if (std::abs(interval - prev_interval) > 1e-9 * prev_interval || !(gap > 0) ||
            gap > 2 * interval * (1 + 1e-9)) {
          char buf[200];
          std::snprintf(buf, sizeof buf, " (starts %.6g s after it ends; sample interval %.6g s, before %.6g s)",
                        gap, interval, prev_interval);
          throw InputError(file.path() + ": does not continue " + prev_path + buf +
                           ": not the next segment of the same run");
        }
      }
      try {
        visit(tb, pb);
      } catch (const InputError& e) {
        throw InputError(file.path() + ": /series: " + e.what());
      }
      if (!tb.empty()) prev_last = tb.back();
    }
    prev_path = file.path();
    prev_interval = interval;
  }
}

}  // namespace

Catalog extract_catalog(const std::vector<SeriesRun>& runs, const EventOptions& options, std::size_t chunk,
                        SeriesEventsSummary* summary) {
  Catalog catalog;
  SeriesEventsSummary sum;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::vector<Event> events;
    EventDetector detector(options, [&](const Event& e) { events.push_back(e); });
    bool first = true;
    double first_t = 0, last_t = 0;
    for_each_chunk(runs[r], chunk, [&](const std::vector<double>& tb, const std::vector<double>& pb) {
      detector.feed(tb, pb);
      sum.power.add(pb.data(), pb.size());
      if (first && !tb.empty()) first_t = tb.front(), first = false;
      if (!tb.empty()) last_t = tb.back();
    });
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

PowerDistribution read_power_distribution(const SeriesRun& run, std::size_t chunk) {
  PowerDistribution d;
  for_each_chunk(run, chunk, [&](const std::vector<double>&, const std::vector<double>& pb) {
    for (double p : pb) {
      if (!std::isfinite(p)) throw InputError("a power sample is not finite");
    }
    d.add(pb.data(), pb.size());
  });
  return d;
}

SeriesCatalog catalog_from_series(const std::vector<SeriesRun>& runs, const ThresholdChoice& choice,
                                  std::size_t chunk, double bridge_power) {
  SeriesCatalog out;
  EventOptions options;
  options.threshold = choice.fixed;
  options.bridge_power = bridge_power;
  out.bridge_power = bridge_power;
  out.rule = "fixed";
  if (choice.from_floor) {
    // The largest of the replicas' values, so that Udot_c lies above every replica's floor.
    // Pooling their samples instead would measure a mixture: two floors a factor apart give
    // a narrow pooled upper quartile and a Udot_c below the higher floor.
    for (const auto& run : runs) {
      out.per_replica.push_back(floor_threshold(read_power_distribution(run, chunk), choice.sigmas, run.front()));
      if (out.per_replica.back().threshold > out.floor.threshold) out.floor = out.per_replica.back();
    }
    options.threshold = out.floor.threshold;
    out.rule = describe(out.floor);
    if (runs.size() > 1) out.rule += ", the largest of the replicas'";
  }
  out.threshold = options.threshold;
  if (bridge_power >= out.threshold) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "the bridge power %.3g W is not below Udot_c = %.3g W: no rest could be bridged",
                  bridge_power, out.threshold);
    throw UsageError(buf);
  }
  out.catalog = extract_catalog(runs, options, chunk, &out.summary);
  out.paper_active_fraction = out.summary.power.fraction_above(kPaperThreshold);
  return out;
}

}  // namespace gs::seismic
