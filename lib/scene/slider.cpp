#include "scene/slider.hpp"

#include <cmath>

#include "core/error.hpp"
#include "dem/system.hpp"

namespace gs::scene {

namespace {
bool finite_positive(double v) { return std::isfinite(v) && v > 0; }
void require(bool ok, const std::string& what) {
  if (!ok) throw UsageError("slider: " + what);
}

dem::WallElement element(dem::WallKind kind, int material, int body) {
  dem::WallElement e;
  e.kind = kind;
  e.material = material;
  e.body = body;
  return e;
}
dem::WallElement segment(double ax, double ay, double bx, double by, int m, int b) {
  auto e = element(dem::WallKind::segment, m, b);
  e.x0 = ax; e.y0 = ay; e.x1 = bx; e.y1 = by;
  return e;
}
dem::WallElement vertex(double px, double py, double u1x, double u1y, double u2x, double u2y,
                        int m, int b) {
  auto e = element(dem::WallKind::vertex, m, b);
  e.x0 = px; e.y0 = py; e.x1 = u1x; e.y1 = u1y; e.x2 = u2x; e.y2 = u2y;
  return e;
}
}  // namespace

void SliderGeometry::validate() const {
  require(finite_positive(length), "length must be finite and > 0");
  require(finite_positive(height), "height must be finite and > 0");
  require(finite_positive(mass), "mass must be finite and > 0");
  require(finite_positive(groove_radius), "groove_radius must be finite and > 0");
  require(std::isfinite(groove_depth_ratio) && groove_depth_ratio > 0 && groove_depth_ratio <= 1,
          "groove_depth_ratio h_r/r_i must be in (0, 1]");
  require(std::isfinite(pitch) && pitch > 2 * groove_half_width(),
          "pitch must exceed the groove width 2w (grooves may not touch)");
  require(groove_depth() < height, "the grooves must be shallower than the slider is high");
  require(groove_count() >= 1, "no groove fits on the base (length < groove width)");
}

double SliderGeometry::groove_half_width() const {
  const double c = groove_radius - groove_depth();
  return std::sqrt(std::max(0.0, groove_radius * groove_radius - c * c));
}

int SliderGeometry::groove_count() const {
  const double w = groove_half_width();
  if (!(2 * w < length)) return 0;
  int n = static_cast<int>(std::floor((length - 2 * w) / pitch)) + 1;
  // Strictly inside: keep a flat land (> 0) at both ends.
  while (n > 0 && (n - 1) * pitch + 2 * w >= length) --n;
  return n;
}

std::vector<dem::WallElement> slider_walls(const SliderGeometry& g, int m, int b) {
  g.validate();
  const double half = 0.5 * g.length, yb = g.base_y(), yt = 0.5 * g.height;
  const double r = g.groove_radius, w = g.groove_half_width();
  const double yc = yb + g.groove_depth() - r;
  const double th0 = std::asin(std::min(1.0, 1.0 - g.groove_depth_ratio));
  const int n = g.groove_count();
  // Tangent directions of the arc at its ends, pointing into the groove: at the right end
  // (theta_0) the counter-clockwise tangent (-sin, cos); at the left end the clockwise one.
  const double tr_x = -std::sin(th0), tr_y = std::cos(th0);
  const double tl_x = std::sin(th0), tl_y = std::cos(th0);

  std::vector<dem::WallElement> out;
  // Corners of the rectangle.
  out.push_back(vertex(-half, yb, 1, 0, 0, 1, m, b));   // bottom-left: base ->, side ^
  out.push_back(vertex(half, yb, -1, 0, 0, 1, m, b));   // bottom-right
  out.push_back(vertex(half, yt, -1, 0, 0, -1, m, b));  // top-right
  out.push_back(vertex(-half, yt, 1, 0, 0, -1, m, b));  // top-left
  out.push_back(segment(-half, yb, -half, yt, m, b));   // left side
  out.push_back(segment(half, yb, half, yt, m, b));     // right side
  // Top, in kTopPieces collinear pieces joined by vertices (the DEM refuses segments longer
  // than half the periodic box; a slider is shorter than the box, a quarter of it is safe).
  constexpr int kTopPieces = 4;
  for (int k = 0; k < kTopPieces; ++k) {
    const double xa = -half + g.length * k / kTopPieces, xb = -half + g.length * (k + 1) / kTopPieces;
    out.push_back(segment(xa, yt, xb, yt, m, b));
    if (k > 0) out.push_back(vertex(xa, yt, -1, 0, 1, 0, m, b));
  }
  // Base: land, groove, land, ..., land.
  double land_start = -half;
  for (int k = 0; k < n; ++k) {
    const double xc = (k - 0.5 * (n - 1)) * g.pitch;
    out.push_back(segment(land_start, yb, xc - w, yb, m, b));
    out.push_back(vertex(xc - w, yb, -1, 0, tl_x, tl_y, m, b));
    auto arc = element(dem::WallKind::arc, m, b);
    arc.x0 = xc;
    arc.y0 = yc;
    arc.r = r;
    arc.theta_begin = th0;
    arc.theta_end = M_PI - th0;
    out.push_back(arc);
    out.push_back(vertex(xc + w, yb, 1, 0, tr_x, tr_y, m, b));
    land_start = xc + w;
  }
  out.push_back(segment(land_start, yb, half, yb, m, b));
  return out;
}

int add_slider(dem::System& sys, const SliderGeometry& g, double x, double y, int material) {
  g.validate();
  dem::RigidBody body;
  body.x = x;
  body.y = y;
  body.mass = g.mass;
  body.inertia = g.inertia();
  body.lock_rotation = g.lock_rotation;
  const int b = sys.add_body(body);
  for (const auto& e : slider_walls(g, material, b)) sys.walls().elements.push_back(e);
  return b;
}

}  // namespace gs::scene
