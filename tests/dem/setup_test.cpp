// Set-up: mass/inertia conventions, parameter validation, the paper's table.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "dem/system.hpp"
#include "helpers.hpp"

namespace gs::dem {
namespace {

TEST(Conventions, SphereMassAndSelectableInertia) {
  EXPECT_DOUBLE_EQ(sphere_mass(2.5e-3, 2.5e4), 4.0 / 3.0 * M_PI * std::pow(2.5e-3, 3) * 2.5e4);
  EXPECT_EQ(std::string(to_string(InertiaConvention::sphere)), "sphere");
  EXPECT_EQ(inertia_convention_from_string("disc"), InertiaConvention::disc);
  EXPECT_THROW(inertia_convention_from_string("cylinder"), InputError);
  EXPECT_EQ(damping_mode_from_string(to_string(DampingMode::stable)), DampingMode::stable);
  EXPECT_THROW(damping_mode_from_string("implicit"), UsageError);
  for (InertiaConvention c : {InertiaConvention::sphere, InertiaConvention::disc}) {
    SystemConfig cfg;
    cfg.dt = 1e-4;
    cfg.inertia = c;
    Box b;
    System sys(b, cfg);
    sys.set_pair_material(0, 0, sys.add_material(test::elastic_material()));
    const std::size_t i = sys.add_particle(0.5, 0.5, 2e-3, 2.5e4, 0);
    const double m = sys.particles().mass[i];
    EXPECT_DOUBLE_EQ(sys.particles().inertia[i], inertia_factor(c) * m * 4e-6);
    // The integrator uses the same inertia: a torque T for one step changes omega by T dt / I.
    sys.setup();
    sys.particles().torque[i] = 1e-6;  // applied in the first half kick only
    sys.step();
    EXPECT_NEAR(sys.particles().omega[i], 0.5 * 1e-4 * 1e-6 / (inertia_factor(c) * m * 4e-6),
                1e-12);
  }
}

TEST(Materials, PaperTableAndValidation) {
  const PairMaterial s = PairMaterial::paper_substrate(), l = PairMaterial::paper_slider();
  EXPECT_EQ(s.k_n, 1e6);
  EXPECT_EQ(s.eta_n0, 5e5);
  EXPECT_EQ(s.gamma_r, 1e4);
  EXPECT_EQ(l.x_gammat, 1e4);
  EXPECT_EQ(l.mu_t, 1.0);
  EXPECT_FALSE(l.has_rolling());
  EXPECT_NO_THROW(s.validate("substrate"));
  EXPECT_NO_THROW(l.validate("slider"));
  PairMaterial bad = s;
  bad.mu_t = -1;
  EXPECT_THROW(bad.validate("x"), UsageError);
  bad = s;
  bad.k_t = 0;  // friction without a tangential spring: the cap reset divides by k_t
  EXPECT_THROW(bad.validate("x"), UsageError);
  bad = s;
  bad.k_n = NAN;
  EXPECT_THROW(bad.validate("x"), UsageError);
  ContactLawOptions o;
  o.stable_safety = 0.5;
  EXPECT_THROW(o.validate(), UsageError);
}

TEST(Setup, RejectsInconsistentSystems) {
  SystemConfig cfg;
  cfg.dt = 1e-5;
  Box b;
  {
    System sys(b, cfg);  // no material for type 0
    sys.add_particle(0.5, 0.5, 2e-3, 2.5e4, 0);
    EXPECT_THROW(sys.setup(), UsageError);
  }
  {
    System sys(b, cfg);
    sys.set_pair_material(0, 0, sys.add_material(test::elastic_material()));
    sys.add_particle(0.5, 0.5, 2e-3, 2.5e4, 0);
    sys.walls().add_arc(0.5, 0.2, 0.0, 0, M_PI, 0);  // arc of zero radius
    EXPECT_THROW(sys.setup(), UsageError);
  }
  {
    System sys(b, cfg);
    sys.set_pair_material(0, 0, sys.add_material(test::elastic_material()));
    sys.add_particle(0.5, 1.5, 2e-3, 2.5e4, 0);  // outside [y_lo, y_hi]
    EXPECT_THROW(sys.setup(), InputError);
  }
  {
    System sys(b, cfg);
    sys.set_pair_material(0, 0, sys.add_material(test::elastic_material()));
    sys.add_particle(0.5, 0.5, 2e-3, 2.5e4, 0);
    sys.setup();
    sys.walls().add_line(0, 0, 0, 1, 0);  // added after setup: must set up again
    EXPECT_THROW(sys.step(), UsageError);
    sys.setup();
    EXPECT_NO_THROW(sys.step());
  }
  {
    SystemConfig bad = cfg;
    bad.dt = 0;
    System sys(b, bad);
    EXPECT_THROW(sys.setup(), UsageError);
  }
}

}  // namespace
}  // namespace gs::dem
