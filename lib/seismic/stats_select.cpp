// Event selection by size threshold; definitions in stats_select.hpp.
#include "seismic/stats_select.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "seismic/stats_common.hpp"

namespace gs::seismic {

Selection select_events(const Catalog& c, double s_c) {
  c.validate();
  return select_validated_events(c, s_c);
}

Selection select_validated_events(const Catalog& c, double s_c) {
  if (c.count() == 0) throw InputError("select_events: the catalog is empty");
  if (std::isnan(s_c)) throw InputError("select_events: the size threshold S_c is NaN");
  Selection s;
  s.s_c = s_c;
  // Sized once (gs-stats selects every member at every threshold in every pass).
  const auto n_sel = static_cast<std::size_t>(
      std::count_if(c.size.begin(), c.size.end(), [s_c](double v) { return v > s_c; }));
  for (auto* v : {&s.onset, &s.duration, &s.size, &s.tau, &s.tau_w}) v->reserve(n_sel);
  s.row.reserve(n_sel);
  s.replica.reserve(n_sel);
  for (std::size_t i = 0; i < c.count(); ++i) {
    if (!(c.size[i] > s_c)) continue;
    if (!(c.size[i] > 0))
      throw InputError("select_events: event " + std::to_string(i) +
                       " has size 0 and S_c < 0 selects it; use S_c >= 0");
    const std::int32_t rep = c.replica[i];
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
    throw InputError("select_events: no event has S > S_c = " + format_number(s_c) + " (among " +
                     std::to_string(c.count()) + " events)");
  return s;
}

}  // namespace gs::seismic
