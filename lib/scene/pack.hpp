// Random sequential placement of non-overlapping disks (gs-pack's initial condition).
//
// Region: x in [x0, x0 + length), periodic (distances are minimum-image); centres at
// y in [y_floor + R_i, y_top - R_i], i.e. every disk lies wholly between the floor and the top
// of the fill region (paper: "filled up to height 0.3 L"). Disks are placed in a random order
// (a seeded Fisher-Yates shuffle of the radii); each gets up to `attempts` uniform candidate
// positions and keeps the first that overlaps no disk placed before it (|x_i - x_j| >=
// R_i + R_j, tested on a cell grid of cells >= 2 R_max). A disk that finds no place is an
// error (UsageError: the fill region is too small for the bed), never silently dropped.
//
// Deterministic: the same radii, region and seed give the same bits (gs::Rng, no <random>).
#pragma once

#include <cstdint>
#include <vector>

namespace gs::scene {

struct PackRegion {
  double x0 = 0;        // [m]
  double length = 1.5;  // periodic length L [m]
  double y_floor = 0;   // [m]
  double y_top = 0.45;  // top of the fill region [m]
};

struct Packing {
  std::vector<double> x, y, radius;  // [m], in placement order
  double area_fraction = 0;          // sum(pi R^2) / (length (y_top - y_floor))
};

Packing pack_disks(std::vector<double> radii, const PackRegion& region, std::uint64_t seed,
                   int attempts = 10000);

// One row of disks along a periodic line (the rough floor's frozen grains): the radii in a
// seeded shuffled order, centres at height y, each touching the next, x_{k+1} = x_k + R_k +
// R_{k+1} + gap, where the leftover length L - sum(2 R_k) is shared equally between the m
// neighbour pairs (the last pair across the seam), so the row closes on itself. The leftover
// must be >= 0 (UsageError otherwise); with the radii gs-pack chooses (bed.hpp: floor_radii) it
// is < 2 R_max, i.e. gap < 2 R_max / m. x_0 = x0 + R_0 (every centre in [x0, x0 + L)).
struct Row {
  std::vector<double> x, radius;  // [m], along +x
  double y = 0;                   // centres' height [m]
  double gap = 0;                 // surface gap between neighbours [m], >= 0
};
Row pack_row(std::vector<double> radii, double x0, double length, double y, std::uint64_t seed);

}  // namespace gs::scene
