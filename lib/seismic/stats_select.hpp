// The events a statistic looks at: those with size S > S_c, with inter-occurrence and rest
// times re-derived among the selected events only.
//
// For consecutive selected events k−1, k of the same replica:
//   tau_k   = t_k − t_{k−1}                       (inter-occurrence time)
//   tau_w,k = t_k − (t_{k−1} + T_{k−1})           (rest time)
// With S_c below every size this is the catalog's own tau_i and tau_w,i = tau_i − T_{i−1}.
// With a higher threshold, tau_w,k is the time from the end of the previous *selected* event
// to the onset of this one; smaller, unselected events that fall in between count as rest
// (they are below the resolution the threshold defines). The first selected event of each
// replica has no predecessor: tau and tau_w are NaN there, so nothing is ever paired across a
// replica seam.
//
// select_events() validates the catalog (Catalog::validate: equal column lengths, finite
// values, onsets non-decreasing within a replica, contiguous replicas), then throws
// gs::InputError if it is empty, if S_c is NaN, if no event exceeds S_c, or if a selected
// size is not > 0 (log-scale statistics need S > 0; choose S_c >= 0).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "seismic/catalog.hpp"

namespace gs::seismic {

struct Selection {
  double s_c = 0;
  std::vector<std::size_t> row;  // catalog row of each selected event
  std::vector<double> onset, duration, size;
  std::vector<std::int32_t> replica;
  std::vector<double> tau;    // NaN at the first selected event of a replica
  std::vector<double> tau_w;  // NaN likewise

  std::size_t count() const { return row.size(); }
};

Selection select_events(const Catalog& c, double s_c);
// The same for a catalog the caller has validated (c.validate() did not throw), which
// select_events would validate again: gs-stats selects each member at several thresholds.
Selection select_validated_events(const Catalog& c, double s_c);

}  // namespace gs::seismic
