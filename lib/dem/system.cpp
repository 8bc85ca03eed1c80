#include "dem/system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "dem/implicit_walls.hpp"
#include "dem/integrator.hpp"
#include "dem/pair_loop.hpp"

namespace gs::dem {

namespace {

double sq(double v) { return v * v; }

std::string describe_particle(const Particles& p, std::size_t i) {
  std::ostringstream os;
  os << "particle " << p.id[i] << " (index " << i << ")";
  if (p.body[i] >= 0) os << ", a member of rigid body " << p.body[i] << ",";
  return os.str();
}

// Contact of a disk whose centre is (dx, dy) from the nearest point of an element: true with
// the unit normal and overlap if that point lies inside the disk.
bool point_contact(double dx, double dy, double R, double& nx, double& ny, double& delta) {
  const double rsq = dx * dx + dy * dy;
  if (rsq >= R * R || rsq == 0) return false;
  const double r = std::sqrt(rsq);
  nx = dx / r;
  ny = dy / r;
  delta = R - r;
  return true;
}

// Contact of a disk (centre px, py in the element's image, radius R) with a wall element.
// On contact returns true with the unit normal (wall -> disk) and the overlap.
bool wall_contact(const WallLab& w, double px, double py, double R, double& nx, double& ny,
                  double& delta) {
  switch (w.kind) {
    case WallKind::line: {
      const double s = (px - w.x0) * w.x1 + (py - w.y0) * w.y1;
      const double d = std::fabs(s);
      if (d >= R || d == 0) return false;
      nx = s > 0 ? w.x1 : -w.x1;
      ny = s > 0 ? w.y1 : -w.y1;
      delta = R - d;
      return true;
    }
    case WallKind::segment: {
      const double ex = w.x1 - w.x0, ey = w.y1 - w.y0;
      const double t = ((px - w.x0) * ex + (py - w.y0) * ey) / (ex * ex + ey * ey);
      if (!(t > 0 && t < 1)) return false;
      return point_contact(px - (w.x0 + t * ex), py - (w.y0 + t * ey), R, nx, ny, delta);
    }
    case WallKind::vertex: {
      const double dxv = px - w.x0, dyv = py - w.y0;
      if (dxv * w.x1 + dyv * w.y1 > 0 || dxv * w.x2 + dyv * w.y2 > 0) return false;
      return point_contact(dxv, dyv, R, nx, ny, delta);
    }
    case WallKind::arc: {
      const double dxv = px - w.x0, dyv = py - w.y0;
      const double d = std::sqrt(dxv * dxv + dyv * dyv);
      if (d == 0 || d > w.r) return false;
      if (dxv * w.mx + dyv * w.my < w.cos_half * d) return false;  // outside angular range
      const double del = R + d - w.r;
      if (del <= 0) return false;
      nx = -dxv / d;
      ny = -dyv / d;
      delta = del;
      return true;
    }
  }
  return false;
}

// The calling thread's static share [begin, end) of n items (the whole range outside a
// parallel region). Work is split by index only, so no result depends on the thread count.
std::pair<std::size_t, std::size_t> thread_share(std::size_t n) {
  const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
  const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
  return {n * t / nt, n * (t + 1) / nt};
}

}  // namespace

System::System(const Box& box, const SystemConfig& cfg)
    : box_(box), cfg_(cfg), nl_(std::make_unique<NeighborList>()) {}
System::~System() = default;
System::System(System&&) noexcept = default;
System& System::operator=(System&&) noexcept = default;

std::size_t System::add_particle(double x, double y, double radius, double density, int type,
                                 double vx, double vy, double omega) {
  return add_particle_with_mass(x, y, radius, sphere_mass(radius, density), type, vx, vy, omega);
}

std::size_t System::add_particle_with_mass(double x, double y, double radius, double mass,
                                           int type, double vx, double vy, double omega) {
  const double inertia = inertia_factor(cfg_.inertia) * mass * radius * radius;
  const std::size_t i =
      p_.add(x, y, radius, mass, inertia, type, static_cast<std::int64_t>(p_.size()));
  p_.vx[i] = vx;
  p_.vy[i] = vy;
  p_.omega[i] = omega;
  ready_ = false;
  return i;
}

int System::add_material(const PairMaterial& m) {
  materials_.push_back(m);
  ready_ = false;
  return static_cast<int>(materials_.size() - 1);
}

void System::set_pair_material(int ti, int tj, int material) {
  if (ti < 0 || tj < 0) throw UsageError("set_pair_material: negative particle type");
  const int nt = std::max({ntypes_, ti + 1, tj + 1});
  if (nt != ntypes_) {
    std::vector<int> t(static_cast<std::size_t>(nt * nt), -1);
    for (int a = 0; a < ntypes_; ++a)
      for (int b = 0; b < ntypes_; ++b)
        t[static_cast<std::size_t>(a * nt + b)] = type_material_[static_cast<std::size_t>(a * ntypes_ + b)];
    type_material_.swap(t);
    ntypes_ = nt;
  }
  type_material_[static_cast<std::size_t>(ti * ntypes_ + tj)] = material;
  type_material_[static_cast<std::size_t>(tj * ntypes_ + ti)] = material;
  ready_ = false;
}

int System::pair_material(int ti, int tj) const {
  if (ti < 0 || tj < 0 || ti >= ntypes_ || tj >= ntypes_) return -1;
  return type_material_[static_cast<std::size_t>(ti * ntypes_ + tj)];
}

int System::add_body(const RigidBody& b) {
  bodies_.push_back(b);
  ready_ = false;
  return static_cast<int>(bodies_.size() - 1);
}

std::size_t System::add_body_member(int body, double bx, double by, double radius,
                                    double mass, int type) {
  if (body < 0 || body >= static_cast<int>(bodies_.size()))
    throw UsageError("add_body_member: unknown body " + std::to_string(body));
  const std::size_t i = add_particle_with_mass(0, 0, radius, mass, type);
  p_.body[i] = body;
  p_.body_x[i] = bx;
  p_.body_y[i] = by;
  return i;
}

void System::update_body_rotations() {
  body_cos_.resize(bodies_.size());
  body_sin_.resize(bodies_.size());
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    body_cos_[b] = std::cos(bodies_[b].theta);
    body_sin_[b] = std::sin(bodies_[b].theta);
  }
}

void System::place_members(bool positions) {
  update_body_rotations();
  for (std::size_t i : members_) {
    const std::size_t b = static_cast<std::size_t>(p_.body[i]);
    const RigidBody& rb = bodies_[b];
    const double c = body_cos_[b], s = body_sin_[b];
    const double rx = c * p_.body_x[i] - s * p_.body_y[i];
    const double ry = s * p_.body_x[i] + c * p_.body_y[i];
    if (positions) {
      double xi = rb.x + rx;
      if (box_.periodic_x) xi = box_.x0 + (xi - box_.x0) - box_.length * std::floor((xi - box_.x0) / box_.length);
      p_.x[i] = xi;
      p_.y[i] = rb.y + ry;
    }
    p_.vx[i] = rb.vx - rb.omega * ry;
    p_.vy[i] = rb.vy + rb.omega * rx;
    p_.omega[i] = rb.omega;
  }
}

void System::add_member_reactions() {
  // body_cos_, body_sin_ are the pose's of this step (update_wall_lab, after the drift).
  for (std::size_t i : members_) {
    const std::size_t b = static_cast<std::size_t>(p_.body[i]);
    RigidBody& rb = bodies_[b];
    const double c = body_cos_[b], s = body_sin_[b];
    const double rx = c * p_.body_x[i] - s * p_.body_y[i];
    const double ry = s * p_.body_x[i] + c * p_.body_y[i];
    rb.contact_fx += p_.fx[i];
    rb.contact_fy += p_.fy[i];
    rb.contact_torque += rx * p_.fy[i] - ry * p_.fx[i] + p_.torque[i];
  }
}

void System::set_dt(double dt) {
  if (!(std::isfinite(dt) && dt > 0)) throw UsageError("dt must be finite and > 0");
  cfg_.dt = dt;
}

void System::validate() const {
  if (!(std::isfinite(cfg_.dt) && cfg_.dt > 0))
    throw UsageError("dem: dt = " + std::to_string(cfg_.dt) + " (must be finite and > 0)");
  if (!(box_.length > 0 && box_.y_hi > box_.y_lo))
    throw UsageError("dem: box must have length > 0 and y_hi > y_lo");
  if (!(std::isfinite(cfg_.gravity_x) && std::isfinite(cfg_.gravity_y)))
    throw UsageError("dem: gravity must be finite");
  if (!(cfg_.skin >= 0)) throw UsageError("dem: skin must be >= 0");
  if (!(cfg_.max_overlap_fraction > 0)) throw UsageError("dem: max_overlap_fraction must be > 0");
  cfg_.law.validate();
  for (std::size_t m = 0; m < materials_.size(); ++m)
    materials_[m].validate("dem: material " + std::to_string(m));
  double rmax = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    // The name is built only for the message (formatting it for every disk costs ~1 s at
    // 10^6 disks on every setup and resume).
    auto who = [&] { return "dem: " + describe_particle(p_, i); };
    if (!(p_.radius[i] > 0 && std::isfinite(p_.radius[i]))) throw UsageError(who() + ": radius must be > 0");
    if (!(p_.mass[i] > 0 && std::isfinite(p_.mass[i]))) throw UsageError(who() + ": mass must be > 0");
    if (p_.frozen[i] && p_.body[i] >= 0)
      throw UsageError(who() + ": frozen and a body member (a disk is one or the other)");
    if (p_.frozen[i] && (p_.vx[i] != 0 || p_.vy[i] != 0 || p_.omega[i] != 0))
      throw UsageError(who() + ": frozen but moving (a frozen disk must be at rest)");
    if (p_.type[i] < 0 || p_.type[i] >= ntypes_)
      throw UsageError(who() + ": type " + std::to_string(p_.type[i]) + " has no pair material");
    if (!(std::isfinite(p_.x[i]) && std::isfinite(p_.y[i]) && std::isfinite(p_.vx[i]) &&
          std::isfinite(p_.vy[i]) && std::isfinite(p_.omega[i])))
      throw InputError(who() + ": non-finite position or velocity");
    if (p_.y[i] < box_.y_lo || p_.y[i] > box_.y_hi ||
        (!box_.periodic_x && (p_.x[i] < box_.x0 || p_.x[i] > box_.x0 + box_.length)))
      throw InputError(who() + ": outside the box");
    rmax = std::max(rmax, p_.radius[i]);
  }
  // Every type pair that occurs needs a material.
  std::vector<char> present(static_cast<std::size_t>(std::max(ntypes_, 1)), 0);
  for (std::int32_t t : p_.type) present[static_cast<std::size_t>(t)] = 1;
  for (int a = 0; a < ntypes_; ++a)
    for (int b = 0; b < ntypes_; ++b) {
      if (!present[static_cast<std::size_t>(a)] || !present[static_cast<std::size_t>(b)]) continue;
      const int m = pair_material(a, b);
      if (m < 0 || m >= static_cast<int>(materials_.size()))
        throw UsageError("dem: no pair material for particle types " + std::to_string(a) +
                         " and " + std::to_string(b));
    }
  const double skin = cfg_.skin > 0 ? cfg_.skin : 0.5 * rmax;
  if (box_.periodic_x && box_.length < 2 * (2 * rmax + skin))
    throw UsageError("dem: periodic box length " + std::to_string(box_.length) +
                     " m is below twice the neighbour cut-off (2 (2 R_max + skin))");
  for (std::size_t e = 0; e < walls_.size(); ++e) {
    const WallElement& w = walls_.elements[e];
    const std::string who = "dem: wall element " + std::to_string(e);
    if (w.material < 0 || w.material >= static_cast<int>(materials_.size()))
      throw UsageError(who + ": unknown material " + std::to_string(w.material));
    if (w.body >= static_cast<int>(bodies_.size()) || w.body < -1)
      throw UsageError(who + ": unknown body " + std::to_string(w.body));
    if (w.kind == WallKind::line && !(w.x1 * w.x1 + w.y1 * w.y1 > 0.5))
      throw UsageError(who + ": line normal must be non-zero");
    if (w.kind == WallKind::segment) {
      const double len = std::hypot(w.x1 - w.x0, w.y1 - w.y0);
      if (!(len > 0)) throw UsageError(who + ": segment of zero length");
      if (box_.periodic_x && len + 2 * (rmax + skin) > 0.5 * box_.length)
        throw UsageError(who + ": segment longer than half the periodic box (split it)");
    }
    if (w.kind == WallKind::arc) {
      if (!(w.r > 0)) throw UsageError(who + ": arc radius must be > 0");
      if (!(w.theta_end > w.theta_begin && w.theta_end - w.theta_begin < 2 * M_PI))
        throw UsageError(who + ": arc needs theta_begin < theta_end < theta_begin + 2 pi");
    }
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const RigidBody& rb = bodies_[b];
    if (!(rb.mass > 0 && std::isfinite(rb.mass)))
      throw UsageError("dem: body " + std::to_string(b) + ": mass must be > 0");
    if (!rb.lock_rotation && !(rb.inertia > 0 && std::isfinite(rb.inertia)))
      throw UsageError("dem: body " + std::to_string(b) + ": inertia must be > 0 (or lock rotation)");
  }
}

void System::update_wall_lab() {
  const std::size_t ne = walls_.size();
  wall_lab_.resize(ne);
  update_body_rotations();
  for (std::size_t e = 0; e < ne; ++e) {
    const WallElement& w = walls_.elements[e];
    double c = 1, s = 0, ox = 0, oy = 0;
    if (w.body >= 0) {
      const std::size_t bi = static_cast<std::size_t>(w.body);
      c = body_cos_[bi];
      s = body_sin_[bi];
      ox = bodies_[bi].x;
      oy = bodies_[bi].y;
    }
    auto pt = [&](double x, double y, double& X, double& Y) {
      X = ox + (c * x - s * y);
      Y = oy + (s * x + c * y);
    };
    auto dir = [&](double x, double y, double& X, double& Y) {
      X = c * x - s * y;
      Y = s * x + c * y;
    };
    WallLab& L = wall_lab_[e];
    L.kind = w.kind;
    L.r = w.r;
    switch (w.kind) {
      case WallKind::line:
        pt(w.x0, w.y0, L.x0, L.y0);
        dir(w.x1, w.y1, L.x1, L.y1);
        L.refx = L.x0;
        L.refy = L.y0;
        L.reach = std::numeric_limits<double>::infinity();
        break;
      case WallKind::segment:
        pt(w.x0, w.y0, L.x0, L.y0);
        pt(w.x1, w.y1, L.x1, L.y1);
        L.refx = 0.5 * (L.x0 + L.x1);
        L.refy = 0.5 * (L.y0 + L.y1);
        L.reach = 0.5 * std::hypot(L.x1 - L.x0, L.y1 - L.y0);
        break;
      case WallKind::vertex:
        pt(w.x0, w.y0, L.x0, L.y0);
        dir(w.x1, w.y1, L.x1, L.y1);
        dir(w.x2, w.y2, L.x2, L.y2);
        L.refx = L.x0;
        L.refy = L.y0;
        L.reach = 0;
        break;
      case WallKind::arc: {
        pt(w.x0, w.y0, L.x0, L.y0);
        // Body-frame mid direction and half opening, fixed since set-up.
        dir(arc_const_[3 * e], arc_const_[3 * e + 1], L.mx, L.my);
        L.cos_half = arc_const_[3 * e + 2];
        L.refx = L.x0;
        L.refy = L.y0;
        L.reach = w.r;
        break;
      }
    }
  }
}

void System::setup(bool compute_forces_now) {
  // Members first: validate() checks every disk's position, a member's is its body's pose.
  members_.clear();
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.body[i] == -1) continue;
    if (p_.body[i] < -1 || p_.body[i] >= static_cast<std::int32_t>(bodies_.size()))
      throw UsageError("dem: " + describe_particle(p_, i) + " belongs to no existing body");
    members_.push_back(i);
  }
  place_members(/*positions=*/true);
  validate();
  double rmax = 0;
  for (double r : p_.radius) rmax = std::max(rmax, r);
  const double skin = cfg_.skin > 0 ? cfg_.skin : 0.5 * rmax;
  nl_->configure(box_.x0, box_.length, box_.periodic_x, box_.y_lo, box_.y_hi, skin);
  compute_kick_factors(p_, cfg_.dt, inertia_factor(cfg_.inertia), kick_);
  // The stable caps treat a member as part of a body far heavier in rotation than a disk.
  radius_over_inertia_.resize(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i)
    radius_over_inertia_[i] = p_.free(i) ? p_.radius[i] / p_.inertia[i] : 0.0;
  // A member is part of a body, like a wall: a grain's overlap with it counts against the
  // grain's radius (a liner much smaller than the grains would otherwise set the abort).
  overlap_radius_.resize(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i)
    overlap_radius_[i] = p_.body[i] >= 0 ? std::numeric_limits<double>::infinity() : p_.radius[i];
  arc_const_.assign(3 * walls_.size(), 0.0);
  for (std::size_t e = 0; e < walls_.size(); ++e) {
    const WallElement& w = walls_.elements[e];
    if (w.kind != WallKind::arc) continue;
    const double mid = 0.5 * (w.theta_begin + w.theta_end);
    arc_const_[3 * e] = std::cos(mid);
    arc_const_[3 * e + 1] = std::sin(mid);
    arc_const_[3 * e + 2] = std::cos(0.5 * (w.theta_end - w.theta_begin));
  }
  if (box_.periodic_x) wrap_periodic_x(p_, box_.x0, box_.length);
  update_wall_lab();
  nl_->build(p_, bodies_, wall_lab_, walls_.elements);
  coef_builds_ = -1;  // a new list (configure() restarts the build count)
  apply_pending_history();
  built_walls_ = walls_.size();
  ready_ = true;
  if (compute_forces_now) compute_forces(/*update_history=*/false, /*kick=*/false);
}

void System::apply_pending_history() {
  PairList& P = nl_->pairs;
  WallList& W = nl_->walls;
  for (const ContactRecord& r : pending_history_) {
    if (r.kind == 0) {
      const std::int32_t a = static_cast<std::int32_t>(std::min(r.a, r.b));
      const std::int32_t b = static_cast<std::int32_t>(std::max(r.a, r.b));
      // Pairs are sorted by (i, j): binary search on the composite key.
      std::size_t lo = 0, hi = P.size();
      while (lo < hi) {
        const std::size_t mid = (lo + hi) / 2;
        if (P.i[mid] < a || (P.i[mid] == a && P.j[mid] < b)) lo = mid + 1;
        else hi = mid;
      }
      if (lo < P.size() && P.i[lo] == a && P.j[lo] == b) {
        P.history[lo] = r.history;
        P.touch[lo] = 1;
      }
    } else {
      for (std::size_t k = static_cast<std::size_t>(W.offset[static_cast<std::size_t>(r.a)]);
           k < static_cast<std::size_t>(W.offset[static_cast<std::size_t>(r.a) + 1]); ++k)
        if (W.element[k] == r.b) {
          W.history[k] = r.history;
          W.touch[k] = 1;
        }
    }
  }
  pending_history_.clear();
}

void System::set_contact_history(const std::vector<ContactRecord>& records) {
  for (const ContactRecord& r : records) {
    const auto n = static_cast<std::int64_t>(p_.size());
    const bool ok = r.kind == 0 ? (r.a >= 0 && r.a < n && r.b >= 0 && r.b < n && r.a != r.b)
                                : (r.kind == 1 && r.a >= 0 && r.a < n && r.b >= 0 &&
                                   r.b < static_cast<std::int64_t>(walls_.size()));
    if (!ok) throw InputError("dem: contact history record refers to unknown particles or walls");
  }
  pending_history_ = records;
  if (ready_) apply_pending_history();
}

std::vector<ContactRecord> System::contact_history() const {
  std::vector<ContactRecord> out;
  const PairList& P = nl_->pairs;
  for (std::size_t k = 0; k < P.size(); ++k)
    if (P.touch[k]) out.push_back(ContactRecord{0, P.i[k], P.j[k], P.history[k]});
  const WallList& W = nl_->walls;
  for (std::size_t k = 0; k < W.size(); ++k)
    if (W.touch[k]) out.push_back(ContactRecord{1, W.particle[k], W.element[k], W.history[k]});
  return out;
}

void System::update_pair_coefficients(const ContactStep& cs) {
  const PairList& P = nl_->pairs;
  const std::size_t np = P.size();
  pair_coef_.resize(np);
  const double* rad = p_.radius.data();
  const double* m = p_.mass.data();
  const double* inert = p_.inertia.data();
  const std::uint8_t* frz = p_.frozen.data();
  const std::int32_t* member_of = p_.body.data();
  // pair_granular's mass_rigid rule: a body member counts with its body's total mass.
  auto contact_mass = [&](std::size_t q) {
    return member_of[q] >= 0 ? bodies_[static_cast<std::size_t>(member_of[q])].mass : m[q];
  };
  for (std::size_t k = 0; k < np; ++k) {
    const std::size_t i = static_cast<std::size_t>(P.i[k]), j = static_cast<std::size_t>(P.j[k]);
    PairConstants& c = pair_coef_[k];
    const double radsum = rad[i] + rad[j];
    c.r_eff = rad[i] * rad[j] / radsum;
    // pair_granular's freeze rule: against a frozen disk m_eff is the mobile disk's mass.
    const bool fi = frz[i] != 0, fj = frz[j] != 0;
    const double mi = contact_mass(i), mj = contact_mass(j);
    c.m_eff = fi ? mj : fj ? mi : mi * mj / (mi + mj);
    c.inv_mass_n = (fi ? 0.0 : 1.0 / mi) + (fj ? 0.0 : 1.0 / mj);
    c.cap_n = c.inv_mass_n > 0 ? detail::stable_cap(c.inv_mass_n, cs)
                               : std::numeric_limits<double>::infinity();
    c.material = type_material_[static_cast<std::size_t>(p_.type[i] * ntypes_ + p_.type[j])];
    const PairMaterial& mat = materials_[static_cast<std::size_t>(c.material)];
    const bool ri = p_.free(i), rj = p_.free(j);
    const double inv_mass_r =
        c.r_eff * c.r_eff * ((ri ? 1.0 / inert[i] : 0.0) + (rj ? 1.0 / inert[j] : 0.0));
    c.gamma_r = mat.has_rolling() ? detail::stable_eta(mat.gamma_r, inv_mass_r, cs) : 0.0;
  }
  coef_builds_ = nl_->builds;
  coef_dt_ = cs.dt;
}

int System::threads() const { return cfg_.threads > 0 ? cfg_.threads : omp_get_max_threads(); }

void System::compute_forces(bool update_history, bool kick) {
  const int nt = threads();
  ContactStep cs;
  cs.dt = cfg_.dt;
  cs.update_history = update_history;
  // stable-implicit-walls is `stable` for the law; the wall loop hands the contacts whose
  // tangential cap would bind to the implicit dashpot (implicit_walls.hpp).
  const bool implicit_walls = cfg_.law.damping_mode == DampingMode::stable_implicit_walls;
  cs.damping_mode = implicit_walls ? DampingMode::stable : cfg_.law.damping_mode;
  cs.stable_safety = cfg_.law.stable_safety;
  if (coef_builds_ != nl_->builds || coef_dt_ != cs.dt) update_pair_coefficients(cs);

  const double* x = p_.x.data();
  const double* y = p_.y.data();
  const double* vx = p_.vx.data();
  const double* vy = p_.vy.data();
  const double* w = p_.omega.data();
  const double* rad = p_.radius.data();
  const double* m = p_.mass.data();
  const double* inert = p_.inertia.data();
  const std::uint8_t* frz = p_.frozen.data();
  const std::int32_t* member = p_.body.data();
  const PairMaterial* mats = materials_.data();
  const NeighborList& nl = *nl_;

  PairList& P = nl_->pairs;
  WallList& W = nl_->walls;
  const long nw = static_cast<long>(W.size());
  if (implicit_walls) {
    implicit_flag_.assign(W.size(), 0);
    implicit_slot_.resize(W.size());
  }
  std::uint8_t* implicit_flag = implicit_flag_.data();
  ImplicitWallContact* implicit_slot = implicit_slot_.data();
  const WallLab* lab = wall_lab_.data();
  const WallElement* el = walls_.elements.data();
  const RigidBody* bod = bodies_.data();
  double* fx = p_.fx.data();
  double* fy = p_.fy.data();
  double* tq = p_.torque.data();
  const std::size_t n = p_.size();
  const double gx = cfg_.gravity_x, gy = cfg_.gravity_y;
  PairLoopData pairs;
  pairs.x = x;
  pairs.y = y;
  pairs.vx = vx;
  pairs.vy = vy;
  pairs.omega = w;
  pairs.radius = rad;
  pairs.radius_over_inertia = radius_over_inertia_.data();
  pairs.overlap_radius = overlap_radius_.data();
  pairs.particles = n;
  pairs.pairs = &P;
  pairs.constants = pair_coef_.data();
  pairs.materials = mats;
  pairs.neighbors = nl_.get();
  pairs.step = cs;
  pairs.batched = kPairBatchAvailable && cfg_.batched_pairs;

  // One parallel region: on each thread's share of the particles (pair_loop.hpp), the cross
  // pairs and (split by candidate) the walls, a barrier, then the pair sums, walls and
  // gravity per particle, in a fixed order, and in a step the second half kick.
  double max_ratio = 0;
  std::uint64_t wide_batches = 0, wide_pairs = 0;
#pragma omp parallel num_threads(nt) reduction(max : max_ratio) reduction(+ : wide_batches, wide_pairs) \
    if (static_cast<long>(n) >= kParallelMin)
  {
    const auto share = thread_share(n);
    const std::size_t pa = share.first, pb = share.second;
    PairLoop loop(pairs, pa, pb);
    loop.evaluate_cross_pairs();

    // --- walls: one independent result per candidate ---
#pragma omp for schedule(static)
    for (long k = 0; k < nw; ++k) {
      const std::size_t sk = static_cast<std::size_t>(k);
      const std::size_t i = static_cast<std::size_t>(W.particle[sk]);
      const std::size_t e = static_cast<std::size_t>(W.element[sk]);
      const WallLab& L = lab[e];
      const double px = L.kind == WallKind::line ? x[i] : L.refx + nl.dx(x[i], L.refx);
      const double py = y[i];
      ContactGeometry g;
      if (!wall_contact(L, px, py, rad[i], g.nx, g.ny, g.delta)) {
        W.touch[sk] = 0;
        W.history[sk] = ContactHistory{};
        W.fx[sk] = W.fy[sk] = W.t[sk] = W.bfx[sk] = W.bfy[sk] = W.bt[sk] = 0;
        continue;
      }
      g.r_i = rad[i];
      g.r_j = 0;
      g.r_eff = rad[i];
      g.wall = true;
      // The tangential force acts at the disk's surface point x_i - R_i n (lever arm R_i, as
      // in fix wall/gran); the body's reaction acts there too, conserving angular momentum.
      const double arm = rad[i];
      const double pcx = px - arm * g.nx, pcy = py - arm * g.ny;  // contact point
      double wvx = 0, wvy = 0, wom = 0, inv_mb = 0;
      const int b = el[e].body;
      if (b >= 0) {
        const RigidBody& rb = bod[b];
        wvx = rb.vx - rb.omega * (pcy - rb.y);
        wvy = rb.vy + rb.omega * (pcx - rb.x);
        wom = rb.omega;
        inv_mb = 1.0 / rb.mass;
      }
      ContactKinematics kin;
      kin.vx = vx[i] - wvx;
      kin.vy = vy[i] - wvy;
      kin.wsum = rad[i] * w[i];
      kin.wrel = w[i] - wom;
      kin.m_eff = m[i];
      kin.inv_mass_n = 1.0 / m[i] + inv_mb;
      kin.inv_mass_t = kin.inv_mass_n + rad[i] * arm / inert[i];
      kin.inv_mass_r = rad[i] * rad[i] / inert[i];
      const PairMaterial& mat = mats[el[e].material];
      ContactDamping dmp = contact_damping(g, kin, mat, cs);
      const double eta_t_exact = mat.x_gammat * (mat.eta_n0 * (dmp.a * kin.m_eff));  // uncapped
      const bool implicit = implicit_walls && dmp.eta_t < eta_t_exact;  // the cap binds
      if (implicit) dmp.eta_t = 0;
      const ContactForce f = evaluate_contact(g, kin, mat, dmp, W.history[sk], cs, !implicit);
      if (implicit) {
        ImplicitWallContact& c = implicit_slot[sk];
        c.entry = static_cast<std::int32_t>(k);
        c.tx = -g.ny;
        c.ty = g.nx;
        c.arm = arm;
        c.pcx = pcx;
        c.pcy = pcy;
        c.eta = eta_t_exact;
        c.k = mat.k_t;
        c.crit = mat.mu_t * std::fabs(f.fn);
        c.spring = f.ft_x * c.tx + f.ft_y * c.ty;
        c.hx = f.history.xt;
        c.hy = f.history.yt;
        c.dashpot = 0;
        implicit_flag[sk] = 1;
      }
      W.history[sk] = f.history;
      W.touch[sk] = 1;
      W.fx[sk] = f.fx;
      W.fy[sk] = f.fy;
      W.t[sk] = f.torque_i();
      W.bfx[sk] = -f.fx;
      W.bfy[sk] = -f.fy;
      if (b >= 0) {
        const RigidBody& rb = bod[b];
        W.bt[sk] = -((pcx - rb.x) * f.fy - (pcy - rb.y) * f.fx) - f.torque_roll;
      } else {
        W.bt[sk] = 0;
      }
      if (g.delta > max_ratio * rad[i] * (1 - 1e-12)) {
        const double ratio = g.delta / rad[i];
        if (ratio > max_ratio) max_ratio = ratio;
      }
    }
    // (the walls loop's barrier: every thread's cross pairs are done)
    loop.sum_into(fx, fy, tq);
    if (loop.max_overlap_ratio() > max_ratio) max_ratio = loop.max_overlap_ratio();
    wide_batches += loop.wide_batches();
    wide_pairs += loop.wide_pairs();
    // --- then walls (by element) and gravity, per particle ---
    for (std::size_t q = pa; q < pb; ++q) {
      double sfx = fx[q], sfy = fy[q], st = tq[q];
      for (std::int32_t c = W.offset[q]; c < W.offset[q + 1]; ++c) {
        const std::size_t e = static_cast<std::size_t>(c);
        if (!W.touch[e]) continue;
        sfx += W.fx[e];
        sfy += W.fy[e];
        st += W.t[e];
      }
      // A frozen disk's or a body member's force is the contact load it carries (no gravity:
      // it is held, or its body feels it).
      const bool held = frz[q] || member[q] >= 0;
      fx[q] = held ? sfx : sfx + m[q] * gx;
      fy[q] = held ? sfy : sfy + m[q] * gy;
      tq[q] = st;
    }
    if (kick && !implicit_walls) final_integrate(p_, kick_, share.first, share.second);
  }  // omp parallel
  max_overlap_ratio_ = max_ratio;
  wide_batches_ += wide_batches;
  wide_pairs_ += wide_pairs;

  // --- bodies: reactions in entry order (sorted by particle, element), then gravity and
  // the external wrench at the current pose ---
  for (RigidBody& rb : bodies_) rb.contact_fx = rb.contact_fy = rb.contact_torque = 0;
  for (std::size_t k = 0; k < W.size(); ++k) {
    if (!W.touch[k]) continue;
    const int b = el[static_cast<std::size_t>(W.element[k])].body;
    if (b < 0) continue;
    RigidBody& rb = bodies_[static_cast<std::size_t>(b)];
    rb.contact_fx += W.bfx[k];
    rb.contact_fy += W.bfy[k];
    rb.contact_torque += W.bt[k];
  }
  add_member_reactions();
  for (RigidBody& rb : bodies_) {
    Wrench ext{rb.ext_fx, rb.ext_fy, rb.ext_torque};
    if (rb.external) {
      const Wrench cb = rb.external(rb, time_);
      ext.fx += cb.fx;
      ext.fy += cb.fy;
      ext.torque += cb.torque;
    }
    rb.fx = rb.contact_fx + (rb.gravity ? rb.mass * gx : 0.0) + ext.fx;
    rb.fy = rb.contact_fy + (rb.gravity ? rb.mass * gy : 0.0) + ext.fy;
    rb.torque = rb.lock_rotation ? 0.0 : rb.contact_torque + ext.torque;
  }

  if (implicit_walls) {
    implicit_.clear();
    for (std::size_t k = 0; k < W.size(); ++k)
      if (implicit_flag_[k]) implicit_.push_back(implicit_slot_[k]);
    if (!apply_implicit_wall_dashpots(implicit_, p_, bodies_, walls_.elements, W, cfg_.dt))
      ++implicit_unconverged_;
    if (kick) {
#pragma omp parallel num_threads(nt) if (static_cast<long>(n) >= kParallelMin)
      {
        const auto share = thread_share(n);
        final_integrate(p_, kick_, share.first, share.second);
      }
    }
  }

  if (max_overlap_ratio_ > cfg_.max_overlap_fraction) throw_overlap();
}

// Rare path: the first offending contact, its ratio formed as the loops form it.
void System::throw_overlap() const {
  const PairList& P = nl_->pairs;
  const NeighborList& nl = *nl_;
  const Particles& p = p_;
  for (std::size_t k = 0; k < P.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(P.i[k]), j = static_cast<std::size_t>(P.j[k]);
    const double delx = nl.dx(p.x[i], p.x[j]);
    const double dely = p.y[i] - p.y[j];
    const double rsq = delx * delx + dely * dely;
    const double radsum = p.radius[i] + p.radius[j];
    if (!(rsq < radsum * radsum)) continue;
    const double ratio = (radsum - std::sqrt(rsq)) / std::min(overlap_radius_[i], overlap_radius_[j]);
    if (ratio > cfg_.max_overlap_fraction) {
      std::ostringstream os;
      os << "dem: step " << step_ << ": overlap " << ratio << " x min radius between "
         << describe_particle(p, i) << " and " << describe_particle(p, j)
         << " exceeds max_overlap_fraction " << cfg_.max_overlap_fraction;
      throw NumericalError(os.str());
    }
  }
  const WallList& W = nl_->walls;
  for (std::size_t k = 0; k < W.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(W.particle[k]);
    const WallLab& L = wall_lab_[static_cast<std::size_t>(W.element[k])];
    const double px = L.kind == WallKind::line ? p.x[i] : L.refx + nl.dx(p.x[i], L.refx);
    double nx = 0, ny = 0, delta = 0;
    if (!wall_contact(L, px, p.y[i], p.radius[i], nx, ny, delta)) continue;
    const double ratio = delta / p.radius[i];
    if (ratio > cfg_.max_overlap_fraction) {
      std::ostringstream os;
      os << "dem: step " << step_ << ": overlap " << ratio << " x radius of "
         << describe_particle(p, i) << " with wall element " << W.element[k]
         << " exceeds max_overlap_fraction " << cfg_.max_overlap_fraction;
      throw NumericalError(os.str());
    }
  }
  std::ostringstream os;
  os << "dem: step " << step_ << ": overlap " << max_overlap_ratio_
     << " x min radius exceeds max_overlap_fraction " << cfg_.max_overlap_fraction;
  throw NumericalError(os.str());
}

std::size_t System::first_bad_particle(std::size_t begin, std::size_t end) const {
  const double* x = p_.x.data();
  const double* y = p_.y.data();
  const double* vx = p_.vx.data();
  const double* vy = p_.vy.data();
  const double* w = p_.omega.data();
  const double ylo = box_.y_lo, yhi = box_.y_hi;
  const double xlo = box_.x0, xhi = box_.x0 + box_.length;
  const bool px = box_.periodic_x;
  for (std::size_t i = begin; i < end; ++i) {
    const bool finite = std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(vx[i]) &&
                        std::isfinite(vy[i]) && std::isfinite(w[i]);
    const bool inside = y[i] >= ylo && y[i] <= yhi && (px || (x[i] >= xlo && x[i] <= xhi));
    if (!(finite && inside)) return i;
  }
  return end;
}

void System::throw_bad_particle(std::size_t i) const {
  const double* x = p_.x.data();
  const double* y = p_.y.data();
  std::ostringstream os;
  os << "dem: step " << step_ << ": " << describe_particle(p_, i);
  if (!(std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(p_.vx[i]) &&
        std::isfinite(p_.vy[i]) && std::isfinite(p_.omega[i])))
    os << " has a non-finite position or velocity (NaN/inf)";
  else
    os << " left the box at (" << x[i] << ", " << y[i] << ") m";
  throw NumericalError(os.str());
}

void System::check_bodies() const {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const RigidBody& rb = bodies_[b];
    if (!(std::isfinite(rb.x) && std::isfinite(rb.y) && std::isfinite(rb.theta) &&
          std::isfinite(rb.vx) && std::isfinite(rb.vy) && std::isfinite(rb.omega)))
      throw NumericalError("dem: step " + std::to_string(step_) + ": rigid body " +
                           std::to_string(b) + " has a non-finite state");
  }
}

void System::step() {
  if (!ready_) throw UsageError("dem: System::step() before setup()");
  if (walls_.size() != built_walls_)
    throw UsageError("dem: walls were added after setup(); call setup() again");
  const double dt = cfg_.dt;
  if (kick_.dt != dt) compute_kick_factors(p_, dt, inertia_factor(cfg_.inertia), kick_);
  for (RigidBody& b : bodies_) initial_integrate(b, dt);
  time_ += dt;
  ++step_;
  // One pass over each thread's share of the particles: kick + drift, the state check, the
  // periodic wrap and the displacement test for the neighbour list (a share holding a bad
  // particle is left unwrapped: the error names the particle where it went).
  const std::size_t n = p_.size();
  const bool periodic = box_.periodic_x;
  std::size_t bad = n;
  int moved = 0;
#pragma omp parallel num_threads(threads()) reduction(min : bad) reduction(| : moved) if (static_cast<long>(n) >= kParallelMin)
  {
    const auto share = thread_share(n);
    initial_integrate(p_, kick_, share.first, share.second);
    const std::size_t b = first_bad_particle(share.first, share.second);
    if (b < share.second) {
      bad = b;
    } else {
      if (periodic) wrap_periodic_x(p_, box_.x0, box_.length, share.first, share.second);
      if (nl_->moved(p_, share.first, share.second)) moved = 1;
    }
  }
  if (bad < n) throw_bad_particle(bad);
  check_bodies();
  if (!members_.empty()) {
    place_members(/*positions=*/true);
    for (std::size_t i : members_)
      if (!moved && nl_->moved(p_, i, i + 1)) moved = 1;
  }
  update_wall_lab();
  if (moved || nl_->needs_rebuild_bodies(p_, bodies_))
    nl_->build(p_, bodies_, wall_lab_, walls_.elements);
  compute_forces(/*update_history=*/true, /*kick=*/true);
  for (RigidBody& b : bodies_) final_integrate(b, dt);
  if (!members_.empty()) place_members(/*positions=*/false);  // full-step velocities
}

void System::run(std::int64_t nsteps) {
  for (std::int64_t s = 0; s < nsteps; ++s) step();
}

double System::kinetic_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.body[i] < 0) e += 0.5 * p_.mass[i] * (sq(p_.vx[i]) + sq(p_.vy[i])) + 0.5 * p_.inertia[i] * sq(p_.omega[i]);
  return e;
}

std::size_t System::contact_count() const {
  std::size_t c = 0;
  for (std::uint8_t t : nl_->pairs.touch) c += t;
  for (std::uint8_t t : nl_->walls.touch) c += t;
  return c;
}

Wrench System::wall_reaction(int element) const {
  Wrench r;
  const WallList& W = nl_->walls;
  const bool on_body = element >= 0 && static_cast<std::size_t>(element) < walls_.size() &&
                       walls_.elements[static_cast<std::size_t>(element)].body >= 0;
  for (std::size_t k = 0; k < W.size(); ++k) {
    if (!W.touch[k] || W.element[k] != element) continue;
    r.fx += W.bfx[k];
    r.fy += W.bfy[k];
    if (on_body) {
      r.torque += W.bt[k];
    } else {
      // About the origin: contact point x_i - R_i n in the particle's own image.
      const std::size_t i = static_cast<std::size_t>(W.particle[k]);
      const double fx = -W.bfx[k], fy = -W.bfy[k];
      // Torque of -F at the contact point plus the reaction of the particle's wall torque.
      const double px = p_.x[i], py = p_.y[i];
      r.torque += -(px * fy - py * fx) - W.t[k];
    }
  }
  return r;
}

std::int64_t System::neighbor_builds() const { return nl_->builds; }
double System::max_overlap_ratio() const { return max_overlap_ratio_; }

}  // namespace gs::dem
