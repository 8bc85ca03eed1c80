#include "core/progress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/fault.hpp"
#include "core/interrupt.hpp"

namespace gs {
namespace {

using Clock = std::chrono::steady_clock;

struct ProgressState {
  ProgressSink sink;
  double interval_s = 2;
  std::string phase;
  Clock::time_point phase_start{}, last_report{};
  std::uint64_t phase_first = 0, last_done = 0;
};

ProgressState& state() {
  static ProgressState s;
  return s;
}

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

}  // namespace

void set_progress_sink(ProgressSink sink, double interval_s) {
  state() = ProgressState{};
  state().sink = std::move(sink);
  state().interval_s = interval_s;
}

std::string format_hms(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const auto t = static_cast<long long>(std::llround(s));
  char buf[48];
  std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", t / 3600, t / 60 % 60, t % 60);
  return buf;
}

void tick(const char* phase, std::uint64_t done, std::uint64_t total) {
  fault_point("tick");
  throw_if_interrupted(phase);
  ProgressState& s = state();
  if (!s.sink) return;
  const auto now = Clock::now();
  const bool again = done < s.last_done;
  s.last_done = done;
  if (s.phase != phase || again) {
    s.phase = phase;
    s.phase_start = s.last_report = now;
    s.phase_first = done;
    return;
  }
  if (seconds(s.last_report, now) < s.interval_s || total == 0) return;
  s.last_report = now;
  const double rate = static_cast<double>(done - s.phase_first) / std::max(seconds(s.phase_start, now), 1e-9);
  const double eta = rate > 0 ? static_cast<double>(total - std::min(done, total)) / rate : NAN;
  char line[200];
  std::snprintf(line, sizeof line, "%s: %.0f %% (%llu/%llu), ETA %s", phase,
                100.0 * static_cast<double>(done) / static_cast<double>(total),
                static_cast<unsigned long long>(done), static_cast<unsigned long long>(total), format_hms(eta).c_str());
  s.sink(line);
}

}  // namespace gs
