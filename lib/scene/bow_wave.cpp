#include "scene/bow_wave.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.hpp"

namespace gs::scene {

namespace {
bool finite_positive(double v) { return std::isfinite(v) && v > 0; }
}  // namespace

void BowWaveOptions::validate() const {
  if (!finite_positive(window)) throw UsageError("bow wave: window must be finite and > 0");
  if (!finite_positive(ahead)) throw UsageError("bow wave: ahead must be finite and > 0");
  if (!finite_positive(bin) || bin > ahead)
    throw UsageError("bow wave: bin must be finite, > 0 and at most ahead");
}

BowWave measure_bow_wave(const Scene& s, const BowWaveOptions& o) {
  o.validate();
  if (!s.info.has_slider || s.info.slider_body < 0)
    throw InputError("bow wave: the scene has no slider");
  const dem::System& sys = s.system;
  const dem::RigidBody& body = sys.body(s.info.slider_body);
  const SliderExtent e = slider_extent(s.info.slider);
  const dem::Box& box = sys.box();
  const double c = std::cos(body.theta), sn = std::sin(body.theta);

  BowWave w;
  w.direction = s.info.spring.speed < 0 ? -1 : 1;
  w.face_height = e.y_max - e.y_min;
  // Distance beyond the leading (trailing) face, > 0 outside the slider.
  const double lead = w.direction > 0 ? e.x_max : -e.x_min;
  const double trail = w.direction > 0 ? -e.x_min : e.x_max;
  // A grain is placed the short way round the seam: each face reaches half the box.
  const double reach = box.periodic_x ? 0.5 * box.length : std::numeric_limits<double>::infinity();
  w.window = std::max(0.0, std::min(o.window, reach - std::max(lead, trail)));
  w.ahead = std::max(0.0, std::min(o.ahead, reach - lead - w.window));
  const auto nbins = static_cast<std::size_t>(std::ceil(w.ahead / o.bin - 1e-9));
  std::vector<double> surface(nbins, -std::numeric_limits<double>::infinity());

  const dem::Particles& p = sys.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.frozen[i] != 0 || p.body[i] >= 0) continue;
    double dx = p.x[i] - body.x;
    if (box.periodic_x) dx -= box.length * std::round(dx / box.length);
    const double dy = p.y[i] - body.y;
    const double along = w.direction * (c * dx + sn * dy);  // > 0 toward the leading face
    const double up = -sn * dx + c * dy - e.y_min;          // above the base
    const double r = p.radius[i];
    const double beyond_lead = along - lead, beyond_trail = -along - trail;
    if (beyond_lead > 0 && beyond_lead <= w.window && up - r > 0) {
      ++w.front_grains;
      w.front_peak = std::max(w.front_peak, up + r);
    } else if (beyond_trail > 0 && beyond_trail <= w.window && up - r > 0) {
      ++w.back_grains;
      w.back_peak = std::max(w.back_peak, up + r);
    } else if (beyond_lead <= 0 && beyond_trail <= 0 && up > w.face_height) {
      ++w.roof_grains;
    }
    const double into_ahead = beyond_lead - w.window;
    if (nbins > 0 && into_ahead > 0 && into_ahead <= w.ahead) {
      const auto k = std::min(nbins - 1, static_cast<std::size_t>(into_ahead / o.bin));
      surface[k] = std::max(surface[k], up + r);
    }
  }
  double sum = 0;
  for (double h : surface)
    if (std::isfinite(h)) { sum += h; ++w.surface_bins; }
  w.surface_ahead = w.surface_bins > 0 ? sum / static_cast<double>(w.surface_bins)
                                       : std::numeric_limits<double>::quiet_NaN();
  return w;
}

}  // namespace gs::scene
