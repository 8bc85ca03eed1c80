// A granseis.series with made-up samples, for the command-line tests: every column of
// io::kSeriesColumns, zero but for what fill(k, row) sets in sample k (row[kT], row[kForce],
// ...). Attributes written only where asked: a tool must cope without them.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "io/hdf5.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"

namespace synthetic {

// Positions in io::kSeriesColumns.
constexpr int kT = 0, kForce = 1, kVx = 4, kPower = 8;

struct SeriesAttrs {
  double speed = NAN;            // /series @speed [m/s], when finite
  double sample_interval = NAN;  // /series @sample_interval [s], when finite
  int chunk_rows = 1024;          // HDF5 chunk (small ones make a reader cross chunk seams)
};

using Row = std::function<void(int k, std::vector<double>& row)>;

// Samples from..n−1 (from > 0: a later segment of the same series).
inline void write_series(const std::string& path, int n, const Row& fill, SeriesAttrs attrs = {}, int from = 0) {
  gs::io::Provenance prov = gs::io::Provenance::begin("test", 0, nullptr);
  gs::io::write_output(path, gs::io::kSeriesSchema, prov, [&](gs::io::File& f) {
    std::vector<gs::io::AppendableTable::Column> cols;
    for (const auto& c : gs::io::kSeriesColumns) cols.push_back({c.name, c.unit});
    gs::io::AppendableTable table(f, "/series", cols, attrs.chunk_rows);
    if (std::isfinite(attrs.sample_interval)) f.set_attr("/series", "sample_interval", attrs.sample_interval, "s");
    for (int k = from; k < n; ++k) {
      std::vector<double> row(cols.size(), 0.0);
      fill(k, row);
      table.append(row.data());
    }
    table.flush();
    if (std::isfinite(attrs.speed)) f.set_attr("/series", "speed", attrs.speed, "m/s");
  });
}

}  // namespace synthetic
