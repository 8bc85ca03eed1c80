#include "scene/slider_disks.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace gs::scene {

namespace {

// Points of one piece of the liner path, its end excluded (the next piece starts there).
struct Path {
  std::vector<double> x, y;
  double spacing = 0;
  void line(double ax, double ay, double bx, double by) {
    const int n = intervals(std::hypot(bx - ax, by - ay));
    for (int k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) / n;
      x.push_back(ax + t * (bx - ax));
      y.push_back(ay + t * (by - ay));
    }
  }
  // Arc about (cx, cy) of radius r from angle a to angle b (either direction).
  void arc(double cx, double cy, double r, double a, double b) {
    const int n = intervals(r * std::fabs(b - a));
    for (int k = 0; k < n; ++k) {
      const double th = a + (b - a) * static_cast<double>(k) / n;
      x.push_back(cx + r * std::cos(th));
      y.push_back(cy + r * std::sin(th));
    }
  }
  int intervals(double len) const { return std::max(1, static_cast<int>(std::ceil(len / spacing - 1e-9))); }
};

SliderDisks lined_grooves(const SliderGeometry& g) {
  const double half = 0.5 * g.length, yb = g.base_y(), yt = 0.5 * g.height;
  const double rp = g.liner_radius, ri = g.groove_radius, R = ri + rp;
  const double yl = yb + rp;                     // land liner centres
  const double yc = yb + g.groove_depth() - ri;  // groove centres
  const double dj = std::sqrt(R * R - (yl - yc) * (yl - yc));  // junction half width
  const double thj = std::asin((yl - yc) / R);
  const int n = g.groove_count();
  const double first = -0.5 * (n - 1) * g.pitch;
  if (first - dj < -half + rp || (n > 1 && g.pitch <= 2 * dj)) {
    std::ostringstream m;
    m << "slider: lined grooves: a groove's lining (half width " << dj
      << " m) does not fit between its neighbours or the ends (pitch " << g.pitch
      << " m, length " << g.length << " m)";
    throw UsageError(m.str());
  }
  Path p;
  p.spacing = g.liner_spacing;
  double land = -half + rp;
  for (int k = 0; k < n; ++k) {
    const double xc = first + k * g.pitch;
    p.line(land, yl, xc - dj, yl);
    p.arc(xc, yc, R, M_PI - thj, thj);  // over the groove's top, left to right
    land = xc + dj;
  }
  p.line(land, yl, half - rp, yl);
  p.line(half - rp, yl, half - rp, yt - rp);    // right cap
  p.line(half - rp, yt - rp, -half + rp, yt - rp);  // roof
  p.line(-half + rp, yt - rp, -half + rp, yl);  // left cap
  SliderDisks d;
  d.radius = rp;
  double sx = 0, sy = 0;
  for (std::size_t k = 0; k < p.x.size(); ++k) {
    sx += p.x[k];
    sy += p.y[k];
  }
  d.com_x = sx / static_cast<double>(p.x.size());
  d.com_y = sy / static_cast<double>(p.x.size());
  for (std::size_t k = 0; k < p.x.size(); ++k) {
    d.x.push_back(p.x[k] - d.com_x);
    d.y.push_back(p.y[k] - d.com_y);
  }
  return d;
}

SliderDisks disk_row(const SliderGeometry& g) {
  const double s = disk_row_spacing(g), ri = g.groove_radius;
  const int n = static_cast<int>(std::floor((g.length - 2 * ri) / s + 1e-9)) + 1;
  if (n < 2) throw UsageError("slider: disk row: fewer than two disks of radius r_i fit in its length");
  SliderDisks d;
  d.radius = ri;
  for (int k = 0; k < n; ++k) {
    d.x.push_back((k - 0.5 * (n - 1)) * s);
    d.y.push_back(0.0);
  }
  return d;
}

}  // namespace

double disk_row_spacing(const SliderGeometry& g) { return 2 * g.groove_half_width(); }

SliderDisks slider_disks(const SliderGeometry& g) {
  g.validate();
  switch (g.kind) {
    case SliderKind::lined_grooves: return lined_grooves(g);
    case SliderKind::disk_row: return disk_row(g);
    case SliderKind::walls: break;
  }
  throw UsageError("slider: the wall slider has no member disks");
}

}  // namespace gs::scene
