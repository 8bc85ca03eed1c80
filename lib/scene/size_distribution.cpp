#include "scene/size_distribution.hpp"

#include <cmath>

#include "core/error.hpp"

namespace gs::scene {

const char* to_string(SizeKind k) {
  switch (k) {
    case SizeKind::mono: return "mono";
    case SizeKind::bi: return "bi";
    case SizeKind::poly: return "poly";
  }
  return "?";
}

SizeKind size_kind_from_string(const std::string& s) {
  if (s == "mono") return SizeKind::mono;
  if (s == "bi") return SizeKind::bi;
  if (s == "poly") return SizeKind::poly;
  throw UsageError("unknown size distribution '" + s + "' (expected mono, bi or poly)");
}

namespace {
const UsageCheck require{"size distribution"};
bool finite_positive(double v) { return std::isfinite(v) && v > 0; }

std::size_t poly_species_count(const SizeDistribution& d) {
  return static_cast<std::size_t>(std::llround((d.r_max - d.r_min) / d.dr)) + 1;
}
}  // namespace

void SizeDistribution::validate() const {
  switch (kind) {
    case SizeKind::mono:
      require(finite_positive(radius), "radius must be finite and > 0");
      break;
    case SizeKind::bi:
      require(finite_positive(radius), "radius (R_b) must be finite and > 0");
      require(std::isfinite(size_ratio) && size_ratio > 1, "size_ratio R_b/R_s must be > 1");
      require(finite_positive(number_ratio), "number_ratio N_b/N_s must be finite and > 0");
      break;
    case SizeKind::poly:
      require(finite_positive(r_min), "r_min must be finite and > 0");
      require(std::isfinite(r_max) && r_max >= r_min, "r_max must be >= r_min");
      require(finite_positive(dr), "dr must be finite and > 0");
      // The species must tile [r_min, r_max] with step dr (the appendix's R_i = R_min + i dR).
      require(std::fabs((r_max - r_min) / dr - std::round((r_max - r_min) / dr)) < 1e-6,
              "(r_max - r_min)/dr must be an integer");
      require(poly_species_count(*this) <= 100000, "too many species");
      break;
  }
}

std::vector<Species> species(const SizeDistribution& d, std::size_t n) {
  d.validate();
  std::vector<Species> out;
  switch (d.kind) {
    case SizeKind::mono:
      out.push_back({d.radius, n});
      break;
    case SizeKind::bi: {
      const auto nb = static_cast<std::size_t>(
          std::llround(static_cast<double>(n) * d.number_ratio / (1.0 + d.number_ratio)));
      out.push_back({d.radius / d.size_ratio, n - nb});  // small first: ascending radius
      out.push_back({d.radius, nb});
      break;
    }
    case SizeKind::poly: {
      const std::size_t k = poly_species_count(d);
      for (std::size_t i = 0; i < k; ++i) {
        out.push_back({d.r_min + static_cast<double>(i) * d.dr, n / k + (i < n % k ? 1 : 0)});
      }
      break;
    }
  }
  for (const auto& s : out) {
    if (s.count == 0) {
      throw UsageError("size distribution " + std::string(to_string(d.kind)) + ": " +
                       std::to_string(n) + " disks leave a species empty");
    }
  }
  return out;
}

std::vector<double> radii(const SizeDistribution& d, std::size_t n) {
  std::vector<double> r;
  r.reserve(n);
  for (const auto& s : species(d, n)) r.insert(r.end(), s.count, s.radius);
  return r;
}

}  // namespace gs::scene
