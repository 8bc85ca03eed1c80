#include "scene/timescales.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "dem/system.hpp"

namespace gs::scene {

namespace {
struct Sample {
  double omega, ratio, overlap;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1)));
  return v[k];
}

Sample contact_sample(double r_eff, double m_eff, double delta, double r_min,
                      const dem::PairMaterial& m) {
  const double a = std::sqrt(r_eff * delta);
  const double omega = std::sqrt(a * m.k_n / m_eff);
  return {omega, a * m.eta_n0 / omega, delta / r_min};
}
}  // namespace

ContactStats measure_contacts(const dem::System& sys) {
  const auto& p = sys.particles();
  const auto& box = sys.box();
  const auto& el = sys.walls().elements;
  const auto& mats = sys.materials();
  std::vector<Sample> s;
  ContactStats out;
  for (const auto& c : sys.contact_history()) {
    const auto i = static_cast<std::size_t>(c.a);
    if (c.kind == 0) {
      const auto j = static_cast<std::size_t>(c.b);
      // A disk slider's contacts count with the slider's (as a wall slider's do): the time
      // step is the bed's, whichever slider rides on it.
      if (p.body[i] >= 0 || p.body[j] >= 0) {
        ++out.other_walls;
        continue;
      }
      double dx = p.x[i] - p.x[j];
      if (box.periodic_x) dx -= box.length * std::round(dx / box.length);
      const double dy = p.y[i] - p.y[j];
      const double delta = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy);
      const int mi = sys.pair_material(p.type[i], p.type[j]);
      if (delta <= 0 || mi < 0) continue;
      const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      // Against a frozen disk (the rough floor) m_eff is the mobile mass, as in the DEM; such
      // a contact is a floor contact. (Frozen-frozen pairs are never in the history.)
      const bool fi = p.frozen[i] != 0, fj = p.frozen[j] != 0;
      const double m_eff = fi ? p.mass[j] : fj ? p.mass[i] : p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
      s.push_back(contact_sample(r_eff, m_eff, delta, std::min(p.radius[i], p.radius[j]),
                                 mats[static_cast<std::size_t>(mi)]));
      ++(fi || fj ? out.floor : out.pairs);
    } else {
      const auto& e = el[static_cast<std::size_t>(c.b)];
      if (e.kind != dem::WallKind::line || e.body >= 0) {
        ++out.other_walls;
        continue;
      }
      const double d = std::fabs((p.x[i] - e.x0) * e.x1 + (p.y[i] - e.y0) * e.y1);
      const double delta = p.radius[i] - d;
      if (delta <= 0) continue;
      s.push_back(contact_sample(p.radius[i], p.mass[i], delta, p.radius[i],
                                 mats[static_cast<std::size_t>(e.material)]));
      ++out.floor;
    }
  }
  if (s.empty()) return out;
  std::sort(s.begin(), s.end(), [](const Sample& a, const Sample& b) { return a.omega < b.omega; });
  const Sample& med = s[(s.size() - 1) / 2];
  out.omega_median = med.omega;
  out.damping_ratio_median = med.ratio;
  out.omega_stiffest = s.back().omega;
  out.damping_ratio_stiffest = s.back().ratio;
  std::vector<double> ov;
  ov.reserve(s.size());
  for (const auto& x : s) ov.push_back(x.overlap);
  out.overlap_median = quantile(ov, 0.5);
  out.overlap_p99 = quantile(ov, 0.99);
  out.overlap_max = *std::max_element(ov.begin(), ov.end());
  return out;
}

HydrostaticEstimate estimate_hydrostatic(const std::vector<double>& radii,
                                         const std::vector<double>& masses, double length,
                                         double gravity, const dem::PairMaterial& m) {
  if (radii.empty() || radii.size() != masses.size())
    throw UsageError("timescales: no grains to estimate the load from");
  double weight = 0, rsum = 0, rs = radii[0], ms = masses[0];
  for (std::size_t i = 0; i < radii.size(); ++i) {
    weight += masses[i] * std::fabs(gravity);
    rsum += radii[i];
    if (radii[i] < rs) { rs = radii[i]; ms = masses[i]; }
  }
  HydrostaticEstimate h;
  h.load = weight * 2.0 * (rsum / static_cast<double>(radii.size())) / length;
  double best_omega = 0;
  for (const double f : {1.0, 0.5}) {  // floor contact (R_eff = R_s), pair (R_s/2)
    const double r_eff = f * rs, m_eff = f * ms;
    const double delta = std::cbrt(std::pow(h.load / (m.k_n * std::sqrt(r_eff)), 2.0));
    const double a = std::sqrt(r_eff * delta);
    const double omega = std::sqrt(a * m.k_n / m_eff);
    if (omega > best_omega) {
      best_omega = omega;
      h.omega_n = omega;
      h.damping_ratio = a * m.eta_n0 / omega;
      h.overlap = delta / rs;
    }
  }
  return h;
}

void finish_timescales(Timescales& t, double r_small, double gravity) {
  if (!(t.omega_n > 0)) throw NumericalError("timescales: omega_n is not positive (no contacts?)");
  t.dt = t.dt_factor / t.omega_n;
  t.sqrt_g_over_rs = std::sqrt(std::fabs(gravity) / r_small);
  t.c_over_rs = t.reference_speed / r_small;
}

Timescales timescales_from_contacts(const ContactStats& s, const std::string& basis,
                                    double dt_factor, double r_small, double gravity,
                                    double reference_speed) {
  if (basis != "stiffest" && basis != "median")
    throw UsageError("omega_basis must be stiffest or median, not '" + basis + "'");
  if (s.pairs + s.floor == 0)
    throw NumericalError("timescales: the settled bed has no contacts to measure omega_n on");
  Timescales t;
  t.basis = basis;
  t.dt_factor = dt_factor;
  t.omega_median = s.omega_median;
  t.omega_stiffest = s.omega_stiffest;
  t.omega_n = basis == "stiffest" ? s.omega_stiffest : s.omega_median;
  t.damping_ratio = basis == "stiffest" ? s.damping_ratio_stiffest : s.damping_ratio_median;
  t.reference_speed = reference_speed;
  t.overlap_median = s.overlap_median;
  t.overlap_p99 = s.overlap_p99;
  t.overlap_max = s.overlap_max;
  finish_timescales(t, r_small, gravity);
  return t;
}

std::vector<std::string> Timescales::describe() const {
  char buf[256];
  std::vector<std::string> out;
  if (omega_stiffest > 0)
    std::snprintf(buf, sizeof buf, "omega_n = %.4g rad/s (%s; median %.4g, stiffest %.4g)",
                  omega_n, basis.c_str(), omega_median, omega_stiffest);
  else
    std::snprintf(buf, sizeof buf, "omega_n = %.4g rad/s (%s estimate, no contacts yet)",
                  omega_n, basis.c_str());
  out.emplace_back(buf);
  std::snprintf(buf, sizeof buf, "dt = %.4g/omega_n = %.4g s", dt_factor, dt);
  out.emplace_back(buf);
  std::snprintf(buf, sizeof buf,
                "time scales: omega_n = %.4g >> sqrt(g/R_s) = %.4g >> c/R_s = %.4g 1/s "
                "(c = %.3g m/s; ratios %.3g, %.3g)",
                omega_n, sqrt_g_over_rs, c_over_rs, reference_speed, omega_n / sqrt_g_over_rs,
                sqrt_g_over_rs / c_over_rs);
  out.emplace_back(buf);
  std::snprintf(buf, sizeof buf, "tau_d^-1/omega_n = %.3g (paper: ~0.2)", damping_ratio);
  out.emplace_back(buf);
  if (overlap_max > 0) {
    std::snprintf(buf, sizeof buf, "overlap delta/R_min: median %.3g, p99 %.3g, max %.3g",
                  overlap_median, overlap_p99, overlap_max);
    out.emplace_back(buf);
  }
  return out;
}

}  // namespace gs::scene
