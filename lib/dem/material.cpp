#include "dem/material.hpp"

#include <cmath>

#include "core/error.hpp"

namespace gs::dem {

namespace {
void require(bool ok, const std::string& what, const char* name, double v, const char* rule) {
  if (!ok)
    throw UsageError(what + ": " + name + " = " + std::to_string(v) + " (must be " + rule +
                     ")");
}
}  // namespace

void PairMaterial::validate(const std::string& what) const {
  const struct { const char* name; double v; } all[] = {
      {"k_n", k_n},   {"eta_n0", eta_n0}, {"k_t", k_t},         {"x_gammat", x_gammat},
      {"mu_t", mu_t}, {"k_r", k_r},       {"gamma_r", gamma_r}, {"mu_r", mu_r}};
  for (const auto& c : all) require(std::isfinite(c.v) && c.v >= 0, what, c.name, c.v, ">= 0");
  require(k_n > 0, what, "k_n", k_n, "> 0");
  // The Coulomb cap resets xi = -(F_crit t + eta v)/k: it needs k > 0 wherever a tangential
  // force can arise at all (damping or friction present).
  if (eta_n0 * x_gammat > 0 || mu_t > 0) require(k_t > 0, what, "k_t", k_t, "> 0 when friction or tangential damping is on");
  if (gamma_r > 0 || mu_r > 0) require(k_r > 0, what, "k_r", k_r, "> 0 when rolling friction or damping is on");
}

PairMaterial PairMaterial::paper_substrate() {
  PairMaterial m;
  m.k_n = 1e6;
  m.eta_n0 = 5e5;
  m.k_t = 1e1;
  m.mu_t = 1e1;
  m.x_gammat = 1e1;
  m.mu_r = 1e1;
  m.k_r = 1e1;
  m.gamma_r = 1e4;
  return m;
}

PairMaterial PairMaterial::paper_slider() {
  PairMaterial m;
  m.k_n = 1e6;
  m.eta_n0 = 5e5;
  m.k_t = 1e0;
  m.mu_t = 1e0;
  m.x_gammat = 1e4;
  m.mu_r = 0;
  m.k_r = 0;
  m.gamma_r = 0;
  return m;
}

const char* to_string(DampingMode m) {
  switch (m) {
    case DampingMode::exact: return "exact";
    case DampingMode::stable: return "stable";
    case DampingMode::stable_implicit_walls: return "stable-implicit-walls";
  }
  return "?";
}

DampingMode damping_mode_from_string(const std::string& s) {
  if (s == "exact") return DampingMode::exact;
  if (s == "stable") return DampingMode::stable;
  if (s == "stable-implicit-walls") return DampingMode::stable_implicit_walls;
  throw UsageError("unknown damping_mode '" + s +
                   "' (expected exact, stable or stable-implicit-walls)");
}

void ContactLawOptions::validate() const {
  if (!(std::isfinite(stable_safety) && stable_safety >= 1.0))
    throw UsageError("stable_safety = " + std::to_string(stable_safety) + " (must be >= 1)");
}

}  // namespace gs::dem
