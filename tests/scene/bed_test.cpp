// Size distributions, random packing and the slider's outline: exact counts, no overlaps,
// determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "core/error.hpp"
#include "dem/contact_law.hpp"
#include "dem/system.hpp"
#include "scene/bed.hpp"
#include "scene/pack.hpp"
#include "scene/size_distribution.hpp"
#include "scene/slider.hpp"

namespace gs::scene {
namespace {

TEST(SizeDistribution, PaperBidisperseCountsAreExact) {
  SizeDistribution d;  // bi, R_b = 2.5 mm, 1.25, 2.5
  const auto s = species(d, 7770);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].count, 5550u);  // N_b
  EXPECT_EQ(s[0].count, 2220u);  // N_s
  EXPECT_DOUBLE_EQ(s[1].radius, 2.5e-3);
  EXPECT_DOUBLE_EQ(s[1].radius / s[0].radius, 1.25);
  EXPECT_DOUBLE_EQ(static_cast<double>(s[1].count) / static_cast<double>(s[0].count), 2.5);
  EXPECT_EQ(radii(d, 7770).size(), 7770u);
}

TEST(SizeDistribution, MonoAndPolySpecies) {
  SizeDistribution m;
  m.kind = SizeKind::mono;
  const auto r = radii(m, 10);
  EXPECT_EQ(std::set<double>(r.begin(), r.end()).size(), 1u);
  SizeDistribution p;
  p.kind = SizeKind::poly;  // R in (3.5, 5.5) mm, dR = 0.2 mm: 11 species
  const auto s = species(p, 7770);
  ASSERT_EQ(s.size(), 11u);
  std::size_t total = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s[i].radius, 3.5e-3 + 0.2e-3 * static_cast<double>(i), 1e-15);
    EXPECT_TRUE(s[i].count == 7770 / 11 || s[i].count == 7770 / 11 + 1);
    total += s[i].count;
  }
  EXPECT_EQ(total, 7770u);
  p.r_max = 3.6e-3;  // (r_max - r_min)/dr = 0.5
  EXPECT_THROW(species(p, 10), UsageError);
  EXPECT_THROW(species(SizeDistribution{}, 1), UsageError);  // a bidisperse bed of one disk
}

struct PackCase {
  const char* name;
  SizeKind kind;
  std::size_t n;
};
class Packs : public ::testing::TestWithParam<PackCase> {};

TEST_P(Packs, NoOverlapInsideRegionSeeded) {
  SizeDistribution d;
  d.kind = GetParam().kind;
  d.r_min = 2e-3;
  d.r_max = 3e-3;
  d.dr = 0.5e-3;
  PackRegion reg{0.0, 0.2, 0.0, 0.06};
  const auto a = pack_disks(radii(d, GetParam().n), reg, 7);
  ASSERT_EQ(a.x.size(), GetParam().n);
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    EXPECT_GE(a.x[i], 0.0);
    EXPECT_LT(a.x[i], 0.2);
    EXPECT_GE(a.y[i] - a.radius[i], 0.0);
    EXPECT_LE(a.y[i] + a.radius[i], 0.06);
    for (std::size_t j = 0; j < i; ++j) {
      double dx = a.x[i] - a.x[j];
      dx -= 0.2 * std::round(dx / 0.2);
      const double dy = a.y[i] - a.y[j];
      ASSERT_GE(std::sqrt(dx * dx + dy * dy), a.radius[i] + a.radius[j]) << i << " " << j;
    }
  }
  const auto b = pack_disks(radii(d, GetParam().n), reg, 7);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.radius, b.radius);
  const auto c = pack_disks(radii(d, GetParam().n), reg, 8);
  EXPECT_NE(a.x, c.x);
}

INSTANTIATE_TEST_SUITE_P(Scene, Packs,
                         ::testing::Values(PackCase{"mono", SizeKind::mono, 200},
                                           PackCase{"bi", SizeKind::bi, 300},
                                           PackCase{"poly", SizeKind::poly, 250}),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(Pack, TooDenseIsAnErrorNotADroppedDisk) {
  PackRegion reg{0.0, 0.02, 0.0, 0.01};
  EXPECT_THROW(pack_disks(std::vector<double>(100, 2.5e-3), reg, 1, 200), UsageError);
}

TEST(Slider, GrooveCountAndInertia) {
  SliderGeometry g;  // paper: 0.25 m, pitch 10 mm, full semicircles r_i = 2.5 mm
  EXPECT_EQ(g.groove_count(), 25);
  EXPECT_DOUBLE_EQ(g.groove_half_width(), 2.5e-3);
  EXPECT_DOUBLE_EQ(g.inertia(), 8.5e-2 * (0.25 * 0.25 + 0.02 * 0.02) / 12);
  g.groove_depth_ratio = 0.2;  // w = sqrt(r^2 - (0.8 r)^2) = 0.6 r
  EXPECT_NEAR(g.groove_half_width(), 1.5e-3, 1e-15);
  g.pitch = 1e-3;
  EXPECT_THROW(g.validate(), UsageError);
}

// Every point of the base outline is one element's: corners join, arcs end on the base line.
TEST(Slider, OutlineIsClosedAndArcsMeetTheBase) {
  for (double ratio : {1.0, 0.6, 0.4, 0.2}) {
    SliderGeometry g;
    g.length = 0.05;
    g.groove_depth_ratio = ratio;
    const auto el = slider_walls(g, 1, 0);
    int arcs = 0;
    for (const auto& e : el) {
      EXPECT_EQ(e.body, 0);
      EXPECT_EQ(e.material, 1);
      if (e.kind != dem::WallKind::arc) continue;
      ++arcs;
      for (double th : {e.theta_begin, e.theta_end}) {
        EXPECT_NEAR(e.y0 + e.r * std::sin(th), g.base_y(), 1e-15);  // ends on the base line
      }
      EXPECT_NEAR(e.y0 + e.r, g.base_y() + g.groove_depth(), 1e-15);  // depth h_r
    }
    EXPECT_EQ(arcs, g.groove_count());
  }
}

TEST(Bed, MakeBedIsSeededAndRecordsTheHydrostaticStep) {
  BedSpec spec;
  spec.n = 60;
  spec.length = 0.06;
  spec.fill_fraction = 1.0;
  const Scene a = make_bed(spec);
  const Scene b = make_bed(spec);
  EXPECT_EQ(a.system.particles().x, b.system.particles().x);
  EXPECT_EQ(a.system.particles().size(), 60u);
  EXPECT_GT(a.info.timescales.omega_n, 0);
  EXPECT_DOUBLE_EQ(a.system.config().dt, 0.05 / a.info.timescales.omega_n);
  EXPECT_EQ(a.system.config().law.damping_mode, dem::DampingMode::stable);
}

}  // namespace
}  // namespace gs::scene

namespace gs::scene {
namespace {
// gs-pack's friction-loss note: one line per material with the speed of dem::friction_loss_speed.
TEST(Bed, FrictionLossNoteGivesTheLawsSpeedPerMaterial) {
  BedSpec spec;
  const double r = 2e-3;
  const auto lines = describe_friction_loss(spec, r);
  ASSERT_EQ(lines.size(), 2u);
  const double m = 4.0 / 3.0 * M_PI * r * r * r * spec.density;
  char v[32];
  std::snprintf(v, sizeof v, "%.2g m/s", dem::friction_loss_speed(spec.slider, r, m, m * spec.gravity));
  EXPECT_EQ(lines[0].rfind("substrate", 0), 0u);
  EXPECT_NE(lines[0].find("rolling above"), std::string::npos);
  EXPECT_EQ(lines[1].rfind("slider", 0), 0u);
  EXPECT_NE(lines[1].find(v), std::string::npos) << lines[1];
  EXPECT_EQ(lines[1].find("rolling"), std::string::npos);  // the slider has no rolling
}
}  // namespace
}  // namespace gs::scene
