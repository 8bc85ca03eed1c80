// The slider: a rigid rectangle whose base carries concave circular grooves (paper:
// "Slider-substrate setup"; appendix, groove depth h_r/r_i).
//
// Body frame: origin at the rectangle's centre (the centre of mass and the spring's anchor),
// x along the base. The rectangle is length L_s x height h_s; h_s only enters the moment of
// inertia of a uniform rectangle, I = M (L_s^2 + h_s^2) / 12 (the paper gives no height; the
// default 2 cm is recorded in every state file).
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
#pragma once

#include <vector>

#include "dem/walls.hpp"

namespace gs::dem { class System; }

namespace gs::scene {

struct SliderGeometry {
  double length = 0.25;         // L_s [m]
  double height = 0.02;         // h_s [m] (inertia only)
  double mass = 8.5e-2;         // M [kg]
  double groove_radius = 2.5e-3;  // r_i [m]
  double groove_depth_ratio = 1.0;  // h_r / r_i in (0, 1]
  double pitch = 0.01;          // groove centre spacing [m]
  bool lock_rotation = false;   // true: theta stays 0

  void validate() const;  // throws UsageError
  double inertia() const { return mass * (length * length + height * height) / 12.0; }
  double groove_depth() const { return groove_depth_ratio * groove_radius; }  // h_r [m]
  double groove_half_width() const;  // w [m]
  int groove_count() const;
  double base_y() const { return -0.5 * height; }
};

// The wall elements of the slider in its body frame (body index `body`, material `material`).
std::vector<dem::WallElement> slider_walls(const SliderGeometry& g, int material, int body);

// Adds the slider as a rigid body at rest with its centre at (x, y) and its walls; returns the
// body index. The spring is attached separately (spring.hpp).
int add_slider(dem::System& sys, const SliderGeometry& g, double x, double y, int material);

}  // namespace gs::scene
