// The bow wave (scene/bow_wave.hpp): grains placed by hand around a slider, so every count and
// height is known; the same scene rotated about the slider, carried across the periodic seam
// or pulled the other way must give the same (mirrored) answer.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "scene/bow_wave.hpp"
#include "scene/slider_disks.hpp"

namespace gs::scene {
namespace {

constexpr double kBox = 0.5;
constexpr double kCx = 0.25, kCy = 0.05;  // the slider's centre
constexpr double kR = 0.002;              // every grain's radius

// Grains relative to the slider's centre in its own frame (walls slider: 0.1 m x 0.02 m, base
// at -0.01, faces at +-0.05, roof at +0.01).
const std::vector<std::pair<double, double>> kGrains = {
    {0.052, -0.007},   // against the leading face, bottom 1 mm above the base, top 5 mm
    {0.055, 0.0},      // on top of it: top 12 mm above the base
    {0.053, -0.011},   // bottom below the base: bed, not heap
    {0.10, -0.007},    // beyond the window (0.04): the surface ahead, 1st-cm bin 1, top 5 mm
    {0.15, -0.015},    // surface ahead, bin 6, top -3 mm
    {0.0, 0.012},      // on the roof (centre 22 mm above the base)
    {-0.055, -0.005},  // against the trailing face: top 7 mm
    {0.0, -0.02},      // under the slider
};

Scene make(double theta, double shift, double speed, double box = kBox) {
  Scene s{dem::System(dem::Box{0, box, -0.1, 1.0, true}, dem::SystemConfig{}), {}};
  s.info.slider.length = 0.1;
  s.info.slider.height = 0.02;
  s.info.has_slider = true;
  auto wrap = [box](double x) { return x - box * std::floor(x / box); };
  s.info.slider_body = add_slider(s.system, s.info.slider, wrap(kCx + shift), kCy, 0);
  s.system.body(s.info.slider_body).theta = theta;
  s.info.spring.speed = speed;
  const double c = std::cos(theta), sn = std::sin(theta);
  for (const auto& [bx, by] : kGrains)
    s.system.add_particle(wrap(kCx + shift + c * bx - sn * by), kCy + sn * bx + c * by, kR, 2.5e4, 0);
  return s;
}

void expect_same(const BowWave& a, const BowWave& b) {
  EXPECT_EQ(a.front_grains, b.front_grains);
  EXPECT_EQ(a.back_grains, b.back_grains);
  EXPECT_EQ(a.roof_grains, b.roof_grains);
  EXPECT_EQ(a.surface_bins, b.surface_bins);
  EXPECT_NEAR(a.front_peak, b.front_peak, 1e-14);
  EXPECT_NEAR(a.back_peak, b.back_peak, 1e-14);
  if (a.surface_bins > 0) {
    EXPECT_NEAR(a.surface_ahead, b.surface_ahead, 1e-14);
  }
  EXPECT_DOUBLE_EQ(a.window, b.window);
  EXPECT_DOUBLE_EQ(a.ahead, b.ahead);
}

TEST(BowWave, CountsTheGrainsPlacedAroundASlider) {
  const BowWave w = measure_bow_wave(make(0, 0, 1e-4));
  EXPECT_EQ(w.direction, 1);
  EXPECT_DOUBLE_EQ(w.face_height, 0.02);
  EXPECT_EQ(w.front_grains, 2u);
  EXPECT_NEAR(w.front_peak, 0.012, 1e-15);
  EXPECT_EQ(w.back_grains, 1u);
  EXPECT_NEAR(w.back_peak, 0.007, 1e-15);
  EXPECT_EQ(w.roof_grains, 1u);
  EXPECT_EQ(w.surface_bins, 2u);
  EXPECT_NEAR(w.surface_ahead, 0.5 * (0.005 - 0.003), 1e-15);
  EXPECT_DOUBLE_EQ(w.window, 0.04);
  EXPECT_DOUBLE_EQ(w.ahead, 0.10);
}

// In a 0.22 m box each face sees 0.06 m of free bed: the 0.04 m window stays, the stretch
// ahead is cut to the 0.02 m left, which holds the grain placed 0.10 m ahead (top 5 mm); the
// one placed 0.15 m ahead is now 0.07 m behind: beyond the trailing face, below the base.
TEST(BowWave, AShortBoxCutsTheStretchAhead) {
  const BowWave w = measure_bow_wave(make(0, 0, 1e-4, 0.22));
  EXPECT_DOUBLE_EQ(w.window, 0.04);
  EXPECT_NEAR(w.ahead, 0.02, 1e-15);
  EXPECT_EQ(w.front_grains, 2u);
  EXPECT_EQ(w.back_grains, 1u);
  EXPECT_EQ(w.roof_grains, 1u);
  EXPECT_EQ(w.surface_bins, 1u);
  EXPECT_NEAR(w.surface_ahead, 0.005, 1e-15);
}

TEST(BowWave, ATiltedSliderMeasuresInItsOwnFrame) {
  const BowWave flat = measure_bow_wave(make(0, 0, 1e-4));
  for (double theta : {0.3, -0.2}) expect_same(measure_bow_wave(make(theta, 0, 1e-4)), flat);
}

TEST(BowWave, TheHeapAcrossThePeriodicSeamCounts) {
  const BowWave here = measure_bow_wave(make(0, 0, 1e-4));
  // The slider's leading face at x = 0.495: its heap and the surface ahead lie across the seam.
  expect_same(measure_bow_wave(make(0, 0.195, 1e-4)), here);
  expect_same(measure_bow_wave(make(0.3, -0.24, 1e-4)), here);
}

TEST(BowWave, PulledTowardMinusXTheOtherFaceLeads) {
  const BowWave w = measure_bow_wave(make(0, 0, -1e-4));
  EXPECT_EQ(w.direction, -1);
  EXPECT_EQ(w.front_grains, 1u);  // the former trailing face's heap
  EXPECT_NEAR(w.front_peak, 0.007, 1e-15);
  EXPECT_EQ(w.back_grains, 2u);
  EXPECT_NEAR(w.back_peak, 0.012, 1e-15);
  EXPECT_EQ(w.roof_grains, 1u);
  EXPECT_EQ(w.surface_bins, 0u);  // nothing placed beyond x = -0.09
  EXPECT_TRUE(std::isnan(w.surface_ahead));
}

TEST(BowWave, RefusesASceneWithoutASliderAndBadOptions) {
  Scene bare{dem::System(dem::Box{0, kBox, -0.1, 1.0, true}, dem::SystemConfig{}), {}};
  EXPECT_THROW(measure_bow_wave(bare), InputError);
  BowWaveOptions o;
  o.bin = 0.2;  // wider than the stretch it bins
  EXPECT_THROW(measure_bow_wave(make(0, 0, 1e-4), o), UsageError);
  o = {};
  o.window = std::nan("");
  EXPECT_THROW(o.validate(), UsageError);
}

// The disk sliders' extent is their outline (lined grooves: the liners' inner envelope) or
// their disks, from the centre of mass: the base is where slider_base_depth puts it.
TEST(SliderExtent, BaseAndRoofOfEveryKind) {
  for (SliderKind kind : {SliderKind::walls, SliderKind::lined_grooves, SliderKind::disk_row}) {
    SliderGeometry g;
    g.kind = kind;
    const SliderExtent e = slider_extent(g);
    EXPECT_NEAR(e.y_min, -slider_base_depth(g), 1e-15) << to_string(kind);
    if (kind == SliderKind::disk_row) {
      EXPECT_NEAR(e.y_max - e.y_min, 2 * g.groove_radius, 1e-15);
      const SliderDisks d = slider_disks(g);
      EXPECT_NEAR(e.x_max - e.x_min, d.x.back() - d.x.front() + 2 * d.radius, 1e-15);
    } else {
      EXPECT_NEAR(e.y_max - e.y_min, g.height, 1e-15) << to_string(kind);
      EXPECT_NEAR(e.x_max - e.x_min, g.length, 1e-15) << to_string(kind);
    }
    if (kind == SliderKind::lined_grooves) {
      // Every liner lies inside the envelope by its radius.
      const SliderDisks d = slider_disks(g);
      for (std::size_t k = 0; k < d.x.size(); ++k) {
        EXPECT_GE(d.x[k] - d.radius, e.x_min - 1e-12);
        EXPECT_LE(d.x[k] + d.radius, e.x_max + 1e-12);
        EXPECT_GE(d.y[k] - d.radius, e.y_min - 1e-12);
        EXPECT_LE(d.y[k] + d.radius, e.y_max + 1e-12);
      }
    }
  }
}

}  // namespace
}  // namespace gs::scene
