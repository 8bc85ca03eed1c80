// Golden fixtures with a rigid body of disks: granseis's body members (dem/state.hpp) against
// LAMMPS 29 Sep 2021 `fix rigid single` over a group of atoms, with `pair_style granular`
// between grains and members (m_eff from the body's total mass), `neigh_modify exclude type
// 2 2` inside the body, and the floor acting on the grains only (tests/lammps/rigid/README.md;
// regenerate with tests/lammps/rigid/regenerate.sh).
//
// The body is built from LAMMPS's own step-0 atoms: centre of mass the mean of the member
// centres (equal masses), velocity and spin from the atoms' rigid motion, mass the members'
// sum, inertia sum m (d^2 + 0.4 r^2) (what fix rigid computes for extended sphere atoms).
// Every stored frame, every atom (grains and members), is compared with the scales and
// tolerance of lammps_fixture_test.cpp: 1e-10 relative to 2.5 mm, 0.1 m/s and
// max(|omega|, 1 rad/s), where each fixture's perturbed LAMMPS twin drifts by <= 1e-12.
// rigid_hit agrees to 1.3e-12, rigid_pile to 2.0e-10 (see tolerance()). A member given its own
// mass in m_eff, or the members left as free disks (pairs among them, no rigid motion), move
// these trajectories by more than 1e-6 (EachRigidBodyRuleMattersHere).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/system.hpp"
#include "helpers.hpp"

namespace {

struct Row {
  long id = 0;
  int type = 0;
  double radius = 0, mass = 0, x = 0, y = 0, vx = 0, vy = 0, omega = 0;
};

struct Fixture {
  std::map<std::string, std::string> key;
  std::vector<Row> atoms;                               // step 0
  std::vector<std::pair<long, std::vector<Row>>> frames;  // step, atoms by id
  double num(const std::string& k) const {
    const auto it = key.find(k);
    if (it == key.end()) throw std::runtime_error("rigid fixture: missing key " + k);
    return std::stod(it->second);
  }
};

std::string fixture_path(const std::string& c) {
  const std::string here = __FILE__;
  return here.substr(0, here.find_last_of('/')) + "/../lammps/rigid/fixtures/" + c + ".txt";
}

Fixture load(const std::string& c) {
  std::ifstream in(fixture_path(c));
  if (!in) throw std::runtime_error(fixture_path(c) + ": cannot open");
  Fixture f;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream is(line);
    std::string w;
    if (!(is >> w) || w[0] == '#') continue;
    if (w == "end") break;
    if (w == "atom") {
      Row r;
      is >> r.id >> r.type >> r.radius >> r.mass >> r.x >> r.y >> r.vx >> r.vy >> r.omega;
      f.atoms.push_back(r);
    } else if (w == "frame") {
      long step = 0;
      is >> step;
      f.frames.push_back({step, {}});
    } else if (!f.frames.empty()) {
      Row r;
      r.id = std::stol(w);
      is >> r.x >> r.y >> r.vx >> r.vy >> r.omega;
      f.frames.back().second.push_back(r);
    } else {
      std::string rest;
      std::getline(is, rest);
      f.key[w] = rest.empty() ? rest : rest.substr(1);
    }
  }
  return f;
}

enum class Mistake { none, member_mass_in_m_eff, member_pairs };

// The fixture's scene in granseis; member indices follow the grains, in id order.
gs::dem::System build(const Fixture& f, Mistake mistake = Mistake::none) {
  std::istringstream bx(f.key.at("box"));
  double xlo, xhi, ylo, yhi;
  bx >> xlo >> xhi >> ylo >> yhi;
  gs::dem::SystemConfig cfg;
  cfg.dt = f.num("dt");
  cfg.gravity_y = -f.num("gravity");
  cfg.skin = f.num("skin");
  cfg.law.damping_mode = gs::dem::DampingMode::exact;
  cfg.max_overlap_fraction = 1.0;
  gs::dem::System sys(gs::dem::Box{xlo, xhi - xlo, ylo, yhi, true}, cfg);
  const gs::dem::PairMaterial m = gs::dem::test::material_from_fixture(f);
  const int mat = sys.add_material(m);
  sys.set_pair_material(0, 0, mat);
  sys.set_pair_material(0, 1, mat);
  sys.set_pair_material(1, 1, mat);
  if (f.num("has_wall") != 0) sys.walls().add_line(0.0, 0.0, 0.0, 1.0, mat);

  gs::dem::RigidBody body;
  std::vector<Row> members;
  for (const Row& r : f.atoms) {
    if (r.type == 1) sys.add_particle_with_mass(r.x, r.y, r.radius, r.mass, 0, r.vx, r.vy, r.omega);
    else members.push_back(r);
  }
  for (const Row& r : members) {
    body.mass += r.mass;
    body.x += r.x / static_cast<double>(members.size());
    body.y += r.y / static_cast<double>(members.size());
    body.vx += r.vx / static_cast<double>(members.size());
    body.vy += r.vy / static_cast<double>(members.size());
  }
  body.omega = members.front().omega;
  for (const Row& r : members)
    body.inertia += r.mass * ((r.x - body.x) * (r.x - body.x) + (r.y - body.y) * (r.y - body.y) +
                              0.4 * r.radius * r.radius);
  if (mistake == Mistake::member_pairs) {
    for (const Row& r : members) sys.add_particle_with_mass(r.x, r.y, r.radius, r.mass, 0, r.vx, r.vy, r.omega);
    return sys;  // members as free disks: their mutual contacts and no rigid constraint
  }
  const int b = sys.add_body(body);
  for (const Row& r : members)
    sys.add_body_member(b, r.x - body.x, r.y - body.y, r.radius, r.mass, 1);
  if (mistake == Mistake::member_mass_in_m_eff) sys.body(b).mass = members.front().mass;
  return sys;
}

// Worst deviation over the run, relative to the fixture test's scales.
double worst_deviation(const Fixture& f, gs::dem::System& sys) {
  const double L = sys.box().length;
  double worst = 0;
  sys.setup();
  for (const auto& [step, rows] : f.frames) {
    while (sys.step_count() < step) sys.step();
    const auto& p = sys.particles();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      double dx = p.x[i] - r.x;
      dx -= L * std::round(dx / L);
      worst = std::max({worst, std::fabs(dx) / 2.5e-3, std::fabs(p.y[i] - r.y) / 2.5e-3,
                        std::fabs(p.vx[i] - r.vx) / 0.1, std::fabs(p.vy[i] - r.vy) / 0.1,
                        std::fabs(p.omega[i] - r.omega) / std::max(std::fabs(r.omega), 1.0)});
    }
  }
  return worst;
}

// rigid_hit: one grain, a few contacts: 1e-10 as for the two-body cases. rigid_pile: the body
// lands on 11 grains and rocks; LAMMPS turns it by a Richardson iteration of its quaternion
// (error ~ (omega dt)^3 per step) where granseis adds omega dt to theta, and sums the body's
// ~20 contacts in another order; measured 1.5e-14 after 4000 steps, 1e-10 at step 6850 of
// 15000 as the landing amplifies it, so 1e-9, the grain pile's tolerance.
double tolerance(const std::string& c) { return c == "rigid_pile" ? 1e-9 : 1e-10; }

class RigidFixture : public ::testing::TestWithParam<std::string> {};

TEST_P(RigidFixture, TrajectoryMatchesLammps) {
  const Fixture f = load(GetParam());
  ASSERT_EQ(f.frames.back().first, static_cast<long>(f.num("steps")));
  std::istringstream td(f.key.at("twin_drift"));
  double tp, tv, tw;
  td >> tp >> tv >> tw;
  EXPECT_LT(std::max({tp / 2.5e-3, tv / 0.1, tw}), 1e-11) << "the fixture is not well conditioned";
  gs::dem::System sys = build(f);
  const double worst = worst_deviation(f, sys);
  std::ostringstream w;
  w << worst;
  RecordProperty("worst_relative_deviation", w.str());
  EXPECT_LE(worst, tolerance(GetParam())) << "worst relative deviation " << worst;
}

// Two rules the fixtures pin down, each broken on purpose, move the trajectory far beyond the
// tolerance: the fixtures can tell.
TEST_P(RigidFixture, EachRigidBodyRuleMattersHere) {
  const Fixture f = load(GetParam());
  for (Mistake m : {Mistake::member_mass_in_m_eff, Mistake::member_pairs}) {
    gs::dem::System sys = build(f, m);
    EXPECT_GT(worst_deviation(f, sys), 1e-6) << "mistake " << static_cast<int>(m);
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, RigidFixture, ::testing::Values("rigid_hit", "rigid_pile"));

}  // namespace
