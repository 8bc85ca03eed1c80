#include "dem/integrator.hpp"

#include <cmath>
#include <cstdint>

namespace gs::dem {

// LAMMPS FixNVESphere: dtf = 0.5 dt (ftm2v = 1 in SI), dtfrotate = dtf / inertia_factor,
// dtfm = dtf / m, dtirotate = dtfrotate / (R^2 m). Same grouping here.
void initial_integrate(Particles& p, double dt, double inertia_factor, std::size_t begin,
                       std::size_t end) {
  const double dtf = 0.5 * dt;
  const double dtfrotate = dtf / inertia_factor;
  double* x = p.x.data();
  double* y = p.y.data();
  double* vx = p.vx.data();
  double* vy = p.vy.data();
  double* w = p.omega.data();
  const double* fx = p.fx.data();
  const double* fy = p.fy.data();
  const double* t = p.torque.data();
  const double* m = p.mass.data();
  const double* r = p.radius.data();
  const std::uint8_t* frozen = p.frozen.data();
  for (std::size_t i = begin; i < end; ++i) {
    if (frozen[i]) continue;
    const double dtfm = dtf / m[i];
    vx[i] += dtfm * fx[i];
    vy[i] += dtfm * fy[i];
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    const double dtirotate = dtfrotate / (r[i] * r[i] * m[i]);
    w[i] += dtirotate * t[i];
  }
}

void final_integrate(Particles& p, double dt, double inertia_factor, std::size_t begin,
                     std::size_t end) {
  const double dtf = 0.5 * dt;
  const double dtfrotate = dtf / inertia_factor;
  double* vx = p.vx.data();
  double* vy = p.vy.data();
  double* w = p.omega.data();
  const double* fx = p.fx.data();
  const double* fy = p.fy.data();
  const double* t = p.torque.data();
  const double* m = p.mass.data();
  const double* r = p.radius.data();
  const std::uint8_t* frozen = p.frozen.data();
  for (std::size_t i = begin; i < end; ++i) {
    if (frozen[i]) continue;
    const double dtfm = dtf / m[i];
    vx[i] += dtfm * fx[i];
    vy[i] += dtfm * fy[i];
    const double dtirotate = dtfrotate / (r[i] * r[i] * m[i]);
    w[i] += dtirotate * t[i];
  }
}

void initial_integrate(RigidBody& b, double dt) {
  const double dtf = 0.5 * dt;
  b.vx += dtf / b.mass * b.fx;
  b.vy += dtf / b.mass * b.fy;
  if (b.lock_rotation) b.omega = 0;
  else b.omega += dtf / b.inertia * b.torque;
  b.x += dt * b.vx;
  b.y += dt * b.vy;
  b.theta += dt * b.omega;
}

void final_integrate(RigidBody& b, double dt) {
  const double dtf = 0.5 * dt;
  b.vx += dtf / b.mass * b.fx;
  b.vy += dtf / b.mass * b.fy;
  if (b.lock_rotation) b.omega = 0;
  else b.omega += dtf / b.inertia * b.torque;
}

void wrap_periodic_x(Particles& p, double x0, double length, std::size_t begin,
                     std::size_t end) {
  double* x = p.x.data();
  const double x1 = x0 + length;
  for (std::size_t i = begin; i < end; ++i) {
    // As LAMMPS Domain::remap: one image shift (particles move far less than L per step);
    // non-finite values are left for the System's NaN check.
    double xi = x[i];
    if (xi < x0) xi += length;
    if (xi >= x1) xi -= length;
    if (xi < x0) xi = x0;
    x[i] = xi;
  }
}

void initial_integrate(Particles& p, double dt, double inertia_factor) {
  initial_integrate(p, dt, inertia_factor, 0, p.size());
}

void final_integrate(Particles& p, double dt, double inertia_factor) {
  final_integrate(p, dt, inertia_factor, 0, p.size());
}

void wrap_periodic_x(Particles& p, double x0, double length) {
  wrap_periodic_x(p, x0, length, 0, p.size());
}

}  // namespace gs::dem
