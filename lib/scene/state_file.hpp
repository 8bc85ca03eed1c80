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

#include <string>

#include "io/hdf5.hpp"
#include "io/provenance.hpp"
#include "scene/scene.hpp"

namespace gs::scene {

// Writes the state groups into an open file (the caller stamps schema and provenance).
void write_state(io::File& f, const Scene& s);
// Reads a state from an open file whose schema has been checked.
Scene read_state(const io::File& f, int threads = 0, double max_overlap = 0);
// Opens `path`, checks the schema (granseis.state), reads it. InputError on any problem.
// threads: the DEM force-loop threads of the rebuilt System (0 = OpenMP default); results
// do not depend on it. max_overlap > 0 replaces the stored /run@max_overlap_fraction (the
// abort threshold only; it changes no trajectory that stays below both values).
Scene load_state(const std::string& path, int threads = 0, double max_overlap = 0);
// Writes `path` atomically (schema, state, provenance).
void save_state(const std::string& path, const Scene& s, const io::Provenance& prov);

}  // namespace gs::scene
