#include "scene/state_file.hpp"

#include <cmath>

#include <sstream>

#include "core/error.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"

namespace gs::scene {

namespace {

using io::File;

// Field tables: one place lists each struct's stored members with their units.
struct BodyField {
  const char* name;
  const char* unit;
  double dem::RigidBody::*member;
};
const BodyField kBodyFields[] = {
    {"x", "m", &dem::RigidBody::x},
    {"y", "m", &dem::RigidBody::y},
    {"theta", "rad", &dem::RigidBody::theta},
    {"vx", "m/s", &dem::RigidBody::vx},
    {"vy", "m/s", &dem::RigidBody::vy},
    {"omega", "rad/s", &dem::RigidBody::omega},
    {"mass", "kg", &dem::RigidBody::mass},
    {"inertia", "kg m^2", &dem::RigidBody::inertia},
    {"ext_fx", "N", &dem::RigidBody::ext_fx},
    {"ext_fy", "N", &dem::RigidBody::ext_fy},
    {"ext_torque", "N m", &dem::RigidBody::ext_torque},
    {"contact_fx", "N", &dem::RigidBody::contact_fx},
    {"contact_fy", "N", &dem::RigidBody::contact_fy},
    {"contact_torque", "N m", &dem::RigidBody::contact_torque},
    {"fx", "N", &dem::RigidBody::fx},
    {"fy", "N", &dem::RigidBody::fy},
    {"torque", "N m", &dem::RigidBody::torque},
};

struct MaterialField {
  const char* name;
  const char* unit;
  double dem::PairMaterial::*member;
};
const MaterialField kMaterialFields[] = {
    {"k_n", "N/m^2", &dem::PairMaterial::k_n},
    {"eta_n0", "1/(m s)", &dem::PairMaterial::eta_n0},
    {"k_t", "N/m", &dem::PairMaterial::k_t},
    {"x_gammat", "1", &dem::PairMaterial::x_gammat},
    {"mu_t", "1", &dem::PairMaterial::mu_t},
    {"k_r", "N/m", &dem::PairMaterial::k_r},
    {"gamma_r", "kg/s", &dem::PairMaterial::gamma_r},
    {"mu_r", "1", &dem::PairMaterial::mu_r},
};

struct WallField {
  const char* name;
  const char* unit;
  double dem::WallElement::*member;
};
const WallField kWallFields[] = {
    {"x0", "m", &dem::WallElement::x0},       {"y0", "m", &dem::WallElement::y0},
    {"x1", "m|1", &dem::WallElement::x1},     {"y1", "m|1", &dem::WallElement::y1},
    {"x2", "1", &dem::WallElement::x2},       {"y2", "1", &dem::WallElement::y2},
    {"r", "m", &dem::WallElement::r},         {"theta_begin", "rad", &dem::WallElement::theta_begin},
    {"theta_end", "rad", &dem::WallElement::theta_end},
};

struct ParticleColumn {
  const char* name;
  const char* unit;
  std::vector<double> dem::Particles::*member;
};
const ParticleColumn kParticleColumns[] = {
    {"x", "m", &dem::Particles::x},           {"y", "m", &dem::Particles::y},
    {"vx", "m/s", &dem::Particles::vx},       {"vy", "m/s", &dem::Particles::vy},
    {"omega", "rad/s", &dem::Particles::omega}, {"fx", "N", &dem::Particles::fx},
    {"fy", "N", &dem::Particles::fy},         {"torque", "N m", &dem::Particles::torque},
    {"radius", "m", &dem::Particles::radius}, {"mass", "kg", &dem::Particles::mass},
    {"inertia", "kg m^2", &dem::Particles::inertia},
};

std::int64_t i64(std::size_t v) { return static_cast<std::int64_t>(v); }

void write_timescales(File& f, const Timescales& t) {
  f.create_group("/timescales");
  f.set_attr("/timescales", "basis", t.basis);
  f.set_attr("/timescales", "dt_factor", t.dt_factor, "1");
  f.set_attr("/timescales", "omega_n", t.omega_n, "rad/s");
  f.set_attr("/timescales", "omega_median", t.omega_median, "rad/s");
  f.set_attr("/timescales", "omega_stiffest", t.omega_stiffest, "rad/s");
  f.set_attr("/timescales", "dt", t.dt, "s");
  f.set_attr("/timescales", "sqrt_g_over_rs", t.sqrt_g_over_rs, "1/s");
  f.set_attr("/timescales", "c_over_rs", t.c_over_rs, "1/s");
  f.set_attr("/timescales", "reference_speed", t.reference_speed, "m/s");
  f.set_attr("/timescales", "damping_ratio", t.damping_ratio, "1");
  f.set_attr("/timescales", "overlap_median", t.overlap_median, "1");
  f.set_attr("/timescales", "overlap_p99", t.overlap_p99, "1");
  f.set_attr("/timescales", "overlap_max", t.overlap_max, "1");
}

Timescales read_timescales(const File& f) {
  Timescales t;
  t.basis = f.attr_string("/timescales", "basis");
  t.dt_factor = f.attr_double("/timescales", "dt_factor");
  t.omega_n = f.attr_double("/timescales", "omega_n");
  t.omega_median = f.attr_double("/timescales", "omega_median");
  t.omega_stiffest = f.attr_double("/timescales", "omega_stiffest");
  t.dt = f.attr_double("/timescales", "dt");
  t.sqrt_g_over_rs = f.attr_double("/timescales", "sqrt_g_over_rs");
  t.c_over_rs = f.attr_double("/timescales", "c_over_rs");
  t.reference_speed = f.attr_double("/timescales", "reference_speed");
  t.damping_ratio = f.attr_double("/timescales", "damping_ratio");
  t.overlap_median = f.attr_double("/timescales", "overlap_median");
  t.overlap_p99 = f.attr_double("/timescales", "overlap_p99");
  t.overlap_max = f.attr_double("/timescales", "overlap_max");
  return t;
}

void write_info(File& f, const SceneInfo& in) {
  f.create_group("/scene");
  f.set_attr("/scene", "stage", in.stage);
  f.set_attr("/scene", "seed", static_cast<std::int64_t>(in.seed), "1");
  f.set_attr("/scene", "floor", in.floor);
  f.set_attr("/scene", "density", in.density, "kg/m^3");
  f.set_attr("/scene", "n", i64(in.n), "1");
  f.set_attr("/scene", "size_distribution", std::string(to_string(in.sizes.kind)));
  f.set_attr("/scene", "radius", in.sizes.radius, "m");
  f.set_attr("/scene", "size_ratio", in.sizes.size_ratio, "1");
  f.set_attr("/scene", "number_ratio", in.sizes.number_ratio, "1");
  f.set_attr("/scene", "r_min", in.sizes.r_min, "m");
  f.set_attr("/scene", "r_max", in.sizes.r_max, "m");
  f.set_attr("/scene", "dr", in.sizes.dr, "m");
  f.set_attr("/scene", "r_small", in.r_small, "m");

  f.create_group("/slider");
  f.set_attr("/slider", "present", static_cast<std::int64_t>(in.has_slider), "1");
  f.set_attr("/slider", "body", static_cast<std::int64_t>(in.slider_body), "1");
  const SliderGeometry& g = in.slider;
  f.set_attr("/slider", "length", g.length, "m");
  f.set_attr("/slider", "height", g.height, "m");
  f.set_attr("/slider", "mass", g.mass, "kg");
  f.set_attr("/slider", "inertia", g.inertia(), "kg m^2");
  f.set_attr("/slider", "groove_radius", g.groove_radius, "m");
  f.set_attr("/slider", "groove_depth_ratio", g.groove_depth_ratio, "1");
  f.set_attr("/slider", "groove_depth", g.groove_depth(), "m");
  f.set_attr("/slider", "pitch", g.pitch, "m");
  f.set_attr("/slider", "grooves", static_cast<std::int64_t>(in.has_slider ? g.groove_count() : 0), "1");
  f.set_attr("/slider", "lock_rotation", static_cast<std::int64_t>(g.lock_rotation), "1");
  f.set_attr("/slider", "kind", std::string(to_string(g.kind)));  // since v3
  f.set_attr("/slider", "liner_radius", g.liner_radius, "m");
  f.set_attr("/slider", "liner_spacing", g.liner_spacing, "m");

  const Spring& sp = in.spring;
  f.create_group("/spring");
  f.set_attr("/spring", "attached", static_cast<std::int64_t>(sp.attached), "1");
  f.set_attr("/spring", "body", static_cast<std::int64_t>(sp.body), "1");
  f.set_attr("/spring", "k", sp.k, "N/m");
  f.set_attr("/spring", "drive_x0", sp.drive_x0, "m");
  f.set_attr("/spring", "t0", sp.t0, "s");
  f.set_attr("/spring", "speed", sp.speed, "m/s");
  f.set_attr("/spring", "rest_length", sp.rest_length, "m");
  write_timescales(f, in.timescales);
}

SceneInfo read_info(const File& f) {
  SceneInfo in;
  in.stage = f.attr_string("/scene", "stage");
  in.seed = static_cast<std::uint64_t>(f.attr_int("/scene", "seed"));
  in.floor = f.attr_string("/scene", "floor");
  in.density = f.attr_double("/scene", "density");
  in.n = static_cast<std::size_t>(f.attr_int("/scene", "n"));
  in.sizes.kind = size_kind_from_string(f.attr_string("/scene", "size_distribution"));
  in.sizes.radius = f.attr_double("/scene", "radius");
  in.sizes.size_ratio = f.attr_double("/scene", "size_ratio");
  in.sizes.number_ratio = f.attr_double("/scene", "number_ratio");
  in.sizes.r_min = f.attr_double("/scene", "r_min");
  in.sizes.r_max = f.attr_double("/scene", "r_max");
  in.sizes.dr = f.attr_double("/scene", "dr");
  in.r_small = f.attr_double("/scene", "r_small");
  in.has_slider = f.attr_int("/slider", "present") != 0;
  in.slider_body = static_cast<int>(f.attr_int("/slider", "body"));
  SliderGeometry& g = in.slider;
  g.length = f.attr_double("/slider", "length");
  g.height = f.attr_double("/slider", "height");
  g.mass = f.attr_double("/slider", "mass");
  g.groove_radius = f.attr_double("/slider", "groove_radius");
  g.groove_depth_ratio = f.attr_double("/slider", "groove_depth_ratio");
  g.pitch = f.attr_double("/slider", "pitch");
  g.lock_rotation = f.attr_int("/slider", "lock_rotation") != 0;
  if (f.has_attr("/slider", "kind")) {  // since v3; before, every slider was the wall outline
    try {
      g.kind = slider_kind_from_string(f.attr_string("/slider", "kind"));
    } catch (const UsageError& e) {
      throw InputError(f.path() + ": /slider@kind: " + e.what());
    }
    g.liner_radius = f.attr_double("/slider", "liner_radius");
    g.liner_spacing = f.attr_double("/slider", "liner_spacing");
  }
  Spring& sp = in.spring;
  sp.attached = f.attr_int("/spring", "attached") != 0;
  sp.body = static_cast<int>(f.attr_int("/spring", "body"));
  sp.k = f.attr_double("/spring", "k");
  sp.drive_x0 = f.attr_double("/spring", "drive_x0");
  sp.t0 = f.attr_double("/spring", "t0");
  sp.speed = f.attr_double("/spring", "speed");
  sp.rest_length = f.attr_double("/spring", "rest_length");
  in.timescales = read_timescales(f);
  return in;
}

}  // namespace

void write_state(File& f, const Scene& s) {
  const dem::System& sys = s.system;
  const dem::Particles& p = sys.particles();
  const dem::SystemConfig& cfg = sys.config();

  f.create_group("/run");
  f.set_attr("/run", "time", sys.time(), "s");
  f.set_attr("/run", "step", static_cast<std::int64_t>(sys.step_count()), "1");
  f.set_attr("/run", "dt", cfg.dt, "s");
  f.set_attr("/run", "gravity_x", cfg.gravity_x, "m/s^2");
  f.set_attr("/run", "gravity_y", cfg.gravity_y, "m/s^2");
  f.set_attr("/run", "skin", cfg.skin, "m");
  f.set_attr("/run", "damping_mode", std::string(dem::to_string(cfg.law.damping_mode)));
  f.set_attr("/run", "stable_safety", cfg.law.stable_safety, "1");
  f.set_attr("/run", "inertia_convention", std::string(dem::to_string(cfg.inertia)));
  f.set_attr("/run", "max_overlap_fraction", cfg.max_overlap_fraction, "1");
  f.set_attr("/run", "seed", static_cast<std::int64_t>(s.info.seed), "1");

  const dem::Box& b = sys.box();
  f.create_group("/box");
  f.set_attr("/box", "x0", b.x0, "m");
  f.set_attr("/box", "length", b.length, "m");
  f.set_attr("/box", "y_lo", b.y_lo, "m");
  f.set_attr("/box", "y_hi", b.y_hi, "m");
  f.set_attr("/box", "periodic_x", static_cast<std::int64_t>(b.periodic_x), "1");

  f.create_group("/particles");
  f.write("/particles/id", p.id, "1");
  f.write("/particles/type", p.type, "1");
  f.write("/particles/frozen", p.frozen, "1");  // since v2
  f.write("/particles/body", p.body, "1");      // since v3: rigid-body membership, -1 = none
  f.write("/particles/body_x", p.body_x, "m");  // since v3: offset in the body's frame
  f.write("/particles/body_y", p.body_y, "m");
  for (const auto& c : kParticleColumns) f.write(std::string("/particles/") + c.name, p.*c.member, c.unit);

  const auto& mats = sys.materials();
  f.create_group("/materials");
  for (const auto& c : kMaterialFields) {
    std::vector<double> v;
    for (const auto& m : mats) v.push_back(m.*c.member);
    f.write(std::string("/materials/") + c.name, v, c.unit);
  }
  f.set_attr("/materials", "names", std::string("substrate/substrate,slider/substrate"));
  int nt = 0;
  for (std::int32_t t : p.type) nt = std::max(nt, t + 1);
  while (sys.pair_material(nt, nt) >= 0) ++nt;  // types defined beyond the particles'
  std::vector<std::int64_t> table;
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < nt; ++j) table.push_back(sys.pair_material(i, j));
  f.write_matrix("/materials/type_table", table, static_cast<std::size_t>(nt),
                 static_cast<std::size_t>(nt), "1");

  const auto& el = sys.walls().elements;
  f.create_group("/walls");
  std::vector<std::int32_t> kind, mat, body;
  for (const auto& e : el) {
    kind.push_back(static_cast<std::int32_t>(e.kind));
    mat.push_back(e.material);
    body.push_back(e.body);
  }
  f.write("/walls/kind", kind, "1");
  f.write("/walls/material", mat, "1");
  f.write("/walls/body", body, "1");
  for (const auto& c : kWallFields) {
    std::vector<double> v;
    for (const auto& e : el) v.push_back(e.*c.member);
    f.write(std::string("/walls/") + c.name, v, c.unit);
  }

  f.create_group("/bodies");
  for (const auto& c : kBodyFields) {
    std::vector<double> v;
    for (std::size_t k = 0; k < sys.body_count(); ++k) v.push_back(sys.body(static_cast<int>(k)).*c.member);
    f.write(std::string("/bodies/") + c.name, v, c.unit);
  }
  std::vector<std::uint8_t> lock, grav;
  for (std::size_t k = 0; k < sys.body_count(); ++k) {
    lock.push_back(sys.body(static_cast<int>(k)).lock_rotation);
    grav.push_back(sys.body(static_cast<int>(k)).gravity);
  }
  f.write("/bodies/lock_rotation", lock, "1");
  f.write("/bodies/gravity", grav, "1");

  const auto hist = sys.contact_history();
  f.create_group("/contacts");
  std::vector<std::int32_t> ck;
  std::vector<std::int64_t> ca, cb;
  std::vector<double> xt, yt, xr, yr;
  for (const auto& r : hist) {
    ck.push_back(r.kind);
    ca.push_back(r.a);
    cb.push_back(r.b);
    xt.push_back(r.history.xt);
    yt.push_back(r.history.yt);
    xr.push_back(r.history.xr);
    yr.push_back(r.history.yr);
  }
  f.write("/contacts/kind", ck, "1");
  f.write("/contacts/a", ca, "1");
  f.write("/contacts/b", cb, "1");
  f.write("/contacts/xi_t_x", xt, "m");
  f.write("/contacts/xi_t_y", yt, "m");
  f.write("/contacts/xi_r_x", xr, "m");
  f.write("/contacts/xi_r_y", yr, "m");

  write_info(f, s.info);
}

Scene read_state(const File& f, int threads, const StateOverrides& overrides) {
  if (!(std::isfinite(overrides.dt_scale) && overrides.dt_scale > 0))
    throw UsageError("dt scale must be finite and > 0");
  dem::SystemConfig cfg;
  cfg.threads = threads;
  cfg.dt = f.attr_double("/run", "dt") * overrides.dt_scale;
  cfg.gravity_x = f.attr_double("/run", "gravity_x");
  cfg.gravity_y = f.attr_double("/run", "gravity_y");
  cfg.skin = f.attr_double("/run", "skin");
  cfg.law.damping_mode = overrides.damping_mode.value_or(
      dem::damping_mode_from_string(f.attr_string("/run", "damping_mode")));
  cfg.law.stable_safety = f.attr_double("/run", "stable_safety");
  cfg.inertia = dem::inertia_convention_from_string(f.attr_string("/run", "inertia_convention"));
  cfg.max_overlap_fraction =
      overrides.max_overlap > 0 ? overrides.max_overlap : f.attr_double("/run", "max_overlap_fraction");

  dem::Box box;
  box.x0 = f.attr_double("/box", "x0");
  box.length = f.attr_double("/box", "length");
  box.y_lo = f.attr_double("/box", "y_lo");
  box.y_hi = f.attr_double("/box", "y_hi");
  box.periodic_x = f.attr_int("/box", "periodic_x") != 0;

  dem::System sys(box, cfg);
  const std::size_t nmat = f.shape("/materials/k_n").at(0);
  std::vector<dem::PairMaterial> mats(nmat);
  for (const auto& c : kMaterialFields) {
    const auto v = f.read_doubles(std::string("/materials/") + c.name, static_cast<long long>(nmat));
    for (std::size_t m = 0; m < nmat; ++m) mats[m].*c.member = v[m];
  }
  for (const auto& m : mats) sys.add_material(m);
  std::size_t nt = 0;
  const auto table = f.read_matrix_int64("/materials/type_table", -1, &nt);
  if (table.size() != nt * nt) throw InputError(f.path() + ": /materials/type_table is not square");
  for (std::size_t i = 0; i < nt; ++i)
    for (std::size_t j = i; j < nt; ++j) {
      const std::int64_t m = table[i * nt + j];
      if (m >= static_cast<std::int64_t>(nmat))
        throw InputError(f.path() + ": /materials/type_table refers to material " + std::to_string(m));
      if (m >= 0) sys.set_pair_material(static_cast<int>(i), static_cast<int>(j), static_cast<int>(m));
    }

  const auto n = static_cast<long long>(f.shape("/particles/x").at(0));
  const auto id = f.read_int64("/particles/id", n);
  const auto type = f.read_int32("/particles/type", n);
  std::vector<std::vector<double>> cols;
  for (const auto& c : kParticleColumns) cols.push_back(f.read_doubles(std::string("/particles/") + c.name, n));
  for (long long i = 0; i < n; ++i) sys.add_particle_with_mass(0, 0, 1, 1, type[static_cast<std::size_t>(i)]);
  dem::Particles& p = sys.particles();
  for (std::size_t c = 0; c < cols.size(); ++c) p.*kParticleColumns[c].member = std::move(cols[c]);
  p.id = id;
  // /particles/frozen: since granseis.state v2. A v1 file predates frozen disks: every disk
  // is mobile. A v2 file must have it (0 or 1 per disk).
  const std::int64_t version = f.attr_int("/", "schema_version");
  if (version >= 2) {
    if (!f.is_dataset("/particles/frozen"))
      throw InputError(f.path() + ": /particles/frozen is missing (required in granseis.state v" +
                       std::to_string(version) + ")");
    p.frozen = f.read_uint8("/particles/frozen", n);
    for (std::size_t i = 0; i < p.frozen.size(); ++i)
      if (p.frozen[i] > 1)
        throw InputError(f.path() + ": /particles/frozen[" + std::to_string(i) + "] is " +
                         std::to_string(p.frozen[i]) + " (0 mobile or 1 frozen)");
  }

  // /particles/body, body_x, body_y: since v3 (disk sliders); older files have no members.
  if (version >= 3) {
    for (const char* d : {"/particles/body", "/particles/body_x", "/particles/body_y"})
      if (!f.is_dataset(d))
        throw InputError(f.path() + ": " + d + " is missing (required in granseis.state v" +
                         std::to_string(version) + ")");
    p.body = f.read_int32("/particles/body", n);
    p.body_x = f.read_doubles("/particles/body_x", n);
    p.body_y = f.read_doubles("/particles/body_y", n);
  }

  const long long nw = static_cast<long long>(f.shape("/walls/kind").at(0));
  const auto wk = f.read_int32("/walls/kind", nw);
  const auto wm = f.read_int32("/walls/material", nw);
  const auto wb = f.read_int32("/walls/body", nw);
  std::vector<dem::WallElement> el(static_cast<std::size_t>(nw));
  for (const auto& c : kWallFields) {
    const auto v = f.read_doubles(std::string("/walls/") + c.name, nw);
    for (std::size_t k = 0; k < el.size(); ++k) el[k].*c.member = v[k];
  }
  for (std::size_t k = 0; k < el.size(); ++k) {
    if (wk[k] < 0 || wk[k] > 3) throw InputError(f.path() + ": /walls/kind: unknown kind " + std::to_string(wk[k]));
    el[k].kind = static_cast<dem::WallKind>(wk[k]);
    el[k].material = wm[k];
    el[k].body = wb[k];
  }

  const long long nb = static_cast<long long>(f.shape("/bodies/x").at(0));
  std::vector<dem::RigidBody> bodies(static_cast<std::size_t>(nb));
  for (const auto& c : kBodyFields) {
    const auto v = f.read_doubles(std::string("/bodies/") + c.name, nb);
    for (std::size_t k = 0; k < bodies.size(); ++k) bodies[k].*c.member = v[k];
  }
  const auto lock = f.read_uint8("/bodies/lock_rotation", nb);
  const auto grav = f.read_uint8("/bodies/gravity", nb);
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    bodies[k].lock_rotation = lock[k] != 0;
    bodies[k].gravity = grav[k] != 0;
    sys.add_body(bodies[k]);
  }
  for (std::size_t i = 0; i < p.body.size(); ++i)
    if (p.body[i] < -1 || p.body[i] >= nb)
      throw InputError(f.path() + ": /particles/body[" + std::to_string(i) + "] is " +
                       std::to_string(p.body[i]) + " (-1 or a body index below " +
                       std::to_string(nb) + ")");
  for (const auto& e : el) {
    if (e.body >= nb) throw InputError(f.path() + ": /walls/body refers to a missing body");
    sys.walls().elements.push_back(e);
  }

  const long long nc = static_cast<long long>(f.shape("/contacts/kind").at(0));
  const auto ck = f.read_int32("/contacts/kind", nc);
  const auto ca = f.read_int64("/contacts/a", nc);
  const auto cb = f.read_int64("/contacts/b", nc);
  const auto xt = f.read_doubles("/contacts/xi_t_x", nc);
  const auto yt = f.read_doubles("/contacts/xi_t_y", nc);
  const auto xr = f.read_doubles("/contacts/xi_r_x", nc);
  const auto yr = f.read_doubles("/contacts/xi_r_y", nc);
  std::vector<dem::ContactRecord> hist(static_cast<std::size_t>(nc));
  for (std::size_t k = 0; k < hist.size(); ++k) {
    hist[k].kind = ck[k];
    hist[k].a = ca[k];
    hist[k].b = cb[k];
    hist[k].history = dem::ContactHistory{xt[k], yt[k], xr[k], yr[k]};
  }

  Scene s{std::move(sys), read_info(f)};
  s.info.timescales.dt *= overrides.dt_scale;
  s.info.timescales.dt_factor *= overrides.dt_scale;
  if (s.info.spring.attached &&
      (s.info.spring.body < 0 || s.info.spring.body >= static_cast<int>(nb)))
    throw InputError(f.path() + ": /spring: body " + std::to_string(s.info.spring.body) + " does not exist");
  install_spring(s.system, s.info.spring);
  if (overrides.drop_history) hist.clear();
  s.system.set_time(f.attr_double("/run", "time"), f.attr_int("/run", "step"));
  try {
    s.system.set_contact_history(hist);
    s.system.setup(/*compute_forces=*/overrides.changes_forces());
  } catch (const UsageError& e) {
    throw InputError(f.path() + ": invalid state: " + e.what());
  }
  return s;
}

Scene load_state(const std::string& path, int threads, const StateOverrides& overrides) {
  const File f = File::open(path, io::Mode::read);
  io::require_schema(f, io::kStateSchema);
  return read_state(f, threads, overrides);
}

void save_state(const std::string& path, const Scene& s, const io::Provenance& prov) {
  io::write_output(path, io::kStateSchema, prov, [&](File& f) { write_state(f, s); });
}

}  // namespace gs::scene
