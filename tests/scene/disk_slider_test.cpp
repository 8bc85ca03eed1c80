// The disk sliders (scene/slider_disks.hpp): their geometry against the analytic construction,
// the inside check, a bit-identical resume, and the fast case on a reduced bed.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>

#include "../io/test_dir.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "fixtures.hpp"
#include "io/hdf5.hpp"
#include "io/schemas.hpp"
#include "scene/loads.hpp"
#include "scene/shear.hpp"
#include "io/output.hpp"
#include "scene/slider_disks.hpp"
#include "scene/state_file.hpp"

namespace gs::scene {
namespace {

using testing::kMedium;
using testing::kSmall;
using testing::read_series;
using testing::relaxed_state;

SliderGeometry row(double depth_ratio) {
  SliderGeometry g;
  g.kind = SliderKind::disk_row;
  g.groove_depth_ratio = depth_ratio;
  return g;
}

// Two neighbouring row disks of radius r_i, centres s apart, intersect sqrt(r_i^2 - s^2/4)
// below the row's centre line; the valley between them reaches from the bottom line -r_i up
// to there: depth r_i - sqrt(r_i^2 - s^2/4), which must be h_r.
TEST(DiskRow, ValleyDepthIsTheGrooveDepth) {
  for (double ratio : {1.0, 0.6, 0.4, 0.2}) {
    const SliderGeometry g = row(ratio);
    const SliderDisks d = slider_disks(g);
    ASSERT_GE(d.x.size(), 2u);
    const double s = d.x[1] - d.x[0], r = d.radius;
    EXPECT_DOUBLE_EQ(r, g.groove_radius);
    // The intersection (s/2, -(r_i - h_r)) lies on both disks: (r_i - h_r)^2 + s^2/4 = r_i^2
    // (squared, so that the touching case h_r = r_i is not lost to cancellation).
    const double h = ratio * r;
    // (s from two centres ~0.1 m from the origin: a few ulps of 0.1 m, 1e-12 relative.)
    EXPECT_NEAR((r - h) * (r - h) + 0.25 * s * s, r * r, 1e-12 * r * r) << "h_r/r_i " << ratio;
    for (std::size_t k = 1; k < d.x.size(); ++k) EXPECT_NEAR(d.x[k] - d.x[k - 1], s, 1e-15 * g.length);
    EXPECT_LE((d.x.size() - 1) * s + 2 * r, g.length + 1e-12);  // fits the slider's length
    EXPECT_GT(static_cast<double>(d.x.size()) * s + 2 * r, g.length);  // and no further disk does
    EXPECT_NEAR(d.x.front() + d.x.back(), 0.0, 1e-15);           // centred on its mass centre
    EXPECT_DOUBLE_EQ(slider_base_depth(g), r);
  }
  // Touching disks: valleys as deep as the disks' radius, spacing 2 r_i.
  EXPECT_NEAR(disk_row_spacing(row(1.0)), 2 * row(1.0).groove_radius, 1e-18);
}

// The liners' inner envelope is the wall slider's outline: every liner lies r_p inside it — on
// a groove's circle of radius r_i + r_p, on the base line y_b + r_p, on an end cap
// |x| = L/2 - r_p or on the roof y_t - r_p — none inside a groove's contact circle; no two
// consecutive liners further apart than liner_spacing; centre of mass at the origin.
TEST(LinedGrooves, LinersLineTheOutline) {
  for (double pitch : {6e-3, 1e-2}) {
    SliderGeometry g;
    g.kind = SliderKind::lined_grooves;
    g.pitch = pitch;
    const SliderDisks d = slider_disks(g);
    const double rp = g.liner_radius, ri = g.groove_radius, half = 0.5 * g.length;
    const double yc = g.base_y() + g.groove_depth() - ri;  // outline frame
    const int n = g.groove_count();
    std::size_t on_grooves = 0;
    double sx = 0, sy = 0;
    for (std::size_t k = 0; k < d.x.size(); ++k) {
      sx += d.x[k];
      sy += d.y[k];
      const double ox = d.x[k] + d.com_x, oy = d.y[k] + d.com_y;
      const long q = std::clamp(std::lround(ox / pitch + 0.5 * (n - 1)), 0L, static_cast<long>(n - 1));
      const double rg = std::hypot(ox - (q - 0.5 * (n - 1)) * pitch, oy - yc);
      EXPECT_GE(rg, ri + rp - 1e-12) << "liner " << k;
      const bool groove = std::fabs(rg - (ri + rp)) < 1e-12;
      on_grooves += groove;
      const bool base = std::fabs(oy - (g.base_y() + rp)) < 1e-12;
      const bool cap = std::fabs(std::fabs(ox) - (half - rp)) < 1e-12;
      const bool roof = std::fabs(oy - (0.5 * g.height - rp)) < 1e-12;
      EXPECT_TRUE(groove || base || cap || roof) << "liner " << k << " at " << ox << ", " << oy;
      const std::size_t next = (k + 1) % d.x.size();
      EXPECT_LE(std::hypot(d.x[next] - d.x[k], d.y[next] - d.y[k]), g.liner_spacing + 1e-12);
    }
    EXPECT_GT(on_grooves, static_cast<std::size_t>(5 * n));  // every groove lined
    EXPECT_NEAR(sx, 0.0, 1e-15 * d.x.size());
    EXPECT_NEAR(sy, 0.0, 1e-15 * d.x.size());
    // About 1 000 disks, like the LAMMPS set-up of the issue (995 with 6 mm grooves).
    EXPECT_GT(d.x.size(), 800u);
    EXPECT_LT(d.x.size(), 1300u);
  }
}

TEST(LinedGrooves, RefusesALiningThatDoesNotFit) {
  SliderGeometry g;
  g.kind = SliderKind::lined_grooves;
  g.pitch = 5.5e-3;  // the grooves' linings (half width 2.96 mm) would overlap
  EXPECT_THROW(slider_disks(g), UsageError);
  g.pitch = 0.01;
  g.liner_spacing = 3 * g.liner_radius;  // gaps between liners
  EXPECT_THROW(g.validate(), UsageError);
}

TEST(SliderSolid, ContainsTheBodyNotItsGroovesOrOutside) {
  SliderGeometry w;  // the wall outline: rectangle 0.25 x 0.02, grooves r_i = 2.5 mm at y_b
  const SliderSolid solid(w);
  EXPECT_TRUE(solid.contains(0.0, 0.0));
  EXPECT_TRUE(solid.contains(0.12, 0.009));
  EXPECT_FALSE(solid.contains(0.0, 0.011));                // above the roof
  EXPECT_FALSE(solid.contains(0.126, 0.0));                // beyond the end
  EXPECT_FALSE(solid.contains(0.0, w.base_y() - 1e-4));    // under the base
  const double xg = (0.5 * (w.groove_count() - 1) - 3) * w.pitch * -1;  // a groove's centre
  EXPECT_FALSE(solid.contains(xg, w.base_y() + 1e-3));    // in the groove
  EXPECT_TRUE(solid.contains(xg + 0.5 * w.pitch, w.base_y() + 1e-3));  // the land beside it
  const SliderGeometry r = row(0.6);
  const SliderSolid rs(r);
  EXPECT_TRUE(rs.contains(0.0 + slider_disks(r).x[3], 0.9 * r.groove_radius));
  EXPECT_FALSE(rs.contains(0.0, 1.01 * r.groove_radius));
}

ShearOptions short_pull(const std::string& out, double dt, int steps) {
  ShearOptions o;
  o.speed = 5e-3;
  o.duration = steps * dt;
  o.sample_every = 7;
  o.chunk_rows = 16;
  o.checkpoint_every_s = 0;
  o.progress_every_s = 0;
  o.out = out + ".h5";
  o.state_out = out + ".state.h5";
  return o;
}

// A grain inside the slider is an error naming it. The outline kinds have an inside a grain
// can sit in untouched (a disk row's only inside is its disks: SliderSolid above).
class InsideCheck : public ScratchDir, public ::testing::WithParamInterface<SliderKind> {};

TEST_P(InsideCheck, AGrainInsideTheSliderStopsTheRun) {
  Scene s = load_state(relaxed_state(kSmall, 1, GetParam()), 1);
  const dem::RigidBody& b = s.system.body(s.info.slider_body);
  dem::Particles& p = s.system.particles();
  std::size_t grain = 0;
  while (!p.free(grain)) ++grain;
  p.x[grain] = b.x;  // the mass centre: inside, out of reach of every wall and liner
  p.y[grain] = b.y;
  p.vx[grain] = p.vy[grain] = p.omega[grain] = 0;
  s.system.setup();
  try {
    run_shear(s, short_pull(path("in"), s.system.config().dt, 300),
              io::Provenance::begin("test", 0, nullptr));
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("inside the slider"), std::string::npos) << m;
    EXPECT_NE(m.find("grain " + std::to_string(p.id[grain]) + " "), std::string::npos) << m;
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, InsideCheck,
                         ::testing::Values(SliderKind::walls, SliderKind::lined_grooves));


class DiskSlider : public ScratchDir, public ::testing::WithParamInterface<SliderKind> {};

// Interrupted mid-run and resumed on another thread count: the same bits as one run.
TEST_P(DiskSlider, InterruptedAndResumedRunIsBitIdentical) {
  const io::Provenance prov = io::Provenance::begin("test", 0, nullptr);
  const std::string relaxed = relaxed_state(kSmall, 1, GetParam());
  const double dt = load_state(relaxed).system.config().dt;
  {
    Scene s = load_state(relaxed, 1);
    ASSERT_EQ(run_shear(s, short_pull(path("ref"), dt, 3000), prov).status, ShearStatus::finished);
  }
  ShearOptions o = short_pull(path("int"), dt, 3000);
  Scene s = load_state(relaxed, 1);
  const auto first = run_shear(s, o, prov, [](const ShearProgress& p) {
    if (p.run_step % 1000 > 900) request_interrupt();
  });
  clear_interrupt();
  ASSERT_EQ(first.status, ShearStatus::interrupted);
  o.resume = true;
  ASSERT_EQ(resume_shear(o, prov, 2).result.status, ShearStatus::finished);
  EXPECT_EQ(read_series(path("ref.h5")), read_series(o.out));
  const Scene a = load_state(path("ref.state.h5")), b = load_state(o.state_out);
  EXPECT_EQ(a.system.particles().x, b.system.particles().x);
  EXPECT_EQ(a.system.particles().vy, b.system.particles().vy);
  EXPECT_EQ(a.system.particles().fx, b.system.particles().fx);
  EXPECT_EQ(a.system.particles().body, b.system.particles().body);
  EXPECT_EQ(a.system.body(0).x, b.system.body(0).x);
  EXPECT_EQ(a.system.body(0).theta, b.system.body(0).theta);
  EXPECT_EQ(a.info.slider.kind, GetParam());
}

// The fast case on a reduced bed: pulled at 1 m/s for 1 s (8 box lengths), the disk slider
// slides with the drive (the paper's stable sliding) in the bed, without reaching the floor,
// climbing out or tipping, and no grain gets inside it (the run checks).
TEST_P(DiskSlider, FastPullSlidesOnTheBed) {
  const io::Provenance prov = io::Provenance::begin("test", 0, nullptr);
  // Grains jammed under the front reach just over 0.5 R at 1 m/s (configs/paper-fast sets 0.9
  // for the same reason): the abort threshold only, no trajectory changes below it.
  StateOverrides abort_at;
  abort_at.max_overlap = 0.9;
  Scene s = load_state(relaxed_state(kMedium, 1, GetParam()), 1, abort_at);
  const double y0 = s.system.body(s.info.slider_body).y;
  const double depth = slider_base_depth(s.info.slider);
  ShearOptions o;
  o.speed = 1.0;
  o.duration = 1.0;
  o.sample_every = 10;
  o.checkpoint_every_s = 0;
  o.progress_every_s = 0;
  o.out = path("fast.h5");
  o.state_out = path("fast.state.h5");
  ASSERT_EQ(run_shear(s, o, prov).status, ShearStatus::finished);
  const auto c = read_series(o.out);
  const auto& y = c[3];
  const auto& vx = c[4];
  double mean = 0;
  const std::size_t from = vx.size() / 2;
  for (std::size_t k = from; k < vx.size(); ++k) mean += vx[k];
  mean /= static_cast<double>(vx.size() - from);
  RecordProperty("mean_v_over_c", std::to_string(mean));
  EXPECT_NEAR(mean, 1.0, 0.1) << "mean v/c over the second half";
  const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
  const auto [tlo, thi] = std::minmax_element(c[6].begin(), c[6].end());
  RecordProperty("sink_mm", std::to_string(1e3 * (y0 - *lo)));
  RecordProperty("rise_mm", std::to_string(1e3 * (*hi - y0)));
  RecordProperty("max_tilt_rad", std::to_string(std::max(-*tlo, *thi)));
  // It ploughs (LAMMPS's disk slider does too, tens of mm on the full bed) but keeps at least
  // two grain diameters of bed under its base, does not climb out of it, and does not tip.
  EXPECT_GT(*lo - depth, 4 * 2.5e-3) << "reached the floor";
  EXPECT_LT(*hi, y0 + 0.02) << "climbed out of the bed";
  // Measured 0.19 (lined), 0.30 (row); a slider that tips over turns through radians (the
  // scaled scene's short slider at 1 m/s rolls tens of them, docs/compare-lammps.md).
  EXPECT_LT(std::max(-*tlo, *thi), 0.5) << "tipped over";
}

// At rest the floor carries the bed and the slider once: the members' weight acts only
// through their body (a member that felt gravity too would add its share twice), and their
// contacts pass the body's weight on to the grains.
TEST_P(DiskSlider, FloorCarriesBedAndSliderAtRest) {
  const Scene s = load_state(relaxed_state(kSmall, 1, GetParam()));
  const double weight = bed_weight(s.system) + s.info.slider.mass * 10.0;
  EXPECT_NEAR(floor_load(s.system), weight, 0.01 * weight);
  EXPECT_NEAR(s.system.body(s.info.slider_body).contact_fy, s.info.slider.mass * 10.0,
              0.02 * s.info.slider.mass * 10.0);
  EXPECT_EQ(mobile_count(s.system.particles()), kSmall.grains);
}

INSTANTIATE_TEST_SUITE_P(Kinds, DiskSlider,
                         ::testing::Values(SliderKind::lined_grooves, SliderKind::disk_row),
                         [](const auto& i) { return std::string(i.param == SliderKind::disk_row ? "disk_row" : "lined_grooves"); });

class StateV3 : public ScratchDir {
 protected:
  // The state written as an older version: without what that version lacks.
  void save_as(const std::string& file, const Scene& s, int version, std::vector<std::string> drop) {
    io::write_output(file, {io::kStateSchema.name, version}, io::Provenance::begin("test", 0, nullptr),
                     [&](io::File& f) {
                       write_state(f, s);
                       for (const auto& d : drop) ASSERT_GE(H5Ldelete(f.id(), d.c_str(), H5P_DEFAULT), 0) << d;
                       if (version < 3) {
                         for (const char* a : {"kind", "liner_radius", "liner_spacing"})
                           ASSERT_GE(H5Adelete_by_name(f.id(), "/slider", a, H5P_DEFAULT), 0) << a;
                       }
                     });
  }
};

// A v2 file (before disk sliders) has no members and the wall slider, and steps exactly as
// the v3 file of the same state.
TEST_F(StateV3, AVersionTwoFileHasNoMembersAndTheWallSlider) {
  const Scene a = load_state(relaxed_state(kSmall));
  save_as(path("v2.h5"), a, 2, {"/particles/body", "/particles/body_x", "/particles/body_y"});
  Scene b = load_state(path("v2.h5"), 1);
  EXPECT_EQ(b.system.particles().body, std::vector<std::int32_t>(a.system.particles().size(), -1));
  EXPECT_EQ(b.info.slider.kind, SliderKind::walls);
  Scene c = load_state(relaxed_state(kSmall), 1);
  b.system.run(50);
  c.system.run(50);
  EXPECT_EQ(b.system.particles().x, c.system.particles().x);
  EXPECT_EQ(b.system.body(0).vy, c.system.body(0).vy);
}

TEST_F(StateV3, AVersionThreeFileWithoutMembershipIsRefused) {
  const Scene a = load_state(relaxed_state(kSmall, 1, SliderKind::disk_row));
  save_as(path("v3.h5"), a, 3, {"/particles/body"});
  try {
    load_state(path("v3.h5"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path("v3.h5") + ": /particles/body is missing (required in granseis.state v3)");
  }
}

}  // namespace
}  // namespace gs::scene
