// Avalanche catalogs straight from gs-shear time series files, streamed chunk by chunk so a
// series of 10^8 samples never sits in memory whole.
#pragma once

#include <string>
#include <vector>

#include "seismic/catalog.hpp"
#include "seismic/events.hpp"
#include "seismic/power_distribution.hpp"

namespace gs::seismic {

struct SeriesEventsSummary {
  std::uint64_t samples = 0;
  std::uint64_t events = 0;    // all detected, censored included
  std::uint64_t censored = 0;  // dropped from the catalog (series began or ended inside)
  double max_power = 0;        // W
  // Time above Udot_c (every event, censored included) and the series' spans, summed over
  // replicas [s]: their ratio says whether Udot_c lies above the quiet floor.
  double active_time = 0;
  double span = 0;
  PowerDistribution power;     // all samples of all replicas
  double active_fraction() const { return span > 0 ? active_time / span : 0.0; }
};

// Above this fraction of the series' time spent inside events, Udot_c is taken to lie below
// the quiet floor (the paper's signal is a floor "intermittently interrupted" by avalanches).
constexpr double kFloorActiveFraction = 0.5;

// One line for the user when the catalog cannot be what the paper analyses: Udot_c never
// crossed, or Udot_c below the floor (active_fraction > kFloorActiveFraction: a few long
// events). Empty when neither.
std::string threshold_warning(const SeriesEventsSummary& summary, double threshold);

// Each file (a granseis.series) is one replica, numbered in the order given. Reads
// /series/t and /series/power in chunks of `chunk` samples.
Catalog extract_catalog(const std::vector<std::string>& series_files, const EventOptions& options,
                        std::size_t chunk, SeriesEventsSummary* summary = nullptr);

}  // namespace gs::seismic
