// Walls and rigid bodies: disk-wall contacts for infinite lines, segments, vertices and
// concave circular arcs, static (a floor) or attached to a moving rigid body (the slider).
//
// Every wall contact is evaluated by the same contact law as a pair (contact_law.hpp), with
// the wall treated as LAMMPS `fix wall/gran` treats its wall: R_eff = R_i, m_eff = m_i (the wall
// is infinitely heavy and infinitely large), the wall's own radius never enters the torque,
// and the tangential lever arm is the full radius R_i (not R_i - delta/2 as for pairs).
// The normal n points from the wall to the disk; the contact point is
// p_c = x_i - R_i n, where the wall velocity (body velocity + rotation) is taken
// and where the reaction -F acts on the body; the reaction torque on the body is
// (p_c - X) x (-F) - T_roll, so the total angular momentum is conserved.
//
// Geometry of each element kind (coordinates in the body frame if body >= 0, else lab frame):
//   line    infinite line through p with unit normal m. Two-sided, like wall/gran: distance
//           d = |(x - p)·m|, delta = R - d, n = sign((x - p)·m) m.
//   segment from a to b, interior only (0 < t < 1 for the foot point a + t(b - a)); two-sided.
//   vertex  a point p, delta = R - |x - p|; it only acts where the centre lies outside every
//           adjacent element's interior: (x - p)·u_k <= 0 for its (up to two) directions u_k
//           (unit vectors from p along the adjacent segments or arcs; zero = none), so a
//           polyline corner is never counted twice.
//   arc     concave circular arc, centre c, radius r: the disk is inside the circle,
//           delta = R + |x - c| - r, n = -(x - c)/|x - c|; it acts only while the centre's
//           direction from c lies within the arc's angular range [theta_begin, theta_end]
//           (counter-clockwise, body frame) and |x - c| <= r. A disk with R > r (the paper's
//           polydisperse grains, 3-7 mm, under r_i = 2.5 mm grooves) cannot reach the arc: its
//           surface is flatter than the groove, so it rests on the groove's rim vertices, and
//           its centre could enter the circle only by overlapping a rim by more than R - r.
// Contact history of a wall contact is keyed by (particle index, wall element index).
//
// Rigid bodies integrate with velocity Verlet like the particles (integrator.hpp):
//   V += dt/2 F/M;  Omega += dt/2 T/I;  X += dt V;  theta += dt Omega;  forces;  kicks again,
// where F, T are the reactions of all wall contacts on the body + M g (if gravity is on)
// + the external wrench (constant fields + the optional callback, evaluated at the new
// position, i.e. where the scene layer attaches its spring).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace gs::dem {

enum class WallKind : std::int32_t { line = 0, segment = 1, vertex = 2, arc = 3 };

struct WallElement {
  WallKind kind = WallKind::line;
  std::int32_t material = 0;  // index returned by System::add_material
  std::int32_t body = -1;     // -1: static (lab frame); else index of a RigidBody
  // line: (x0, y0) point, (x1, y1) unit normal.   segment: (x0, y0) -> (x1, y1).
  // vertex: (x0, y0) point, (x1, y1) and (x2, y2) excluded directions (0 = none).
  // arc: (x0, y0) centre, r radius, [theta_begin, theta_end] angular range (radians, CCW).
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  double r = 0, theta_begin = 0, theta_end = 0;
};

// External force/torque on a body, evaluated once per step at the body's new position.
struct Wrench {
  double fx = 0, fy = 0, torque = 0;
};

struct RigidBody {
  double x = 0, y = 0, theta = 0;     // reference point (centre of mass) [m], angle [rad]
  double vx = 0, vy = 0, omega = 0;   // [m/s], [rad/s]
  double mass = 0;                     // [kg]
  double inertia = 0;                  // about the centre of mass [kg m^2]
  bool lock_rotation = false;          // keep omega = 0 (theta fixed)
  bool gravity = true;                 // feel System gravity
  // Constant external wrench (set by the caller; the spring may use either this or callback).
  double ext_fx = 0, ext_fy = 0, ext_torque = 0;
  std::function<Wrench(const RigidBody&, double time)> external;  // optional, called per step
  // Outputs of the last force evaluation: contact reactions only [N], [N m] ...
  double contact_fx = 0, contact_fy = 0, contact_torque = 0;
  // ... and the total that drove the last kick (contacts + gravity + external).
  double fx = 0, fy = 0, torque = 0;
};

// Element list with helpers; indices are stable (history keys).
struct Walls {
  std::vector<WallElement> elements;

  int add_line(double px, double py, double nx, double ny, int material, int body = -1);
  int add_segment(double ax, double ay, double bx, double by, int material, int body = -1);
  int add_vertex(double px, double py, int material, int body = -1, double u1x = 0,
                 double u1y = 0, double u2x = 0, double u2y = 0);
  int add_arc(double cx, double cy, double r, double theta_begin, double theta_end,
              int material, int body = -1);
  // Segments between consecutive points plus a vertex at every point with the right
  // exclusion directions (closed: also last -> first). Returns the first element index.
  int add_polyline(const std::vector<double>& xs, const std::vector<double>& ys, bool closed,
                   int material, int body = -1);
  std::size_t size() const { return elements.size(); }
};

}  // namespace gs::dem
