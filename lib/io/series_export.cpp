#include "io/series_export.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "io/hdf5.hpp"
#include "io/schema.hpp"
#include "io/schemas.hpp"

namespace gs::io {

namespace {

const SeriesColumn* find_column(const std::string& name) {
  for (const auto& c : kSeriesColumns)
    if (name == c.name) return &c;
  return nullptr;
}

// Streams rows [begin, end) of every reader chunk by chunk; fn(index, row) per sample. A
// value that is not finite is an InputError naming the file, column and sample: a table
// with "nan" in it would plot as a gap nobody asked for (issue 16).
template <class Fn>
void for_each_row(const std::string& path, const std::vector<ColumnReader>& readers,
                  const std::vector<std::string>& names, std::size_t begin, std::size_t end, std::size_t chunk,
                  Fn&& fn) {
  std::vector<std::vector<double>> buf(readers.size());
  std::vector<double> row(readers.size());
  for (std::size_t off = begin; off < end; off += chunk) {
    tick("export", off - begin, end - begin);
    const std::size_t n = std::min(chunk, end - off);
    for (std::size_t c = 0; c < readers.size(); ++c) readers[c].read(off, n, buf[c]);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t c = 0; c < readers.size(); ++c) {
        row[c] = buf[c][k];
        if (!std::isfinite(row[c]))
          throw InputError(path + ": /series/" + names[c] + ": sample " + std::to_string(off + k) + " is not finite");
      }
      fn(off + k, row);
    }
  }
}

// /series/t must be finite and strictly increasing: the window and the rows' order rest on it.
void check_time(const std::string& path, const ColumnReader& t, std::size_t chunk) {
  std::vector<double> buf;
  double prev = -HUGE_VAL;
  for (std::size_t off = 0; off < t.size(); off += chunk) {
    const std::size_t n = t.read(off, std::min(chunk, t.size() - off), buf);
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(buf[k])) throw InputError(path + ": /series/t: sample " + std::to_string(off + k) + " is not finite");
      if (!(buf[k] > prev))
        throw InputError(path + ": /series/t: sample " + std::to_string(off + k) + " is not later than the one before");
      prev = buf[k];
    }
  }
}

// First index in [from, size) whose time satisfies pred (times are non-decreasing).
template <class Pred>
std::size_t first_index(const ColumnReader& t, std::size_t from, std::size_t chunk, Pred pred) {
  std::vector<double> buf;
  for (std::size_t off = from; off < t.size(); off += chunk) {
    const std::size_t n = t.read(off, std::min(chunk, t.size() - off), buf);
    for (std::size_t k = 0; k < n; ++k)
      if (pred(buf[k])) return off + k;
  }
  return t.size();
}

}  // namespace

SeriesExport export_series(const std::string& path, const SeriesExportOptions& o) {
  if (o.columns.empty()) throw UsageError("series export: no columns chosen");
  if (o.max_rows == 0) throw UsageError("series export: max_rows must be positive");
  if (!(o.t_min <= o.t_max)) throw UsageError("series export: t_min must not exceed t_max");
  const auto file = File::open(path, Mode::read);
  require_schema(file, kSeriesSchema);

  SeriesExport r;
  if (file.has_attr("/series", "speed")) r.speed = file.attr_double("/series", "speed");
  std::vector<ColumnReader> readers;
  std::vector<std::size_t> plotted;  // indices of the non-time columns
  for (const auto& name : o.columns) {
    const SeriesColumn* c = find_column(name);
    if (!c) throw UsageError("series export: unknown column '" + name + "' (see docs/schemas.md)");
    readers.emplace_back(file, std::string("/series/") + c->name);
    if (name != "t") plotted.push_back(readers.size() - 1);
    r.table.columns.push_back({c->name, c->unit, {}});
  }
  const ColumnReader t(file, "/series/t");
  for (const auto& rd : readers)
    if (rd.size() != t.size()) throw InputError(path + ": /series columns have different lengths");
  check_time(path, t, o.chunk);
  std::vector<std::string> names;
  for (const auto& c : r.table.columns) names.push_back(c.name);

  const std::size_t begin = first_index(t, 0, o.chunk, [&](double v) { return v >= o.t_min; });
  const std::size_t end = first_index(t, begin, o.chunk, [&](double v) { return v > o.t_max; });
  if (begin >= end) throw InputError(path + ": no samples in the chosen time window");
  r.samples = end - begin;

  auto keep = [&](const std::vector<double>& row) {
    for (std::size_t c = 0; c < row.size(); ++c) r.table.columns[c].values.push_back(row[c]);
  };
  std::ostringstream how;
  const bool all = r.samples <= o.max_rows;
  if (all) {
    for_each_row(path, readers, names, begin, end, o.chunk, [&](std::size_t, const std::vector<double>& row) { keep(row); });
    how << "every sample";
  } else if (o.decimation == Decimation::stride || plotted.empty()) {
    const std::size_t k = (r.samples + o.max_rows - 1) / o.max_rows;
    for_each_row(path, readers, names, begin, end, o.chunk, [&](std::size_t i, const std::vector<double>& row) {
      if ((i - begin) % k == 0) keep(row);
    });
    how << "stride decimation, every " << k << "th sample";
  } else {
    const std::size_t buckets = o.max_rows / (2 * plotted.size());
    if (buckets == 0)
      throw UsageError("series export: max_rows must be at least 2 x the plotted columns (" +
                       std::to_string(2 * plotted.size()) + ")");
    // Per bucket and plotted column: the index and row of its minimum and maximum.
    struct Extreme {
      std::size_t index = 0;
      double value = 0;
      bool set = false;
      std::vector<double> row;
    };
    std::vector<Extreme> lo(plotted.size()), hi(plotted.size());
    std::size_t bucket = 0;
    auto bucket_end = [&](std::size_t b) { return begin + (b + 1) * r.samples / buckets; };
    auto flush = [&] {
      std::vector<const Extreme*> picks;
      for (std::size_t p = 0; p < plotted.size(); ++p) {
        if (lo[p].set) picks.push_back(&lo[p]);
        if (hi[p].set) picks.push_back(&hi[p]);
      }
      std::sort(picks.begin(), picks.end(), [](const Extreme* a, const Extreme* b) { return a->index < b->index; });
      for (std::size_t k = 0; k < picks.size(); ++k)
        if (k == 0 || picks[k]->index != picks[k - 1]->index) keep(picks[k]->row);
      for (auto& e : lo) e.set = false;
      for (auto& e : hi) e.set = false;
    };
    for_each_row(path, readers, names, begin, end, o.chunk, [&](std::size_t i, const std::vector<double>& row) {
      while (i >= bucket_end(bucket)) {
        flush();
        ++bucket;
      }
      for (std::size_t p = 0; p < plotted.size(); ++p) {
        const double v = row[plotted[p]];
        if (std::isnan(v)) continue;
        if (!lo[p].set || v < lo[p].value) lo[p] = {i, v, true, row};
        if (!hi[p].set || v > hi[p].value) hi[p] = {i, v, true, row};
      }
    });
    flush();
    how << "minmax decimation: min and max of each plotted column in " << buckets << " buckets of ~"
        << r.samples / buckets << " samples";
  }
  r.kept = r.table.columns.front().values.size();
  std::ostringstream title;
  title << "series " << path << ": " << r.kept << " of " << r.samples << " samples (" << how.str()
        << "); speed " << r.speed << " m/s";
  r.table.title = title.str();
  return r;
}

}  // namespace gs::io
