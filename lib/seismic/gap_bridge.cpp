#include "seismic/gap_bridge.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/error.hpp"

namespace gs::seismic {

GapBridge::GapBridge(double bridge_power, Sink sink) : bridge_(bridge_power), sink_(std::move(sink)) {
  if (!std::isfinite(bridge_) || bridge_ < 0) throw UsageError("events: bridge_power must be finite and >= 0");
}

void GapBridge::add(const Event& e) {
  if (held_ && bridge_ > 0 && e.rest_min_power > bridge_) {
    const double end = e.onset + e.duration;
    cur_.duration = end - cur_.onset;
    cur_.size += e.size;
    cur_.peak = std::max(cur_.peak, e.peak);
    cur_.last_sample = e.last_sample;
    cur_.right_censored = e.right_censored;
    return;
  }
  if (held_ && sink_) sink_(cur_);
  cur_ = e;
  held_ = true;
}

void GapBridge::finish() {
  if (held_ && sink_) sink_(cur_);
  held_ = false;
}

}  // namespace gs::seismic
