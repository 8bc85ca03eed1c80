#include "scene/lammps_deck.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "io/schemas.hpp"
#include "io/table.hpp"
#include "scene/bed.hpp"

namespace gs::scene {

namespace {

std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// LAMMPS atom types of the deck.
constexpr int kGrain = 1, kMember = 2, kFrozen = 3;

int lammps_type(const dem::Particles& p, std::size_t i) {
  return p.body[i] >= 0 ? kMember : p.frozen[i] ? kFrozen : kGrain;
}

// granseis particle type behind a LAMMPS type (the deck's types 1 and 3 are grains).
int granseis_type(int t) { return t == kMember ? kSliderType : kGrainType; }

std::string model(const dem::PairMaterial& m) {
  std::ostringstream os;
  os << "hertz " << g17(m.k_n) << " " << g17(m.eta_n0) << " damping viscoelastic tangential linear_history "
     << g17(m.k_t) << " " << g17(m.x_gammat) << " " << g17(m.mu_t);
  if (m.has_rolling()) os << " rolling sds " << g17(m.k_r) << " " << g17(m.gamma_r) << " " << g17(m.mu_r);
  return os.str();
}

}  // namespace

LammpsDeck lammps_deck(const Scene& s, const LammpsDeckOptions& o) {
  if (!(std::isfinite(o.duration) && o.duration > 0)) throw UsageError("lammps: duration must be > 0");
  if (!(std::isfinite(o.speed) && o.speed >= 0)) throw UsageError("lammps: speed must be >= 0");
  if (o.sample_every < 1 || o.thermo_every < 1) throw UsageError("lammps: sample_every and thermo_every must be >= 1");
  const dem::System& sys = s.system;
  const dem::Particles& p = sys.particles();
  const dem::Box& box = sys.box();
  if (!s.info.has_slider || !s.info.spring.attached)
    throw InputError("lammps: the state has no slider on a spring (export a relaxed or sheared state)");
  if (!s.info.slider.made_of_disks())
    throw InputError("lammps: the wall slider has no LAMMPS counterpart (a spring cannot drive fix "
                     "wall/gran/region); relax the bed with gs-relax --slider-kind lined-grooves or disk-row");
  if (!box.periodic_x) throw InputError("lammps: only x-periodic scenes are exported");
  const int body = s.info.slider_body;
  const auto& walls = sys.walls().elements;
  for (std::size_t e = 0; e < walls.size(); ++e) {
    const auto& w = walls[e];
    const bool floor = w.kind == dem::WallKind::line && w.body < 0 && w.x1 == 0 && w.y1 == 1;
    if (!floor) throw InputError("lammps: wall element " + std::to_string(e) + " is not a floor line y = const");
  }
  const dem::RigidBody& b = sys.body(body);

  LammpsDeck d;
  d.steps = static_cast<std::int64_t>(std::llround(o.duration / sys.config().dt));
  if (sys.config().law.damping_mode != dem::DampingMode::exact)
    d.caveats.push_back(std::string("the state's damping mode '") + dem::to_string(sys.config().law.damping_mode) +
                        "' has no LAMMPS counterpart: the deck runs the exact law (compare with gs-shear --damping exact)");
  d.caveats.push_back("contact history is not carried (LAMMPS reads it only from its restart files): "
                      "tangential and rolling springs start from zero");

  // --- data file ---
  std::ostringstream dat;
  dat << "granseis scene (" << s.info.stage << ", t = " << g17(sys.time()) << " s), written by gs-lammps export\n\n"
      << p.size() << " atoms\n3 atom types\n\n"
      << g17(box.x0) << " " << g17(box.x0 + box.length) << " xlo xhi\n"
      << g17(box.y_lo) << " " << g17(box.y_hi) << " ylo yhi\n-0.005 0.005 zlo zhi\n\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    const double rho = p.mass[i] / (4.0 * M_PI / 3.0 * r * r * r);
    long image = 0;
    if (p.body[i] >= 0) {  // unwrapped about the body's centre, as fix rigid needs
      const double c = std::cos(b.theta), sn = std::sin(b.theta);
      const double xu = b.x + c * p.body_x[i] - sn * p.body_y[i];
      image = std::lround((xu - p.x[i]) / box.length);
    }
    dat << i + 1 << " " << lammps_type(p, i) << " " << g17(2 * r) << " " << g17(rho) << " " << g17(p.x[i])
        << " " << g17(p.y[i]) << " 0 " << image << " 0 0\n";
  }
  dat << "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    dat << i + 1 << " " << g17(p.vx[i]) << " " << g17(p.vy[i]) << " 0 0 0 " << g17(p.omega[i]) << "\n";
  d.data = dat.str();

  // Two members at the same body-frame y, furthest apart: the body's angle from their heights.
  std::size_t ma = p.size(), mb = p.size();
  double span = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] != body) continue;
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (p.body[j] == body && p.body_y[j] == p.body_y[i] && std::fabs(p.body_x[j] - p.body_x[i]) > span) {
        span = std::fabs(p.body_x[j] - p.body_x[i]);
        ma = p.body_x[i] < p.body_x[j] ? i : j;
        mb = p.body_x[i] < p.body_x[j] ? j : i;
      }
  }
  if (ma == p.size()) throw InputError("lammps: the slider has no two members at one height to measure its angle");

  // --- input deck ---
  const Spring& sp = s.info.spring;
  const double t_now = sys.time();
  const double drive_now = sp.drive_x(t_now);
  const double g = std::hypot(sys.config().gravity_x, sys.config().gravity_y);
  const bool frozen = frozen_count(p) > 0;
  std::ostringstream in;
  in << "# granseis scene as a LAMMPS run (gs-lammps export; lib/scene/lammps_deck.hpp).\n"
     << "# Continues the state at t = " << g17(t_now) << " s for " << g17(o.duration) << " s ("
     << d.steps << " steps) at c = " << g17(o.speed) << " m/s.\n";
  for (const auto& c : d.caveats) in << "# caveat: " << c << "\n";
  in << "units           si\ndimension       2\natom_style      sphere\n"
     << "atom_modify     map array sort 0 0.0\nboundary        p f p\nnewton          off\n"
     << "comm_modify     vel yes\nread_data       scene.data\n"
     << "group           grains type 1\ngroup           members type 2\ngroup           frozen type 3\n"
     << "pair_style      granular\n";
  for (int ti = 1; ti <= 3; ++ti)
    for (int tj = ti; tj <= 3; ++tj) {
      int m = sys.pair_material(granseis_type(ti), granseis_type(tj));
      if (m < 0) m = kSubstrateMaterial;  // a pair that never occurs (e.g. no members)
      in << "pair_coeff      " << ti << " " << tj << " " << model(sys.materials()[static_cast<std::size_t>(m)]) << "\n";
    }
  const double skin = sys.config().skin > 0 ? sys.config().skin : 0.5 * [&] {
    double r = 0;
    for (double x : p.radius) r = std::max(r, x);
    return r;
  }();
  in << "neighbor        " << g17(skin) << " bin\n"
     << "neigh_modify    every 1 delay 0 check yes exclude type 2 2 exclude type 3 3\n"
     << "timestep        " << g17(sys.config().dt) << "\n"
     << "variable        t equal " << g17(t_now) << "+elapsed*dt\n"
     << "variable        M equal mass(members)\n"
     << "variable        xd equal " << g17(drive_now) << "+" << g17(o.speed) << "*(v_t-" << g17(t_now) << ")\n"
     << "variable        F equal " << g17(sp.k) << "*(v_xd-xcm(members,x)-" << g17(sp.rest_length) << ")\n"
     << "variable        fa atom v_F*mass/v_M\n"
     << "fix             integrate grains nve/sphere\n";
  if (frozen) in << "fix             hold frozen freeze\n";
  for (std::size_t e = 0; e < walls.size(); ++e)
    in << "fix             floor" << e << " grains wall/gran granular "
       << model(sys.materials()[static_cast<std::size_t>(walls[e].material)]) << " yplane " << g17(walls[e].y0)
       << " NULL\n";
  in << "# force fixes before fix rigid: it sums its body's force in its own setup()\n";
  if (g > 0)
    in << "fix             gravity all gravity " << g17(g) << " vector " << g17(sys.config().gravity_x / g) << " "
       << g17(sys.config().gravity_y / g) << " 0\n";
  in << "fix             spring members addforce v_fa 0.0 0.0\n"
     << "fix             slider members rigid single force * on on off torque * off off "
     << (b.lock_rotation ? "off" : "on") << "\n"
     << "fix             planar all enforce2d\n"
     << "compute         ket grains ke\ncompute         ker grains erotate/sphere\n"
     // atan2 of the two members' separation (x minimum-imaged): the angle in (-pi, pi]; the
     // importer unwraps it into a continuous angle (a tumbling slider turns many times).
     << "variable        mdx equal x[" << mb + 1 << "]-x[" << ma + 1 << "]\n"
     << "variable        angle equal atan2(y[" << mb + 1 << "]-y[" << ma + 1 << "],v_mdx-" << g17(box.length)
     << "*round(v_mdx/" << g17(box.length) << "))\n"
     << "variable        px equal xcm(members,x)\nvariable        py equal xcm(members,y)\n"
     << "variable        pvx equal vcm(members,x)\nvariable        pvy equal vcm(members,y)\n"
     << "variable        pw equal omega(members,z)\nvariable        pp equal v_F*v_pvx\n"
     << "variable        pke equal c_ket+c_ker\n";
  std::string title = "#", row;
  const char* vars[] = {"t", "F", "px", "py", "pvx", "pvy", "angle", "pw", "pp", "pke", "xd"};
  static_assert(sizeof vars / sizeof vars[0] == io::kSeriesColumns.size(), "one variable per series column");
  for (const auto& c : io::kSeriesColumns) title += std::string(" ") + c.name;
  for (const char* v : vars) row += std::string(row.empty() ? "" : " ") + "$(v_" + v + ":%.17g)";
  // Quoted: LAMMPS substitutes the $(...) each time the fix prints, not when it reads the line.
  in << "fix             series all print " << o.sample_every << " \"" << row
     << "\" file series.txt screen no title \"" << title << "\"\n"
     << "thermo_style    custom step atoms v_F\nthermo          " << o.thermo_every << "\n"
     << "thermo_modify   lost error norm no\n"
     << "run             " << d.steps << "\n";
  d.input = in.str();

  std::ostringstream meta;
  meta << "format granseis-lammps-meta 1\n"
       << "speed " << g17(o.speed) << "\nspring_k " << g17(sp.k) << "\ndt " << g17(sys.config().dt) << "\n"
       << "sample_every " << o.sample_every << "\nstart_step " << sys.step_count() << "\n"
       << "start_time " << g17(t_now) << "\nslider_mass " << g17(b.mass) << "\n"
       << "grains " << mobile_count(p) << "\nfrozen_grains " << frozen_count(p) << "\n"
       << "slider_kind " << to_string(s.info.slider.kind) << "\nsteps " << d.steps << "\n";
  d.meta = meta.str();
  return d;
}

LammpsDeck write_lammps_deck(const std::string& dir, const Scene& s, const LammpsDeckOptions& o) {
  LammpsDeck d = lammps_deck(s, o);
  io::write_text(dir + "/scene.data", d.data);
  io::write_text(dir + "/in.scene.lmp", d.input);
  io::write_text(dir + "/scene.meta", d.meta);
  return d;
}

}  // namespace gs::scene
