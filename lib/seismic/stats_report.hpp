// Every statistic of the paper for one catalog and its null model: what gs-stats computes.
//
// The null model is the shuffled ensemble (gs-shuffle). Where a statistic is a curve
// (productivity, Omori rates, Båth, inter-event distributions) the ensemble is pooled: each
// member becomes its own replica of one large catalog, so no sequence or inter-event time
// ever crosses from one member (or one original replica) into another, and the null curve
// has K times the events of the actual one. The ratio test and c(n) use the members one by
// one (mean and spread across members). Every fitted exponent is reported with its one
// standard error and the range it was fitted over; "z" values compare actual and shuffled
// fits, z = (a − s)/sqrt(σa² + σs²).
//
// Null models (docs/null-models.md). The shuffles may be the paper's (sizes apart from
// durations: what the paper's figures show) or whole events (shuffle.hpp). The curves and
// the /significance tests use them as given. The member-by-member tests of productivity and
// Omori rates are also run against whole events, side by side (/significance_whole_event):
// when the shuffles are the paper's, against K' = whole_event_members (0: K) whole-event
// shuffles generated here from whole_event_seed — the members `gs-shuffle --model
// whole-event --seed whole_event_seed -k K'` writes, never all held (one per thread at a
// time), within the given shuffles' blocks (Ensemble::block(), gs-shuffle --block); when they
// are whole events already, the same results are reported under both names.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/hdf5.hpp"
#include "io/table.hpp"
#include "seismic/aftershock.hpp"
#include "seismic/catalog.hpp"
#include "seismic/correlation.hpp"
#include "seismic/ensemble.hpp"
#include "seismic/interevent.hpp"
#include "seismic/powerlaw.hpp"
#include "seismic/ratio.hpp"
#include "seismic/stats_ensemble.hpp"

namespace gs::seismic {

struct StatsOptions {
  std::vector<double> s_c = {1e-6};  // size thresholds [J]; the first is the primary one
  std::size_t bins_per_decade = 5;
  PowerLawOptions powerlaw;
  double c0 = 2.0 / 3.0;             // magnitude m = c0 log10 S − c1
  double c1 = 0.0;
  DurationOptions duration;
  RescaledOptions interevent;
  RatioOptions ratio;
  int max_lag = 5;                   // c(n) for n = −max_lag..max_lag
  ProductivityOptions productivity;
  OmoriOptions omori;
  std::size_t bath_bins_per_decade = 5;
  std::uint64_t whole_event_seed = 1;   // master seed of the generated whole-event members
  std::size_t whole_event_members = 0;  // K' (0: as many as the shuffles)
};

struct AftershockReport {
  Productivity productivity;
  OmoriRates omori;
  Bath bath;
  std::size_t mainshocks = 0, censored = 0;
};

// A statistic the catalog cannot support (too few events in range, zero durations, ...) is
// left out and listed in `skipped` with the reason; the others are still computed. Only an
// empty catalog, or one where not even the size distribution can be computed, is an error.
struct StatsReport {
  std::size_t events = 0, replicas = 0, shuffles = 0;
  double s_c = 0;  // primary threshold
  SizeStatistics sizes;
  std::optional<DurationScaling> duration;
  std::vector<IntereventStatistics> interevent, interevent_shuffled;
  std::optional<RatioTest> ratio;
  std::optional<CrossCorrelation> correlation;
  std::optional<SizeRestBinned> size_rest;  // fig. crltnFunction a)'s binning average
  std::optional<AftershockReport> aftershocks, aftershocks_shuffled;
  // Member-by-member significance of productivity and Omori rates against the ensemble.
  std::optional<ProductivityComparison> productivity_significance;
  std::optional<OmoriComparison> omori_significance;
  NullModel null_model = NullModel::paper;  // of the shuffles given
  // The same two tests against whole events; generated: from whole_event_seed (not the given
  // shuffles); members: K' (0: not run).
  std::optional<ProductivityComparison> productivity_whole_event;
  std::optional<OmoriComparison> omori_whole_event;
  bool whole_event_generated = false;
  std::size_t whole_event_members = 0;
  std::uint64_t whole_event_seed = 0;
  double whole_event_block = 0;  // [s] the whole-event members' shuffle block (0: whole replicas)
  std::vector<std::pair<std::string, std::string>> skipped;  // statistic, reason
  // Inter-event times tau_i = t_i − t_{i−1} that are exactly 0 (equal onsets: onsets beyond
  // float64 resolution, or duplicated rows); any makes a warning — the rescaled P(tau), the
  // ratio test and the Omori delays cannot resolve them.
  std::size_t zero_inter_event = 0, inter_event = 0;
  std::vector<std::string> warnings;  // one line each, for the tool to print
};

// Throws InputError for an empty catalog or one too small for a statistic, naming it.
// The ensemble is streamed (ensemble.hpp): two or three passes over it, one member per thread
// in memory at a time (a batch: each member's own work in parallel, then every pooled
// accumulator fed the batch in member order, so the report is the same bits for any number
// of threads), so memory is O(one catalog per thread + the binned results) whatever K is: pooled
// histograms, bin means and sums accumulate member by member in the pooled order, the
// pooled order statistics (Båth's medians, KS distances) are found exactly from histograms
// and a second look at the few values that matter, and the member-by-member comparisons keep
// each member's binned curve (a few dozen numbers). Errors a member's shuffled file holds
// (unreadable, invalid) propagate from the ensemble; a statistic the data cannot support is
// skipped as below.
StatsReport compute_stats(const Catalog& catalog, const Ensemble& shuffles, const StatsOptions& options);

// The same statistics from the ensemble held in memory and pooled into one catalog — the
// straightforward computation compute_stats streams (O(K catalogs) of memory). The two give
// the same report, bit for bit, on shuffles of the catalog (tests/seismic/stats_stream_test.cpp).
StatsReport compute_stats_pooled(const Catalog& catalog, const std::vector<Catalog>& shuffles,
                                 const StatsOptions& options, NullModel model = NullModel::paper);

// All K members as replicas of one catalog (replica ids remapped, blocks kept apart).
Catalog pool_shuffles(const std::vector<Catalog>& shuffles);

void write_stats(io::File& file, const StatsReport& report);

// One text table file per statistic: name -> blocks (gnuplot `index` per block). Every name of
// stats_table_names() is there; one whose statistic was skipped holds a single empty block
// whose title gives the reasons.
std::vector<std::pair<std::string, std::vector<io::TableBlock>>> stats_tables(const StatsReport& report);
const std::vector<const char*>& stats_table_names();

// Every fitted number of a report, by name (beta, gamma, tau_exponent_sc<S_c>, c0, alpha,
// omori_p_class<k>, ...): value, its error and the x-span of the points fitted (range_unit:
// J for sizes, s for Omori times, 1 for tau/mean; empty when there is no range). write_stats
// stores them as /summary/<name>.
struct SummaryRow {
  std::string name;
  double value, error, range_lo, range_hi;
  std::string range_unit;
};
std::vector<SummaryRow> summary_rows(const StatsReport& report);

// "name value error lo hi" lines of summary_rows (and the skipped statistics), for people and
// for figure scripts.
std::string stats_summary(const StatsReport& report);

}  // namespace gs::seismic
