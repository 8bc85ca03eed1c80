// The slider: a rigid rectangle whose base carries concave circular grooves (paper:
// "Slider-substrate setup"; appendix, groove depth h_r/r_i).
//
// Body frame: origin at the rectangle's centre (the centre of mass and the spring's anchor),
// x along the base. The rectangle is length L_s x height h_s (the paper gives no height; the
// default 2 cm is recorded in every state file): h_s places the end faces and the roof, which
// the heap a moving slider pushes leans on (bow_wave.hpp), and enters the wall slider's moment
// of inertia, that of a uniform rectangle, I = M (L_s^2 + h_s^2) / 12.
//
// Base line y_b = -h_s/2. Groove k (k = 0 .. n-1) is a circle of radius r_i centred at
//   x_k = (k - (n-1)/2) · pitch,  y_c = y_b + h_r - r_i,
// of which only the cap above the base line is wall:
//   theta in [theta_0, pi - theta_0],  theta_0 = asin(1 - h_r/r_i),
// so the groove is h_r deep and 2w wide, w = sqrt(r_i^2 - (r_i - h_r)^2) (h_r = r_i: full
// semicircles, w = r_i). n is the largest count with (n-1)·pitch + 2w < L_s (grooves centred
// along the base, a flat land at both ends). Between grooves the base is flat segments; a
// vertex sits at every corner, its exclusion directions the adjacent segment's direction and
// the arc's tangent into the groove, so each point of the outline is counted by one element.
// The sides and the top (in four pieces) are segments with vertices (a disk reaching them is already
// far from equilibrium, but nothing may pass through the body).
//
// The same slider as a rigid body of disks (`kind`; LAMMPS can build a spring-driven grooved
// slider only this way: `fix rigid` over a group of atoms; slider_disks.hpp):
//   lined-grooves  the outline above, lined with disks of radius r_p (liner_radius) whose
//                  inner envelope is the outline: liner centres r_p inside it (on circles of
//                  radius r_i + r_p around the groove centres), at most liner_spacing apart
//                  along it; base, end caps and roof.
//   disk-row       one row of disks of radius r_i, centre spacing s = 2w, so the valley
//                  between two neighbours is h_r deep (h_r = r_i: touching disks; the
//                  appendix's 0.6, 0.4, 0.2 overlap them); pitch is not used.
#pragma once

#include <string>
#include <vector>

#include "dem/walls.hpp"

namespace gs::dem { class System; }

namespace gs::scene {

enum class SliderKind { walls, lined_grooves, disk_row };
const char* to_string(SliderKind k);           // "walls" | "lined-grooves" | "disk-row"
SliderKind slider_kind_from_string(const std::string& s);  // throws UsageError

struct SliderGeometry {
  SliderKind kind = SliderKind::walls;
  double length = 0.25;         // L_s [m]
  double height = 0.02;         // h_s [m]: faces, roof, wall slider's inertia
  double mass = 8.5e-2;         // M [kg]
  double groove_radius = 2.5e-3;  // r_i [m]
  double groove_depth_ratio = 1.0;  // h_r / r_i in (0, 1]
  double pitch = 0.01;          // groove centre spacing [m]
  bool lock_rotation = false;   // true: theta stays 0
  double liner_radius = 0.5e-3;   // lined-grooves: r_p [m]
  double liner_spacing = 0.75e-3; // lined-grooves: largest liner centre spacing [m], <= 2 r_p

  void validate() const;  // throws UsageError
  bool made_of_disks() const { return kind != SliderKind::walls; }
  // Moment of inertia about the centre of mass: a uniform rectangle for the wall slider; for
  // a disk slider its disks' (equal masses, each with its own 0.4 m r^2: LAMMPS `fix rigid`).
  double inertia() const;
  double groove_depth() const { return groove_depth_ratio * groove_radius; }  // h_r [m]
  double groove_half_width() const;  // w [m]
  int groove_count() const;
  double base_y() const { return -0.5 * height; }
};

// The wall elements of the slider in its body frame (body index `body`, material `material`).
std::vector<dem::WallElement> slider_walls(const SliderGeometry& g, int material, int body);

// Adds the slider as a rigid body at rest with its centre of mass at (x, y), with its walls
// or (disk kinds) its member disks of particle type `member_type`; returns the body index.
// The spring is attached separately (spring.hpp).
int add_slider(dem::System& sys, const SliderGeometry& g, double x, double y, int material,
               int member_type = -1);

// Height of the slider's lowest point below its centre of mass [m] (> 0).
double slider_base_depth(const SliderGeometry& g);

// The slider's bounding rectangle in its body frame (from the centre of mass) [m]: the
// outline's for walls and lined-grooves (the liners' inner envelope is the outline), the
// disks' for the disk row. y_min = -slider_base_depth.
struct SliderExtent {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
};
SliderExtent slider_extent(const SliderGeometry& g);

// The slider's solid, for the inside check: for the outline kinds (walls, lined-grooves) the
// rectangle less its grooves; for the disk row the union of its disks. A grain whose centre
// lies inside has gone through the slider's surface (a wall outline lets a fast grain
// through; a disk slider only with an overlap beyond its liners' radius).
class SliderSolid {
 public:
  explicit SliderSolid(const SliderGeometry& g);
  // (bx, by): body-frame point from the centre of mass [m].
  bool contains(double bx, double by) const;

 private:
  SliderGeometry g_;
  double com_x_ = 0, com_y_ = 0;  // centre of mass in the outline frame (rectangle centre)
  std::vector<double> groove_x_;  // groove centres (outline kinds), row disks (disk row)
  double groove_y_ = 0, spacing_ = 0;
};

// Index of the first grain (not a member of `body`) whose centre lies inside the slider
// body `body`'s solid, or sys.particles().size() if none.
std::size_t first_grain_inside(const dem::System& sys, int body, const SliderSolid& solid);

}  // namespace gs::scene
