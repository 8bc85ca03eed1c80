// The contact law: LAMMPS `pair_style granular` with
//   hertz k_n eta_n0  damping viscoelastic  tangential linear_history k_t x_gammat mu_t
//   rolling sds k_r gamma_r mu_r
// restricted to 2D (all vectors in the x-y plane, rotations about +z, counter-clockwise > 0).
// Paper: "Mechanics of DE", Eqs. (EqForceNormal), (EqDamping) and the F_t, F_r equations.
// One pure function, called by the pair loop and by disk-wall contacts alike.
//
// Geometry (input). i is a disk, j a disk or a wall. n is the unit normal from j to i,
// delta = R_i + R_j - |x_i - x_j| > 0 the overlap (wall: delta = R_i - distance to the wall),
// R_eff = R_i R_j/(R_i + R_j) (wall: R_i), m_eff = m_i m_j/(m_i + m_j) (wall: m_i).
// Kinematics: v = v_i - v_j (wall: v_i - velocity of the wall at the contact point),
// W = R_i w_i + R_j w_j (wall: R_i w_i), dw = w_i - w_j (wall: w_i - body rotation rate).
//
// Normal (signed scalar along +n on i; > 0 repulsive):
//   a      = sqrt(R_eff delta)
//   F_ne   = k_n · delta · a                          [= k_n R_eff^1/2 delta^3/2]
//   eta_n  = eta_n0 · a · m_eff
//   v_n    = v · n
//   F_n    = F_ne - eta_n v_n                          (may be < 0 just before separation:
//                                                       no limit_damping, as in the paper)
// Tangential (linear_history; xi = history of tangential displacement):
//   v_t    = v - v_n n - W (e_z x n),      e_z x n = (-n_y, n_x)
//   F_crit = mu_t |F_n|                                (elastic + damping normal force)
//   if history is updated this step (every step except the set-up force evaluation):
//     if |xi·n| k_t > 1e-10 F_crit: xi <- |xi| · P(xi)/|P(xi)|, P(xi) = xi - (xi·n) n
//                                   (or 0 if |P(xi)| = 0) — rotate onto the current tangent
//     xi <- xi + v_t dt                                (v_t at the half-step velocities)
//   eta_t  = x_gammat · eta_n
//   F_t    = -k_t xi - eta_t v_t
//   if |F_t| > F_crit:
//     if |xi| != 0: xi <- -(F_crit F_t/|F_t| + eta_t v_t)/k_t ;  F_t <- F_crit F_t/|F_t|
//     else:         F_t <- 0
// Rolling (sds; xi_r = rolling history):
//   v_r    = R_eff dw (e_z x n)
//   xi_r: same projection/rescale test (with k_r, F_rcrit) and xi_r <- xi_r + v_r dt
//   F_r    = -k_r xi_r - gamma_r v_r,  capped at F_rcrit = mu_r |F_n| with the same reset
// Forces and torques (z components):
//   F on i = F_n n + F_t,   F on j = -(F on i)
//   T_i    = -(R_i - delta/2) (n x F_t)_z + R_eff (n x F_r)_z
//   T_j    = -(R_j - delta/2) (n x F_t)_z - R_eff (n x F_r)_z
// The tangential lever arm R - delta/2 reaches the midpoint of the overlap, the same point
// seen from i and from j, so angular momentum is conserved although T_i != -T_j.
// Walls (`fix wall/gran`, 29 Sep 2021): the lever arm is the full radius, T_i = -R_i (n x F_t)_z
// + R_i (n x F_r)_z (checked against the LAMMPS fixtures; R - delta/2 misses them at 1e-3).
// History convention: the pair is ordered, xi belongs to "i" (the System orders every pair
// by ascending particle index, so no sign flip is ever needed); when the disks separate
// (delta <= 0) the caller zeroes the history.
//
// DampingMode::stable replaces eta_n, eta_t, gamma_r by min(eta, 1/(safety · dt · w)) with
// the inverse effective mass w of the damped relative motion (see ContactKinematics);
// docs/contact-law.md derives and tests it.
//
// Units: SI throughout (m, s, kg, N, N m).
#pragma once

#include <cmath>

#include "dem/material.hpp"

namespace gs::dem {

struct ContactGeometry {
  double nx = 0, ny = 0;  // unit normal from j (or the wall) to i
  double delta = 0;       // overlap [m], > 0
  double r_i = 0;         // radius of i [m]
  double r_j = 0;         // radius of j [m] (walls: only the lever arm of torque_slide_j)
  double r_eff = 0;       // effective radius [m]
  // Lever arm of the tangential torque on i: R_i - delta/2 for pairs (pair_style granular);
  // walls set wall = true and get the full R_i, as LAMMPS 29 Sep 2021 `fix wall/gran` does.
  bool wall = false;
};

struct ContactKinematics {
  double vx = 0, vy = 0;  // relative translational velocity v_i - v_j [m/s]
  double wsum = 0;        // R_i w_i + R_j w_j [m/s]
  double wrel = 0;        // w_i - w_j [1/s]
  double m_eff = 0;       // effective mass [kg]
  // Inverse effective masses of the damped modes, used only by DampingMode::stable:
  //   normal      w_n = 1/m_i + 1/m_j
  //   tangential  w_t = w_n + R_i (R_i - delta/2)/I_i + R_j (R_j - delta/2)/I_j
  //   rolling     w_r = R_eff^2 (1/I_i + 1/I_j)        (rolling velocity per rolling force)
  // (walls: the j terms are those of the wall's rigid body, or 0 for a static wall).
  double inv_mass_n = 0, inv_mass_t = 0, inv_mass_r = 0;
};

struct ContactHistory {
  double xt = 0, yt = 0;  // tangential displacement xi [m]
  double xr = 0, yr = 0;  // rolling displacement xi_r [m]
};

struct ContactStep {
  double dt = 0;               // time step [s]
  bool update_history = true;  // false only for the set-up force evaluation (LAMMPS setupflag)
  DampingMode damping_mode = DampingMode::exact;
  double stable_safety = 12.0;
};

struct ContactForce {
  double fx = 0, fy = 0;        // force on i [N]; j receives -(fx, fy)
  double torque_slide_i = 0;    // -(R_i - delta/2) (n x F_t)_z [N m]
  double torque_slide_j = 0;    // -(R_j - delta/2) (n x F_t)_z [N m]
  double torque_roll = 0;       // R_eff (n x F_r)_z: + on i, - on j [N m]
  double fn = 0;                // F_n, signed (> 0 repulsive) [N]
  double ft_x = 0, ft_y = 0;    // F_t on i [N]
  double fr_x = 0, fr_y = 0;    // rolling pseudo-force F_r [N]
  ContactHistory history;       // the updated history
  bool sliding = false;         // Coulomb cap on F_t was active
  bool roll_capped = false;     // cap on F_r was active

  double torque_i() const { return torque_slide_i + torque_roll; }
  double torque_j() const { return torque_slide_j - torque_roll; }
};

namespace detail {
// LAMMPS pair_granular.cpp EPSILON: threshold of the "history has a normal component" test.
constexpr double kFrameEpsilon = 1e-10;

// Rotates the history onto the current tangent and rescales it to its previous length.
inline void project_history(double& hx, double& hy, double nx, double ny, double k,
                            double crit) {
  const double hn = hx * nx + hy * ny;
  if (std::fabs(hn) * k > kFrameEpsilon * crit) {
    // One square root of the ratio instead of LAMMPS's |xi|/|P xi| (equal to an ulp): in a
    // packed bed every contact's normal turns every step, so this runs for nearly all.
    const double mag2 = hx * hx + hy * hy;
    hx -= hn * nx;
    hy -= hn * ny;
    const double prj2 = hx * hx + hy * hy;
    const double scale = prj2 > 0 ? std::sqrt(mag2 / prj2) : 0.0;
    hx *= scale;
    hy *= scale;
  }
}

// The stable cap 1/(safety · dt · w) of a damping coefficient (inv_mass = w > 0) and its
// application; stable_eta is both together (callers that know w in advance precompute the cap).
inline double stable_cap(double inv_mass, const ContactStep& s) {
  return 1.0 / (s.stable_safety * s.dt * inv_mass);
}
inline double apply_cap(double eta, double cap) { return eta < cap ? eta : cap; }

// One history spring-dashpot with its Coulomb cap, shared by the tangential (linear_history)
// and rolling (sds) sub-models: rotate the history onto the tangent, integrate it with the
// relative velocity (v_x, v_y), F = -k xi - eta v, and if |F| > crit rescale F to crit and
// reset xi to -(crit F/|F| + eta v)/k (F = 0 if xi is zero, LAMMPS's set-up rule). Returns
// whether the cap acted. Operation order is LAMMPS's except where a comment says otherwise
// (the fixtures agree to 1e-12 or better).
// With cap = false only the history and F are formed (an implicit dashpot caps later).
[[gnu::always_inline]] inline bool history_spring(double& hx, double& hy, double vx, double vy, double k,
                                                  double eta, double crit, double nx, double ny,
                                                  const ContactStep& s, double& fx, double& fy,
                                                  bool cap = true) {
  if (s.update_history) {
    project_history(hx, hy, nx, ny, k, crit);
    hx += vx * s.dt;
    hy += vy * s.dt;
  }
  fx = -k * hx - eta * vx;
  fy = -k * hy - eta * vy;
  if (!cap) return false;
  // |F| > crit tested on the squares (crit >= 0): the square root only where the cap acts.
  const double f2 = fx * fx + fy * fy;
  if (!(f2 > crit * crit)) return false;
  if (hx * hx + hy * hy != 0.0) {
    // One division per contact for the rescale (LAMMPS divides four times: crit F_x/|F|,
    // crit F_y/|F| and twice by k; equal to an ulp).
    const double scale = crit / std::sqrt(f2);
    fx *= scale;
    fy *= scale;
    const double inv_k = 1.0 / k;  // (so the eight-wide path divides once per batch)
    hx = -((fx + eta * vx) * inv_k);
    hy = -((fy + eta * vy) * inv_k);
  } else {
    fx = fy = 0.0;
  }
  return true;
}

inline double stable_eta(double eta, double inv_mass, const ContactStep& s) {
  if (s.damping_mode != DampingMode::stable || inv_mass <= 0) return eta;
  return apply_cap(eta, stable_cap(inv_mass, s));
}
}  // namespace detail

// The damping coefficients of one contact, resolved before the law proper:
//   a       = sqrt(R_eff delta)
//   eta_n   = eta_n0 · a · m_eff           (capped in DampingMode::stable)
//   eta_t   = x_gammat · eta_n0 · a · m_eff (capped; the cap uses the uncapped eta_n)
//   gamma_r                                 (capped; 0 without rolling)
// evaluate_contact computes them from ContactKinematics; the System's pair loop computes the
// same expressions from per-pair constants it keeps between neighbour builds.
struct ContactDamping {
  double a = 0, eta_n = 0, eta_t = 0, gamma_r = 0;
};

// The law with its damping coefficients resolved (ContactDamping); k.m_eff and k.inv_mass_*
// are not read. Forced inline: the pair loop keeps only the outputs it uses.
// tangential_cap = false leaves the Coulomb cap of F_t (and its reset) to the caller: the
// implicit wall dashpot (implicit_walls.hpp) passes eta_t = 0 and caps spring + dashpot.
[[gnu::always_inline]] inline ContactForce evaluate_contact(const ContactGeometry& g,
                                                            const ContactKinematics& k,
                                                            const PairMaterial& p,
                                                            const ContactDamping& d,
                                                            const ContactHistory& h,
                                                            const ContactStep& s,
                                                            bool tangential_cap = true) {
  ContactForce out;
  ContactHistory hist = h;
  const double nx = g.nx, ny = g.ny;

  // Normal.
  const double vnn = k.vx * nx + k.vy * ny;
  const double a = d.a;
  const double fne = p.k_n * g.delta * a;
  const double eta_n = d.eta_n;
  const double fntot = fne + (-eta_n * vnn);
  const double fncrit = std::fabs(fntot);

  // Tangential.
  const double vtx = k.vx - nx * vnn;
  const double vty = k.vy - ny * vnn;
  const double vtrx = vtx + ny * k.wsum;  // v_t - W (e_z x n)
  const double vtry = vty - nx * k.wsum;
  const double fscrit = p.mu_t * fncrit;
  double fsx = 0, fsy = 0;
  out.sliding = detail::history_spring(hist.xt, hist.yt, vtrx, vtry, p.k_t, d.eta_t, fscrit, nx, ny, s,
                                       fsx, fsy, tangential_cap);

  // Rolling.
  double frx = 0, fry = 0;
  if (p.has_rolling()) {
    const double vrlx = -g.r_eff * (k.wrel * ny);
    const double vrly = g.r_eff * (k.wrel * nx);
    const double frcrit = p.mu_r * fncrit;
    out.roll_capped =
        detail::history_spring(hist.xr, hist.yr, vrlx, vrly, p.k_r, d.gamma_r, frcrit, nx, ny, s, frx, fry);
  }

  out.fx = nx * fntot + fsx;
  out.fy = ny * fntot + fsy;
  const double nxft = nx * fsy - ny * fsx;  // (n x F_t)_z
  out.torque_slide_i = -((g.wall ? g.r_i : g.r_i - 0.5 * g.delta) * nxft);
  out.torque_slide_j = -((g.r_j - 0.5 * g.delta) * nxft);
  out.torque_roll = g.r_eff * (nx * fry - ny * frx);
  out.fn = fntot;
  out.ft_x = fsx;
  out.ft_y = fsy;
  out.fr_x = frx;
  out.fr_y = fry;
  out.history = hist;
  return out;
}

// Damping coefficients from the kinematics (DampingMode::stable caps with k.inv_mass_*).
inline ContactDamping contact_damping(const ContactGeometry& g, const ContactKinematics& k,
                                      const PairMaterial& p, const ContactStep& s) {
  ContactDamping d;
  d.a = std::sqrt(g.delta * g.r_eff);
  const double eta_n_exact = p.eta_n0 * (d.a * k.m_eff);
  d.eta_n = detail::stable_eta(eta_n_exact, k.inv_mass_n, s);
  d.eta_t = detail::stable_eta(p.x_gammat * eta_n_exact, k.inv_mass_t, s);
  d.gamma_r = p.has_rolling() ? detail::stable_eta(p.gamma_r, k.inv_mass_r, s) : 0.0;
  return d;
}

// Slip speed above which the cap reset takes a contact's sliding friction away: a contact
// that reaches its Coulomb cap while sliding at v gets xi = -(F_crit F^ + eta_t v)/k_t, and
// where eta_t v > F_crit that spring then cancels the dashpot, so the contact slides on with
// almost no friction for ~eta_t/k_t (docs/contact-law.md, "Overdamped walls"). For a contact
// carrying the normal force f_n [N] at rest (Hertz overlap), with the exact law's damping:
//   v* = mu_t f_n / eta_t,  eta_t = x_gammat eta_n0 a m_eff,  a = sqrt(R_eff delta),
//   delta = (f_n / (k_n sqrt(R_eff)))^(2/3).
// Infinite without tangential damping. The rolling analogue is mu_r f_n / gamma_r.
inline double friction_loss_speed(const PairMaterial& p, double r_eff, double m_eff, double f_n) {
  const double delta = std::cbrt((f_n / (p.k_n * std::sqrt(r_eff))) * (f_n / (p.k_n * std::sqrt(r_eff))));
  const double eta_t = p.x_gammat * p.eta_n0 * std::sqrt(r_eff * delta) * m_eff;
  return eta_t > 0 ? p.mu_t * f_n / eta_t : HUGE_VAL;
}
inline double rolling_friction_loss_speed(const PairMaterial& p, double f_n) {
  return p.gamma_r > 0 ? p.mu_r * f_n / p.gamma_r : HUGE_VAL;
}

// Evaluates one contact (delta > 0 assumed; the caller tests contact and zeroes history).
inline ContactForce evaluate_contact(const ContactGeometry& g, const ContactKinematics& k,
                                     const PairMaterial& p, const ContactHistory& h,
                                     const ContactStep& s) {
  return evaluate_contact(g, k, p, contact_damping(g, k, p, s), h, s);
}

}  // namespace gs::dem
