// The time step and the separation of time scales (paper: "Mechanics of DE").
//
// Per contact (Hertz, LAMMPS conventions: walls have R_eff = R_i, m_eff = m_i):
//   a        = sqrt(R_eff · delta)                     contact radius [m]
//   omega_n  = sqrt(a · k_n / m_eff)                   normal vibration frequency [rad/s]
//   tau_d^-1 = a · eta_n0                              normal damping rate [1/s]
// and the step dt = dt_factor / omega_n (paper: dt_factor = 0.05).
//
// Before the bed has settled there are no contacts to measure: estimate_hydrostatic()
// takes the load of one bottom grain as the weight of the column above it,
//   F = (sum_i m_i g) · (2 <R>) / L,
// and inverts Hertz, delta = (F / (k_n sqrt(R_eff)))^(2/3), for two grains of the smallest
// species (R_eff = R_s/2, m_eff = m_s/2) and for a smallest grain on the floor (R_eff = R_s,
// m_eff = m_s); the larger omega_n of the two is the estimate.
//
// After settling, measure_contacts() evaluates every particle pair in touch and every disk in
// touch with a static line wall (the floor) at the current positions, and reports the median
// and the stiffest omega_n. A pair with a frozen disk (the rough floor's grains) counts as a
// floor contact, with m_eff = the mobile disk's mass (the DEM's freeze rule). Contacts with the slider's walls are counted but do not enter:
// they carry the slider's weight shared over its contacts (~1e-2 N each for the paper's slider)
// while floor contacts carry the bed's column (~0.4 N for the paper's bed), and with the same
// R_eff, m_eff convention the floor is the stiffer of the two.
//
// The paper's separation of time scales: omega_n >> sqrt(g/R_s) >> c/R_s, and
// tau_d^-1/omega_n ~ 0.2.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "dem/material.hpp"

namespace gs::dem { class System; }

namespace gs::scene {

struct ContactStats {
  std::size_t pairs = 0;        // particle pairs in touch
  std::size_t floor = 0;        // disk - static line wall or disk - frozen disk contacts in touch
  std::size_t other_walls = 0;  // disk - other wall element contacts (slider), not measured
  double omega_median = 0;      // [rad/s]
  double omega_stiffest = 0;    // [rad/s]
  double damping_ratio_median = 0;    // tau_d^-1/omega_n of the median contact [-]
  double damping_ratio_stiffest = 0;  // ... of the stiffest contact [-]
  double overlap_median = 0;    // delta / min(R_i, R_j) over measured contacts [-]
  double overlap_p99 = 0;
  double overlap_max = 0;
};

ContactStats measure_contacts(const dem::System& sys);

struct HydrostaticEstimate {
  double load = 0;           // F on one bottom grain [N]
  double omega_n = 0;        // [rad/s]
  double damping_ratio = 0;  // tau_d^-1/omega_n [-]
  double overlap = 0;        // delta / R_s [-]
};

HydrostaticEstimate estimate_hydrostatic(const std::vector<double>& radii,
                                         const std::vector<double>& masses, double length,
                                         double gravity, const dem::PairMaterial& substrate);

// Recorded in /timescales of every state file and printed by gs-pack/gs-relax.
struct Timescales {
  std::string basis = "hydrostatic";  // which omega_n set dt: hydrostatic | stiffest | median
  double dt_factor = 0.05;      // dt = dt_factor / omega_n [-]
  double omega_n = 0;           // [rad/s]
  double omega_median = 0;      // [rad/s] (0 before contacts are measured)
  double omega_stiffest = 0;    // [rad/s]
  double dt = 0;                // [s]
  double sqrt_g_over_rs = 0;    // sqrt(g / R_s) [1/s]
  double c_over_rs = 0;         // c / R_s for the reference pulling speed [1/s]
  double reference_speed = 1e-4;  // c used for c_over_rs [m/s]
  double damping_ratio = 0;     // tau_d^-1 / omega_n of the basis contact [-]
  double overlap_median = 0, overlap_p99 = 0, overlap_max = 0;  // delta/min(R) [-]

  // One line per quantity, for the tools' notes.
  std::vector<std::string> describe() const;
};

// Fills sqrt(g/R_s), c/R_s and dt from omega_n and the smallest radius.
void finish_timescales(Timescales& t, double r_small, double gravity);

// From measured contacts: basis "stiffest" (conservative, the default) or "median".
Timescales timescales_from_contacts(const ContactStats& s, const std::string& basis,
                                    double dt_factor, double r_small, double gravity,
                                    double reference_speed);

}  // namespace gs::scene
