// Event selection by size threshold; definitions in stats_select.hpp.
#include "seismic/stats_select.hpp"

#include <cmath>
#include <set>
#include <string>

#include "core/error.hpp"
#include "seismic/stats_common.hpp"

namespace gs::seismic {

void validate_catalog(const Catalog& c) {
  const std::size_t n = c.count();
  if (c.duration.size() != n || c.size.size() != n)
    throw InputError("catalog: column lengths differ (onset " + std::to_string(n) +
                     ", duration " + std::to_string(c.duration.size()) + ", size " +
                     std::to_string(c.size.size()) + ")");
  if (!c.peak.empty() && c.peak.size() != n)
    throw InputError("catalog: peak column has " + std::to_string(c.peak.size()) +
                     " rows, onset " + std::to_string(n));
  if (!c.replica.empty() && c.replica.size() != n)
    throw InputError("catalog: replica column has " + std::to_string(c.replica.size()) +
                     " rows, onset " + std::to_string(n));
  std::set<std::int32_t> seen;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = " at event " + std::to_string(i);
    if (!std::isfinite(c.onset[i])) throw InputError("catalog: non-finite onset" + at);
    if (!std::isfinite(c.duration[i]) || c.duration[i] < 0)
      throw InputError("catalog: duration must be finite and >= 0" + at);
    if (!std::isfinite(c.size[i]) || !(c.size[i] > 0))
      throw InputError("catalog: size must be finite and > 0" + at);
    const bool same_replica = i > 0 && (c.replica.empty() || c.replica[i] == c.replica[i - 1]);
    if (same_replica && c.onset[i] < c.onset[i - 1])
      throw InputError("catalog: onsets decrease within a replica" + at);
    if (!c.replica.empty() && !same_replica && !seen.insert(c.replica[i]).second)
      throw InputError("catalog: replica " + std::to_string(c.replica[i]) +
                       " is not contiguous (it reappears" + at + ")");
  }
}

Selection select_events(const Catalog& c, double s_c) {
  validate_catalog(c);
  if (c.count() == 0) throw InputError("select_events: the catalog is empty");
  if (std::isnan(s_c)) throw InputError("select_events: the size threshold S_c is NaN");
  Selection s;
  s.s_c = s_c;
  for (std::size_t i = 0; i < c.count(); ++i) {
    if (!(c.size[i] > s_c)) continue;
    const std::int32_t rep = c.replica.empty() ? 0 : c.replica[i];
    const bool first = s.row.empty() || s.replica.back() != rep;
    s.tau.push_back(first ? kNaN : c.onset[i] - s.onset.back());
    s.tau_w.push_back(first ? kNaN : c.onset[i] - (s.onset.back() + s.duration.back()));
    s.row.push_back(i);
    s.onset.push_back(c.onset[i]);
    s.duration.push_back(c.duration[i]);
    s.size.push_back(c.size[i]);
    s.replica.push_back(rep);
  }
  if (s.row.empty())
    throw InputError("select_events: no event has S > S_c = " + format_number(s_c) +
                     " (among " + std::to_string(c.count()) + " events)");
  return s;
}

}  // namespace gs::seismic
