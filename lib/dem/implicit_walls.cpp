#include "dem/implicit_walls.hpp"

#include <algorithm>
#include <cmath>

namespace gs::dem {

DashpotSolution solve_dashpot(const ImplicitWallContact& c, double s_pred, double w, double dt) {
  DashpotSolution out;
  out.hx = c.hx;
  out.hy = c.hy;
  out.dashpot = -c.eta * s_pred / (1.0 + c.eta * w * dt);
  out.force = c.spring + out.dashpot;
  if (!(std::fabs(out.force) > c.crit)) return out;
  out.sliding = true;
  if (c.hx * c.hx + c.hy * c.hy == 0.0) {
    out.force = 0.0;
    out.dashpot = -c.spring;
    return out;
  }
  out.force = std::copysign(c.crit, out.force);
  out.dashpot = out.force - c.spring;
  const double s_new = s_pred + dt * w * out.dashpot;
  const double xi = -(out.force + c.eta * s_new) / c.k;
  out.hx = xi * c.tx;
  out.hy = xi * c.ty;
  return out;
}

namespace {

// Adds dD along t to the disk, the wall entry and the body of contact c.
void add_dashpot(const ImplicitWallContact& c, double dD, std::size_t i, RigidBody* rb,
                 double lever, Particles& p, WallList& W) {
  const std::size_t e = static_cast<std::size_t>(c.entry);
  const double fx = dD * c.tx, fy = dD * c.ty;
  const double t = -c.arm * dD;  // -(R_i)(n x D t)_z, n x t = 1
  p.fx[i] += fx;
  p.fy[i] += fy;
  p.torque[i] += t;
  W.fx[e] += fx;
  W.fy[e] += fy;
  W.t[e] += t;
  W.bfx[e] -= fx;
  W.bfy[e] -= fy;
  if (rb == nullptr) return;
  const double bt = -dD * lever;  // (p_c - X) x (-D t)
  W.bt[e] += bt;
  rb->contact_fx -= fx;
  rb->contact_fy -= fy;
  rb->contact_torque += bt;
  rb->fx -= fx;
  rb->fy -= fy;
  if (!rb->lock_rotation) rb->torque += bt;
}

}  // namespace

bool apply_implicit_wall_dashpots(std::vector<ImplicitWallContact>& contacts, Particles& p,
                                  std::vector<RigidBody>& bodies,
                                  const std::vector<WallElement>& elements, WallList& W,
                                  double dt) {
  bool moved = true;
  for (int sweep = 0; moved && sweep < kMaxImplicitSweeps; ++sweep) {
    moved = false;
    for (ImplicitWallContact& c : contacts) {
      const std::size_t e = static_cast<std::size_t>(c.entry);
      const std::size_t i = static_cast<std::size_t>(W.particle[e]);
      const int b = elements[static_cast<std::size_t>(W.element[e])].body;
      RigidBody* rb = b >= 0 ? &bodies[static_cast<std::size_t>(b)] : nullptr;
      const double m = p.mass[i], inertia = p.inertia[i];
      // The step's forces without this dashpot.
      const double fx = p.fx[i] - c.dashpot * c.tx, fy = p.fy[i] - c.dashpot * c.ty;
      const double tq = p.torque[i] + c.arm * c.dashpot;
      double svx = p.vx[i] + dt * fx / m, svy = p.vy[i] + dt * fy / m;
      const double sw = p.omega[i] + dt * tq / inertia;
      double w = 1.0 / m + c.arm * c.arm / inertia;
      double lever = 0;
      if (rb != nullptr) {
        const double rx = c.pcx - rb->x, ry = c.pcy - rb->y;
        lever = rx * c.ty - ry * c.tx;
        const double bfx = rb->fx + c.dashpot * c.tx, bfy = rb->fy + c.dashpot * c.ty;
        const double btq = rb->lock_rotation ? 0.0 : rb->torque + c.dashpot * lever;
        const double bvx = rb->vx + dt * bfx / rb->mass, bvy = rb->vy + dt * bfy / rb->mass;
        const double bom = rb->lock_rotation ? 0.0 : rb->omega + dt * btq / rb->inertia;
        svx -= bvx - bom * ry;
        svy -= bvy + bom * rx;
        w += 1.0 / rb->mass + (rb->lock_rotation ? 0.0 : lever * lever / rb->inertia);
      }
      const double s_pred = svx * c.tx + svy * c.ty - c.arm * sw;
      const DashpotSolution sol = solve_dashpot(c, s_pred, w, dt);
      const double dD = sol.dashpot - c.dashpot;
      if (dD != 0.0) {
        add_dashpot(c, dD, i, rb, lever, p, W);
        c.dashpot = sol.dashpot;
        if (std::fabs(dD) > 1e-12 * std::max({c.crit, std::fabs(sol.dashpot), 1e-300}))
          moved = true;
      }
      W.history[e].xt = sol.hx;
      W.history[e].yt = sol.hy;
    }
  }
  return !moved;
}

}  // namespace gs::dem
