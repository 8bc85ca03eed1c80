// An avalanche catalog: one row per event, in time order, as gs-events writes it.
//
// Columns (SI): onset t [s], duration T [s], size S = ∫(Udot − Udot_c) dt [J], peak power
// [W]. Inter-occurrence times tau_i = t_i − t_{i−1} and rest times tau_w,i = tau_i − T_{i−1}
// are derived (paper, "Avalanche inter-occurrence time and slider rest time statistics"), and
// never cross a replica seam: events of different replicas (independent runs pooled in one
// catalog) carry different `replica` ids and are contiguous.
#pragma once

#include <cstdint>
#include <vector>

namespace gs::seismic {

struct Catalog {
  std::vector<double> onset;      // t_i [s]
  std::vector<double> duration;   // T_i [s]
  std::vector<double> size;       // S_i [J]
  std::vector<double> peak;       // max Udot within the event [W]
  std::vector<std::int32_t> replica;  // which independent run the event came from

  std::size_t count() const { return onset.size(); }
};

}  // namespace gs::seismic
