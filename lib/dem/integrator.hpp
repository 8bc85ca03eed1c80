// Time integration: velocity Verlet exactly as LAMMPS `fix nve/sphere` (+ `fix enforce2d`:
// the motion is planar, rotation about +z only, counter-clockwise positive).
//
//   initial:  v += (dt/2)/m · F;   w += ((dt/2)/c)/(R^2 m) · T;   x += dt · v
//   (forces at the new x with the half-step v, w)
//   final:    v += (dt/2)/m · F;   w += ((dt/2)/c)/(R^2 m) · T
// with c = I/(m R^2) the inertia factor (0.4 sphere, 0.5 disc); the arithmetic is grouped as
// LAMMPS groups it, so two-body trajectories agree to round-off. Rigid bodies use the same
// scheme with their own M, I (no R), the angle advancing with the half-step Omega.
// Kernels: no allocation, no I/O, no throwing; NaN and escapes are detected by the System.
#pragma once

#include <cstddef>
#include <vector>

#include "dem/state.hpp"
#include "dem/walls.hpp"

namespace gs::dem {

// Per-particle kick factors for one dt: v[i] = (dt/2)/m_i and w[i] = ((dt/2)/c)/(R_i^2 m_i),
// 0 for frozen disks (which therefore never move: their velocity stays 0) and for members of
// rigid bodies (the System places them at their body's pose). Recompute after a change of
// dt, masses, radii, frozen flags or body membership.
struct KickFactors {
  std::vector<double> v, w;
  double dt = 0, inertia_factor = 0;
};
void compute_kick_factors(const Particles& p, double dt, double inertia_factor, KickFactors& k);

// Particles [begin, end): the System splits the particles between its threads (one parallel
// region per phase of a step) and calls these on each thread's share.
void initial_integrate(Particles& p, const KickFactors& k, std::size_t begin, std::size_t end);
void final_integrate(Particles& p, const KickFactors& k, std::size_t begin, std::size_t end);
// Maps x into [x0, x0 + L) (periodic seam).
void wrap_periodic_x(Particles& p, double x0, double length, std::size_t begin, std::size_t end);

// All particles, on the calling thread.
void initial_integrate(Particles& p, const KickFactors& k);
void final_integrate(Particles& p, const KickFactors& k);
void wrap_periodic_x(Particles& p, double x0, double length);

void initial_integrate(RigidBody& b, double dt);
void final_integrate(RigidBody& b, double dt);

}  // namespace gs::dem
