// Avalanche catalogs straight from gs-shear time series files, streamed chunk by chunk so a
// series of 10^8 samples never sits in memory whole.
#pragma once

#include <string>
#include <vector>

#include "seismic/catalog.hpp"
#include "seismic/events.hpp"

namespace gs::seismic {

struct SeriesEventsSummary {
  std::uint64_t samples = 0;
  std::uint64_t events = 0;    // all detected, censored included
  std::uint64_t censored = 0;  // dropped from the catalog (series began or ended inside)
  double max_power = 0;        // W
};

// Each file (a granseis.series) is one replica, numbered in the order given. Reads
// /series/t and /series/power in chunks of `chunk` samples.
Catalog extract_catalog(const std::vector<std::string>& series_files, const EventOptions& options,
                        std::size_t chunk, SeriesEventsSummary* summary = nullptr);

}  // namespace gs::seismic
