// System: particles + pair materials + walls + rigid bodies + box, advanced by step().
//
// One step (velocity Verlet, LAMMPS `fix nve/sphere` + `fix enforce2d` + `fix gravity`):
//   1. half kick + drift of particles and bodies          (integrator.hpp)
//   2. wrap periodic x; rebuild neighbour lists if some particle moved more than skin/2 since
//      the last build, or a body's walls did               (neighbor.hpp)
//   3. contact forces at the new positions and the half-step velocities (contact_law.hpp,
//      history integrated), gravity, external wrenches of bodies
//   4. second half kick
//   5. checks: NaN, overlap > max_overlap_fraction · min radius, particle outside the box ->
//      gs::NumericalError naming the particle (index and id) and the step.
//
// Determinism: every particle's force is the sum of its contacts in ascending partner index
// (then walls, then gravity), whatever the thread count: each thread owns a block of
// particles and the pairs whose first disk is in it, and sums straight into the particles in
// pair order, which is ascending partner order; a pair whose second disk belongs to a later
// thread is evaluated first into a per-pair array and starts that disk's sum. The result is
// therefore bit-identical for any thread count and for any neighbour-rebuild schedule (a
// resumed run rebuilds at other steps and still gives the same bits as an uninterrupted one,
// given the same state, forces and history).
//
// Typical use (see lib/dem/README.md):
//   gs::dem::SystemConfig cfg; cfg.dt = 1e-5; cfg.gravity_y = -10;
//   gs::dem::System sys(gs::dem::Box{0.0, 1.5, -0.1, 1.0}, cfg);
//   int sub = sys.add_material(gs::dem::PairMaterial::paper_substrate());
//   sys.set_pair_material(0, 0, sub);
//   sys.add_particle(x, y, R, rho, /*type=*/0);
//   sys.walls().add_line(0, 0, 0, 1, sub);          // floor y = 0
//   sys.setup();                                     // validates, builds lists, forces
//   for (...) sys.step();
//   sys.particles().x[i], .vy[i], .omega[i] ...
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/integrator.hpp"
#include "dem/material.hpp"
#include "dem/neighbor.hpp"
#include "dem/pair_batch.hpp"
#include "dem/state.hpp"
#include "dem/implicit_walls.hpp"
#include "dem/walls.hpp"

namespace gs::dem {

// Simulation box. x is periodic on [x0, x0 + length) when periodic_x (the default); y is
// bounded by [y_lo, y_hi]: a particle whose centre leaves it is an error (put walls inside
// the box to confine particles; the box itself exerts no force). Non-periodic x is bounded by
// [x0, x0 + length] in the same way.
struct Box {
  double x0 = 0;
  double length = 1;
  double y_lo = 0;
  double y_hi = 1;
  bool periodic_x = true;
};

struct SystemConfig {
  double dt = 0;                    // time step [s], > 0
  double gravity_x = 0, gravity_y = 0;  // [m/s^2]
  double skin = 0;                  // neighbour skin [m]; 0 = auto: 0.5 · max radius
  InertiaConvention inertia = InertiaConvention::sphere;
  ContactLawOptions law;            // damping_mode exact | stable
  double max_overlap_fraction = 0.5;  // error if delta > this · min(R_i, R_j) (walls and body members: R_i of the disk)
  int threads = 0;                  // OpenMP threads for the force loop; 0 = OpenMP default
  // Evaluate pairs eight at a time where the build targets AVX-512 or AVX2 (pair_batch.hpp).
  // Same bits either way; false only to compare the two paths.
  bool batched_pairs = true;
};

// One stored contact history entry, as the IO layer writes it.
struct ContactRecord {
  std::int32_t kind = 0;  // 0 = pair (a < b particle indices), 1 = wall (a particle, b element)
  std::int64_t a = 0, b = 0;
  ContactHistory history;
};

class System {
 public:
  System(const Box& box, const SystemConfig& cfg);
  ~System();
  System(System&&) noexcept;
  System& operator=(System&&) noexcept;
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  // --- set-up (before setup(); adding particles/walls/bodies after it needs setup() again) ---
  // Disk with the LAMMPS `set density` mass (4/3 pi R^3 rho) and the configured inertia.
  std::size_t add_particle(double x, double y, double radius, double density, int type,
                           double vx = 0, double vy = 0, double omega = 0);
  // Disk with an explicit mass (inertia = factor · m · R^2).
  std::size_t add_particle_with_mass(double x, double y, double radius, double mass, int type,
                                     double vx = 0, double vy = 0, double omega = 0);
  int add_material(const PairMaterial& m);       // returns material index
  // Material of contacts between particle types ti and tj (symmetric).
  void set_pair_material(int ti, int tj, int material);
  int add_body(const RigidBody& b);               // returns body index
  // Member disk of body `body` (LAMMPS `fix rigid`, state.hpp): at body-frame offset
  // (bx, by) [m] from the body's centre, radius [m], its share `mass` [kg] of the body
  // (informational: the body integrates with RigidBody::mass, and its contacts use that as
  // the member's mass), particle type `type`. Placed at the body's pose at setup() and after
  // every drift. Returns the particle index.
  std::size_t add_body_member(int body, double bx, double by, double radius, double mass,
                              int type);
  Walls& walls() { return walls_; }
  const Walls& walls() const { return walls_; }

  // Validates everything (materials, types, radii, walls, dt), builds the neighbour lists,
  // restores any contact history given by set_contact_history and, if compute_forces,
  // evaluates the forces at the current state WITHOUT integrating the history (as LAMMPS
  // does at the start of a `run`). compute_forces = false keeps the forces already in
  // particles()/bodies (resume from a checkpoint that stored them, for bit-identical runs).
  void setup(bool compute_forces = true);
  // One velocity-Verlet step; throws NumericalError on NaN/overlap/escape.
  void step();
  void run(std::int64_t nsteps);

  // --- state access ---
  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }
  RigidBody& body(int b) { return bodies_.at(static_cast<std::size_t>(b)); }
  const RigidBody& body(int b) const { return bodies_.at(static_cast<std::size_t>(b)); }
  std::size_t body_count() const { return bodies_.size(); }
  const Box& box() const { return box_; }
  const SystemConfig& config() const { return cfg_; }
  const std::vector<PairMaterial>& materials() const { return materials_; }
  int pair_material(int ti, int tj) const;  // -1 if unset
  double time() const { return time_; }
  std::int64_t step_count() const { return step_; }
  void set_time(double t, std::int64_t step) { time_ = t; step_ = step; }
  void set_dt(double dt);  // takes effect at the next step
  // stable-implicit-walls: force evaluations of this System whose Gauss–Seidel pass hit
  // kMaxImplicitSweeps unconverged (the paper's slider takes 2–4 sweeps; a body much lighter
  // than its disks cycles at the Coulomb cap); gs-shear reports it as a warning.
  std::int64_t implicit_unconverged() const { return implicit_unconverged_; }

  // Contact history of every contact currently in touch (for checkpoints) and its restore
  // (applied at the next setup(); entries of pairs not within the neighbour cut-off are
  // dropped, as they cannot be in contact).
  std::vector<ContactRecord> contact_history() const;
  void set_contact_history(const std::vector<ContactRecord>& records);

  // Force and torque (about the lab origin for static elements, about the body's centre for
  // body elements) that the disks exerted on wall element e at the last force evaluation;
  // e.g. the bed's load on the floor. Summed over contacts in a fixed order.
  Wrench wall_reaction(int element) const;

  // --- diagnostics ---
  double kinetic_energy() const;  // disks only (body members apart), translational + rotational [J]
  std::size_t contact_count() const;  // pairs + wall contacts in touch at the last evaluation
  std::int64_t neighbor_builds() const;
  double max_overlap_ratio() const;   // max delta/min(R) at the last force evaluation
  // Calls of the eight-wide pair law since construction, and the pairs they evaluated (0 on
  // the scalar path); not saved in states.
  std::uint64_t wide_law_batches() const { return wide_batches_; }
  std::uint64_t wide_law_pairs() const { return wide_pairs_; }

 private:
  // Per-pair constants (pair_batch.hpp), valid between neighbour builds and for one dt.
  void update_pair_coefficients(const ContactStep& cs);
  // Contact forces, gravity, body wrenches; with kick, also the particles' second half kick.
  void compute_forces(bool update_history, bool kick);
  [[noreturn]] void throw_overlap() const;
  void update_wall_lab();
  int threads() const;
  std::size_t first_bad_particle(std::size_t begin, std::size_t end) const;  // end if none
  [[noreturn]] void throw_bad_particle(std::size_t i) const;
  void check_bodies() const;
  // body_cos_, body_sin_ of every body's current theta.
  void update_body_rotations();
  // Members at their bodies' poses (x, y) and rigid motion (vx, vy, omega), x wrapped.
  void place_members(bool positions);
  // Adds the members' contact loads to their bodies' contact reactions, in index order.
  void add_member_reactions();
  void validate() const;
  void apply_pending_history();

  Box box_;
  SystemConfig cfg_;
  Particles p_;
  std::vector<PairMaterial> materials_;
  std::vector<int> type_material_;  // ntypes x ntypes
  int ntypes_ = 0;
  Walls walls_;
  std::vector<RigidBody> bodies_;
  std::vector<std::size_t> members_;  // particle indices of body members, ascending
  std::vector<ContactRecord> pending_history_;
  std::unique_ptr<NeighborList> nl_;
  std::vector<WallLab> wall_lab_;
  std::vector<double> body_cos_, body_sin_;
  std::vector<double> arc_const_;  // per element: cos, sin of the mid angle, cos(half opening)
  std::vector<PairConstants> pair_coef_;
  // Per particle R/I (0 for frozen disks): the tangential inverse mass of a pair is
  // inv_mass_n + (R_i - delta/2) R_i/I_i + (R_j - delta/2) R_j/I_j without a division.
  std::vector<double> radius_over_inertia_;
  std::vector<double> overlap_radius_;  // R, or +inf for body members (pair_loop.hpp)
  // stable-implicit-walls: per wall entry, whether the implicit dashpot takes it and its
  // record, then the records in entry order (reused between steps: no allocation).
  std::vector<std::uint8_t> implicit_flag_;
  std::vector<ImplicitWallContact> implicit_slot_, implicit_;
  std::int64_t implicit_unconverged_ = 0;
  KickFactors kick_;  // per-particle (dt/2)/m and rotational factor, for cfg_.dt
  std::int64_t coef_builds_ = -1;  // neighbour build and dt the coefficients were made for
  double coef_dt_ = 0;
  double max_overlap_ratio_ = 0;
  std::uint64_t wide_batches_ = 0, wide_pairs_ = 0;
  std::size_t built_walls_ = 0;
  double time_ = 0;
  std::int64_t step_ = 0;
  bool ready_ = false;
};

}  // namespace gs::dem
