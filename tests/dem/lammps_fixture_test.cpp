// Golden-fixture tests: granseis's DEM core against LAMMPS 29 Sep 2021 (Debian `lammps`).
//
// Each fixture in tests/lammps/fixtures/ (format and cases: tests/lammps/README.md; regenerate
// with tests/lammps/regenerate.sh) holds a LAMMPS initial state, the full parameter set and the
// per-step trajectory. The test builds the same system with gs::dem::System, steps it and
// compares positions, velocities and angular velocities at every stored frame:
//
//   |x - x_L|, |y - y_L|       <= tol · 2.5 mm               (x modulo L where periodic)
//   |vx - vx_L|, |vy - vy_L|   <= tol · 0.1 m/s
//   |omega - omega_L|          <= tol · max(|omega_L|, 1 rad/s)
//
// Tolerances and why. Every fixture also records, per frame, how far a LAMMPS twin run with a
// 1e-15 perturbation of one atom's position has drifted: in every case, the 100-disk pile
// included, that stays below ~1e-12 relative to the scales above (the runs are well
// conditioned). A re-implementation that differs only in the order of floating-point
// operations should therefore stay near that level; any real difference in the law (a sign,
// a lever arm R vs R - delta/2, which normal force the caps use, the set-up cap rule) was
// measured to produce 1e-6 to 1e-2 (tests/lammps/crosscheck.py flags). So: tol = 1e-10 for
// the two-body and wall cases (100x above the twin drift, 1e4x below a real error), 1e-9 for
// the pile, where the summation order of ~300 contacts differs from LAMMPS's. The test also
// asserts that each fixture's own twin drift stays 10x below its tolerance, so a regenerated
// fixture that is not well conditioned cannot pass silently.
//
// Fixture directory: $GRANSEIS_LAMMPS_FIXTURES, else ../lammps/fixtures next to this source
// file (from __FILE__; the Makefile compiles from the repository root).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/system.hpp"
#include "helpers.hpp"

namespace {

constexpr double kPosScale = 2.5e-3;   // [m], the big radius
constexpr double kVelScale = 0.1;      // [m/s], the impact speeds of the cases
constexpr double kOmegaFloor = 1.0;    // [rad/s], scale of omega where |omega| < 1

std::string fixture_dir() {
  if (const char* env = std::getenv("GRANSEIS_LAMMPS_FIXTURES")) return env;
  const std::string here = __FILE__;
  const auto slash = here.find_last_of('/');
  return (slash == std::string::npos ? std::string(".") : here.substr(0, slash)) +
         "/../lammps/fixtures";
}

struct AtomRow {
  long id = 0;
  double x = 0, y = 0, vx = 0, vy = 0, omega = 0;
};

struct InitialAtom {
  long id = 0;
  double radius = 0, mass = 0;
  AtomRow state;
};

struct Frame {
  long step = 0;
  double twin_pos = 0, twin_vel = 0, twin_omega = 0;  // drift of the perturbed LAMMPS twin
  std::vector<AtomRow> atoms;
};

struct Fixture {
  std::string path;
  std::map<std::string, std::string> key;
  std::vector<InitialAtom> initial;
  std::vector<Frame> frames;

  const std::string& text(const std::string& k) const {
    const auto it = key.find(k);
    if (it == key.end()) throw std::runtime_error(path + ": missing key '" + k + "'");
    return it->second;
  }
  double num(const std::string& k) const { return std::stod(text(k)); }
  std::vector<double> nums(const std::string& k) const {
    std::istringstream is(text(k));
    std::vector<double> v;
    for (double d; is >> d;) v.push_back(d);
    return v;
  }
};

AtomRow parse_row(std::istringstream& is, const std::string& where) {
  AtomRow r;
  if (!(is >> r.id >> r.x >> r.y >> r.vx >> r.vy >> r.omega))
    throw std::runtime_error(where + ": malformed atom row");
  return r;
}

Fixture load_fixture(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open (set GRANSEIS_LAMMPS_FIXTURES?)");
  Fixture f;
  f.path = path;
  std::string line;
  std::size_t natoms = 0;
  bool ended = false;
  while (!ended && std::getline(in, line)) {
    std::istringstream is(line);
    std::string word;
    if (!(is >> word) || word[0] == '#') continue;
    if (word == "initial") {
      InitialAtom a;
      if (!(is >> a.id >> a.radius >> a.mass >> a.state.x >> a.state.y >> a.state.vx >>
            a.state.vy >> a.state.omega))
        throw std::runtime_error(path + ": malformed initial row");
      a.state.id = a.id;
      f.initial.push_back(a);
    } else if (word == "frame") {
      Frame fr;
      if (!(is >> fr.step >> fr.twin_pos >> fr.twin_vel >> fr.twin_omega))
        throw std::runtime_error(path + ": malformed frame line");
      for (std::size_t k = 0; k < natoms; ++k) {
        if (!std::getline(in, line)) throw std::runtime_error(path + ": truncated frame");
        std::istringstream rs(line);
        fr.atoms.push_back(parse_row(rs, path));
      }
      f.frames.push_back(std::move(fr));
    } else if (word == "end") {
      ended = true;
    } else {
      std::string rest;
      std::getline(is >> std::ws, rest);
      f.key[word] = rest;
      if (word == "natoms") natoms = static_cast<std::size_t>(std::stoul(rest));
    }
  }
  if (!ended) throw std::runtime_error(path + ": no 'end' line (truncated file)");
  return f;
}

struct CaseSpec {
  const char* name;
  double tol;  // relative to kPosScale, kVelScale, max(|omega|, kOmegaFloor)
};

void PrintTo(const CaseSpec& c, std::ostream* os) { *os << c.name; }

struct Deviation {
  double pos = 0, vel = 0, omega = 0;
  double max() const { return std::max({pos, vel, omega}); }
};

class LammpsFixture : public ::testing::TestWithParam<CaseSpec> {};

TEST_P(LammpsFixture, TrajectoryMatches) {
  const CaseSpec spec = GetParam();
  const Fixture f = load_fixture(fixture_dir() + "/" + spec.name + ".txt");

  // --- the fixture is what it says it is ---
  ASSERT_EQ(f.text("format"), "granseis-lammps-fixture 1");
  ASSERT_EQ(f.text("case"), spec.name);
  ASSERT_EQ(f.text("units"), "si");
  ASSERT_EQ(f.text("dimension"), "2");
  ASSERT_EQ(f.text("inertia_factor"), "0.4");
  const auto nsteps = static_cast<long>(f.num("steps"));
  const std::size_t natoms = static_cast<std::size_t>(f.num("natoms"));
  ASSERT_EQ(f.initial.size(), natoms);
  ASSERT_EQ(f.frames.size(), static_cast<std::size_t>(f.num("nframes")));
  ASSERT_FALSE(f.frames.empty());
  ASSERT_EQ(f.frames.front().step, 0);
  ASSERT_EQ(f.frames.back().step, nsteps);
  for (std::size_t k = 0; k < natoms; ++k) ASSERT_EQ(f.initial[k].id, static_cast<long>(k + 1));

  // The tolerance must sit well above what round-off does to LAMMPS itself (the twin drift).
  Deviation twin;
  for (const Frame& fr : f.frames) {
    twin.pos = std::max(twin.pos, fr.twin_pos / kPosScale);
    twin.vel = std::max(twin.vel, fr.twin_vel / kVelScale);
    twin.omega = std::max(twin.omega, fr.twin_omega / kOmegaFloor);
  }
  EXPECT_LE(twin.max(), spec.tol / 10)
      << "fixture not well conditioned enough for tol " << spec.tol;

  // --- the same system in granseis ---
  const std::vector<double> box = f.nums("box");
  ASSERT_EQ(box.size(), 4u);
  gs::dem::Box gbox;
  gbox.x0 = box[0];
  gbox.length = box[1] - box[0];
  gbox.y_lo = box[2];
  gbox.y_hi = box[3];
  gbox.periodic_x = f.text("periodic_x") == "1";
  const bool periodic = gbox.periodic_x;

  gs::dem::SystemConfig cfg;
  cfg.dt = f.num("dt");
  cfg.gravity_y = -f.num("gravity");
  cfg.skin = f.num("skin");
  cfg.inertia = gs::dem::InertiaConvention::sphere;
  cfg.law.damping_mode = gs::dem::DampingMode::exact;
  cfg.threads = 1;

  const gs::dem::PairMaterial mat = gs::dem::test::material_from_fixture(f);

  gs::dem::System sys(gbox, cfg);
  const int m = sys.add_material(mat);
  sys.set_pair_material(0, 0, m);
  const std::string wall = f.text("wall");
  if (wall != "none") {
    std::istringstream ws(wall);
    std::string kind;
    double y0 = 0;
    ws >> kind >> y0;
    ASSERT_EQ(kind, "yplane");
    sys.walls().add_line(0.0, y0, 0.0, 1.0, m);  // LAMMPS fix wall/gran ... yplane y0 NULL
  }
  const double rho = f.num("rho");
  for (const InitialAtom& a : f.initial)
    sys.add_particle(a.state.x, a.state.y, a.radius, rho, 0, a.state.vx, a.state.vy,
                     a.state.omega);
  // LAMMPS `set density` mass and nve/sphere inertia, to the last bits.
  for (std::size_t i = 0; i < natoms; ++i) {
    const double mi = sys.particles().mass[i];
    EXPECT_NEAR(mi, f.initial[i].mass, 4e-16 * f.initial[i].mass) << "mass of atom " << i + 1;
    EXPECT_NEAR(sys.particles().inertia[i], 0.4 * mi * f.initial[i].radius * f.initial[i].radius,
                4e-16 * sys.particles().inertia[i]);
  }

  // --- step and compare ---
  Deviation worst;
  std::string first_failure;
  auto compare = [&](const Frame& fr) {
    const gs::dem::Particles& p = sys.particles();
    for (std::size_t i = 0; i < natoms; ++i) {
      const AtomRow& r = fr.atoms[i];
      double dx = p.x[i] - r.x;
      if (periodic) dx -= gbox.length * std::round(dx / gbox.length);
      const Deviation d{std::max(std::fabs(dx), std::fabs(p.y[i] - r.y)) / kPosScale,
                        std::max(std::fabs(p.vx[i] - r.vx), std::fabs(p.vy[i] - r.vy)) /
                            kVelScale,
                        std::fabs(p.omega[i] - r.omega) / std::max(std::fabs(r.omega),
                                                                   kOmegaFloor)};
      worst.pos = std::max(worst.pos, d.pos);
      worst.vel = std::max(worst.vel, d.vel);
      worst.omega = std::max(worst.omega, d.omega);
      if (first_failure.empty() && d.max() > spec.tol) {
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "first beyond tol at step %ld, atom %ld: "
                      "granseis (x %.17g, y %.17g, vx %.17g, vy %.17g, omega %.17g) vs "
                      "LAMMPS (%.17g, %.17g, %.17g, %.17g, %.17g); rel. dev. pos %.2e vel %.2e "
                      "omega %.2e",
                      fr.step, r.id, p.x[i], p.y[i], p.vx[i], p.vy[i], p.omega[i], r.x, r.y,
                      r.vx, r.vy, r.omega, d.pos, d.vel, d.omega);
        first_failure = buf;
      }
    }
  };

  try {
    sys.setup();
    std::size_t next = 0;
    for (long s = 0; s <= nsteps; ++s) {
      if (s > 0) sys.step();
      if (next < f.frames.size() && f.frames[next].step == s) compare(f.frames[next++]);
    }
    ASSERT_EQ(next, f.frames.size());
  } catch (const std::exception& e) {
    FAIL() << spec.name << ": granseis threw: " << e.what();
  }

  std::printf("[ lammps   ] %-14s worst rel. deviation pos %.1e vel %.1e omega %.1e "
              "(tol %.0e; LAMMPS twin drift %.1e)\n",
              spec.name, worst.pos, worst.vel, worst.omega, spec.tol, twin.max());
  EXPECT_TRUE(first_failure.empty()) << spec.name << ": " << first_failure
                                     << "\nworst over the run: pos " << worst.pos << " vel "
                                     << worst.vel << " omega " << worst.omega;
}

INSTANTIATE_TEST_SUITE_P(Cases, LammpsFixture,
                         ::testing::Values(CaseSpec{"head_on", 1e-10},
                                           CaseSpec{"oblique_spin", 1e-10},
                                           CaseSpec{"oblique_slide", 1e-10},
                                           CaseSpec{"wall", 1e-10}, CaseSpec{"pile", 1e-9}),
                         [](const ::testing::TestParamInfo<CaseSpec>& param_info) {
                           return std::string(param_info.param.name);
                         });

// The pile is the only case that checks the periodic seam; make sure it still does.
TEST(LammpsFixtureCoverage, PileCrossesTheSeam) {
  const Fixture f = load_fixture(fixture_dir() + "/pile.txt");
  EXPECT_GE(f.num("seam_crossings"), 1);
  EXPECT_GE(f.num("natoms"), 90);
  EXPECT_GE(f.num("steps"), 1000);
}

}  // namespace
