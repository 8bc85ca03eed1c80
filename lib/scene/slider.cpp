#include "scene/slider.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "dem/system.hpp"
#include "scene/slider_disks.hpp"

namespace gs::scene {

namespace {
bool finite_positive(double v) { return std::isfinite(v) && v > 0; }
const UsageCheck require{"slider"};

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

const char* to_string(SliderKind k) {
  switch (k) {
    case SliderKind::walls: return "walls";
    case SliderKind::lined_grooves: return "lined-grooves";
    case SliderKind::disk_row: return "disk-row";
  }
  return "?";
}

SliderKind slider_kind_from_string(const std::string& s) {
  for (SliderKind k : {SliderKind::walls, SliderKind::lined_grooves, SliderKind::disk_row})
    if (s == to_string(k)) return k;
  throw UsageError("slider: kind '" + s + "' is not available (walls | lined-grooves | disk-row)");
}

double SliderGeometry::inertia() const {
  if (!made_of_disks()) return mass * (length * length + height * height) / 12.0;
  const SliderDisks d = slider_disks(*this);
  double r2 = 0;
  for (std::size_t k = 0; k < d.x.size(); ++k) r2 += d.x[k] * d.x[k] + d.y[k] * d.y[k];
  return mass * (r2 / static_cast<double>(d.x.size()) + 0.4 * d.radius * d.radius);
}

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
  if (kind == SliderKind::lined_grooves) {
    require(finite_positive(liner_radius) && liner_radius < groove_radius,
            "liner_radius r_p must be finite, > 0 and below the groove radius");
    require(finite_positive(liner_spacing) && liner_spacing <= 2 * liner_radius,
            "liner_spacing must be finite, > 0 and at most 2 r_p (no gaps between liners)");
    require(4 * liner_radius < height, "the slider must be higher than four liner radii");
  }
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

int add_slider(dem::System& sys, const SliderGeometry& g, double x, double y, int material,
               int member_type) {
  g.validate();
  dem::RigidBody body;
  body.x = x;
  body.y = y;
  body.mass = g.mass;
  body.inertia = g.inertia();
  body.lock_rotation = g.lock_rotation;
  const int b = sys.add_body(body);
  if (!g.made_of_disks()) {
    for (const auto& e : slider_walls(g, material, b)) sys.walls().elements.push_back(e);
    return b;
  }
  if (member_type < 0) throw UsageError("slider: a disk slider needs a particle type for its disks");
  const SliderDisks d = slider_disks(g);
  const double share = g.mass / static_cast<double>(d.x.size());
  for (std::size_t k = 0; k < d.x.size(); ++k)
    sys.add_body_member(b, d.x[k], d.y[k], d.radius, share, member_type);
  return b;
}

double slider_base_depth(const SliderGeometry& g) {
  switch (g.kind) {
    case SliderKind::walls: return 0.5 * g.height;
    case SliderKind::lined_grooves: return slider_disks(g).com_y - g.base_y();
    case SliderKind::disk_row: return g.groove_radius;
  }
  return 0.5 * g.height;
}

SliderExtent slider_extent(const SliderGeometry& g) {
  const double half_l = 0.5 * g.length, half_h = 0.5 * g.height;
  switch (g.kind) {
    case SliderKind::walls: return {-half_l, half_l, -half_h, half_h};
    case SliderKind::lined_grooves: {
      const SliderDisks d = slider_disks(g);
      return {-half_l - d.com_x, half_l - d.com_x, -half_h - d.com_y, half_h - d.com_y};
    }
    case SliderKind::disk_row: {
      const SliderDisks d = slider_disks(g);
      const auto [lo, hi] = std::minmax_element(d.x.begin(), d.x.end());
      return {*lo - d.radius, *hi + d.radius, -d.radius, d.radius};
    }
  }
  return {-half_l, half_l, -half_h, half_h};
}

SliderSolid::SliderSolid(const SliderGeometry& g) : g_(g) {
  g.validate();
  if (g.kind == SliderKind::disk_row) {
    groove_x_ = slider_disks(g).x;
    spacing_ = disk_row_spacing(g);
    return;
  }
  if (g.kind == SliderKind::lined_grooves) {
    const SliderDisks d = slider_disks(g);
    com_x_ = d.com_x;
    com_y_ = d.com_y;
  }
  const int n = g.groove_count();
  for (int k = 0; k < n; ++k) groove_x_.push_back((k - 0.5 * (n - 1)) * g.pitch);
  groove_y_ = g.base_y() + g.groove_depth() - g.groove_radius;
  spacing_ = g.pitch;
}

bool SliderSolid::contains(double bx, double by) const {
  const double r = g_.groove_radius;
  if (groove_x_.empty()) return false;
  // The groove (or row disk) nearest in x; its neighbours cannot be nearer than it in a row.
  const double k0 = std::round((bx + com_x_ - groove_x_.front()) / spacing_);
  const long k = std::clamp(static_cast<long>(k0), 0L, static_cast<long>(groove_x_.size()) - 1);
  const double dx = bx + com_x_ - groove_x_[static_cast<std::size_t>(k)];
  if (g_.kind == SliderKind::disk_row) {
    for (long q = std::max(0L, k - 1); q <= std::min(static_cast<long>(groove_x_.size()) - 1, k + 1); ++q) {
      const double ex = bx - groove_x_[static_cast<std::size_t>(q)];
      if (ex * ex + by * by < r * r) return true;
    }
    return false;
  }
  const double ox = bx + com_x_, oy = by + com_y_;
  if (!(std::fabs(ox) < 0.5 * g_.length && oy > g_.base_y() && oy < 0.5 * g_.height)) return false;
  const double dy = oy - groove_y_;
  return dx * dx + dy * dy >= r * r;  // inside the rectangle, outside the groove
}

std::size_t first_grain_inside(const dem::System& sys, int body, const SliderSolid& solid) {
  const dem::Particles& p = sys.particles();
  const dem::RigidBody& b = sys.body(body);
  const double c = std::cos(b.theta), s = std::sin(b.theta);
  const dem::Box& box = sys.box();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] == body) continue;
    double dx = p.x[i] - b.x;
    if (box.periodic_x) dx -= box.length * std::round(dx / box.length);
    const double dy = p.y[i] - b.y;
    if (solid.contains(c * dx + s * dy, -s * dx + c * dy)) return i;
  }
  return p.size();
}

}  // namespace gs::scene
