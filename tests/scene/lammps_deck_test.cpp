// The LAMMPS round trip's two halves, without LAMMPS (CI has none; `make compare-lammps` runs
// it for real): the deck states the scene exactly, and a LAMMPS series comes back unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "../io/test_dir.hpp"
#include "core/error.hpp"
#include "fixtures.hpp"
#include "io/hdf5.hpp"
#include "io/schemas.hpp"
#include "scene/lammps_deck.hpp"
#include "scene/lammps_series.hpp"

namespace gs::scene {
namespace {

using testing::kSmall;
using testing::relaxed_state;

struct DataAtom {
  long id = 0;
  int type = 0;
  double diameter = 0, density = 0, x = 0, y = 0;
  long ix = 0;
};

std::vector<DataAtom> atoms_of(const std::string& data) {
  std::istringstream in(data);
  std::vector<DataAtom> out;
  bool atoms = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Atoms", 0) == 0) { atoms = true; continue; }
    if (line.rfind("Velocities", 0) == 0) break;
    std::istringstream is(line);
    DataAtom a;
    double z = 0;
    long iy = 0, iz = 0;
    if (atoms && (is >> a.id >> a.type >> a.diameter >> a.density >> a.x >> a.y >> z >> a.ix >> iy >> iz)) out.push_back(a);
  }
  return out;
}

LammpsDeckOptions deck_options() {
  LammpsDeckOptions o;
  o.speed = 1e-3;
  o.duration = 0.1;
  return o;
}

// Every atom as the state has it: LAMMPS's mass 4/3 pi r^3 rho from the written density is
// the disk's mass (a member's: its share of the body) to an ulp; members unwrapped about the
// body's centre through their image flags; types grain 1, member 2.
TEST(LammpsDeck, DataFileIsTheState) {
  const Scene s = load_state(relaxed_state(kSmall, 1, SliderKind::lined_grooves));
  const LammpsDeck d = lammps_deck(s, deck_options());
  const auto a = atoms_of(d.data);
  const dem::Particles& p = s.system.particles();
  ASSERT_EQ(a.size(), p.size());
  const dem::RigidBody& b = s.system.body(s.info.slider_body);
  const double L = s.system.box().length;
  double member_mass = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(a[i].id, static_cast<long>(i + 1));
    EXPECT_EQ(a[i].type, p.body[i] >= 0 ? 2 : 1);
    const double r = 0.5 * a[i].diameter;
    EXPECT_DOUBLE_EQ(r, p.radius[i]);
    EXPECT_NEAR(4.0 * M_PI / 3.0 * r * r * r * a[i].density, p.mass[i], 4e-16 * p.mass[i]);
    EXPECT_EQ(a[i].x, p.x[i]);
    EXPECT_EQ(a[i].y, p.y[i]);
    if (p.body[i] >= 0) {
      member_mass += p.mass[i];
      const double xu = a[i].x + static_cast<double>(a[i].ix) * L;
      EXPECT_NEAR(xu - b.x, std::cos(b.theta) * p.body_x[i] - std::sin(b.theta) * p.body_y[i], 1e-12);
    } else {
      EXPECT_EQ(a[i].ix, 0);
    }
  }
  EXPECT_NEAR(member_mass, b.mass, 1e-12 * b.mass);  // fix rigid's body mass is the members'
  EXPECT_EQ(d.steps, std::llround(0.1 / s.system.config().dt));
}

// The deck: force fixes before fix rigid (tests/lammps/rigid/README.md), enforce2d last, the
// members' pairs excluded, each material on its type pair, the stated caveats.
TEST(LammpsDeck, InputOrdersFixesAsLammpsNeeds) {
  const Scene s = load_state(relaxed_state(kSmall, 1, SliderKind::disk_row));
  const LammpsDeck d = lammps_deck(s, deck_options());
  const auto at = [&](const std::string& what) {
    const auto k = d.input.find(what);
    EXPECT_NE(k, std::string::npos) << what;
    return k;
  };
  EXPECT_LT(at("fix             gravity"), at("rigid single"));
  EXPECT_LT(at("addforce"), at("rigid single"));
  EXPECT_LT(at("rigid single"), at("enforce2d"));
  at("exclude type 2 2");
  at("pair_coeff      1 2 hertz 1000000 500000 damping viscoelastic tangential linear_history 1 10000 1\n");
  at("rolling sds 10 10000 10");  // grain pairs keep rolling, the slider's contacts have none
  at("wall/gran granular");
  at("atan2(");  // the angle in (-pi, pi], unwrapped on import
  ASSERT_EQ(d.caveats.size(), 2u);  // stable damping, contact history
  EXPECT_NE(d.caveats[0].find("stable"), std::string::npos);
}

TEST(LammpsDeck, RefusesTheWallSlider) {
  const Scene s = load_state(relaxed_state(kSmall));
  try {
    lammps_deck(s, deck_options());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lined-grooves or disk-row"), std::string::npos) << e.what();
  }
}

class LammpsSeries : public ScratchDir {
 protected:
  void write(const std::string& name, const std::string& text) { std::ofstream(path(name)) << text; }
  std::string title() const {
    std::string t = "#";
    for (const auto& c : io::kSeriesColumns) t += std::string(" ") + c.name;
    return t + "\n";
  }
  void meta() {
    write("scene.meta", "format granseis-lammps-meta 1\nspeed 0.001\nspring_k 70\ndt 2e-05\nsample_every 10\n"
                        "start_step 5\nstart_time 1.5\nslider_mass 0.085\ngrains 60\nfrozen_grains 0\n");
  }
};

TEST_F(LammpsSeries, RowsComeBackAsASeries) {
  meta();
  write("series.txt", title() + "1.5 0.25 0.1 0.02 1e-3 0 0.01 0 2.5e-4 1e-9 0.1\n"
                                "1.5002 0.2500000000000001 0.1000002 0.02 1.1e-3 -1e-5 0.01 3e-3 2.75e-4 2e-9 0.1000002\n");
  const auto r = import_lammps_series(path("series.txt"), path("scene.meta"), path("s.h5"),
                                      io::Provenance::begin("test", 0, nullptr));
  EXPECT_EQ(r.rows, 2u);
  const auto f = io::File::open(path("s.h5"), io::Mode::read);
  io::require_schema(f, io::kSeriesSchema);
  EXPECT_EQ(f.read_doubles("/series/force"), (std::vector<double>{0.25, 0.2500000000000001}));
  EXPECT_EQ(f.read_doubles("/series/omega"), (std::vector<double>{0, 3e-3}));
  EXPECT_EQ(f.attr_string("/series", "engine"), "lammps");
  EXPECT_DOUBLE_EQ(f.attr_double("/series", "sample_interval"), 2e-4);
  EXPECT_EQ(f.unit("/series/power"), "W");
}

// The deck prints atan2's angle in (-pi, pi]; a slider turning through pi comes back as one
// continuous angle (as gs-shear writes it), whichever way it turns and however often.
TEST_F(LammpsSeries, TheAngleIsUnwrapped) {
  meta();
  std::string rows;
  const double th[] = {3.0, 3.1, -3.1, -3.0, 3.1, 3.0, -3.1};  // +, +, back, back
  for (int k = 0; k < 7; ++k)
    rows += std::to_string(1.5 + 1e-3 * k) + " 0 0.1 0.02 0 0 " + std::to_string(th[k]) + " 0 0 0 0.1\n";
  write("series.txt", title() + rows);
  import_lammps_series(path("series.txt"), path("scene.meta"), path("s.h5"), io::Provenance::begin("test", 0, nullptr));
  const auto a = io::File::open(path("s.h5"), io::Mode::read).read_doubles("/series/angle");
  const double tp = 2 * M_PI;
  const std::vector<double> want{3.0, 3.1, tp - 3.1, tp - 3.0, 3.1, 3.0, tp - 3.1};
  ASSERT_EQ(a.size(), want.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], want[k], 1e-12) << k;
}

TEST_F(LammpsSeries, BadRowsAreRefusedNamingTheLine) {
  meta();
  const std::string good = "1.5 0.25 0.1 0.02 1e-3 0 0.01 0 2.5e-4 1e-9 0.1\n";
  for (const auto& [bad, says] : std::vector<std::pair<std::string, std::string>>{
           {"1.6 0.25 nan 0.02 1e-3 0 0.01 0 2.5e-4 1e-9 0.1\n", ":3: non-finite x"},
           {"1.4 0.25 0.1 0.02 1e-3 0 0.01 0 2.5e-4 1e-9 0.1\n", ":3: time 1.4 does not increase"},
           {"1.6 0.25 0.1 0.02\n", ":3: 4 values"},
           {"1.6 0.25 0.1 0.02 1e-3 0 0.01 0 2.5e-4 1e-9 0.1 7\n", ":3: more than 11"},
           {"1.6 0.25 0.1x 0.02 1e-3 0 0.01 0 2.5e-4 1e-9 0.1\n", "'0.1x' is not a number"}}) {
    write("series.txt", title() + good + bad);
    try {
      import_lammps_series(path("series.txt"), path("scene.meta"), path("s.h5"), io::Provenance::begin("test", 0, nullptr));
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  }
  write("series.txt", "# t force\n" + good + good);
  EXPECT_THROW(import_lammps_series(path("series.txt"), path("scene.meta"), path("s.h5"),
                                    io::Provenance::begin("test", 0, nullptr)), InputError);
}

}  // namespace
}  // namespace gs::scene
