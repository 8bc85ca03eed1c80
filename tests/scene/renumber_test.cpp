// Spatial renumbering is a pure relabelling: the same grains (by id) in the same state, the same
// contacts with their history, the same forces and energy to rounding, and the same motion;
// the order is the documented one, idempotent, and a function of the bed alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

#include "core/error.hpp"
#include "core/random.hpp"
#include "fixtures.hpp"
#include "scene/loads.hpp"
#include "scene/renumber.hpp"

namespace gs::scene {
namespace {

using testing::kMedium;
using testing::kSmall;
using testing::relaxed_state;

// Contact history keyed by the grains' ids, each pair oriented from the lower id (the
// tangential displacement belongs to the lower index and changes sign with the order).
using HistoryById = std::map<std::tuple<int, std::int64_t, std::int64_t>, dem::ContactHistory>;
HistoryById history_by_id(const dem::System& sys) {
  const auto& id = sys.particles().id;
  HistoryById out;
  for (const auto& r : sys.contact_history()) {
    const std::int64_t a = id[static_cast<std::size_t>(r.a)];
    if (r.kind == 1) {
      out[{1, a, r.b}] = r.history;
      continue;
    }
    const std::int64_t b = id[static_cast<std::size_t>(r.b)];
    dem::ContactHistory h = r.history;
    if (a > b) {
      h.xt = -h.xt;
      h.yt = -h.yt;
    }
    out[{0, std::min(a, b), std::max(a, b)}] = h;
  }
  return out;
}

// Index of each id in sys.
std::map<std::int64_t, std::size_t> index_of(const dem::System& sys) {
  std::map<std::int64_t, std::size_t> m;
  for (std::size_t i = 0; i < sys.particles().size(); ++i) m[sys.particles().id[i]] = i;
  return m;
}

// Pointwise per-id comparison of a column (exact when tol = 0).
template <class T>
void expect_same_by_id(const dem::System& a, const dem::System& b,
                       std::vector<T> dem::Particles::*col, double tol, const char* what) {
  const auto ib = index_of(b);
  const auto& pa = a.particles();
  ASSERT_EQ(pa.size(), b.particles().size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    const auto it = ib.find(pa.id[i]);
    ASSERT_NE(it, ib.end()) << "id " << pa.id[i] << " lost";
    const double u = static_cast<double>((pa.*col)[i]);
    const double v = static_cast<double>((b.particles().*col)[it->second]);
    if (tol == 0) {
      EXPECT_EQ(u, v) << what << " of id " << pa.id[i];
    } else {
      EXPECT_NEAR(u, v, tol) << what << " of id " << pa.id[i];
    }
  }
}

TEST(SpatialOrder, IsColumnMajorThenByYThenXThenId) {
  // Columns of width 1 from x0 = 0: column 0 holds x in [0, 1), column 1 [1, 2), ...
  const std::vector<double> x = {1.5, 0.2, 0.9, 2.1, 0.5, 1.0, 0.5};
  const std::vector<double> y = {0.0, 3.0, 1.0, -1.0, 1.0, 5.0, 1.0};
  const std::vector<std::int64_t> id = {0, 1, 2, 3, 9, 5, 6};
  // Column 0: (0.5,1,id 6), (0.5,1,id 9), (0.9,1), (0.2,3); column 1: (1.5,0), (1.0,5); column 2.
  const std::vector<std::size_t> want = {6, 4, 2, 1, 0, 5, 3};
  EXPECT_EQ(spatial_order(x, y, id, 0.0, 1.0), want);
  // Shifting x0 by a column shifts every column alike: same order.
  EXPECT_EQ(spatial_order(x, y, id, -1.0, 1.0), want);
  // Wider columns merge columns 0 and 1.
  EXPECT_EQ(spatial_order(x, y, id, 0.0, 2.0), (std::vector<std::size_t>{0, 6, 4, 2, 1, 5, 3}));
  EXPECT_THROW(spatial_order(x, y, id, 0.0, 0.0), UsageError);
  EXPECT_THROW(spatial_order(x, {1.0}, id, 0.0, 1.0), UsageError);
  std::vector<double> bad = x;
  bad[2] = std::nan("");
  EXPECT_THROW(spatial_order(bad, y, id, 0.0, 1.0), UsageError);
}

// dem::Particles is permuted column by column (renumber.cpp lists them); a new column there
// must be added to that list (and to the state file) — this trips when one appears.
TEST(Renumber, KnowsEveryParticleColumn) {
  EXPECT_EQ(sizeof(dem::Particles), 17 * sizeof(std::vector<double>))
      << "dem::Particles changed: permute the new column in lib/scene/renumber.cpp";
}

// Everything stored, compared grain by grain (by id): bit for bit.
void expect_same_state_by_id(const Scene& a, const Scene& b) {
  for (auto c : {&dem::Particles::x, &dem::Particles::y, &dem::Particles::vx, &dem::Particles::vy,
                 &dem::Particles::omega, &dem::Particles::fx, &dem::Particles::fy,
                 &dem::Particles::torque, &dem::Particles::radius, &dem::Particles::mass,
                 &dem::Particles::inertia, &dem::Particles::body_x, &dem::Particles::body_y})
    expect_same_by_id(a.system, b.system, c, 0, "column");
  expect_same_by_id(a.system, b.system, &dem::Particles::body, 0, "body");
  expect_same_by_id(a.system, b.system, &dem::Particles::type, 0, "type");
  expect_same_by_id(a.system, b.system, &dem::Particles::frozen, 0, "frozen");
  EXPECT_EQ(a.system.time(), b.system.time());
  EXPECT_EQ(a.system.step_count(), b.system.step_count());
  EXPECT_EQ(a.system.config().dt, b.system.config().dt);
  EXPECT_EQ(a.system.body(0).x, b.system.body(0).x);
  EXPECT_EQ(a.system.body(0).fx, b.system.body(0).fx);
  EXPECT_EQ(a.system.walls().size(), b.system.walls().size());
  // The history follows its contact: the same set of contacts, the same displacements.
  const auto ha = history_by_id(a.system), hb = history_by_id(b.system);
  ASSERT_GT(ha.size(), 200u);
  ASSERT_EQ(ha.size(), hb.size());
  std::size_t sliding = 0;
  for (const auto& [key, h] : ha) {
    const auto it = hb.find(key);
    ASSERT_NE(it, hb.end()) << "contact " << std::get<1>(key) << "-" << std::get<2>(key) << " lost";
    EXPECT_EQ(h.xt, it->second.xt);
    EXPECT_EQ(h.yt, it->second.yt);
    EXPECT_EQ(h.xr, it->second.xr);
    EXPECT_EQ(h.yr, it->second.yr);
    sliding += h.xt != 0 || h.yt != 0;
  }
  EXPECT_GT(sliding, ha.size() / 2);  // the comparison means something
}

// A seeded random relabelling (every pair's order flips with probability 1/2).
std::vector<std::size_t> shuffled(std::size_t n, std::uint64_t seed) {
  std::vector<std::size_t> o(n);
  std::iota(o.begin(), o.end(), std::size_t{0});
  Rng rng(seed);
  for (std::size_t k = n - 1; k > 0; --k) std::swap(o[k], o[rng.below(k + 1)]);
  return o;
}

TEST(Renumber, IsAPureRelabellingOfARelaxedBed) {
  const Scene a = load_state(relaxed_state(kMedium), 1);
  const std::size_t n = a.system.particles().size();
  Scene b = load_state(relaxed_state(kMedium), 1);
  renumber(b, shuffled(n, 7));
  ASSERT_NE(b.system.particles().id, a.system.particles().id);
  expect_same_state_by_id(a, b);

  // Forces evaluated afresh from the same state: the same to rounding (each grain's sum runs
  // over its partners in a new order), and the kinetic energy (a sum over grains) likewise.
  Scene fa = load_state(relaxed_state(kMedium), 1);
  fa.system.setup(true);
  b.system.setup(true);
  EXPECT_EQ(fa.system.contact_count(), b.system.contact_count());
  // Net forces at rest nearly cancel; rounding is relative to the contact forces, each below
  // the whole bed's weight W (and torques below W R_max).
  const double w = bed_weight(fa.system);
  expect_same_by_id(fa.system, b.system, &dem::Particles::fx, 1e-13 * w, "fx");
  expect_same_by_id(fa.system, b.system, &dem::Particles::fy, 1e-13 * w, "fy");
  expect_same_by_id(fa.system, b.system, &dem::Particles::torque, 1e-13 * w * 2.5e-3, "torque");
  EXPECT_NEAR(fa.system.kinetic_energy(), b.system.kinetic_energy(), 1e-12 * fa.system.kinetic_energy());
  EXPECT_NEAR(fa.system.body(0).contact_fy, b.system.body(0).contact_fy,
              1e-12 * std::fabs(fa.system.body(0).contact_fy));

  // Back to spatial order: the fixture's own numbering, so the very same bits.
  Scene c = load_state(relaxed_state(kMedium), 1);
  renumber(c, shuffled(n, 8));
  renumber_spatially(c);
  EXPECT_EQ(c.system.particles().id, a.system.particles().id);
  expect_same_state_by_id(a, c);
}

// The motion too: pulled for 2000 steps, two numberings stay together to rounding. (A history
// handed to the wrong pair, or with the wrong sign, shows at once: k_t xi is a sizeable part
// of the tangential force of a bed at rest.)
TEST(Renumber, RelabelledBedMovesTheSame) {
  Scene ma = load_state(relaxed_state(kMedium), 1);
  Scene mb = load_state(relaxed_state(kMedium), 1);
  renumber(mb, shuffled(mb.system.particles().size(), 9));
  ma.info.spring = start_pulling(ma.system, ma.info.spring, 5e-2);
  mb.info.spring = start_pulling(mb.system, mb.info.spring, 5e-2);
  ma.system.run(2000);
  mb.system.run(2000);
  expect_same_by_id(ma.system, mb.system, &dem::Particles::x, 1e-9 * 2.5e-3, "x after 2000 steps");
  expect_same_by_id(ma.system, mb.system, &dem::Particles::vx, 1e-9, "vx after 2000 steps");
  expect_same_by_id(ma.system, mb.system, &dem::Particles::omega, 1e-6, "omega after 2000 steps");
  EXPECT_NEAR(ma.system.body(0).x, mb.system.body(0).x, 1e-12);
  EXPECT_GT(std::fabs(ma.system.body(0).x - load_state(relaxed_state(kMedium), 1).system.body(0).x), 1e-6);
}

TEST(Renumber, TwiceIsTheIdentity) {
  Scene s = load_state(relaxed_state(kSmall), 1);
  renumber(s, shuffled(s.system.particles().size(), 5));
  renumber_spatially(s);
  const auto ids = s.system.particles().id;
  const auto hist = s.system.contact_history();
  const auto order = renumber_spatially(s);
  std::vector<std::size_t> identity(order.size());
  std::iota(identity.begin(), identity.end(), std::size_t{0});
  EXPECT_EQ(order, identity);
  EXPECT_EQ(s.system.particles().id, ids);
  const auto again = s.system.contact_history();
  ASSERT_EQ(again.size(), hist.size());
  for (std::size_t k = 0; k < hist.size(); ++k) {
    EXPECT_EQ(again[k].a, hist[k].a);
    EXPECT_EQ(again[k].b, hist[k].b);
    EXPECT_EQ(again[k].history.xt, hist[k].history.xt);
  }
}

// The order depends on the bed, not on how it was numbered: a packed bed renumbered, or
// shuffled first and then renumbered, ends in the same bits; the same seed, the same bits.
TEST(Renumber, DependsOnTheBedOnly) {
  BedSpec spec;
  spec.n = 300;
  spec.length = 0.15;
  spec.fill_fraction = 1.0;
  spec.seed = 3;
  spec.threads = 1;
  Scene a = make_bed(spec), b = make_bed(spec);
  std::vector<std::size_t> rev(b.system.particles().size());
  std::iota(rev.rbegin(), rev.rend(), std::size_t{0});
  renumber(b, rev);
  renumber_spatially(a);
  renumber_spatially(b);
  EXPECT_EQ(a.system.particles().id, b.system.particles().id);
  EXPECT_EQ(a.system.particles().x, b.system.particles().x);
  EXPECT_EQ(a.system.particles().y, b.system.particles().y);
  EXPECT_EQ(a.system.particles().radius, b.system.particles().radius);
  EXPECT_EQ(a.system.particles().fy, b.system.particles().fy);
}

// What the order is for: within a column, by y; a contact between columns c and c+1 is at most
// the two columns' population apart in the index (the periodic seam excepted).
TEST(Renumber, PutsContactsCloseInTheIndex) {
  Scene s = load_state(relaxed_state(kMedium), 1);
  renumber_spatially(s);
  const auto& p = s.system.particles();
  const double w = 2 * *std::max_element(p.radius.begin(), p.radius.end());
  const auto ncol = static_cast<std::size_t>(std::ceil(s.system.box().length / w));
  std::vector<std::size_t> column(p.size()), count(ncol + 1, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    column[i] = static_cast<std::size_t>(std::floor((p.x[i] - s.system.box().x0) / w));
    ++count[column[i]];
    if (i > 0) {
      ASSERT_GE(column[i], column[i - 1]) << "index " << i;
      if (column[i] == column[i - 1]) {
        EXPECT_GE(p.y[i], p.y[i - 1]) << "index " << i;
      }
    }
  }
  std::size_t pairs = 0;
  for (const auto& r : s.system.contact_history()) {
    if (r.kind != 0) continue;
    const auto a = static_cast<std::size_t>(r.a), b = static_cast<std::size_t>(r.b);
    if (column[b] - column[a] > 1) continue;  // across the periodic seam
    ++pairs;
    EXPECT_LE(b - a, count[column[a]] + count[column[b]]) << "pair " << a << "-" << b;
  }
  EXPECT_GT(pairs, 200u);
}

TEST(Renumber, RejectsAnOrderThatIsNotAPermutation) {
  Scene s = load_state(relaxed_state(kSmall), 1);
  const std::size_t n = s.system.particles().size();
  std::vector<std::size_t> o(n);
  std::iota(o.begin(), o.end(), std::size_t{0});
  EXPECT_THROW(renumber(s, std::vector<std::size_t>(o.begin(), o.end() - 1)), UsageError);
  o[1] = 0;
  EXPECT_THROW(renumber(s, o), UsageError);
  o[1] = n;
  EXPECT_THROW(renumber(s, o), UsageError);
}

}  // namespace
}  // namespace gs::scene
