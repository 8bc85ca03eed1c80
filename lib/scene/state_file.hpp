// granseis.state v2: a Scene written to / read from HDF5 (schema documented in
// docs/schemas.md, section "granseis.state"). v2 added /particles/frozen (the rough floor's
// frozen grains); a v1 file is read with every disk mobile.
//
// The file holds everything needed to continue a run exactly: every particle column
// (including the forces of the last evaluation), the box, the materials and the type ->
// material table, every wall element, every rigid body (including its last forces), the
// spring, the contact history of every contact in touch, and the run's time, step, dt,
// gravity, contact-law options and inertia convention. Reading a state and stepping gives the
// same bits as not having stopped: load_state() rebuilds the System, restores the history and
// calls setup(/*compute_forces=*/false), so the stored forces drive the first half kick.
#pragma once

#include <optional>
#include <string>

#include "io/hdf5.hpp"
#include "io/provenance.hpp"
#include "scene/scene.hpp"

namespace gs::scene {

// Writes the state groups into an open file (the caller stamps schema and provenance).
void write_state(io::File& f, const Scene& s);
// What a run may change in the state it continues from; the defaults change nothing.
struct StateOverrides {
  // > 0: replaces /run@max_overlap_fraction (the abort threshold only; it changes no
  // trajectory that stays below both values).
  double max_overlap = 0;
  // Replaces /run@damping_mode: e.g. a bed relaxed with `stable` sheared with
  // `stable-implicit-walls` (docs/contact-law.md).
  std::optional<dem::DampingMode> damping_mode;
  // Multiplies /run@dt (and /timescales dt, dt_factor), for time-step convergence studies.
  double dt_scale = 1;
  // Drops the stored contact history (the state as a LAMMPS data file gives it to LAMMPS).
  bool drop_history = false;
  bool changes_forces() const { return damping_mode.has_value() || dt_scale != 1 || drop_history; }
};

// Reads a state from an open file whose schema has been checked. With overrides that change
// the forces (damping mode, dt: the stable caps scale with 1/dt) the forces are evaluated
// anew with the new law (history untouched) instead of taken from the file.
Scene read_state(const io::File& f, int threads = 0, const StateOverrides& overrides = {});
// Opens `path`, checks the schema (granseis.state), reads it. InputError on any problem.
// threads: the DEM force-loop threads of the rebuilt System (0 = OpenMP default); results
// do not depend on it. The scene carries the overrides, so a state saved from it records them.
Scene load_state(const std::string& path, int threads = 0, const StateOverrides& overrides = {});
// Writes `path` atomically (schema, state, provenance).
void save_state(const std::string& path, const Scene& s, const io::Provenance& prov);

}  // namespace gs::scene
