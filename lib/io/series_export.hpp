// Series export: chosen columns of a granseis.series as a plain-text table small enough to
// plot, streamed so a 10^8-sample series never sits in memory.
//
// Decimation (at most max_rows rows are written; every written row is a real sample, all of
// its columns from the same time step):
//   minmax  the samples of the time window are cut into B consecutive buckets of equal length
//           (B = max_rows / (2 · plotted columns), plotted = every column but t); each bucket
//           contributes the rows where each plotted column takes its minimum and its maximum
//           (deduplicated, in time order). Every local extreme at the bucket scale survives,
//           so force drops and velocity spikes are drawn at their true height; in particular
//           the global minimum and maximum of every column are always kept.
//   stride  every k-th sample, k = ceil(n / max_rows) (cheap; may miss short spikes).
// When the window holds no more than max_rows samples every sample is written.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "io/table.hpp"

namespace gs::io {

enum class Decimation { minmax, stride };

struct SeriesExportOptions {
  std::vector<std::string> columns{"t", "force", "vx", "power"};  // names of kSeriesColumns
  std::size_t max_rows = 20000;
  Decimation decimation = Decimation::minmax;
  double t_min = -std::numeric_limits<double>::infinity();  // time window [s]
  double t_max = std::numeric_limits<double>::infinity();
  std::size_t chunk = 1 << 20;  // samples read per chunk
};

struct SeriesExport {
  TableBlock table;          // the decimated columns
  std::size_t samples = 0;   // samples in the window
  std::size_t kept = 0;      // rows written
  double speed = 0;          // pulling speed c of the series [m/s] (0 if not recorded)
};

// Reads `path` (schema granseis.series); InputError on a bad file, an unknown column or an
// empty window; UsageError if max_rows is smaller than what one bucket needs.
SeriesExport export_series(const std::string& path, const SeriesExportOptions& options);

}  // namespace gs::io
