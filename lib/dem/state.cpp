#include "dem/state.hpp"

#include <cmath>

#include "core/error.hpp"

namespace gs::dem {

const char* to_string(InertiaConvention c) {
  return c == InertiaConvention::sphere ? "sphere" : "disc";
}

InertiaConvention inertia_convention_from_string(const std::string& s) {
  if (s == "sphere") return InertiaConvention::sphere;
  if (s == "disc") return InertiaConvention::disc;
  throw InputError("unknown inertia convention '" + s + "' (expected sphere or disc)");
}

double sphere_mass(double radius, double density) {
  // LAMMPS AtomVecSphere::set density: 4/3 pi r^3 rho, also in 2D.
  return 4.0 * M_PI / 3.0 * radius * radius * radius * density;
}

void Particles::reserve(std::size_t n) {
  for (auto* v : {&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &radius, &mass, &inertia})
    v->reserve(n);
  type.reserve(n);
  id.reserve(n);
  frozen.reserve(n);
  body.reserve(n);
  body_x.reserve(n);
  body_y.reserve(n);
}

std::size_t Particles::add(double x_, double y_, double radius_, double mass_,
                           double inertia_, std::int32_t type_, std::int64_t id_) {
  x.push_back(x_);
  y.push_back(y_);
  vx.push_back(0);
  vy.push_back(0);
  omega.push_back(0);
  fx.push_back(0);
  fy.push_back(0);
  torque.push_back(0);
  radius.push_back(radius_);
  mass.push_back(mass_);
  inertia.push_back(inertia_);
  type.push_back(type_);
  id.push_back(id_);
  frozen.push_back(0);
  body.push_back(-1);
  body_x.push_back(0);
  body_y.push_back(0);
  return x.size() - 1;
}

}  // namespace gs::dem
