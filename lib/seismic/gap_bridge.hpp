// Joins avalanches across rests that never come down to the quiet floor (events.hpp,
// "Bridging"): with a single threshold, one slip whose power dips under Udot_c for a few
// samples is counted as two events, a mainshock and an instant "aftershock" after a short
// rest. Not the paper's definition: an option for measuring what that splitting does.
#pragma once

#include <functional>

#include "seismic/events.hpp"

namespace gs::seismic {

class GapBridge {
 public:
  using Sink = std::function<void(const Event&)>;

  // bridge_power 0: every event passes unchanged. Throws gs::UsageError if negative or not finite.
  GapBridge(double bridge_power, Sink sink);

  // The next event of one series, in time order. It is joined to the held one when its
  // rest_min_power > bridge_power: onset, first_sample and left_censored of the held one;
  // end, last_sample and right_censored of the new one; sizes summed; the larger peak.
  void add(const Event& event);
  // End of the series: emits the held event.
  void finish();

 private:
  double bridge_;
  Sink sink_;
  bool held_ = false;
  Event cur_;
};

}  // namespace gs::seismic
