// Pair materials: one column of the paper's Table "Microscopic material parameters", i.e.
// the coefficients of
//   pair_coeff I J hertz k_n eta_n0 damping viscoelastic
//                  tangential linear_history k_t x_gammat mu_t rolling sds k_r gamma_r mu_r
// and the contact-law options shared by every contact.
//
// Parameters are validated once, when a System is set up (System::setup), never in the loop.
#pragma once

#include <string>

namespace gs::dem {

struct PairMaterial {
  double k_n = 0;       // Hertz stiffness [N/m^2]: F_ne = k_n · a · delta, a = sqrt(R_eff delta)
  double eta_n0 = 0;    // viscoelastic damping prefactor [1/(m s)]: eta_n = eta_n0 · a · m_eff
  double k_t = 0;       // tangential stiffness [N/m] (linear_history: not scaled by a)
  double x_gammat = 0;  // eta_t / eta_n [-]
  double mu_t = 0;      // sliding friction coefficient [-]
  double k_r = 0;       // rolling stiffness [N/m]
  double gamma_r = 0;   // rolling damping [kg/s]
  double mu_r = 0;      // rolling friction coefficient [-]

  // Throws gs::UsageError naming `what` and the offending coefficient: every value finite and
  // >= 0, k_n > 0; a history spring (k_t, k_r) > 0 wherever its Coulomb cap can act (mu > 0
  // or the damping > 0), because the LAMMPS cap resets the history with a division by k.
  void validate(const std::string& what) const;

  bool has_rolling() const { return k_r != 0 || gamma_r != 0 || mu_r != 0; }

  // The paper's table, column "Substrate/Substrate" (type i) and "Slider/Substrate" (type ii).
  static PairMaterial paper_substrate();
  static PairMaterial paper_slider();
};

// How the damped terms are integrated (docs/contact-law.md, "Stiff damping").
//   exact:  LAMMPS `pair_style granular` verbatim. Explicitly unstable when a damping rate
//           eta·w exceeds ~2/dt (w: inverse effective mass of the damped mode).
//   stable: every damping coefficient is capped at 1 / (safety · dt · w), the value at which
//           one explicit step removes 1/safety of the contact's relative velocity of that mode
//           (w for normal, tangential and rolling motion below). Identical to `exact` wherever
//           eta·w·dt·safety <= 1, so it converges to `exact` as dt -> 0.
//   stable-implicit-walls: `stable`, except that the tangential dashpot of a disk-wall
//           contact which the cap would bind is integrated by backward Euler with the full
//           eta_t (implicit_walls.hpp). An overdamped dashpot (eta·w·dt >> 1, the paper's
//           slider with x_gammat = 1e4) then creeps at F/eta as the exact law does at
//           small dt, instead of at F/eta_cap. Opt-in: it also reproduces the exact law's
//           loss of sliding friction after a cap reset with eta·v > mu·F_n, which the cap
//           mostly hides (docs/contact-law.md, "Overdamped walls").
enum class DampingMode { exact, stable, stable_implicit_walls };
const char* to_string(DampingMode m);
DampingMode damping_mode_from_string(const std::string& s);  // throws UsageError

struct ContactLawOptions {
  DampingMode damping_mode = DampingMode::exact;
  // Only for the stable modes; >= 1. A disk's spin is damped by two terms per contact
  // (tangential and rolling), and a disk has up to 6 contacts in 2D; safety = 2 · 6 = 12 keeps
  // the fastest damped mode of any packing inside the explicit stability limit (Gershgorin
  // bound; derivation and measurements in docs/contact-law.md).
  double stable_safety = 12.0;

  void validate() const;  // throws UsageError
};

}  // namespace gs::dem
