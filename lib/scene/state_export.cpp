#include "scene/state_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "core/error.hpp"
#include "io/atomic_output.hpp"

namespace gs::scene {

namespace {

using io::TableBlock;

std::vector<int> size_classes(const dem::Particles& p) {
  std::vector<double> radii(p.radius);
  std::sort(radii.begin(), radii.end());
  radii.erase(std::unique(radii.begin(), radii.end()), radii.end());
  std::vector<int> cls(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    cls[i] = static_cast<int>(std::lower_bound(radii.begin(), radii.end(), p.radius[i]) - radii.begin());
  return cls;
}

double hertz(const dem::PairMaterial& m, double r_eff, double delta) {
  return m.k_n * std::sqrt(r_eff) * std::pow(delta, 1.5);
}

struct Segments {
  std::vector<double> x1, y1, x2, y2, f;
  void add(double a, double b, double c, double d, double force = 0) {
    x1.push_back(a), y1.push_back(b), x2.push_back(c), y2.push_back(d), f.push_back(force);
  }
};

// A wall element's frame: lab coordinates of body-frame point (u, v).
struct Frame {
  double x = 0, y = 0, c = 1, s = 0;
  void lab(double u, double v, double& X, double& Y) const { X = x + c * u - s * v, Y = y + s * u + c * v; }
  void body(double X, double Y, double& u, double& v) const {
    const double dx = X - x, dy = Y - y;
    u = c * dx + s * dy, v = -s * dx + c * dy;
  }
};

double wrap(double x, const dem::Box& b) {
  if (!b.periodic_x) return x;
  return b.x0 + std::fmod(std::fmod(x - b.x0, b.length) + b.length, b.length);
}

Frame body_frame(const dem::System& sys, int body) {
  if (body < 0) return {};
  const auto& b = sys.body(body);
  return {wrap(b.x, sys.box()), b.y, std::cos(b.theta), std::sin(b.theta)};
}

// Overlap of disk (u, v, R) with a wall element in the element's frame; n = wall -> disk.
double wall_overlap(const dem::WallElement& e, double u, double v, double R, double& nu, double& nv) {
  switch (e.kind) {
    case dem::WallKind::line: {
      const double d = (u - e.x0) * e.x1 + (v - e.y0) * e.y1;
      nu = d >= 0 ? e.x1 : -e.x1, nv = d >= 0 ? e.y1 : -e.y1;
      return R - std::abs(d);
    }
    case dem::WallKind::segment: {
      const double ex = e.x1 - e.x0, ey = e.y1 - e.y0, l2 = ex * ex + ey * ey;
      const double t = ((u - e.x0) * ex + (v - e.y0) * ey) / l2;
      if (t <= 0 || t >= 1) return -1;
      const double fx = u - (e.x0 + t * ex), fy = v - (e.y0 + t * ey), d = std::hypot(fx, fy);
      if (d == 0) return -1;
      nu = fx / d, nv = fy / d;
      return R - d;
    }
    case dem::WallKind::vertex: {
      const double fx = u - e.x0, fy = v - e.y0, d = std::hypot(fx, fy);
      if (d == 0 || fx * e.x1 + fy * e.y1 > 0 || fx * e.x2 + fy * e.y2 > 0) return -1;
      nu = fx / d, nv = fy / d;
      return R - d;
    }
    case dem::WallKind::arc: {
      const double fx = u - e.x0, fy = v - e.y0, d = std::hypot(fx, fy);
      if (d == 0 || d > e.r) return -1;
      double th = std::atan2(fy, fx);
      if (th < e.theta_begin) th += 2 * M_PI;
      if (th > e.theta_end) return -1;
      nu = -fx / d, nv = -fy / d;
      return R + d - e.r;
    }
  }
  return -1;
}

void pair_contacts(const dem::System& sys, Segments& out) {
  const auto& p = sys.particles();
  const auto& box = sys.box();
  const std::size_t n = p.size();
  if (n == 0) return;
  auto consider = [&](std::size_t i, std::size_t j) {
    double dx = p.x[j] - p.x[i];
    if (box.periodic_x) dx -= box.length * std::round(dx / box.length);
    const double dy = p.y[j] - p.y[i];
    const double delta = p.radius[i] + p.radius[j] - std::hypot(dx, dy);
    const int m = sys.pair_material(p.type[i], p.type[j]);
    if (delta <= 0 || m < 0 || (p.frozen[i] && p.frozen[j])) return;  // frozen pairs: never evaluated
    const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
    out.add(p.x[i], p.y[i], p.x[i] + dx, p.y[i] + dy, hertz(sys.materials()[m], r_eff, delta));
  };
  const double cell = 2 * *std::max_element(p.radius.begin(), p.radius.end());
  // Cell lists of side >= 2 R_max keyed by (column, row); periodic columns wrap. With fewer
  // than 3 periodic columns the 3x3 neighbourhood would repeat cells: compare all pairs.
  const long ncol = box.periodic_x ? static_cast<long>(box.length / cell) : 0;
  if (box.periodic_x && ncol < 3) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) consider(i, j);
    return;
  }
  const double wcol = box.periodic_x ? box.length / ncol : cell;
  auto wrap_col = [&](long c) { return box.periodic_x ? ((c % ncol) + ncol) % ncol : c; };
  auto col_of = [&](double x) { return wrap_col(static_cast<long>(std::floor((x - box.x0) / wcol))); };
  auto row_of = [&](double y) { return static_cast<long>(std::floor((y - box.y_lo) / cell)); };
  std::map<std::pair<long, long>, std::vector<std::size_t>> cells;
  for (std::size_t i = 0; i < n; ++i) cells[{col_of(p.x[i]), row_of(p.y[i])}].push_back(i);
  for (std::size_t i = 0; i < n; ++i) {
    const long ci = col_of(p.x[i]), ri = row_of(p.y[i]);
    for (long dc = -1; dc <= 1; ++dc)
      for (long dr = -1; dr <= 1; ++dr) {
        const auto it = cells.find({wrap_col(ci + dc), ri + dr});
        if (it == cells.end()) continue;
        for (std::size_t j : it->second)
          if (j > i) consider(i, j);
      }
  }
}

void wall_contacts(const dem::System& sys, Segments& out) {
  const auto& p = sys.particles();
  const auto& box = sys.box();
  for (const auto& e : sys.walls().elements) {
    const Frame fr = body_frame(sys, e.body);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.frozen[i]) continue;  // frozen-wall contacts are never evaluated
      double x = p.x[i];
      if (box.periodic_x) x = fr.x + (x - fr.x) - box.length * std::round((x - fr.x) / box.length);
      double u, v, nu = 0, nv = 0;
      fr.body(x, p.y[i], u, v);
      const double delta = wall_overlap(e, u, v, p.radius[i], nu, nv);
      if (delta <= 0) continue;
      double cx, cy;
      fr.lab(u - p.radius[i] * nu, v - p.radius[i] * nv, cx, cy);
      out.add(p.x[i], p.y[i], p.x[i] + (cx - x), cy, hertz(sys.materials()[e.material], p.radius[i], delta));
    }
  }
}

// The slider's walls and the floor as drawable chords (lab frame).
Segments outline(const dem::System& sys) {
  Segments s;
  const auto& box = sys.box();
  for (const auto& e : sys.walls().elements) {
    const Frame fr = body_frame(sys, e.body);
    double a, b, c, d;
    if (e.kind == dem::WallKind::segment) {
      fr.lab(e.x0, e.y0, a, b), fr.lab(e.x1, e.y1, c, d), s.add(a, b, c, d);
    } else if (e.kind == dem::WallKind::arc) {
      constexpr int kChords = 16;
      for (int k = 0; k < kChords; ++k) {
        const double t0 = e.theta_begin + (e.theta_end - e.theta_begin) * k / kChords;
        const double t1 = e.theta_begin + (e.theta_end - e.theta_begin) * (k + 1) / kChords;
        fr.lab(e.x0 + e.r * std::cos(t0), e.y0 + e.r * std::sin(t0), a, b);
        fr.lab(e.x0 + e.r * std::cos(t1), e.y0 + e.r * std::sin(t1), c, d);
        s.add(a, b, c, d);
      }
    } else if (e.kind == dem::WallKind::line && e.body < 0) {
      // Infinite line drawn across the box: the floor (normal +y) or any tilted line.
      const double tx = -e.y1, ty = e.x1;
      const double t0 = (box.x0 - e.x0) / (tx != 0 ? tx : 1), t1 = (box.x0 + box.length - e.x0) / (tx != 0 ? tx : 1);
      s.add(e.x0 + t0 * tx, e.y0 + t0 * ty, e.x0 + t1 * tx, e.y0 + t1 * ty);
    }
  }
  // Repeat chords that stick out of a periodic box one length over.
  if (box.periodic_x) {
    const std::size_t n = s.x1.size();
    for (std::size_t k = 0; k < n; ++k) {
      const double hi = std::max(s.x1[k], s.x2[k]), lo = std::min(s.x1[k], s.x2[k]);
      if (hi > box.x0 + box.length) s.add(s.x1[k] - box.length, s.y1[k], s.x2[k] - box.length, s.y2[k]);
      if (lo < box.x0) s.add(s.x1[k] + box.length, s.y1[k], s.x2[k] + box.length, s.y2[k]);
    }
  }
  return s;
}

TableBlock segment_block(const std::string& title, const Segments& s, bool with_force) {
  TableBlock b{title, {{"x1", "m", s.x1}, {"y1", "m", s.y1}, {"x2", "m", s.x2}, {"y2", "m", s.y2}}};
  if (with_force) b.columns.push_back({"normal_force", "N", s.f});
  return b;
}

std::ofstream open_partial(const std::string& path, std::string& partial) {
  io::make_parent_dirs(path);
  partial = io::partial_path(path);
  std::ofstream out(partial);
  if (!out) throw IoError(partial + ": cannot create file");
  return out;
}

void finish(std::ofstream& out, const std::string& partial, const std::string& path) {
  out.flush();
  if (!out) {
    std::remove(partial.c_str());
    throw IoError(partial + ": write failed (disk full?)");
  }
  out.close();
  io::durable_rename(partial, path);
}

// One line a disk: id type x y 0 radius vx vy 0 omega frozen, ids and types counted from
// `base` (0 for extended XYZ, 1 for LAMMPS).
void write_atoms(std::ostream& out, const dem::Particles& p, const std::vector<int>& cls, int base) {
  char buf[512];
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%lld %d %.17g %.17g 0 %.17g %.17g %.17g 0 %.17g %d\n",
                  static_cast<long long>(p.id[i]) + base, cls[i] + base, p.x[i], p.y[i], p.radius[i],
                  p.vx[i], p.vy[i], p.omega[i], static_cast<int>(p.frozen[i]));
    out << buf;
  }
}

}  // namespace

std::vector<io::TableBlock> state_tables(const Scene& s) {
  const auto& sys = s.system;
  const auto& p = sys.particles();
  const auto cls = size_classes(p);
  TableBlock disks{"disks of " + s.info.stage + " state at t = " + std::to_string(sys.time()) +
                       " s; type = size class (0 = smallest radius); box x0 " +
                       std::to_string(sys.box().x0) + " length " + std::to_string(sys.box().length) + " m",
                   {{"x", "m", {}}, {"y", "m", {}}, {"radius", "m", p.radius}, {"type", "1", {}},
                    {"speed", "m/s", {}}, {"vx", "m/s", p.vx}, {"vy", "m/s", p.vy},
                    {"omega", "rad/s", p.omega}, {"id", "1", {}}, {"frozen", "1", {}}}};
  for (std::size_t i = 0; i < p.size(); ++i) {
    disks.columns[0].values.push_back(p.x[i]);
    disks.columns[1].values.push_back(p.y[i]);
    disks.columns[3].values.push_back(cls[i]);
    disks.columns[4].values.push_back(std::hypot(p.vx[i], p.vy[i]));
    disks.columns[8].values.push_back(static_cast<double>(p.id[i]));
    disks.columns[9].values.push_back(p.frozen[i]);
  }
  Segments contacts;
  pair_contacts(sys, contacts);
  wall_contacts(sys, contacts);
  Segments spring;
  if (s.info.has_slider && s.info.slider_body >= 0) {
    const auto& b = sys.body(s.info.slider_body);
    const double xw = wrap(b.x, sys.box());
    const double drive = s.info.spring.attached ? s.info.spring.drive_x(sys.time()) - b.x + xw : xw;
    spring.add(xw, b.y, drive, b.y);
  }
  return {disks,
          segment_block("contacts in touch: centre to centre (wall: to the contact point); elastic Hertz normal force", contacts, true),
          segment_block("outline: slider walls (arcs as chords) and floor", outline(sys), false),
          segment_block("spring: slider centre to pulled end", spring, false)};
}

void write_xyz(const std::string& path, const Scene& s) {
  const auto& sys = s.system;
  const auto& p = sys.particles();
  const auto& box = sys.box();
  const auto cls = size_classes(p);
  std::string partial;
  auto out = open_partial(path, partial);
  char buf[512];
  out << p.size() << "\n";
  std::snprintf(buf, sizeof buf,
                "Lattice=\"%.17g 0 0 0 %.17g 0 0 0 1\" Origin=\"%.17g %.17g -0.5\" "
                "Properties=id:I:1:type:I:1:pos:R:3:radius:R:1:velo:R:3:omegaz:R:1:frozen:I:1 "
                "Time=%.17g pbc=\"%c F F\"\n",
                box.length, box.y_hi - box.y_lo, box.x0, box.y_lo, sys.time(), box.periodic_x ? 'T' : 'F');
  out << buf;
  write_atoms(out, p, cls, 0);
  finish(out, partial, path);
}

void write_lammps_dump(const std::string& path, const Scene& s) {
  const auto& sys = s.system;
  const auto& p = sys.particles();
  const auto& box = sys.box();
  const auto cls = size_classes(p);
  std::string partial;
  auto out = open_partial(path, partial);
  char buf[512];
  out << "ITEM: TIMESTEP\n" << sys.step_count() << "\nITEM: NUMBER OF ATOMS\n" << p.size() << "\n";
  std::snprintf(buf, sizeof buf, "ITEM: BOX BOUNDS %s ff pp\n%.17g %.17g\n%.17g %.17g\n-0.5 0.5\n",
                box.periodic_x ? "pp" : "ff", box.x0, box.x0 + box.length, box.y_lo, box.y_hi);
  out << buf << "ITEM: ATOMS id type x y z radius vx vy vz omegaz frozen\n";
  write_atoms(out, p, cls, 1);
  finish(out, partial, path);
}

}  // namespace gs::scene
