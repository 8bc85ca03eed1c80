#include "dem/walls.hpp"

#include <cmath>

#include "core/error.hpp"

namespace gs::dem {

namespace {
int push(Walls& w, const WallElement& e) {
  w.elements.push_back(e);
  return static_cast<int>(w.elements.size() - 1);
}
void unit(double& x, double& y) {
  const double n = std::sqrt(x * x + y * y);
  if (n > 0) {
    x /= n;
    y /= n;
  }
}
}  // namespace

int Walls::add_line(double px, double py, double nx, double ny, int material, int body) {
  WallElement e;
  e.kind = WallKind::line;
  e.material = material;
  e.body = body;
  e.x0 = px;
  e.y0 = py;
  unit(nx, ny);
  e.x1 = nx;
  e.y1 = ny;
  return push(*this, e);
}

int Walls::add_segment(double ax, double ay, double bx, double by, int material, int body) {
  WallElement e;
  e.kind = WallKind::segment;
  e.material = material;
  e.body = body;
  e.x0 = ax;
  e.y0 = ay;
  e.x1 = bx;
  e.y1 = by;
  return push(*this, e);
}

int Walls::add_vertex(double px, double py, int material, int body, double u1x, double u1y,
                      double u2x, double u2y) {
  WallElement e;
  e.kind = WallKind::vertex;
  e.material = material;
  e.body = body;
  e.x0 = px;
  e.y0 = py;
  unit(u1x, u1y);
  unit(u2x, u2y);
  e.x1 = u1x;
  e.y1 = u1y;
  e.x2 = u2x;
  e.y2 = u2y;
  return push(*this, e);
}

int Walls::add_arc(double cx, double cy, double r, double theta_begin, double theta_end,
                   int material, int body) {
  WallElement e;
  e.kind = WallKind::arc;
  e.material = material;
  e.body = body;
  e.x0 = cx;
  e.y0 = cy;
  e.r = r;
  e.theta_begin = theta_begin;
  e.theta_end = theta_end;
  return push(*this, e);
}

int Walls::add_polyline(const std::vector<double>& xs, const std::vector<double>& ys,
                        bool closed, int material, int body) {
  const std::size_t n = xs.size();
  if (n < 2 || ys.size() != n) throw UsageError("add_polyline: need >= 2 points, xs/ys same size");
  const int first = static_cast<int>(elements.size());
  const std::size_t nseg = closed ? n : n - 1;
  for (std::size_t k = 0; k < nseg; ++k) {
    const std::size_t l = (k + 1) % n;
    add_segment(xs[k], ys[k], xs[l], ys[l], material, body);
  }
  for (std::size_t k = 0; k < n; ++k) {
    double u1x = 0, u1y = 0, u2x = 0, u2y = 0;
    if (closed || k + 1 < n) {  // towards the next point
      const std::size_t l = (k + 1) % n;
      u1x = xs[l] - xs[k];
      u1y = ys[l] - ys[k];
    }
    if (closed || k > 0) {  // towards the previous point
      const std::size_t l = (k + n - 1) % n;
      u2x = xs[l] - xs[k];
      u2y = ys[l] - ys[k];
    }
    add_vertex(xs[k], ys[k], material, body, u1x, u1y, u2x, u2y);
  }
  return first;
}

}  // namespace gs::dem
