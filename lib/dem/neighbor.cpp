#include "dem/neighbor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs::dem {

namespace {

double sq(double v) { return v * v; }

// Distance from a point to the element's full curve (no interior / angular restriction):
// a conservative candidate test for the wall list.
double element_distance(const WallLab& w, double px, double py) {
  switch (w.kind) {
    case WallKind::line:
      return std::fabs((px - w.x0) * w.x1 + (py - w.y0) * w.y1);
    case WallKind::segment: {
      const double ex = w.x1 - w.x0, ey = w.y1 - w.y0;
      const double l2 = ex * ex + ey * ey;
      double t = l2 > 0 ? ((px - w.x0) * ex + (py - w.y0) * ey) / l2 : 0.0;
      t = std::min(1.0, std::max(0.0, t));
      return std::sqrt(sq(px - (w.x0 + t * ex)) + sq(py - (w.y0 + t * ey)));
    }
    case WallKind::vertex:
      return std::sqrt(sq(px - w.x0) + sq(py - w.y0));
    case WallKind::arc:
      return std::fabs(std::sqrt(sq(px - w.x0) + sq(py - w.y0)) - w.r);
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

void NeighborList::configure(double x0, double length, bool periodic, double y_lo,
                             double y_hi, double skin) {
  x0_ = x0;
  length_ = length;
  half_length_ = 0.5 * length;
  periodic_ = periodic;
  y_lo_ = y_lo;
  y_hi_ = y_hi;
  skin_ = skin;
  builds = 0;
  xb_.clear();
}

int NeighborList::cell_x(double x) const {
  int c = static_cast<int>(std::floor((x - x0_) / cell_w_));
  if (periodic_) {
    c %= ncx_;
    if (c < 0) c += ncx_;
  }
  return std::min(ncx_ - 1, std::max(0, c));
}

int NeighborList::cell_y(double y) const {
  const int c = static_cast<int>(std::floor((y - y_lo_) / cell_h_));
  return std::min(ncy_ - 1, std::max(0, c));
}

bool NeighborList::needs_rebuild_bodies(const Particles& p,
                                        const std::vector<RigidBody>& bodies) const {
  if (xb_.size() != p.size() || body_xb_.size() != bodies.size()) return true;
  const double lim = 0.5 * skin_;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const double dth = std::fabs(bodies[b].theta - body_tb_[b]);
    const double d = std::sqrt(sq(bodies[b].x - body_xb_[b]) + sq(bodies[b].y - body_yb_[b])) +
                     (dth > 0 ? dth * body_extent_[b] : 0.0);
    if (!(d <= lim)) return true;
  }
  return false;
}

bool NeighborList::moved(const Particles& p, std::size_t begin, std::size_t end) const {
  const double lim = 0.5 * skin_;
  const double lim2 = lim * lim;
  const double* x = p.x.data();
  const double* y = p.y.data();
  const double* xb = xb_.data();
  const double* yb = yb_.data();
  bool any = false;
  for (std::size_t i = begin; i < end; ++i) {
    const double d2 = sq(dx(x[i], xb[i])) + sq(y[i] - yb[i]);
    any |= !(d2 <= lim2);  // NaN counts as moved
  }
  return any;
}

bool NeighborList::needs_rebuild(const Particles& p, const std::vector<RigidBody>& bodies) const {
  return needs_rebuild_bodies(p, bodies) || moved(p, 0, p.size());
}

void NeighborList::build(const Particles& p, const std::vector<RigidBody>& bodies,
                         const std::vector<WallLab>& wl, const std::vector<WallElement>& elems) {
  const std::size_t n = p.size();
  const int ni = static_cast<int>(n);
  double rmax = 0;
  for (std::size_t i = 0; i < n; ++i) rmax = std::max(rmax, p.radius[i]);
  const double cut = 2 * rmax + skin_;

  // --- cell grid: cells at least `cut` wide, at most ~4 cells per particle ---
  const double ylen = y_hi_ - y_lo_;
  const double cell_min = std::max(cut, 1e-300);
  ncx_ = std::max(1, static_cast<int>(std::floor(length_ / cell_min)));
  ncy_ = std::max(1, static_cast<int>(std::floor(ylen / cell_min)));
  const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
  while (static_cast<double>(ncx_) * ncy_ > max_cells) {
    if (ncx_ > 1) ncx_ = std::max(1, ncx_ / 2);
    if (ncy_ > 1) ncy_ = std::max(1, ncy_ / 2);
  }
  cell_w_ = length_ / ncx_;
  cell_h_ = ylen / ncy_;
  const std::size_t ncell = static_cast<std::size_t>(ncx_) * static_cast<std::size_t>(ncy_);
  cell_head_.assign(ncell, -1);
  cell_next_.assign(n, -1);
  // Insert in descending index so each cell's chain is in ascending index order.
  for (int i = ni - 1; i >= 0; --i) {
    const int c = cell_y(p.y[static_cast<std::size_t>(i)]) * ncx_ + cell_x(p.x[static_cast<std::size_t>(i)]);
    cell_next_[static_cast<std::size_t>(i)] = cell_head_[static_cast<std::size_t>(c)];
    cell_head_[static_cast<std::size_t>(c)] = i;
  }
  // Stencil offsets without duplicates when the grid is narrow.
  int offx[3], nox = 0, offy[3], noy = 0;
  if (ncx_ >= 3 || !periodic_) { offx[0] = -1; offx[1] = 0; offx[2] = 1; nox = 3; }
  else if (ncx_ == 2) { offx[0] = 0; offx[1] = 1; nox = 2; }
  else { offx[0] = 0; nox = 1; }
  offy[0] = -1; offy[1] = 0; offy[2] = 1; noy = 3;

  // --- keep the old pair list to carry history over ---
  PairList& L = pairs;
  old_i_.swap(L.i);
  old_j_.swap(L.j);
  old_h_.swap(L.history);
  old_touch_.swap(L.touch);
  L.i.clear();
  L.j.clear();
  L.history.clear();
  L.touch.clear();

  for (int i = 0; i < ni; ++i) {
    const std::size_t si = static_cast<std::size_t>(i);
    const double xi = p.x[si], yi = p.y[si], ri = p.radius[si];
    const bool frozen_i = p.frozen[si] != 0;
    const std::int32_t body_i = p.body[si];
    const int cx = cell_x(xi), cy = cell_y(yi);
    tmp_.clear();
    for (int a = 0; a < noy; ++a) {
      const int yy = cy + offy[a];
      if (yy < 0 || yy >= ncy_) continue;
      for (int b = 0; b < nox; ++b) {
        int xx = cx + offx[b];
        if (periodic_) xx = (xx + ncx_) % ncx_;
        else if (xx < 0 || xx >= ncx_) continue;
        for (int j = cell_head_[static_cast<std::size_t>(yy * ncx_ + xx)]; j >= 0;
             j = cell_next_[static_cast<std::size_t>(j)]) {
          if (j <= i) continue;
          const std::size_t sj = static_cast<std::size_t>(j);
          if (frozen_i && p.frozen[sj]) continue;  // two held disks exert nothing that matters
          if (body_i >= 0 && p.body[sj] == body_i) continue;  // members of one rigid body
          const double rc = ri + p.radius[sj] + skin_;
          if (sq(dx(xi, p.x[sj])) + sq(yi - p.y[sj]) < rc * rc) tmp_.push_back(j);
        }
      }
    }
    std::sort(tmp_.begin(), tmp_.end());
    for (int j : tmp_) {
      L.i.push_back(i);
      L.j.push_back(j);
    }
  }
  const std::size_t np = L.i.size();
  L.history.assign(np, ContactHistory{});
  L.touch.assign(np, 0);
  // Merge walk: both lists are sorted by (i, j).
  {
    std::size_t k = 0;
    for (std::size_t o = 0; o < old_i_.size(); ++o) {
      if (!old_touch_[o]) continue;
      const std::uint64_t ko = (static_cast<std::uint64_t>(old_i_[o]) << 32) |
                               static_cast<std::uint32_t>(old_j_[o]);
      while (k < np && ((static_cast<std::uint64_t>(L.i[k]) << 32) |
                        static_cast<std::uint32_t>(L.j[k])) < ko)
        ++k;
      if (k < np && L.i[k] == old_i_[o] && L.j[k] == old_j_[o]) {
        L.history[k] = old_h_[o];
        L.touch[k] = 1;
      }
    }
  }
  L.force.assign(np, PairForce{});
  // Incidence CSR (filling in pair order gives ascending partner order, see header).
  count_.assign(n + 1, 0);
  for (std::size_t k = 0; k < np; ++k) {
    ++count_[static_cast<std::size_t>(L.i[k]) + 1];
    ++count_[static_cast<std::size_t>(L.j[k]) + 1];
  }
  L.inc_offset.assign(n + 1, 0);
  for (std::size_t q = 0; q < n; ++q) L.inc_offset[q + 1] = L.inc_offset[q] + count_[q + 1];
  L.first_of.assign(n + 1, 0);
  for (std::size_t k = 0; k < np; ++k) ++L.first_of[static_cast<std::size_t>(L.i[k]) + 1];
  for (std::size_t q = 0; q < n; ++q) L.first_of[q + 1] += L.first_of[q];
  L.inc_code.assign(2 * np, 0);
  for (std::size_t q = 0; q < n; ++q) count_[q] = L.inc_offset[q];
  for (std::size_t k = 0; k < np; ++k) {
    const std::size_t a = static_cast<std::size_t>(L.i[k]), b = static_cast<std::size_t>(L.j[k]);
    const std::int32_t code = static_cast<std::int32_t>(2 * k);
    L.inc_code[static_cast<std::size_t>(count_[a]++)] = code + 1;
    L.inc_code[static_cast<std::size_t>(count_[b]++)] = code;
  }

  // --- wall candidates ---
  WallList& W = walls;
  old_i_.clear();
  old_j_.clear();
  old_h_.clear();
  for (std::size_t k = 0; k < W.size(); ++k)
    if (W.touch[k]) {
      old_i_.push_back(W.particle[k]);
      old_j_.push_back(W.element[k]);
      old_h_.push_back(W.history[k]);
    }
  keys_.clear();
  const double reach_pad = rmax + skin_;
  for (std::size_t e = 0; e < wl.size(); ++e) {
    const WallLab& w = wl[e];
    // Cell range of the element's bounding box (lines: a row/column band or everything).
    int cx0 = 0, cx1 = ncx_ - 1, cy0 = 0, cy1 = ncy_ - 1;
    bool all_x = true;
    if (w.kind == WallKind::line) {
      if (std::fabs(w.x1) < 1e-12) {
        cy0 = cell_y(w.y0 - reach_pad);
        cy1 = cell_y(w.y0 + reach_pad);
      } else if (std::fabs(w.y1) < 1e-12 && !periodic_) {
        all_x = false;
        cx0 = cell_x(w.x0 - reach_pad);
        cx1 = cell_x(w.x0 + reach_pad);
      }
    } else {
      const double ext = w.reach + reach_pad;
      cy0 = cell_y(w.refy - ext);
      cy1 = cell_y(w.refy + ext);
      if (2 * ext + cell_w_ < length_ || !periodic_) {
        all_x = false;
        cx0 = static_cast<int>(std::floor((w.refx - ext - x0_) / cell_w_));
        cx1 = static_cast<int>(std::floor((w.refx + ext - x0_) / cell_w_));
        if (!periodic_) {
          cx0 = std::max(0, cx0);
          cx1 = std::min(ncx_ - 1, cx1);
        }
      }
    }
    if (all_x) { cx0 = 0; cx1 = ncx_ - 1; }
    for (int yy = cy0; yy <= cy1; ++yy)
      for (int xr = cx0; xr <= cx1; ++xr) {
        const int xx = periodic_ ? ((xr % ncx_) + ncx_) % ncx_ : xr;
        for (int i = cell_head_[static_cast<std::size_t>(yy * ncx_ + xx)]; i >= 0;
             i = cell_next_[static_cast<std::size_t>(i)]) {
          const std::size_t si = static_cast<std::size_t>(i);
          // Held in place, or a member of a rigid body: its wall contacts are not evaluated.
          if (!p.free(si)) continue;
          // Minimum image of the particle relative to the element's reference point.
          const double px = w.kind == WallKind::line ? p.x[si] : w.refx + dx(p.x[si], w.refx);
          if (element_distance(w, px, p.y[si]) < p.radius[si] + skin_)
            keys_.push_back((static_cast<std::uint64_t>(i) << 32) | static_cast<std::uint32_t>(e));
        }
      }
  }
  std::sort(keys_.begin(), keys_.end());
  keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
  const std::size_t nw = keys_.size();
  W.particle.resize(nw);
  W.element.resize(nw);
  for (std::size_t k = 0; k < nw; ++k) {
    W.particle[k] = static_cast<std::int32_t>(keys_[k] >> 32);
    W.element[k] = static_cast<std::int32_t>(keys_[k] & 0xffffffffu);
  }
  W.history.assign(nw, ContactHistory{});
  W.touch.assign(nw, 0);
  {
    std::size_t k = 0;
    for (std::size_t o = 0; o < old_i_.size(); ++o) {
      const std::uint64_t ko = (static_cast<std::uint64_t>(old_i_[o]) << 32) |
                               static_cast<std::uint32_t>(old_j_[o]);
      while (k < nw && keys_[k] < ko) ++k;
      if (k < nw && keys_[k] == ko) {
        W.history[k] = old_h_[o];
        W.touch[k] = 1;
      }
    }
  }
  for (auto* v : {&W.fx, &W.fy, &W.t, &W.bfx, &W.bfy, &W.bt}) v->assign(nw, 0.0);
  W.offset.assign(n + 1, 0);
  for (std::size_t k = 0; k < nw; ++k) ++W.offset[static_cast<std::size_t>(W.particle[k]) + 1];
  for (std::size_t q = 0; q < n; ++q) W.offset[q + 1] += W.offset[q];

  // --- build reference ---
  xb_.assign(p.x.begin(), p.x.end());
  yb_.assign(p.y.begin(), p.y.end());
  const std::size_t nb = bodies.size();
  body_xb_.resize(nb);
  body_yb_.resize(nb);
  body_tb_.resize(nb);
  body_extent_.assign(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    body_xb_[b] = bodies[b].x;
    body_yb_[b] = bodies[b].y;
    body_tb_[b] = bodies[b].theta;
  }
  for (const WallElement& e : elems) {
    if (e.body < 0) continue;
    double ext = 0;
    switch (e.kind) {
      case WallKind::line: ext = std::numeric_limits<double>::infinity(); break;
      case WallKind::segment:
        ext = std::max(std::hypot(e.x0, e.y0), std::hypot(e.x1, e.y1));
        break;
      case WallKind::vertex: ext = std::hypot(e.x0, e.y0); break;
      case WallKind::arc: ext = std::hypot(e.x0, e.y0) + e.r; break;
    }
    double& be = body_extent_[static_cast<std::size_t>(e.body)];
    be = std::max(be, ext);
  }
  ++builds;
}

}  // namespace gs::dem
