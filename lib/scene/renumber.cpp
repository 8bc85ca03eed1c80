#include "scene/renumber.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

#include "core/error.hpp"

namespace gs::scene {

std::vector<std::size_t> spatial_order(const std::vector<double>& x, const std::vector<double>& y,
                                       const std::vector<std::int64_t>& id, double x0,
                                       double column) {
  const std::size_t n = x.size();
  if (y.size() != n || id.size() != n) throw UsageError("spatial_order: x, y and id differ in length");
  if (!(std::isfinite(column) && column > 0)) throw UsageError("spatial_order: the column width must be finite and > 0");
  if (!std::isfinite(x0)) throw UsageError("spatial_order: x0 must be finite");
  std::vector<double> col(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(std::isfinite(x[i]) && std::isfinite(y[i])))
      throw UsageError("spatial_order: disk " + std::to_string(i) + " has a non-finite position");
    col[i] = std::floor((x[i] - x0) / column);  // an integer-valued double: no overflow to worry about
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  // A strict total order on (column, y, x, id, index): the result does not depend on the
  // sort algorithm, and the index only separates disks that are identical in everything else.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (col[a] != col[b]) return col[a] < col[b];
    if (y[a] != y[b]) return y[a] < y[b];
    if (x[a] != x[b]) return x[a] < x[b];
    if (id[a] != id[b]) return id[a] < id[b];
    return a < b;
  });
  return order;
}

namespace {

template <class T>
void permute(std::vector<T>& v, const std::vector<std::size_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t q = 0; q < order.size(); ++q) out[q] = v[order[q]];
  v = std::move(out);
}

// Number of particle types the System knows (as write_state counts them: those of the
// particles, and any defined beyond them).
int type_count(const dem::System& sys) {
  int nt = 0;
  for (std::int32_t t : sys.particles().type) nt = std::max(nt, t + 1);
  while (sys.pair_material(nt, nt) >= 0) ++nt;
  return nt;
}

}  // namespace

void renumber(Scene& s, const std::vector<std::size_t>& order) {
  const dem::System& old = s.system;
  const dem::Particles& p = old.particles();
  const std::size_t n = p.size();
  if (order.size() != n)
    throw UsageError("renumber: the order has " + std::to_string(order.size()) + " entries for " +
                     std::to_string(n) + " grains");
  std::vector<std::int64_t> new_index(n, -1);
  for (std::size_t q = 0; q < n; ++q) {
    if (order[q] >= n || new_index[order[q]] >= 0)
      throw UsageError("renumber: the order is not a permutation of the grains");
    new_index[order[q]] = static_cast<std::int64_t>(q);
  }

  // A fresh System, not the old one permuted in place: the DEM carries contact history across
  // neighbour rebuilds by index pair, so a live list would hand the history of old pair (i, j)
  // to whichever grains are now numbered i and j.
  dem::System sys(old.box(), old.config());
  for (const auto& m : old.materials()) sys.add_material(m);
  const int nt = type_count(old);
  for (int i = 0; i < nt; ++i)
    for (int j = i; j < nt; ++j)
      if (old.pair_material(i, j) >= 0) sys.set_pair_material(i, j, old.pair_material(i, j));
  for (std::size_t b = 0; b < old.body_count(); ++b) sys.add_body(old.body(static_cast<int>(b)));
  sys.walls().elements = old.walls().elements;

  // Every column of dem::Particles, each permuted (tests/scene/renumber_test.cpp fails when
  // Particles gains a column this list does not know).
  dem::Particles np = p;
  for (auto* v : {&np.x, &np.y, &np.vx, &np.vy, &np.omega, &np.fx, &np.fy, &np.torque,
                  &np.radius, &np.mass, &np.inertia, &np.body_x, &np.body_y})
    permute(*v, order);
  permute(np.body, order);
  permute(np.type, order);
  permute(np.id, order);
  permute(np.frozen, order);
  sys.particles() = std::move(np);

  std::vector<dem::ContactRecord> hist = old.contact_history();
  for (auto& r : hist) {
    r.a = new_index[static_cast<std::size_t>(r.a)];
    if (r.kind != 0) continue;  // wall record: b is the wall element
    r.b = new_index[static_cast<std::size_t>(r.b)];
    if (r.a > r.b) {
      // The tangential displacement belongs to the lower index (its sign follows the
      // relative velocity v_a - v_b); the rolling displacement R_eff (w_a - w_b) (e_z x n)
      // is even under the swap, as n flips too.
      std::swap(r.a, r.b);
      r.history.xt = -r.history.xt;
      r.history.yt = -r.history.yt;
    }
  }
  sys.set_time(old.time(), old.step_count());
  sys.set_contact_history(hist);
  sys.setup(/*compute_forces=*/false);
  s.system = std::move(sys);
}

std::vector<std::size_t> renumber_spatially(Scene& s) {
  const dem::Particles& p = s.system.particles();
  if (p.size() == 0) return {};
  const double r_max = *std::max_element(p.radius.begin(), p.radius.end());
  auto order = spatial_order(p.x, p.y, p.id, s.system.box().x0, 2 * r_max);
  renumber(s, order);
  return order;
}

}  // namespace gs::scene
