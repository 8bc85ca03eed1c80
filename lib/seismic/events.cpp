// Streaming avalanche detection; the definition of an event is in events.hpp.
#include "seismic/events.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/error.hpp"

namespace gs::seismic {

EventDetector::EventDetector(EventOptions options, Sink sink)
    : opt_(options),
      sink_(std::move(sink)),
      max_udot_(-std::numeric_limits<double>::infinity()),
      rest_min_(std::numeric_limits<double>::infinity()) {
  if (!std::isfinite(opt_.threshold))
    throw UsageError("events: threshold must be finite, got " + std::to_string(opt_.threshold));
  if (!(opt_.uniform_rtol >= 0))
    throw UsageError("events: uniform_rtol must be >= 0");
  if (!(opt_.bridge_power >= 0) || !std::isfinite(opt_.bridge_power))
    throw UsageError("events: bridge_power must be finite and >= 0");
}

void EventDetector::feed(const std::vector<double>& t, const std::vector<double>& udot) {
  if (t.size() != udot.size())
    throw InputError("events: time has " + std::to_string(t.size()) + " samples, power has " +
                     std::to_string(udot.size()));
  feed(t.data(), udot.data(), t.size());
}

void EventDetector::feed(const double* t, const double* udot, std::size_t n) {
  if (finished_) throw std::logic_error("EventDetector::feed after finish()");
  const double c = opt_.threshold;
  for (std::size_t j = 0; j < n; ++j) {
    const std::uint64_t g = count_;
    const double tk = t[j], uk = udot[j];
    if (!std::isfinite(tk))
      throw InputError("events: time is not finite at sample " + std::to_string(g));
    if (!std::isfinite(uk))
      throw InputError("events: power Udot is not finite at sample " + std::to_string(g));
    if (uk > max_udot_) max_udot_ = uk;
    const double ek = uk - c;

    if (g == 0) {
      if (ek > 0) {  // the series starts inside an event
        open_ = true;
        cur_ = Event{};
        cur_.onset = tk;
        cur_.peak = uk;
        cur_.first_sample = cur_.last_sample = g;
        cur_.left_censored = true;
        cur_.rest_min_power = rest_min_;
      }
    } else {
      const double dt = tk - prev_t_;
      if (!(dt > 0))
        throw InputError("events: time does not increase at sample " + std::to_string(g) + " (t=" +
                         std::to_string(tk) + " after " + std::to_string(prev_t_) + ")");
      if (g == 1) {
        dt0_ = dt;
      } else if (opt_.uniform_rtol > 0 && std::abs(dt - dt0_) > opt_.uniform_rtol * dt0_) {
        throw InputError("events: non-uniform time step at sample " + std::to_string(g));
      }
      const double ep = prev_e_;
      if (ep > 0 && ek > 0) {  // inside: trapezoid
        cur_.size += 0.5 * (ep + ek) * dt;
        if (uk > cur_.peak) cur_.peak = uk;
        cur_.last_sample = g;
      } else if (ek > 0) {  // up-crossing in (t_{k-1}, t_k]: ep <= 0 < ek
        const double frac = -ep / (ek - ep);  // fraction of dt below the threshold
        open_ = true;
        cur_ = Event{};
        cur_.onset = prev_t_ + dt * frac;
        cur_.size = 0.5 * ek * (dt * (1.0 - frac));
        cur_.peak = uk;
        cur_.first_sample = cur_.last_sample = g;
        cur_.rest_min_power = rest_min_;
      } else if (ep > 0) {  // down-crossing: ep > 0 >= ek
        const double frac = ep / (ep - ek);  // fraction of dt still above
        cur_.size += 0.5 * ep * (dt * frac);
        emit(prev_t_ + dt * frac, false);
      }
    }
    if (ek <= 0) rest_min_ = std::min(rest_min_, uk);
    prev_t_ = tk;
    prev_e_ = ek;
    ++count_;
  }
}

void EventDetector::emit(double end_time, bool right_censored) {
  cur_.duration = end_time - cur_.onset;
  cur_.right_censored = right_censored;
  open_ = false;
  rest_min_ = std::numeric_limits<double>::infinity();
  deliver(cur_);
}

void EventDetector::deliver(const Event& e) {
  if (opt_.bridge_power <= 0) {
    ++emitted_;
    if (sink_) sink_(e);
    return;
  }
  if (holding_ && e.rest_min_power > opt_.bridge_power) {
    held_.duration = e.onset + e.duration - held_.onset;
    held_.size += e.size;
    held_.peak = std::max(held_.peak, e.peak);
    held_.last_sample = e.last_sample;
    held_.right_censored = e.right_censored;
    return;
  }
  if (holding_) {
    ++emitted_;
    if (sink_) sink_(held_);
  }
  held_ = e;
  holding_ = true;
}

void EventDetector::finish() {
  if (finished_) return;
  finished_ = true;
  if (open_) emit(prev_t_, true);
  if (holding_) {
    holding_ = false;
    ++emitted_;
    if (sink_) sink_(held_);
  }
}

std::vector<Event> detect_events(const std::vector<double>& t, const std::vector<double>& udot,
                                 const EventOptions& options) {
  std::vector<Event> out;
  EventDetector d(options, [&out](const Event& e) { out.push_back(e); });
  d.feed(t, udot);
  d.finish();
  return out;
}

void append_events(Catalog& catalog, const std::vector<Event>& events, std::int32_t replica,
                   bool keep_censored) {
  for (const Event& e : events)
    if (keep_censored || !e.censored())
      catalog.push_back(e.onset, e.duration, e.size, e.peak, replica);
}

Catalog to_catalog(const std::vector<Event>& events, std::int32_t replica, bool keep_censored) {
  Catalog c;
  append_events(c, events, replica, keep_censored);
  return c;
}

}  // namespace gs::seismic
