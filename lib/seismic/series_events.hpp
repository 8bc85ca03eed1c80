// Avalanche catalogs straight from gs-shear time series files, streamed chunk by chunk so a
// series of 10^8 samples never sits in memory whole.
#pragma once

#include <string>
#include <vector>

#include "seismic/catalog.hpp"
#include "seismic/events.hpp"
#include "seismic/power_distribution.hpp"
#include "seismic/threshold_rule.hpp"

namespace gs::seismic {

// One replica: a series file, or the consecutive segments of one run (each gs-shear started
// from the previous one's final state), read as one series so that an event across a seam
// is one event. Each segment must begin within two sample intervals after the previous one
// ends, with the same sample interval.
using SeriesRun = std::vector<std::string>;

struct SeriesEventsSummary {
  std::uint64_t samples = 0;
  std::uint64_t events = 0;    // all detected, censored included
  std::uint64_t censored = 0;  // dropped from the catalog (series began or ended inside)
  double max_power = 0;        // W
  // Time above Udot_c (every event, censored included; with bridging, the bridged rests too)
  // and the series' spans, summed over replicas [s]: their ratio says whether Udot_c lies
  // above the quiet floor.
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

// Replica r is runs[r], numbered in the order given. Reads /series/t and /series/power in
// chunks of `chunk` samples.
Catalog extract_catalog(const std::vector<SeriesRun>& runs, const EventOptions& options, std::size_t chunk,
                        SeriesEventsSummary* summary = nullptr);

// The distribution of the power samples of one run (the first pass of the floor rule).
PowerDistribution read_power_distribution(const SeriesRun& run, std::size_t chunk);

// How Udot_c is chosen: given (the paper's 1e-6 W by default), or by the floor rule
// (threshold_rule.hpp) applied to each replica, the largest value taken.
struct ThresholdChoice {
  bool from_floor = false;
  double fixed = kPaperThreshold;  // W
  double sigmas = kFloorSigmas;
};

struct SeriesCatalog {
  Catalog catalog;
  SeriesEventsSummary summary;
  double threshold = 0;                  // the Udot_c used [W]
  std::string rule;                      // "fixed" or describe(floor)
  FloorThreshold floor;                  // the replica's whose value was taken (from_floor only)
  std::vector<FloorThreshold> per_replica;  // each replica's own (from_floor only)
  double paper_active_fraction = 0;      // fraction of samples above the paper's 1e-6 W
  double bridge_power = 0;               // W; 0: no bridging
};

// bridge_power > 0 joins events across rests whose power stays above it (events.hpp, "Bridging").
SeriesCatalog catalog_from_series(const std::vector<SeriesRun>& runs, const ThresholdChoice& choice,
                                  std::size_t chunk, double bridge_power = 0);

}  // namespace gs::seismic
