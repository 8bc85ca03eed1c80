// Avalanche detection from the dissipated power Udot(t) = F·v (paper, "Avalanche
// Statistics"), streaming.
//
// Definition. Udot is taken as the piecewise-linear interpolant of the samples (t_k, Udot_k)
// and e(t) = Udot(t) − Udot_c its excess over the threshold Udot_c (default 1e-6 W). An
// avalanche is a maximal interval on which e(t) > 0:
//   onset  t_i   the up-crossing, linearly interpolated inside the sample interval where
//                e goes from ≤ 0 to > 0:  t* = t_{k−1} + (t_k − t_{k−1}) (−e_{k−1})/(e_k − e_{k−1})
//                (so a sample exactly at the threshold is the onset itself);
//   end          the down-crossing, interpolated the same way (e from > 0 to ≤ 0);
//   duration T_i = end − onset;
//   size     S_i = ∫ max(e, 0) dt of the interpolant, exactly: trapezoids over whole sample
//                intervals inside the event plus the triangles ½ e (t − t*) of the two
//                partial intervals at the crossings  [J];
//   peak         the largest sample Udot_k in the event (the interpolant's maximum) [W].
// A sample is "in" an event iff e_k > 0 (strictly above the threshold). An event can be one
// sample long (e ≤ 0, > 0, ≤ 0): its duration and size are then those of the interpolated
// triangle between the two crossings.
//
// Rest. Each event records rest_min_power, the smallest sample Udot between the previous
// event's last sample (or the series' start) and its own first sample, i.e. over the samples
// with e <= 0 before it (+inf for an event that opens the series). A rest whose minimum stays high is a slip whose power dipped under
// Udot_c rather than a stop.
//
// Bridging (opt-in; not the paper's definition). With one threshold, a slip whose power dips
// under Udot_c for a few samples is two events, a "mainshock" and an instant "aftershock". With
// options.bridge_power > 0 an event whose rest_min_power is above bridge_power is joined to the
// one before it: onset, first_sample and left_censored of the first; end, last_sample and
// right_censored of the last; sizes summed (the rest adds nothing: e <= 0 there); the larger
// peak. The joined event reaches the sink when the next rest falls to bridge_power or at
// finish(); with bridge_power 0 every event reaches it as it closes.
//
// Censoring. If the first sample is above the threshold the true onset is unknown: the
// event gets onset t_0 and left_censored = true. If the series ends above the threshold
// (finish() called while an event is open) it ends at the last sample with
// right_censored = true. Their sizes and durations are lower bounds. to_catalog() drops
// censored events (the default); the detector itself reports them all.
//
// Input rules. t must be strictly increasing across the whole series (chunk seams included);
// it need not be uniform (the interpolation above is exact for any grid). If
// options.uniform_rtol > 0, a step differing from the first step by more than that relative
// tolerance is an error (for callers that assume a uniform sampling). A NaN or infinite t or
// Udot is an error. Errors throw gs::InputError naming the global sample index (0-based,
// counted over all chunks fed so far).
//
// Streaming. feed() may be called with chunks of any size (including 0); the events
// produced are bit-identical however the series is split, because each sample interval is
// processed from the same (previous, current) pair in the same order. State is O(1): the
// previous sample and the open event's running sums; completed events go to the sink
// callback as they close (or are collected by detect_events()).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "seismic/catalog.hpp"

namespace gs::seismic {

struct EventOptions {
  double threshold = 1e-6;    // Udot_c [W]
  double uniform_rtol = 0.0;  // > 0: require |dt − dt_0| ≤ rtol·dt_0 for every step
  double bridge_power = 0.0;  // > 0: join events across rests whose Udot stays above it [W]
};

struct Event {
  double onset = 0;     // t_i [s]
  double duration = 0;  // T_i [s]
  double size = 0;      // S_i [J]
  double peak = 0;      // max Udot over the event's samples [W]
  std::uint64_t first_sample = 0;  // global index of the first sample with e > 0
  std::uint64_t last_sample = 0;   // ... and of the last
  double rest_min_power = 0;       // smallest Udot in the rest before it [W] (+inf: none)
  bool left_censored = false;      // series started inside this event
  bool right_censored = false;     // series ended inside this event
  bool censored() const { return left_censored || right_censored; }
};

class EventDetector {
 public:
  using Sink = std::function<void(const Event&)>;

  // Throws gs::UsageError if the threshold is not finite or uniform_rtol is negative.
  EventDetector(EventOptions options, Sink sink);

  // Feed the next n samples. Throws gs::InputError as described above; after an error the
  // detector must not be fed again.
  void feed(const double* t, const double* udot, std::size_t n);
  void feed(const std::vector<double>& t, const std::vector<double>& udot);

  // End of series: emits the open event (right-censored), if any. Further feed() throws.
  void finish();

  std::uint64_t samples() const { return count_; }  // samples fed so far
  std::uint64_t events() const { return emitted_; }  // events delivered to the sink so far
  double max_power() const { return max_udot_; }     // largest Udot seen (−inf before any)

 private:
  void emit(double end_time, bool right_censored);
  void deliver(const Event& event);  // to sink_, through the bridge

  EventOptions opt_;
  Sink sink_;
  std::uint64_t count_ = 0, emitted_ = 0;
  bool finished_ = false;
  double prev_t_ = 0, prev_e_ = 0, dt0_ = 0;
  double max_udot_;
  double rest_min_;  // smallest Udot since the last event closed
  // Open event.
  bool open_ = false;
  Event cur_;
  // The bridged event waiting for its next rest (bridge_power > 0 only).
  bool holding_ = false;
  Event held_;
};

// Whole series at once: every event, censored ones included, in time order.
std::vector<Event> detect_events(const std::vector<double>& t, const std::vector<double>& udot,
                                 const EventOptions& options = {});

// Appends the uncensored events (all events if keep_censored) to catalog with replica id.
void append_events(Catalog& catalog, const std::vector<Event>& events, std::int32_t replica,
                   bool keep_censored = false);
Catalog to_catalog(const std::vector<Event>& events, std::int32_t replica = 0,
                   bool keep_censored = false);

}  // namespace gs::seismic
