#include "scene/loads.hpp"

#include <cmath>

#include "dem/system.hpp"

namespace gs::scene {

double floor_load(const dem::System& sys) {
  const auto& p = sys.particles();
  const auto& el = sys.walls().elements;
  double load = 0;
  for (const auto& c : sys.contact_history()) {
    if (c.kind != 1) continue;
    const auto& e = el[static_cast<std::size_t>(c.b)];
    if (e.kind != dem::WallKind::line || e.body >= 0) continue;
    const auto i = static_cast<std::size_t>(c.a);
    const double d = std::fabs((p.x[i] - e.x0) * e.x1 + (p.y[i] - e.y0) * e.y1);
    const double delta = p.radius[i] - d;
    if (delta <= 0) continue;
    const double kn = sys.materials()[static_cast<std::size_t>(e.material)].k_n;
    load += kn * delta * std::sqrt(p.radius[i] * delta) * std::fabs(e.y1);
  }
  return load + frozen_load(sys);
}

double frozen_load(const dem::System& sys) {
  const auto& p = sys.particles();
  double load = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.frozen[i]) load -= p.fy[i];
  return load;
}

double bed_weight(const dem::System& sys) {
  const auto& p = sys.particles();
  const double g = std::hypot(sys.config().gravity_x, sys.config().gravity_y);
  double w = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.free(i)) w += p.mass[i] * g;
  return w;
}

}  // namespace gs::scene
