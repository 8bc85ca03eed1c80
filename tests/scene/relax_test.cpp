// The relax protocol: the bed and slider end at rest, the floor carries their weight, the
// step comes from the measured contacts, and a lost grain is an error naming it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "fixtures.hpp"
#include "scene/loads.hpp"

namespace gs::scene {
namespace {

using testing::kSmall;
using testing::relaxed_state;

TEST(Relax, BedAndSliderAreAtRestAndTheFloorCarriesTheirWeight) {
  const Scene s = load_state(relaxed_state(kSmall));
  const auto& sys = s.system;
  const auto& p = sys.particles();
  EXPECT_EQ(s.info.stage, "relaxed");
  ASSERT_TRUE(s.info.has_slider);
  EXPECT_LT(sys.kinetic_energy() / static_cast<double>(p.size()), 1e-10);
  const auto& b = sys.body(s.info.slider_body);
  EXPECT_LT(0.5 * b.mass * (b.vx * b.vx + b.vy * b.vy), 1e-10);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GT(p.y[i], 0.0) << "grain " << i << " below the floor";
    // No grain under the slider got inside it: in the body frame (the slider may tilt),
    // centres stay below its base + groove depth.
    double dx = p.x[i] - b.x;
    dx -= sys.box().length * std::round(dx / sys.box().length);
    const double dy = p.y[i] - b.y;
    const double bx = std::cos(b.theta) * dx + std::sin(b.theta) * dy;
    const double by = -std::sin(b.theta) * dx + std::cos(b.theta) * dy;
    if (std::fabs(bx) < 0.5 * s.info.slider.length) {
      EXPECT_LT(by, s.info.slider.base_y() + s.info.slider.groove_depth()) << "grain " << i;
    }
  }
  // Tolerance 1%: the floor load is the elastic Hertz force of the floor contacts (damping
  // dropped, < 1e-3 at rest); measured agreement is ~1e-4.
  const double weight = bed_weight(sys) + s.info.slider.mass * 10.0;
  EXPECT_NEAR(floor_load(sys), weight, 0.01 * weight);
  // The slider rests on the bed: the bed pushes it up by its weight, the spring is slack.
  EXPECT_NEAR(b.contact_fy, s.info.slider.mass * 10.0, 0.01 * s.info.slider.mass * 10.0);
  EXPECT_TRUE(s.info.spring.attached);
  EXPECT_EQ(s.info.spring.force(b.x, sys.time()), s.info.spring.k * (s.info.spring.drive_x0 - b.x));
  EXPECT_LT(std::fabs(s.info.spring.force(b.x, sys.time())), 1e-3);
  // dt from the stiffest measured contact, the paper's time-scale separation holds.
  const auto& ts = s.info.timescales;
  EXPECT_EQ(ts.basis, "stiffest");
  EXPECT_DOUBLE_EQ(sys.config().dt, 0.05 / ts.omega_stiffest);
  EXPECT_GE(ts.omega_stiffest, ts.omega_median);
  EXPECT_GT(ts.omega_n / ts.sqrt_g_over_rs, 5);
  EXPECT_GT(ts.sqrt_g_over_rs / ts.c_over_rs, 100);
  EXPECT_GT(ts.damping_ratio, 0.1);
  EXPECT_LT(ts.damping_ratio, 0.5);
  EXPECT_LT(ts.overlap_max, 0.5);
}

// The paper's table with the stable damping keeps a relaxed bed at rest: a quiet second
// (spring attached, not pulled) stays below the relax threshold and nothing drifts.
TEST(Relax, ARelaxedBedStaysAtRestForAQuietSecond) {
  Scene s = load_state(relaxed_state(kSmall), 1);
  auto& sys = s.system;
  const auto x0 = sys.particles().x, y0 = sys.particles().y;
  const double n = static_cast<double>(sys.particles().size());
  const auto steps = static_cast<std::int64_t>(1.0 / sys.config().dt);
  double ke_max = 0;
  for (std::int64_t k = 0; k < steps; ++k) {
    sys.step();
    if (k % 100 == 0) ke_max = std::max(ke_max, sys.kinetic_energy() / n);
  }
  EXPECT_LT(ke_max, 1e-10);
  const auto& p = sys.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    double dx = p.x[i] - x0[i];
    dx -= sys.box().length * std::round(dx / sys.box().length);
    EXPECT_LT(std::hypot(dx, p.y[i] - y0[i]), 0.01 * p.radius[i]) << "grain " << i;
  }
}

// gs-relax's rest test includes the slider's speed (relax.hpp: the kinetic-energy test alone
// admits half the paper's drive speed).
TEST(Relax, TheRelaxedSliderMovesSlowerThanTheRestSpeed) {
  const Scene s = load_state(relaxed_state(kSmall));
  const auto& b = s.system.body(s.info.slider_body);
  const double rest = RelaxOptions{}.slider_rest_speed;
  EXPECT_EQ(rest, 1e-5);
  EXPECT_LT(std::hypot(b.vx, b.vy), rest);
}

// The speed test is live: one the slider cannot meet keeps the rest phase going until it
// gives up, naming the slider's speed; a negative or NaN limit is refused.
TEST(Relax, ASliderAboveTheRestSpeedKeepsTheRestPhaseGoing) {
  BedSpec spec;
  spec.n = kSmall.grains;
  spec.length = kSmall.length;
  spec.fill_fraction = 1.0;
  spec.threads = 1;
  RelaxOptions o;
  o.slider.length = kSmall.slider_length;
  o.slider_rest_speed = 1e-30;  // below any speed a settling slider reaches
  o.max_phase_time = 4.0;       // enough for the pour, settle and drop of this bed
  Scene s = make_bed(spec);
  try {
    relax(s, o);
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("the rest phase"), std::string::npos) << m;
    EXPECT_NE(m.find("slider speed"), std::string::npos) << m;
  }
  for (double bad : {-1e-6, std::nan("")}) {
    RelaxOptions b;
    b.slider_rest_speed = bad;
    Scene t = make_bed(spec);
    EXPECT_THROW(relax(t, b), UsageError) << bad;
  }
}

TEST(Relax, PouredBedWithoutSliderWeighsOnTheFloor) {
  BedSpec spec;
  spec.n = 40;
  spec.sizes.kind = SizeKind::mono;
  spec.length = 0.05;
  spec.fill_fraction = 0.8;
  spec.threads = 1;
  Scene s = make_bed(spec);
  RelaxOptions o;
  o.with_slider = false;
  const auto rep = relax(s, o);
  EXPECT_LT(rep.ke_per_grain, 1e-10);
  EXPECT_NEAR(floor_load(s.system), bed_weight(s.system), 0.01 * bed_weight(s.system));
}

TEST(Relax, ALostGrainIsAnErrorNamingIt) {
  BedSpec spec;
  spec.n = 30;
  spec.length = 0.05;
  spec.fill_fraction = 0.8;
  spec.threads = 1;
  Scene s = make_bed(spec);
  s.system.particles().vy[7] = -30.0;  // shot through the soft floor
  RelaxOptions o;
  o.with_slider = false;
  try {
    relax(s, o);
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("particle 7"), std::string::npos) << m;
    EXPECT_NE(m.find("step"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace gs::scene
