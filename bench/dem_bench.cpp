// dem_bench: the DEM side of `make bench` (bench/README.md). Not a pipeline tool: it links
// build/release/libgranseis.a and drives lib/dem and lib/scene directly.
//
//   dem_bench tile  --out F [--grains N] [--seed S] [--threads T]
//       Pours a bed of N disks (paper's bidisperse mix, density and table) in a periodic box
//       of width N/7770 · 1.5 m filled to the paper's 0.45 m, with scene::relax (drag-limited
//       pour, settle, no slider) -> granseis.state. The size sweep tiles this bed.
//   dem_bench run   --state F [--tile K] [--steps S] [--warmup W] [--threads T]
//                   [--mode stable|exact|state] [--gamma-r G] [--safety S] [--keep-history]
//                   [--order state|random|sorted] [--scalar]
//       Builds a System from the grains of a state (slider dropped; floor kept), repeated K
//       times along x (box K·L, still periodic; seam pairs map onto the neighbouring copy),
//       runs W untimed and S timed steps at the state's dt, prints one JSON line. --gamma-r
//       and --safety override the substrate's rolling damping and the stable-mode safety.
//   dem_bench renumber --state F --out G
//       G = F with the grains in spatial order (what gs-pack/gs-relax write since 07ff24b).
//   dem_bench lammps-data --state F [--tile K] --out F.data
//       The same bed as a LAMMPS data file (atom_style sphere; diameter, density with
//       mass = 4/3 pi R^3 rho; velocities and spins).
//
// Exit codes as the tools': 0 ok, 1 usage, 2 bad input, 3 numerical failure, 4 I/O.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/random.hpp"
#include "dem/system.hpp"
#include "io/provenance.hpp"
#include "scene/bed.hpp"
#include "scene/relax.hpp"
#include "scene/renumber.hpp"
#include "scene/state_file.hpp"

namespace {

using gs::dem::System;

struct Args {
  std::map<std::string, std::string> kv;
  bool has(const std::string& k) const { return kv.count(k) != 0; }
  std::string str(const std::string& k, const std::string& def = "") const {
    auto it = kv.find(k);
    return it == kv.end() ? def : it->second;
  }
  double num(const std::string& k, double def) const {
    auto it = kv.find(k);
    if (it == kv.end()) return def;
    char* end = nullptr;
    const double v = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str() || *end != '\0')
      throw gs::UsageError("--" + k + ": not a number: " + it->second);
    return v;
  }
};

Args parse(int argc, char** argv, int first) {
  Args a;
  for (int i = first; i < argc; ++i) {
    std::string k = argv[i];
    if (k.rfind("--", 0) != 0) throw gs::UsageError("unexpected argument " + k);
    k = k.substr(2);
    if (k == "keep-history" || k == "scalar") {  // flags without a value
      a.kv[k] = "1";
      continue;
    }
    if (i + 1 >= argc) throw gs::UsageError("--" + k + " needs a value");
    a.kv[k] = argv[++i];
  }
  return a;
}

// Resident set size [bytes] now (VmRSS) and at its peak (VmHWM), from /proc/self/status.
double proc_status_kb(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(key);
  while (std::getline(f, line))
    if (line.compare(0, n, key) == 0) return std::atof(line.c_str() + n + 1);
  return 0;
}

// User + system CPU time of the process (every thread) [s].
double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec) + 1e-6 * static_cast<double>(ru.ru_utime.tv_usec) +
         static_cast<double>(ru.ru_stime.tv_sec) + 1e-6 * static_cast<double>(ru.ru_stime.tv_usec);
}

// Particle order of the built System. `state`: as in the file, copy after copy (gs-pack and
// gs-relax write grains in spatial order, scene/renumber.hpp, so a bed of theirs is sorted
// within each copy; `tile` beds and states written before keep gs-pack's shuffled placement
// order, with no spatial locality in their indices). `random`: a seeded permutation of all
// grains, the shuffled placement order of a bed that size. `sorted`: scene::spatial_order
// over the whole tiled bed (x columns of width 2 R_max, by y within a column), so neighbours
// are close in memory (LAMMPS sorts atoms spatially every 1000 steps).
enum class Order { state, random, sorted };

Order order_from_string(const std::string& o) {
  if (o == "state") return Order::state;
  if (o == "random") return Order::random;
  if (o == "sorted") return Order::sorted;
  throw gs::UsageError("--order: state | random | sorted, not " + o);
}

// The grains of `src` (slider and its walls dropped), K copies along x, floor line wall.
System tiled_system(const gs::scene::Scene& src, int tiles, gs::dem::DampingMode mode,
                    bool override_mode, double gamma_r, double safety, int threads,
                    bool keep_history, Order order, bool batched_pairs) {
  const System& s = src.system;
  const auto& p = s.particles();
  const std::size_t n = p.size();
  const std::size_t total = n * static_cast<std::size_t>(tiles);
  const double L = s.box().length;
  gs::dem::Box box = s.box();
  box.length = L * tiles;
  gs::dem::SystemConfig cfg = s.config();
  cfg.threads = threads;
  cfg.batched_pairs = batched_pairs;
  if (override_mode) cfg.law.damping_mode = mode;
  if (safety > 0) cfg.law.stable_safety = safety;
  gs::dem::PairMaterial sub = s.materials().at(gs::scene::kSubstrateMaterial);
  if (gamma_r >= 0) sub.gamma_r = gamma_r;
  System out = gs::scene::make_system(box, cfg, sub, s.materials().at(gs::scene::kSliderMaterial));
  // Source grain k = t·n + i (copy t of grain i) becomes particle slot[k] of the new System.
  auto src_x = [&](std::size_t k) { return p.x[k % n] + static_cast<double>(k / n) * L; };
  std::vector<std::size_t> by_slot(total);
  for (std::size_t k = 0; k < total; ++k) by_slot[k] = k;
  if (order == Order::random) {
    gs::Rng rng(12345);
    for (std::size_t k = total - 1; k > 0; --k) std::swap(by_slot[k], by_slot[rng.below(k + 1)]);
  } else if (order == Order::sorted) {
    double rmax = 0;
    for (double r : p.radius) rmax = std::max(rmax, r);
    std::vector<double> xs(total), ys(total);
    std::vector<std::int64_t> ks(total);
    for (std::size_t k = 0; k < total; ++k) {
      xs[k] = src_x(k);
      ys[k] = p.y[k % n];
      ks[k] = static_cast<std::int64_t>(k);
    }
    by_slot = gs::scene::spatial_order(xs, ys, ks, box.x0, 2 * rmax);
  }
  std::vector<std::int64_t> slot(total);
  for (std::size_t q = 0; q < total; ++q) slot[by_slot[q]] = static_cast<std::int64_t>(q);
  for (std::size_t q = 0; q < total; ++q) {
    const std::size_t k = by_slot[q], i = k % n;
    out.add_particle_with_mass(src_x(k), p.y[i], p.radius[i], p.mass[i], p.type[i], p.vx[i],
                               p.vy[i], p.omega[i]);
  }
  out.walls().add_line(0.0, 0.0, 0.0, 1.0, gs::scene::kSubstrateMaterial);
  if (keep_history) {
    std::vector<gs::dem::ContactRecord> rec;
    for (const auto& r : s.contact_history()) {
      if (r.kind == 1) {
        if (r.b != 0) continue;  // slider walls are gone; element 0 is the floor
        for (int t = 0; t < tiles; ++t) {
          auto c = r;
          c.a = slot[static_cast<std::size_t>(r.a) + static_cast<std::size_t>(t) * n];
          rec.push_back(c);
        }
        continue;
      }
      // Pair (a < b). Across the periodic seam the partner sits in the next/previous copy.
      const double raw = p.x[static_cast<std::size_t>(r.a)] - p.x[static_cast<std::size_t>(r.b)];
      const int shift = raw > 0.5 * L ? 1 : (raw < -0.5 * L ? -1 : 0);
      for (int t = 0; t < tiles; ++t) {
        const int tb = ((t + shift) % tiles + tiles) % tiles;
        auto c = r;
        c.a = slot[static_cast<std::size_t>(r.a) + static_cast<std::size_t>(t) * n];
        c.b = slot[static_cast<std::size_t>(r.b) + static_cast<std::size_t>(tb) * n];
        if (c.a > c.b) {  // order flipped: the tangential history changes sign, rolling not
          std::swap(c.a, c.b);
          c.history.xt = -c.history.xt;
          c.history.yt = -c.history.yt;
        }
        rec.push_back(c);
      }
    }
    out.set_contact_history(rec);
  }
  return out;
}

int cmd_tile(const Args& a) {
  gs::scene::BedSpec spec;
  spec.n = static_cast<std::size_t>(a.num("grains", 1000));
  spec.length = 1.5 * static_cast<double>(spec.n) / 7770.0;
  spec.fill_fraction = 0.45 / spec.length;  // the paper's fill height 0.3 · 1.5 m
  spec.seed = static_cast<std::uint64_t>(a.num("seed", 1));
  spec.threads = static_cast<int>(a.num("threads", 0));
  auto scene = gs::scene::make_bed(spec);
  gs::scene::RelaxOptions ro;
  ro.with_slider = false;
  const auto rep = gs::scene::relax(scene, ro);
  const std::string out = a.str("out");
  if (out.empty()) throw gs::UsageError("tile: --out is required");
  gs::io::Provenance prov;
  prov.tool = "dem_bench";
  prov.version = gs::io::granseis_version();
  prov.command_line = "dem_bench tile";
  prov.started_utc = gs::io::utc_now();
  prov.set_seed(spec.seed);
  gs::scene::save_state(out, scene, prov);
  std::fprintf(stderr, "dem_bench: tile %zu grains, L = %.4g m, %lld steps, dt = %.4g s -> %s\n",
               spec.n, spec.length, static_cast<long long>(rep.steps), scene.system.config().dt,
               out.c_str());
  return 0;
}

int cmd_run(const Args& a) {
  const double rss0 = proc_status_kb("VmRSS:");
  const auto scene = gs::scene::load_state(a.str("state"), 1);
  const int tiles = static_cast<int>(a.num("tile", 1));
  const long steps = static_cast<long>(a.num("steps", 1000));
  const long warmup = static_cast<long>(a.num("warmup", 20));
  const int threads = static_cast<int>(a.num("threads", 1));
  const std::string mode_s = a.str("mode", "state");
  const bool override_mode = mode_s != "state";
  const auto mode = override_mode ? gs::dem::damping_mode_from_string(mode_s)
                                  : scene.system.config().law.damping_mode;
  if (tiles < 1 || steps < 1 || warmup < 0 || threads < 1) throw gs::UsageError("run: bad counts");
  const double rss1 = proc_status_kb("VmRSS:");
  System sys = tiled_system(scene, tiles, mode, override_mode, a.num("gamma-r", -1),
                            a.num("safety", 0), threads, a.has("keep-history"),
                            order_from_string(a.str("order", "state")), !a.has("scalar"));
  sys.setup();
  const double rss2 = proc_status_kb("VmRSS:");
  sys.run(warmup);
  const double rss3 = proc_status_kb("VmRSS:");
  const auto b0 = sys.neighbor_builds();
  const double c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  sys.run(steps);
  const auto t1 = std::chrono::steady_clock::now();
  const double cpu = cpu_seconds() - c0;  // all threads of the timed loop
  const double wall = std::chrono::duration<double>(t1 - t0).count();
  const double n = static_cast<double>(sys.particles().size());
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const auto& m = sys.materials().at(gs::scene::kSubstrateMaterial);
  // FNV-1a over the final kinematics: equal hashes = the same bits (threads, builds, ISAs).
  std::uint64_t hash = 1469598103934665603ull;
  const auto& fp = sys.particles();
  for (const auto* v : {&fp.x, &fp.y, &fp.vx, &fp.vy, &fp.omega}) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(v->data());
    for (std::size_t b = 0; b < v->size() * sizeof(double); ++b) hash = (hash ^ bytes[b]) * 1099511628211ull;
  }
  std::printf(
      "{\"engine\": \"granseis\", \"n\": %.0f, \"tiles\": %d, \"threads\": %d, \"mode\": \"%s\", "
      "\"order\": \"%s\", \"batched\": %s, \"gamma_r\": %g, \"stable_safety\": %g, \"dt\": %.6g, \"steps\": %ld, \"warmup\": %ld, "
      "\"wall_s\": %.6g, \"particle_steps_per_s\": %.6g, \"neighbor_builds\": %lld, "
      "\"contacts\": %zu, \"ke_per_grain\": %.4g, \"max_overlap_ratio\": %.4g, "
      "\"rss_base_kb\": %.0f, \"rss_state_kb\": %.0f, \"rss_setup_kb\": %.0f, "
      "\"rss_run_kb\": %.0f, \"peak_rss_kb\": %ld, \"bytes_per_particle\": %.1f, "
      "\"loop_cpu_s\": %.6g, \"particle_steps_per_cpu_s\": %.6g, \"state_hash\": \"%016llx\"}\n",
      n, tiles, threads, gs::dem::to_string(mode), a.str("order", "state").c_str(), sys.config().batched_pairs && gs::dem::kPairBatchAvailable ? "true" : "false", m.gamma_r, sys.config().law.stable_safety,
      sys.config().dt, steps, warmup, wall, n * static_cast<double>(steps) / wall,
      static_cast<long long>(sys.neighbor_builds() - b0), sys.contact_count(),
      sys.kinetic_energy() / n, sys.max_overlap_ratio(), rss0, rss1, rss2, rss3, ru.ru_maxrss,
      (rss3 - rss1) * 1024.0 / n, cpu, n * static_cast<double>(steps) / cpu,
      static_cast<unsigned long long>(hash));
  return 0;
}

// A copy of a state with its grains in the spatial order gs-pack and gs-relax write
// (scene::renumber_spatially), for beds cached before they did.
int cmd_renumber(const Args& a) {
  auto scene = gs::scene::load_state(a.str("state"), 1);
  const std::string out = a.str("out");
  if (out.empty()) throw gs::UsageError("renumber: --out is required");
  gs::scene::renumber_spatially(scene);
  gs::scene::save_state(out, scene, gs::io::Provenance::begin("dem_bench renumber", 0, nullptr));
  return 0;
}

int cmd_lammps_data(const Args& a) {
  const auto scene = gs::scene::load_state(a.str("state"), 1);
  const int tiles = static_cast<int>(a.num("tile", 1));
  const std::string out = a.str("out");
  if (out.empty() || tiles < 1) throw gs::UsageError("lammps-data: --out and --tile >= 1");
  const System& s = scene.system;
  const auto& p = s.particles();
  const std::size_t n = p.size();
  const auto& box = s.box();
  double rmax = 0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  FILE* f = std::fopen(out.c_str(), "w");
  if (!f) throw gs::IoError(out + ": cannot write");
  std::fprintf(f, "granseis bench bed: %zu grains x %d copies, dt %.17g (from %s)\n\n", n, tiles,
               s.config().dt, a.str("state").c_str());
  std::fprintf(f, "%zu atoms\n1 atom types\n\n", n * static_cast<std::size_t>(tiles));
  std::fprintf(f, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\n", box.x0,
               box.x0 + box.length * tiles, box.y_lo, box.y_hi, -2 * rmax, 2 * rmax);
  std::fprintf(f, "Atoms # sphere\n\n");
  std::size_t id = 1;
  for (int t = 0; t < tiles; ++t)
    for (std::size_t i = 0; i < n; ++i, ++id) {
      const double rho = p.mass[i] / (4.0 / 3.0 * M_PI * p.radius[i] * p.radius[i] * p.radius[i]);
      std::fprintf(f, "%zu 1 %.17g %.17g %.17g %.17g 0\n", id, 2 * p.radius[i], rho,
                   p.x[i] + t * box.length, p.y[i]);
    }
  std::fprintf(f, "\nVelocities\n\n");
  id = 1;
  for (int t = 0; t < tiles; ++t)
    for (std::size_t i = 0; i < n; ++i, ++id)
      std::fprintf(f, "%zu %.17g %.17g 0 0 0 %.17g\n", id, p.vx[i], p.vy[i], p.omega[i]);
  if (std::fclose(f) != 0) throw gs::IoError(out + ": write failed");
  const auto& m = s.materials().at(gs::scene::kSubstrateMaterial);
  // Parameters for the LAMMPS input, one "key value" per line on stdout.
  double rsum = 0;
  for (double r : p.radius) rsum += r;
  std::printf("natoms %zu\ndt %.17g\nrmax %.17g\nrmean %.17g\nk_n %.17g\neta_n0 %.17g\nk_t %.17g\n"
              "x_gammat %.17g\nmu_t %.17g\nk_r %.17g\ngamma_r %.17g\nmu_r %.17g\ngravity %.17g\n",
              n * static_cast<std::size_t>(tiles), s.config().dt, rmax, rsum / n, m.k_n, m.eta_n0,
              m.k_t, m.x_gammat, m.mu_t, m.k_r, m.gamma_r, m.mu_r, -s.config().gravity_y);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) throw gs::UsageError("usage: dem_bench tile|run|renumber|lammps-data [--key value ...]");
    const std::string cmd = argv[1];
    const Args a = parse(argc, argv, 2);
    if (cmd == "tile") return cmd_tile(a);
    if (cmd == "run") return cmd_run(a);
    if (cmd == "lammps-data") return cmd_lammps_data(a);
    if (cmd == "renumber") return cmd_renumber(a);
    throw gs::UsageError("unknown command " + cmd);
  } catch (const gs::Error& e) {
    std::fprintf(stderr, "dem_bench: error: %s\n", e.what());
    return static_cast<int>(e.code());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem_bench: error: %s\n", e.what());
    return 3;
  }
}
