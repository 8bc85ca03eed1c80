// Neighbour search: cell lists -> half Verlet list with a skin, periodic in x, plus the list
// of candidate disk-wall contacts; both carry the contact history.
//
// A pair (i, j), i < j, is listed when |x_i - x_j| < R_i + R_j + skin (minimum image in x);
// a (particle, wall element) candidate when its distance to the element is < R_i + skin.
// Pairs of two frozen disks, pairs of two members of one rigid body and wall candidates of
// frozen disks and body members are never listed.
// The lists are rebuilt only when some particle moved more than skin/2 since the last build
// or some body's walls did (|dX| + |dtheta| · extent > skin/2), so no contact can be missed.
// The contact history of every pair that was in touch is copied into the new list (pairs are
// keyed by their index pair, i < j, which never changes; across the periodic seam too, because
// distances are always minimum-image), wall history likewise by (particle, element).
// Capacity grows only inside build(); the per-step loops never allocate.
//
// Deterministic accumulation: `incidence` lists, for each particle, its pairs sorted by
// partner index, so the System can sum forces per particle in an order independent of how
// and when the list was built.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/state.hpp"
#include "dem/walls.hpp"

namespace gs::dem {

// Lab-frame geometry of a wall element at the current body pose (recomputed every step).
struct WallLab {
  WallKind kind = WallKind::line;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  double r = 0;
  double mx = 0, my = 0, cos_half = 1;  // arc: unit mid direction and cos(half opening)
  double refx = 0, refy = 0;            // reference point for the minimum image in x
  double reach = 0;                     // max distance of the element's points from ref
};

// Result of one pair at the last evaluation: force on i (j gets the opposite) and the torques
// on i and j; all +0.0 while the pair is apart, so the per-particle sum may include it.
struct PairForce {
  double fx = 0, fy = 0, ti = 0, tj = 0;
};

struct PairList {
  std::vector<std::int32_t> i, j;           // i < j
  std::vector<ContactHistory> history;
  std::vector<std::uint8_t> touch;          // in contact at the last evaluation
  std::vector<PairForce> force;             // results of "cross" pairs (System::compute_forces)
  // CSR over particles: the pairs of particle p are inc_code[inc_offset[p] .. inc_offset[p+1]),
  // sorted by partner index, each coded 2 k + 1 if p is pair k's i, 2 k if it is its j.
  std::vector<std::int32_t> inc_offset, inc_code;
  // Pairs k with i[k] == p are first_of[p] .. first_of[p+1] (the list is sorted by i).
  std::vector<std::int32_t> first_of;
  std::size_t size() const { return i.size(); }
};

struct WallList {
  std::vector<std::int32_t> particle, element;  // sorted by (particle, element)
  std::vector<ContactHistory> history;
  std::vector<std::uint8_t> touch;
  std::vector<double> fx, fy, t;                // force/torque on the particle
  std::vector<double> bfx, bfy, bt;             // reaction on the element's body
  std::vector<std::int32_t> offset;             // CSR over particles into the entries
  std::size_t size() const { return particle.size(); }
};

class NeighborList {
 public:
  // x0, length: the periodic box (periodic = false: no images); y_lo..y_hi: the cell range.
  void configure(double x0, double length, bool periodic, double y_lo, double y_hi,
                 double skin);
  double skin() const { return skin_; }
  double box_length() const { return length_; }
  bool periodic() const { return periodic_; }

  // True if a rebuild is needed before the next force evaluation.
  bool needs_rebuild(const Particles& p, const std::vector<RigidBody>& bodies) const;
  // Its two parts: the particle count changed or some body's walls moved too far ...
  bool needs_rebuild_bodies(const Particles& p, const std::vector<RigidBody>& bodies) const;
  // ... or some particle of [begin, end) moved more than skin/2 (NaN counts as moved); only
  // valid where needs_rebuild_bodies() is false (same particle count as the last build).
  bool moved(const Particles& p, std::size_t begin, std::size_t end) const;
  // Rebuilds both lists; history of contacts in touch is carried over.
  void build(const Particles& p, const std::vector<RigidBody>& bodies,
             const std::vector<WallLab>& walls, const std::vector<WallElement>& elems);

  // Minimum-image x difference.
  double dx(double a, double b) const {
    double d = a - b;
    if (periodic_) {
      if (d > half_length_) d -= length_;
      else if (d < -half_length_) d += length_;
    }
    return d;
  }

  PairList pairs;
  WallList walls;
  std::int64_t builds = 0;

 private:
  double x0_ = 0, length_ = 1, half_length_ = 0.5, y_lo_ = 0, y_hi_ = 1, skin_ = 0;
  bool periodic_ = true;
  // Build reference.
  std::vector<double> xb_, yb_;
  std::vector<double> body_xb_, body_yb_, body_tb_, body_extent_;
  // Cell grid of the last build.
  int ncx_ = 1, ncy_ = 1;
  double cell_w_ = 1, cell_h_ = 1;
  int cell_x(double x) const;
  int cell_y(double y) const;
  // Scratch (capacity reused across builds).
  std::vector<std::int32_t> cell_head_, cell_next_, tmp_, count_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::int32_t> old_i_, old_j_;
  std::vector<ContactHistory> old_h_;
  std::vector<std::uint8_t> old_touch_;
};

}  // namespace gs::dem
