// granseis.state: write/read round trip is bit-exact, and stepping a reloaded state gives the
// same bits as never having stopped (any thread count).
#include <gtest/gtest.h>

#include "../io/test_dir.hpp"
#include "fixtures.hpp"
#include "io/hdf5.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "core/error.hpp"

namespace gs::scene {
namespace {

using testing::kSmall;
using testing::relaxed_state;

void expect_same_bits(const dem::System& a, const dem::System& b) {
  const auto& p = a.particles();
  const auto& q = b.particles();
  EXPECT_EQ(p.x, q.x);
  EXPECT_EQ(p.y, q.y);
  EXPECT_EQ(p.vx, q.vx);
  EXPECT_EQ(p.vy, q.vy);
  EXPECT_EQ(p.omega, q.omega);
  EXPECT_EQ(p.fx, q.fx);
  EXPECT_EQ(p.fy, q.fy);
  EXPECT_EQ(p.torque, q.torque);
  EXPECT_EQ(p.radius, q.radius);
  EXPECT_EQ(p.mass, q.mass);
  EXPECT_EQ(p.inertia, q.inertia);
  EXPECT_EQ(p.type, q.type);
  EXPECT_EQ(p.id, q.id);
  ASSERT_EQ(a.body_count(), b.body_count());
  for (std::size_t k = 0; k < a.body_count(); ++k) {
    const auto& u = a.body(static_cast<int>(k));
    const auto& v = b.body(static_cast<int>(k));
    EXPECT_EQ(u.x, v.x);
    EXPECT_EQ(u.y, v.y);
    EXPECT_EQ(u.theta, v.theta);
    EXPECT_EQ(u.vx, v.vx);
    EXPECT_EQ(u.vy, v.vy);
    EXPECT_EQ(u.omega, v.omega);
    EXPECT_EQ(u.fx, v.fx);
    EXPECT_EQ(u.fy, v.fy);
    EXPECT_EQ(u.torque, v.torque);
  }
  const auto h = a.contact_history(), g = b.contact_history();
  ASSERT_EQ(h.size(), g.size());
  for (std::size_t k = 0; k < h.size(); ++k) {
    EXPECT_EQ(h[k].kind, g[k].kind);
    EXPECT_EQ(h[k].a, g[k].a);
    EXPECT_EQ(h[k].b, g[k].b);
    EXPECT_EQ(h[k].history.xt, g[k].history.xt);
    EXPECT_EQ(h[k].history.yt, g[k].history.yt);
    EXPECT_EQ(h[k].history.xr, g[k].history.xr);
    EXPECT_EQ(h[k].history.yr, g[k].history.yr);
  }
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.step_count(), b.step_count());
  EXPECT_EQ(a.config().dt, b.config().dt);
}

class StateFile : public ScratchDir {};

TEST_F(StateFile, RoundTripIsBitExact) {
  const Scene a = load_state(relaxed_state(kSmall));
  save_state(path("b.h5"), a, io::Provenance::begin("test", 0, nullptr));
  const Scene b = load_state(path("b.h5"));
  expect_same_bits(a.system, b.system);
  EXPECT_EQ(a.system.walls().size(), b.system.walls().size());
  EXPECT_EQ(a.info.slider_body, b.info.slider_body);
  EXPECT_EQ(a.info.spring.drive_x0, b.info.spring.drive_x0);
  EXPECT_EQ(a.info.timescales.omega_n, b.info.timescales.omega_n);
  EXPECT_EQ(a.info.stage, "relaxed");
  EXPECT_GT(a.system.contact_history().size(), 50u);
  const auto f = io::File::open(path("b.h5"), io::Mode::read);
  EXPECT_EQ(io::schema_of(f), "granseis.state");
  EXPECT_EQ(f.unit("/particles/vx"), "m/s");
  EXPECT_EQ(f.attr_unit("/run", "dt"), "s");
  EXPECT_EQ(f.attr_string("/run", "damping_mode"), "stable");
}

// Stop after 200 steps of a pull, write, read, 300 more == 500 uninterrupted steps.
TEST_F(StateFile, SteppingAReloadedStateIsBitIdentical) {
  Scene a = load_state(relaxed_state(kSmall), 1);
  a.info.spring = start_pulling(a.system, a.info.spring, 5e-3);
  Scene b = load_state(relaxed_state(kSmall), 1);
  b.info.spring = start_pulling(b.system, b.info.spring, 5e-3);
  a.system.run(500);
  b.system.run(200);
  save_state(path("mid.h5"), b, io::Provenance::begin("test", 0, nullptr));
  Scene c = load_state(path("mid.h5"), 1);
  c.system.run(300);
  expect_same_bits(a.system, c.system);
}

TEST_F(StateFile, ThreadCountDoesNotChangeTheBits) {
  Scene a = load_state(relaxed_state(kSmall), 1);
  Scene b = load_state(relaxed_state(kSmall), 2);
  for (Scene* s : {&a, &b}) {
    s->info.spring = start_pulling(s->system, s->info.spring, 5e-3);
    s->system.run(300);
  }
  expect_same_bits(a.system, b.system);
}

TEST_F(StateFile, WrongSchemaAndMissingFileAreInputErrors) {
  EXPECT_THROW(load_state(path("none.h5")), InputError);
  io::write_output(path("series.h5"), io::kSeriesSchema, io::Provenance::begin("test", 0, nullptr),
                   [](io::File&) {});
  try {
    load_state(path("series.h5"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected granseis.state"), std::string::npos) << e.what();
  }
}

TEST(SameSeed, PackAndRelaxGiveTheSameBits) {
  const Scene a = load_state(relaxed_state(kSmall));
  const Scene b = testing::make_relaxed(kSmall);
  expect_same_bits(a.system, b.system);
}

}  // namespace
}  // namespace gs::scene
