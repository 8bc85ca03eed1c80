// The rough floor (gs-pack floor = "frozen-grains", lib/scene/bed.hpp): one row of frozen
// grains drawn from the bed's size distribution. It closes across the periodic box, its flag
// round-trips through granseis.state v2 (and a v1 file reads as all mobile), a bed poured on
// it rests with the frozen grains carrying its weight, no frozen grain moves by a bit through
// pack -> relax -> shear, and it holds the bottom layer better than the flat wall does.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "../io/test_dir.hpp"
#include "core/error.hpp"
#include "fixtures.hpp"
#include "io/hdf5.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "scene/loads.hpp"
#include "scene/shear.hpp"

namespace gs::scene {
namespace {

using testing::kMedium;
using testing::kSmall;
using testing::relaxed_state;

// kMedium's bed (240 grains, 12 cm box, 6 cm slider) on the rough floor.
BedSpec rough_spec(std::uint64_t seed = 1) {
  BedSpec spec;
  spec.n = kMedium.grains;
  spec.length = kMedium.length;
  spec.fill_fraction = 1.0;
  spec.seed = seed;
  spec.threads = 1;
  spec.floor = "frozen-grains";
  return spec;
}

const Scene& rough_packed() {
  static const Scene s = make_bed(rough_spec());
  return s;
}

// Relaxed once per test process (~3 s), like fixtures.hpp's.
const std::string& rough_relaxed() {
  static const std::string path = [] {
    Scene s = make_bed(rough_spec());
    RelaxOptions o;
    o.slider.length = kMedium.slider_length;
    relax(s, o);
    const std::string p = testing::fixture_dir() + "/relaxed-rough-" + std::to_string(kMedium.grains) + ".h5";
    save_state(p, s, io::Provenance::begin("test", 0, nullptr));
    return p;
  }();
  return path;
}

std::vector<std::size_t> frozen_indices(const dem::Particles& p) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.frozen[i]) out.push_back(i);
  return out;
}

double min_image(double dx, double length) { return dx - length * std::round(dx / length); }

TEST(RoughFloor, TheRowClosesAcrossTheBoxBelowTheBed) {
  const Scene& s = rough_packed();
  const auto& p = s.system.particles();
  const auto fz = frozen_indices(p);
  const std::size_t m = fz.size();
  const double L = s.system.box().length;
  ASSERT_GE(m, 20u);
  EXPECT_EQ(p.size(), kMedium.grains + m);
  EXPECT_EQ(s.info.n, kMedium.grains);  // N counts the bed only
  EXPECT_EQ(s.info.floor, "frozen-grains");
  EXPECT_EQ(mobile_count(p), kMedium.grains);
  // Radii from the bed's distribution (bi: 2.5 and 2 mm, both present), centres at R_max.
  std::set<double> species;
  double r_max = 0, diameters = 0;
  for (std::size_t i : fz) species.insert(p.radius[i]), r_max = std::max(r_max, p.radius[i]), diameters += 2 * p.radius[i];
  EXPECT_EQ(species, (std::set<double>{2.0e-3, 2.5e-3}));
  for (std::size_t i : fz) EXPECT_EQ(p.y[i], r_max);
  // Touching: equal gaps between neighbours (the last pair across the seam), smaller than
  // 2 R_max / m; one more grain of the distribution would not fit.
  const double gap = (L - diameters) / static_cast<double>(m);
  EXPECT_GE(gap, 0.0);
  EXPECT_LT(gap, 2 * r_max / static_cast<double>(m));
  std::vector<std::size_t> along(fz);  // by x (the grains may have been renumbered)
  std::sort(along.begin(), along.end(), [&](std::size_t i, std::size_t j) { return p.x[i] < p.x[j]; });
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = along[k], j = along[(k + 1) % m];
    double dx = p.x[j] - p.x[i];
    if (k + 1 == m) dx += L;
    EXPECT_NEAR(dx - p.radius[i] - p.radius[j], gap, 1e-12) << "pair " << k;
    EXPECT_GE(p.x[i], 0.0);
    EXPECT_LT(p.x[i], L);
  }
  EXPECT_EQ(floor_radii(rough_spec().sizes, L).size(), m);
  // Every bed grain lies wholly above the row's top.
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.frozen[i]) {
      EXPECT_GE(p.y[i] - p.radius[i], 2 * r_max) << "grain " << i;
    }
  }
  // Wall 0 stays below as the safety net.
  ASSERT_GE(s.system.walls().size(), 1u);
  EXPECT_EQ(s.system.walls().elements[0].kind, dem::WallKind::line);
  // Seeded: same seed same bits, another seed another order.
  const Scene again = make_bed(rough_spec());
  EXPECT_EQ(again.system.particles().x, p.x);
  EXPECT_EQ(again.system.particles().radius, p.radius);
  const Scene other = make_bed(rough_spec(2));
  const auto row_radii = [](const dem::Particles& q) {  // the row's radii along x
    std::vector<std::pair<double, double>> xr;
    for (std::size_t i = 0; i < q.size(); ++i)
      if (q.frozen[i]) xr.emplace_back(q.x[i], q.radius[i]);
    std::sort(xr.begin(), xr.end());
    std::vector<double> r;
    for (const auto& v : xr) r.push_back(v.second);
    return r;
  };
  EXPECT_NE(row_radii(p), row_radii(other.system.particles()));
  EXPECT_EQ(row_radii(other.system.particles()).size(), m);
}

TEST(RoughFloor, UnknownFloorIsAUsageError) {
  BedSpec spec = rough_spec();
  spec.floor = "rough";
  try {
    make_bed(spec);
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("floor 'rough'"), std::string::npos) << e.what();
  }
  spec.floor = "frozen-grains";
  spec.length = 3e-3;  // shorter than two grains
  spec.n = 1;
  EXPECT_THROW(make_bed(spec), UsageError);
}

class RoughFloorFile : public ScratchDir {
 protected:
  // What a granseis.state v1 writer wrote: every dataset of today but /particles/frozen.
  void save_without_frozen(const std::string& path, const Scene& s, int version) {
    io::write_output(path, {io::kStateSchema.name, version}, io::Provenance::begin("test", 0, nullptr),
                     [&](io::File& f) {
                       write_state(f, s);
                       ASSERT_GE(H5Ldelete(f.id(), "/particles/frozen", H5P_DEFAULT), 0);
                     });
  }
};

TEST_F(RoughFloorFile, TheFrozenFlagRoundTripsThroughTheStateFile) {
  EXPECT_GE(io::kStateSchema.version, 2);
  for (const std::string& in : {std::string(), rough_relaxed()}) {
    const Scene a = in.empty() ? make_bed(rough_spec()) : load_state(in);
    save_state(path("a.h5"), a, io::Provenance::begin("test", 0, nullptr));
    const Scene b = load_state(path("a.h5"));
    EXPECT_EQ(b.system.particles().frozen, a.system.particles().frozen);
    EXPECT_EQ(b.system.particles().x, a.system.particles().x);
    EXPECT_EQ(b.system.particles().y, a.system.particles().y);
    EXPECT_EQ(b.system.particles().fy, a.system.particles().fy);
    EXPECT_EQ(b.info.floor, "frozen-grains");
    EXPECT_EQ(frozen_count(b.system.particles()), frozen_count(rough_packed().system.particles()));
    const auto f = io::File::open(path("a.h5"), io::Mode::read);
    EXPECT_GE(f.attr_int("/", "schema_version"), 2);  // frozen since v2
    EXPECT_EQ(f.unit("/particles/frozen"), "1");
    EXPECT_EQ(f.read_uint8("/particles/frozen"), a.system.particles().frozen);
  }
}

// docs/schemas.md: a v1 file (written before /particles/frozen existed) loads with every
// disk mobile, otherwise bit-identical; a v2 file without it, or with a value other than 0
// and 1, is refused naming the dataset.
TEST_F(RoughFloorFile, AVersionOneFileLoadsWithEveryGrainMobile) {
  const Scene a = load_state(relaxed_state(kSmall));
  save_without_frozen(path("v1.h5"), a, 1);
  const Scene b = load_state(path("v1.h5"));
  EXPECT_EQ(b.system.particles().frozen, std::vector<std::uint8_t>(a.system.particles().size(), 0));
  EXPECT_EQ(b.system.particles().x, a.system.particles().x);
  EXPECT_EQ(b.system.particles().fy, a.system.particles().fy);
  // And it steps exactly as the v2 file of the same state.
  Scene c = load_state(path("v1.h5"), 1);
  Scene d = load_state(relaxed_state(kSmall), 1);
  c.system.run(50);
  d.system.run(50);
  EXPECT_EQ(c.system.particles().x, d.system.particles().x);
  EXPECT_EQ(c.system.particles().vy, d.system.particles().vy);
}

TEST_F(RoughFloorFile, AVersionTwoFileWithoutOrWithABadFlagIsRefused) {
  const Scene a = load_state(rough_relaxed());
  save_without_frozen(path("v2.h5"), a, 2);
  try {
    load_state(path("v2.h5"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path("v2.h5") + ": /particles/frozen is missing (required in granseis.state v2)");
  }
  Scene bad = load_state(rough_relaxed());
  bad.system.particles().frozen[3] = 2;
  save_state(path("bad.h5"), bad, io::Provenance::begin("test", 0, nullptr));
  try {
    load_state(path("bad.h5"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/particles/frozen[3] is 2"), std::string::npos) << e.what();
  }
  // A moving frozen grain is an invalid state, not a silent thaw.
  Scene moving = load_state(rough_relaxed());
  moving.system.particles().vx[frozen_indices(moving.system.particles()).front()] = 1e-3;
  save_state(path("moving.h5"), moving, io::Provenance::begin("test", 0, nullptr));
  try {
    load_state(path("moving.h5"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frozen but moving"), std::string::npos) << e.what();
  }
}

// Tolerance 1%, as for the flat floor (relax_test): at rest the damping forces are < 1e-3 of
// the elastic ones; measured agreement ~1e-6 here (the frozen part is the DEM's force sum).
TEST(RoughFloor, APouredBedRestsOnTheFrozenRowWhichCarriesItsWeight) {
  const Scene s = load_state(rough_relaxed());
  const auto& sys = s.system;
  const auto& p = sys.particles();
  ASSERT_TRUE(s.info.has_slider);
  EXPECT_EQ(s.info.stage, "relaxed");
  EXPECT_LT(sys.kinetic_energy() / static_cast<double>(mobile_count(p)), 1e-10);
  const double slider_weight = s.info.slider.mass * 10.0;
  double mobile_weight = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.frozen[i]) mobile_weight += p.mass[i] * 10.0;
  EXPECT_DOUBLE_EQ(bed_weight(sys), mobile_weight);  // frozen grains weigh nothing
  const double weight = mobile_weight + slider_weight;
  const double wall = sys.wall_reaction(0).fy;  // the safety net
  EXPECT_NEAR(floor_load(sys), weight, 0.01 * weight);
  EXPECT_NEAR(frozen_load(sys) - wall, weight, 0.01 * weight);
  EXPECT_EQ(wall, 0.0);  // nothing got through the row
  EXPECT_GT(frozen_load(sys), 0.99 * weight);
  // The load is spread over the row: most frozen grains carry some of it.
  std::size_t loaded = 0;
  for (std::size_t i : frozen_indices(p)) loaded += p.fy[i] < 0;
  EXPECT_GT(loaded, frozen_count(p) / 2);
  // Every bed grain is above the row's centre line; the slider rests on the bed.
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.frozen[i]) {
      EXPECT_GT(p.y[i], 2.5e-3) << "grain " << i;
    }
  }
  const auto& b = sys.body(s.info.slider_body);
  EXPECT_NEAR(b.contact_fy, slider_weight, 0.01 * slider_weight);
  // The measured step counts the frozen-row contacts as floor contacts.
  EXPECT_GT(s.info.timescales.omega_stiffest, 0.0);
  EXPECT_DOUBLE_EQ(sys.config().dt, 0.05 / s.info.timescales.omega_stiffest);
}

class RoughFloorShear : public ScratchDir {};

TEST_F(RoughFloorShear, NoFrozenGrainMovesThroughPackRelaxAndShear) {
  // Frozen grains by id (the scene tools may renumber the grains; ids follow them).
  const auto frozen_by_id = [](const dem::Particles& p) {
    std::map<std::int64_t, std::array<double, 5>> out;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.frozen[i]) out[p.id[i]] = {p.x[i], p.y[i], p.vx[i], p.vy[i], p.omega[i]};
    return out;
  };
  const auto packed = frozen_by_id(rough_packed().system.particles());
  ASSERT_FALSE(packed.empty());
  Scene s = load_state(rough_relaxed(), 1);
  ShearOptions o;
  o.speed = 0.1;  // fast: the bed is stirred hard
  o.duration = 4000 * s.system.config().dt;
  o.sample_every = 50;
  o.checkpoint_every_s = 0;
  o.checkpoint_every_steps = 1500;
  o.progress_every_s = 0;
  o.out = path("s.h5");
  o.state_out = path("end.h5");
  run_shear(s, o, io::Provenance::begin("test", 0, nullptr));
  const Scene relaxed = load_state(rough_relaxed());
  const Scene end = load_state(path("end.h5"));
  for (const Scene* x : {&relaxed, &end}) {
    const auto now = frozen_by_id(x->system.particles());
    ASSERT_EQ(now.size(), packed.size());
    for (const auto& [id, v] : packed) {
      ASSERT_EQ(now.count(id), 1u) << "frozen grain id " << id;
      const auto& w = now.at(id);
      EXPECT_EQ(w[0], v[0]) << "x of frozen grain id " << id;  // bit-exact
      EXPECT_EQ(w[1], v[1]) << "y of frozen grain id " << id;
      EXPECT_EQ(w[2], 0.0);
      EXPECT_EQ(w[3], 0.0);
      EXPECT_EQ(w[4], 0.0);
    }
  }
  // The bed did move, and the series counts the bed's grains, the row apart.
  double moved = 0;
  const auto& pe = end.system.particles();
  const auto& pr = relaxed.system.particles();
  ASSERT_EQ(pe.id, pr.id);  // gs-shear does not renumber
  for (std::size_t i = 0; i < pe.size(); ++i)
    moved = std::max(moved, std::fabs(min_image(pe.x[i] - pr.x[i], kMedium.length)));
  EXPECT_GT(moved, 1e-4);
  const auto f = io::File::open(path("s.h5"), io::Mode::read);
  EXPECT_EQ(f.attr_int("/series", "grains"), static_cast<std::int64_t>(kMedium.grains));
  EXPECT_EQ(f.attr_int("/series", "frozen_grains"), static_cast<std::int64_t>(packed.size()));
}

// Mean horizontal displacement of the bed's bottom layer (the grains touching the floor at
// the start: the wall, or a frozen grain) during a fast pull: 0.1 m/s (the fast side of the
// transition, shear_test) for 0.3 s, the spring's end moving 3 cm.
double bottom_layer_slip(const std::string& state, double speed, double duration, std::size_t* layer) {
  Scene s = load_state(state, 1);
  auto& sys = s.system;
  const auto& p = sys.particles();
  std::set<std::size_t> bottom;
  for (const auto& c : sys.contact_history()) {
    const auto a = static_cast<std::size_t>(c.a);
    if (c.kind == 1 && c.b == 0) bottom.insert(a);  // wall 0, the floor
    if (c.kind == 0) {
      const auto b = static_cast<std::size_t>(c.b);
      if (p.frozen[a] && !p.frozen[b]) bottom.insert(b);
      if (p.frozen[b] && !p.frozen[a]) bottom.insert(a);
    }
  }
  const auto x0 = p.x;
  s.info.spring = start_pulling(sys, s.info.spring, speed);
  sys.run(static_cast<std::int64_t>(duration / sys.config().dt));
  double sum = 0;
  for (std::size_t i : bottom) sum += min_image(p.x[i] - x0[i], sys.box().length);
  *layer = bottom.size();
  return sum / static_cast<double>(bottom.size());
}

TEST(RoughFloor, HoldsTheBottomLayerBetterThanTheFlatWall) {
  std::size_t n_flat = 0, n_rough = 0;
  const double flat = bottom_layer_slip(relaxed_state(kMedium), 0.1, 0.3, &n_flat);
  const double rough = bottom_layer_slip(rough_relaxed(), 0.1, 0.3, &n_rough);
  EXPECT_GT(n_flat, 15u);
  EXPECT_GT(n_rough, 15u);
  // Measured: flat 2.7 mm (about one radius: the soft tangential spring, k_t = 10 N/m, lets
  // a bottom grain shift by F_t/k_t on the wall before it even slides), rough 0.28 mm (the row's
  // dimples hold it through the stiff Hertz normal forces). Asserted with a factor 2 margin.
  EXPECT_GT(flat, 0.0);  // dragged along the pull
  EXPECT_LT(std::fabs(rough), 0.5 * flat) << "bottom layer slip: flat " << flat << " m (" << n_flat
                                          << " grains), rough " << rough << " m (" << n_rough << " grains)";
}

}  // namespace
}  // namespace gs::scene
