// Backward-Euler tangential dashpots for overdamped disk-wall contacts
// (DampingMode::stable_implicit_walls; docs/contact-law.md, "Overdamped walls").
//
// Why: the paper's slider/substrate dashpot (x_gammat = 1e4) has eta_t·w·dt ~ 400 at the
// paper's step. Explicitly it is unstable; the stable cap keeps it stable by lowering eta_t
// ~5000-fold, which also makes a loaded contact creep 5000x faster than the law says (the
// law's overdamped contact creeps at F/eta_t). Backward Euler is stable for any eta and keeps
// the creep rate: for eta·w·dt >> 1 the new relative velocity tends to F/eta.
//
// Scheme. The wall loop evaluates such a contact without its dashpot and without the
// Coulomb cap (normal force, rolling, the history advanced, spring S = (-k_t xi)·t). Once
// every other force of the step is known, the dashpot force D acts on the tangential relative
// velocity that the two half kicks will produce, v_{n+3/2} = v_{n+1/2} + dt F/m:
//     s' = s* + dt w D,   D = -eta s'   =>   D = -eta s* / (1 + eta w dt),
// with s* = s_{n+1/2} + dt [(a_i - a_wall(p_c))·t - R_i alpha_i] from the other forces and
// w = 1/m_i + R_i^2/I_i + 1/M + lever^2/I_body (t = e_z x n, s = v_rel·t - R_i w_i, as in
// contact_law.hpp). Then the law's cap on spring + dashpot: if |S + D| > mu_t |F_n| the
// force is crit·sign(S + D), D = F_t - S and the history is reset as pair_granular resets it,
// xi <- -(F_t + eta s')/k_t · t, with the implicit s' in place of the half-step velocity
// (F_t = 0 if xi is exactly zero, the set-up rule).
// Contacts that share a disk or a body are coupled through it: Gauss-Seidel sweeps in
// wall-list order until no D moves by more than 1e-12 of its scale (at most kMaxSweeps).
// Serial and in a fixed order: the same bits for any thread count.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/neighbor.hpp"
#include "dem/state.hpp"
#include "dem/walls.hpp"

namespace gs::dem {

struct ImplicitWallContact {
  std::int32_t entry = 0;    // index into the WallList
  double tx = 0, ty = 0;     // unit tangent e_z x n
  double arm = 0;            // tangential lever arm on the disk, R_i [m]
  double pcx = 0, pcy = 0;   // contact point, in the frame the body position uses [m]
  double eta = 0;            // eta_t of the exact law, x_gammat · eta_n0 · a · m_eff [kg/s]
  double k = 0;              // k_t [N/m]
  double crit = 0;           // mu_t |F_n| [N]
  double spring = 0;         // S = (-k_t xi)·t after the history advance [N]
  double hx = 0, hy = 0;     // the advanced history, before any reset [m]
  double dashpot = 0;        // D applied so far [N]
};

struct DashpotSolution {
  double force = 0;    // F_t = S + D along t [N]
  double dashpot = 0;  // D [N]
  double hx = 0, hy = 0;
  bool sliding = false;
};

// One contact, given s* [m/s] and w [1/kg].
DashpotSolution solve_dashpot(const ImplicitWallContact& c, double s_pred, double w, double dt);

constexpr int kMaxImplicitSweeps = 100;

// Adds each contact's D to its disk (force and torque), to its wall entry (fx, fy, t and the
// reaction bfx, bfy, bt) and to its body (contact_* and the totals that drive the kick), and
// stores the final history. The forces on disks and bodies must be complete otherwise.
// Returns whether the last sweep moved no dashpot by more than 1e-12 of its scale (false:
// kMaxImplicitSweeps reached first; the forces are those of the last sweep).
bool apply_implicit_wall_dashpots(std::vector<ImplicitWallContact>& contacts, Particles& p,
                                  std::vector<RigidBody>& bodies,
                                  const std::vector<WallElement>& elements, WallList& walls,
                                  double dt);

}  // namespace gs::dem
