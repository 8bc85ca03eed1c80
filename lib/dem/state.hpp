// Particle state of the 2D DEM: structure of arrays, double precision, SI units.
//
// Index i of every array is one disk. Indices are stable for the lifetime of a System: the
// library never reorders, inserts or removes particles behind the caller's back, so
// `x[i]` after a million steps is the same grain as `x[i]` at set-up. `id` is a separate
// 64-bit label the IO layer writes (default: the index); contact history is keyed by index.
//
// Mass and inertia convention (lammps-granular-notes.md, "Mass and inertia in 2D"):
// LAMMPS `atom_style sphere` + `dimension 2` + `set density rho` gives every disk the mass of a
// *sphere*, m = 4/3·pi·R^3·rho, and `fix nve/sphere` integrates it with the inertia of a
// sphere, I = 0.4·m·R^2 (`InertiaConvention::sphere`, the default); `fix nve/sphere disc`
// uses I = 0.5·m·R^2 (`InertiaConvention::disc`). The mass is always the sphere mass: with the
// paper's SI values a disc mass pi·R^2·rho would make a grain (0.49 kg) heavier than the
// slider (0.085 kg).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gs::dem {

// Loops over fewer items than this run on one thread: on a small system an OpenMP fork/join
// costs more than the work (and results never depend on the thread count anyway).
constexpr long kParallelMin = 2048;

enum class InertiaConvention { sphere, disc };

// "sphere" / "disc": the strings the IO layer writes and reads back.
const char* to_string(InertiaConvention c);
InertiaConvention inertia_convention_from_string(const std::string& s);  // throws InputError

// I / (m R^2): 0.4 for a sphere, 0.5 for a disc.
constexpr double inertia_factor(InertiaConvention c) {
  return c == InertiaConvention::sphere ? 0.4 : 0.5;
}

// m = 4/3·pi·R^3·rho [kg] (radius [m], density [kg/m^3]); the LAMMPS `set density` mass.
double sphere_mass(double radius, double density);

struct Particles {
  // Kinematics. Positions of periodic particles are kept in [x0, x0 + L) after every step.
  std::vector<double> x, y;         // centre [m]
  std::vector<double> vx, vy;       // velocity [m/s]
  std::vector<double> omega;        // angular velocity about +z [rad/s], > 0 counter-clockwise
  // Force and torque of the last force evaluation (contacts + gravity) [N], [N m].
  std::vector<double> fx, fy, torque;
  // Constants: the System reads them at setup() and keeps per-pair values derived from them
  // between neighbour builds, so change them only before setup() (then call it again).
  std::vector<double> radius;       // [m]
  std::vector<double> mass;         // [kg]
  std::vector<double> inertia;      // [kg m^2], = inertia_factor · m · R^2
  std::vector<std::int32_t> type;   // material type, selects the pair material (System)
  std::vector<std::int64_t> id;     // stable label for files; default = index
  // 1 = frozen (LAMMPS `fix freeze`): never integrated, no gravity, must be at rest; its
  // contacts with mobile disks use m_eff = the mobile mass (pair_granular's freeze rule), and
  // its fx, fy, torque are the contact load it carries. Frozen-frozen pairs and frozen-wall
  // contacts are not evaluated. A layer of frozen grains is a rough floor.
  std::vector<std::uint8_t> frozen;
  // Rigid-body membership (LAMMPS `fix rigid`): -1 = a free disk; b >= 0 = a member disk of
  // body b, placed every step at the body's pose from its body-frame offset (body_x, body_y)
  // [m], moving with the body's rigid motion (v = V + Omega x r, omega = Omega). A member is
  // never integrated on its own, feels no gravity of its own (the body does), has no pair
  // with another member of its body (`neigh_modify exclude`) and no wall contacts; against a
  // grain its m_eff uses the body's total mass (pair_granular's mass_rigid rule). Its fx,
  // fy, torque are the contact load it carries, summed into the body's reaction. Its own
  // `mass` is its share of the body (what a LAMMPS export gives the atom).
  std::vector<std::int32_t> body;
  std::vector<double> body_x, body_y;

  std::size_t size() const { return x.size(); }
  // Integrated by the particle integrator (neither frozen nor a body member).
  bool free(std::size_t i) const { return frozen[i] == 0 && body[i] < 0; }
  void reserve(std::size_t n);
  // Appends one disk at rest; returns its index.
  std::size_t add(double x, double y, double radius, double mass, double inertia,
                  std::int32_t type, std::int64_t id);
};

}  // namespace gs::dem
