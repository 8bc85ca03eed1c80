// Grain size distributions of the substrate (paper: "Slider-substrate setup" and the appendix
// on polydispersity).
//
//   mono   every disk has radius R (default 2.5 mm).
//   bi     two species, R_b (default 2.5 mm) and R_s = R_b / ratio (ratio = R_b/R_s, default
//          1.25), in the number ratio N_b/N_s = q (default 2.5): N_b = round(N q/(1 + q)),
//          N_s = N - N_b. The paper's N = 7770 gives N_b = 5550, N_s = 2220 exactly.
//   poly   species R_i = R_min + i·dR, i = 0 .. K-1 with K = round((R_max - R_min)/dR) + 1,
//          equal counts: N/K each, the first N mod K species one more (so the counts differ by
//          at most one and sum to N).
//
// radii() lists the radii species by species in ascending species order (deterministic); the
// packer shuffles them with its seeded generator. Radii in metres.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace gs::scene {

enum class SizeKind { mono, bi, poly };
const char* to_string(SizeKind k);
SizeKind size_kind_from_string(const std::string& s);  // throws UsageError

struct SizeDistribution {
  SizeKind kind = SizeKind::bi;
  double radius = 2.5e-3;        // mono: R; bi: R_b (the big species) [m]
  double size_ratio = 1.25;      // bi: R_b / R_s [-], > 1
  double number_ratio = 2.5;     // bi: N_b / N_s [-], > 0
  double r_min = 3.5e-3;         // poly [m]
  double r_max = 5.5e-3;         // poly [m], >= r_min
  double dr = 0.2e-3;            // poly [m], > 0

  void validate() const;  // throws UsageError naming the offending parameter
};

struct Species {
  double radius = 0;       // [m]
  std::size_t count = 0;
};

// The species and their exact integer counts for n disks (every count > 0 is required:
// throws UsageError if n is too small to give each species one disk).
std::vector<Species> species(const SizeDistribution& d, std::size_t n);
// n radii, species by species (ascending species index).
std::vector<double> radii(const SizeDistribution& d, std::size_t n);

}  // namespace gs::scene
