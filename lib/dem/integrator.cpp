#include "dem/integrator.hpp"

#include <cmath>
#include <cstdint>

namespace gs::dem {

// LAMMPS FixNVESphere: dtf = 0.5 dt (ftm2v = 1 in SI), dtfrotate = dtf / inertia_factor,
// dtfm = dtf / m, dtirotate = dtfrotate / (R^2 m). Same grouping here, evaluated once per
// particle and dt instead of twice per step (the same values, so the same bits).
void compute_kick_factors(const Particles& p, double dt, double inertia_factor, KickFactors& k) {
  const double dtf = 0.5 * dt;
  const double dtfrotate = dtf / inertia_factor;
  const std::size_t n = p.size();
  k.v.resize(n);
  k.w.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double m = p.mass[i], r = p.radius[i];
    k.v[i] = p.free(i) ? dtf / m : 0.0;
    k.w[i] = p.free(i) ? dtfrotate / (r * r * m) : 0.0;
  }
  k.dt = dt;
  k.inertia_factor = inertia_factor;
}

void initial_integrate(Particles& p, const KickFactors& k, std::size_t begin, std::size_t end) {
  const double dt = k.dt;
  double* x = p.x.data();
  double* y = p.y.data();
  double* vx = p.vx.data();
  double* vy = p.vy.data();
  double* w = p.omega.data();
  const double* fx = p.fx.data();
  const double* fy = p.fy.data();
  const double* t = p.torque.data();
  const double* kv = k.v.data();
  const double* kw = k.w.data();
  for (std::size_t i = begin; i < end; ++i) {
    vx[i] += kv[i] * fx[i];
    vy[i] += kv[i] * fy[i];
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    w[i] += kw[i] * t[i];
  }
}

void final_integrate(Particles& p, const KickFactors& k, std::size_t begin, std::size_t end) {
  double* vx = p.vx.data();
  double* vy = p.vy.data();
  double* w = p.omega.data();
  const double* fx = p.fx.data();
  const double* fy = p.fy.data();
  const double* t = p.torque.data();
  const double* kv = k.v.data();
  const double* kw = k.w.data();
  for (std::size_t i = begin; i < end; ++i) {
    vx[i] += kv[i] * fx[i];
    vy[i] += kv[i] * fy[i];
    w[i] += kw[i] * t[i];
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

void initial_integrate(Particles& p, const KickFactors& k) { initial_integrate(p, k, 0, p.size()); }
void final_integrate(Particles& p, const KickFactors& k) { final_integrate(p, k, 0, p.size()); }

void wrap_periodic_x(Particles& p, double x0, double length) {
  wrap_periodic_x(p, x0, length, 0, p.size());
}

}  // namespace gs::dem
