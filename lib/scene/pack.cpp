#include "scene/pack.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/random.hpp"

namespace gs::scene {

namespace {

// Uniform grid over the fill region; cell side >= the largest diameter, so every disk that
// can overlap a candidate lies in the 3 x 3 block of cells around it.
class CellGrid {
 public:
  CellGrid(const PackRegion& r, double r_max) : reg_(r) {
    const double side = 2.0 * r_max;
    nx_ = std::max<long>(1, static_cast<long>(std::floor(r.length / side)));
    ny_ = std::max<long>(1, static_cast<long>(std::floor((r.y_top - r.y_floor) / side)));
    wx_ = r.length / static_cast<double>(nx_);
    wy_ = (r.y_top - r.y_floor) / static_cast<double>(ny_);
    cells_.assign(static_cast<std::size_t>(nx_ * ny_), {});
  }
  long cx(double x) const {
    return std::clamp(static_cast<long>(std::floor((x - reg_.x0) / wx_)), 0L, nx_ - 1);
  }
  long cy(double y) const {
    return std::clamp(static_cast<long>(std::floor((y - reg_.y_floor) / wy_)), 0L, ny_ - 1);
  }
  void insert(std::size_t i, double x, double y) { cells_[index(cx(x), cy(y))].push_back(i); }

  // True if a disk (x, y, r) overlaps none of the placed disks.
  bool free(double x, double y, double r, const Packing& p) const {
    const long ix = cx(x), iy = cy(y);
    // With fewer than 3 columns the periodic neighbours repeat: visit every column once.
    const long dx_lo = nx_ < 3 ? 0 : -1, dx_hi = nx_ < 3 ? nx_ - 1 : 1;
    for (long dy = -1; dy <= 1; ++dy) {
      const long jy = iy + dy;
      if (jy < 0 || jy >= ny_) continue;
      for (long dx = dx_lo; dx <= dx_hi; ++dx) {
        const long jx = nx_ < 3 ? dx : ((ix + dx) % nx_ + nx_) % nx_;
        for (std::size_t j : cells_[index(jx, jy)]) {
          double ddx = x - p.x[j];
          ddx -= reg_.length * std::round(ddx / reg_.length);  // minimum image
          const double ddy = y - p.y[j];
          const double s = r + p.radius[j];
          if (ddx * ddx + ddy * ddy < s * s) return false;
        }
      }
    }
    return true;
  }

 private:
  std::size_t index(long ix, long iy) const { return static_cast<std::size_t>(iy * nx_ + ix); }
  PackRegion reg_;
  long nx_ = 1, ny_ = 1;
  double wx_ = 1, wy_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
};

}  // namespace

Packing pack_disks(std::vector<double> radii, const PackRegion& region, std::uint64_t seed,
                   int attempts) {
  if (!(std::isfinite(region.length) && region.length > 0))
    throw UsageError("pack: length must be finite and > 0");
  if (!(std::isfinite(region.y_top) && region.y_top > region.y_floor))
    throw UsageError("pack: the fill region's top must lie above the floor");
  if (radii.empty()) throw UsageError("pack: no disks to place");
  double r_max = 0, area = 0;
  for (double r : radii) {
    if (!(std::isfinite(r) && r > 0)) throw UsageError("pack: radii must be finite and > 0");
    r_max = std::max(r_max, r);
    area += M_PI * r * r;
  }
  const double height = region.y_top - region.y_floor;
  if (2 * r_max > height || 2 * r_max > region.length)
    throw UsageError("pack: the fill region is smaller than one disk");

  Rng rng(seed);
  rng.shuffle(radii);
  Packing p;
  p.x.reserve(radii.size());
  p.y.reserve(radii.size());
  p.radius.reserve(radii.size());
  p.area_fraction = area / (region.length * height);
  CellGrid grid(region, r_max);
  for (std::size_t i = 0; i < radii.size(); ++i) {
    const double r = radii[i];
    bool placed = false;
    for (int a = 0; a < attempts && !placed; ++a) {
      const double x = region.x0 + rng.uniform() * region.length;
      const double y = region.y_floor + r + rng.uniform() * (height - 2 * r);
      if (grid.free(x, y, r, p)) {
        grid.insert(p.x.size(), x, y);
        p.x.push_back(x);
        p.y.push_back(y);
        p.radius.push_back(r);
        placed = true;
      }
    }
    if (!placed) {
      std::ostringstream m;
      m << "pack: disk " << i << " of " << radii.size() << " (R = " << r << " m) found no free "
        << "place in " << attempts << " attempts; the bed's area fraction in the fill region is "
        << p.area_fraction << ": enlarge the region (fill height or length) or use fewer disks";
      throw UsageError(m.str());
    }
  }
  return p;
}

Row pack_row(std::vector<double> radii, double x0, double length, double y, std::uint64_t seed) {
  if (!(std::isfinite(length) && length > 0)) throw UsageError("pack: row length must be finite and > 0");
  if (radii.size() < 2) throw UsageError("pack: a periodic row needs at least 2 disks");
  double diameters = 0;
  for (double r : radii) {
    if (!(std::isfinite(r) && r > 0)) throw UsageError("pack: radii must be finite and > 0");
    diameters += 2 * r;
  }
  if (diameters > length) {
    std::ostringstream m;
    m << "pack: a row of " << radii.size() << " disks (sum of diameters " << diameters
      << " m) does not fit in the periodic length " << length << " m";
    throw UsageError(m.str());
  }
  Rng rng(seed);
  rng.shuffle(radii);
  Row row;
  row.y = y;
  row.gap = (length - diameters) / static_cast<double>(radii.size());
  row.radius = radii;
  row.x.reserve(radii.size());
  double x = x0 + radii[0];
  for (std::size_t k = 0; k < radii.size(); ++k) {
    if (k > 0) x += radii[k - 1] + radii[k] + row.gap;
    row.x.push_back(x < x0 + length ? x : x - length);  // rounding at the seam
  }
  return row;
}

}  // namespace gs::scene
