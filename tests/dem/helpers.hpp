// Shared set-ups for the DEM tests: small systems with exactly known answers.
#pragma once

#include <cmath>

#include "dem/system.hpp"

namespace gs::dem::test {

// Frictionless, undamped Hertz material (only k_n), for energy tests.
inline PairMaterial elastic_material(double k_n = 1e6) {
  PairMaterial m;
  m.k_n = k_n;
  return m;
}

// The paper's substrate material with selected terms switched off.
inline PairMaterial substrate() { return PairMaterial::paper_substrate(); }

// A LAMMPS fixture's pair_style granular coefficients, by the key names both fixture formats
// (tests/lammps/fixtures, tests/lammps/rigid/fixtures) write; Keys has num(name).
template <class Keys>
PairMaterial material_from_fixture(const Keys& f) {
  PairMaterial m;
  m.k_n = f.num("k_n");
  m.eta_n0 = f.num("eta_n0");
  m.k_t = f.num("k_t");
  m.x_gammat = f.num("x_gammat");
  m.mu_t = f.num("mu_t");
  m.k_r = f.num("k_r");
  m.gamma_r = f.num("gamma_r");
  m.mu_r = f.num("mu_r");
  return m;
}

// omega_n = sqrt(k_n a / m_eff) of a contact at overlap delta (paper's definition).
inline double omega_n(double k_n, double r_eff, double m_eff, double delta) {
  return std::sqrt(k_n * std::sqrt(r_eff * delta) / m_eff);
}

// Two-disk system in a large periodic box, no gravity.
struct TwoDisks {
  System sys;
  TwoDisks(const PairMaterial& mat, double dt, double R1, double R2, double gap_x,
           double rho = 2.5e4, DampingMode mode = DampingMode::exact)
      : sys(make_box(), make_cfg(dt, mode)) {
    const int m = sys.add_material(mat);
    sys.set_pair_material(0, 0, m);
    sys.add_particle(0.5 - 0.5 * gap_x, 0.5, R1, rho, 0);
    sys.add_particle(0.5 + 0.5 * gap_x, 0.5, R2, rho, 0);
  }
  static Box make_box() {
    Box b;
    b.x0 = 0;
    b.length = 1;
    b.y_lo = 0;
    b.y_hi = 1;
    return b;
  }
  static SystemConfig make_cfg(double dt, DampingMode mode) {
    SystemConfig c;
    c.dt = dt;
    c.law.damping_mode = mode;
    c.max_overlap_fraction = 0.9;
    return c;
  }
};

}  // namespace gs::dem::test
