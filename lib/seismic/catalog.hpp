// An avalanche catalog: one row per event, in time order, as gs-events writes it.
//
// Columns (SI): onset t [s], duration T [s], size S = ∫(Udot − Udot_c) dt [J], peak power
// [W]. Inter-occurrence times tau_i = t_i − t_{i−1} and rest times tau_w,i = tau_i − T_{i−1}
// are derived (paper, "Avalanche inter-occurrence time and slider rest time statistics"), and
// never cross a replica seam: events of different replicas (independent runs pooled in one
// catalog) carry different `replica` ids and are contiguous.
//
// Derived columns (inter_occurrence(), rest_time()) have one entry per event; the first event
// of each replica has no predecessor and gets NaN there. Statistics skip NaN entries.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace gs::seismic {

struct Catalog {
  std::vector<double> onset;      // t_i [s]
  std::vector<double> duration;   // T_i [s]
  std::vector<double> size;       // S_i [J]
  std::vector<double> peak;       // max Udot within the event [W]
  std::vector<std::int32_t> replica;  // which independent run the event came from

  std::size_t count() const { return onset.size(); }

  void push_back(double t, double T, double S, double peak_power, std::int32_t rep) {
    onset.push_back(t);
    duration.push_back(T);
    size.push_back(S);
    peak.push_back(peak_power);
    replica.push_back(rep);
  }

  // [begin, end) index ranges of the replicas, in catalog order.
  std::vector<std::pair<std::size_t, std::size_t>> replica_ranges() const {
    std::vector<std::pair<std::size_t, std::size_t>> r;
    for (std::size_t i = 0; i < count(); ++i) {
      if (i == 0 || replica[i] != replica[i - 1]) {
        if (!r.empty()) r.back().second = i;
        r.emplace_back(i, count());
      }
    }
    return r;
  }

  // tau_i = t_i − t_{i−1} within a replica; NaN for each replica's first event.
  std::vector<double> inter_occurrence() const {
    std::vector<double> tau(count(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 1; i < count(); ++i)
      if (replica[i] == replica[i - 1]) tau[i] = onset[i] - onset[i - 1];
    return tau;
  }

  // tau_w,i = tau_i − T_{i−1} within a replica; NaN for each replica's first event.
  std::vector<double> rest_time() const {
    std::vector<double> tw(count(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 1; i < count(); ++i)
      if (replica[i] == replica[i - 1]) tw[i] = onset[i] - onset[i - 1] - duration[i - 1];
    return tw;
  }

  // Throws gs::InputError (naming the row) unless: all columns have the same length, all
  // values are finite, durations and sizes are ≥ 0, onsets are non-decreasing within a
  // replica, and each replica id occupies one contiguous block.
  void validate() const {
    const std::size_t n = count();
    if (duration.size() != n || size.size() != n || peak.size() != n || replica.size() != n)
      throw InputError("catalog: columns have different lengths");
    std::vector<std::int32_t> seen;
    // The row's text is made only for a message (once per row it cost more than the checks:
    // gs-stats validates every member several times).
    auto row_text = [](std::size_t i) { return " at event " + std::to_string(i); };
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(onset[i]) || !std::isfinite(duration[i]) || !std::isfinite(size[i]) ||
          !std::isfinite(peak[i]))
        throw InputError("catalog: non-finite value" + row_text(i));
      if (duration[i] < 0 || size[i] < 0) throw InputError("catalog: negative duration or size" + row_text(i));
      if (i > 0 && replica[i] == replica[i - 1] && onset[i] < onset[i - 1])
        throw InputError("catalog: onsets decrease" + row_text(i));
      if (i == 0 || replica[i] != replica[i - 1]) {
        for (std::int32_t r : seen)
          if (r == replica[i])
            throw InputError("catalog: replica " + std::to_string(r) + " is not contiguous" + row_text(i));
        seen.push_back(replica[i]);
      }
    }
  }
};

}  // namespace gs::seismic
