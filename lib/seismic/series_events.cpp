#include "seismic/series_events.hpp"

#include "core/error.hpp"
#include "io/hdf5.hpp"
#include "io/schemas.hpp"

namespace gs::seismic {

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
    for (std::size_t off = 0; off < t.size(); off += chunk) {
      t.read(off, chunk, tb);
      power.read(off, chunk, pb);
      try {
        detector.feed(tb, pb);
      } catch (const InputError& e) {
        throw InputError(file.path() + ": /series: " + e.what());
      }
    }
    detector.finish();
    sum.samples += detector.samples();
    sum.events += events.size();
    for (const auto& e : events) sum.censored += e.censored();
    if (detector.samples() > 0) sum.max_power = std::max(sum.max_power, detector.max_power());
    append_events(catalog, events, static_cast<std::int32_t>(r));
  }
  if (summary) *summary = sum;
  return catalog;
}

}  // namespace gs::seismic
