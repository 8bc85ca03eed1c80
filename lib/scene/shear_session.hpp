// One gs-shear invocation: start afresh, resume, or resume when the checkpoint belongs to
// this very run and start afresh otherwise (what the Make stages use).
//
// A resume must not lie (issue 16). It goes ahead only if
//   - the checkpoint <out>.checkpoint.h5 and the row log <out>.partial both exist;
//   - the checkpoint's provenance (io/run_identity.hpp) names the same tool version and the
//     same value of every option that shapes the series (speed, distance or duration,
//     fraction, sample-every, chunk-rows, max-overlap, damping, dt-scale), and an input given
//     again with -i has the content the run started from;
//   - the row log continues the checkpoint: its row series_rows - 1 has the drive position
//     the checkpoint's spring gives at that row's time (a log overwritten by another run,
//     e.g. a fresh run with other flags killed before its first checkpoint, fails this).
// Otherwise --resume is a UsageError saying, in one line, what differs; --resume-or-start
// warns the same line, removes the stale checkpoint and row log, and starts afresh.
// Options listed in kShearMayChangeOnResume are applied and reported ("--threads 2 (was 1)").
// A fresh start refuses to overwrite the row log of a checkpointed run: a checkpoint at the
// checkpoint path is a UsageError (continue with --resume or remove it).
//
// The resumed run's outputs carry the provenance of the run they continue (command line,
// config, inputs with their hashes, seed), with each resume's command line appended.
#pragma once

#include <functional>
#include <set>
#include <string>

#include "io/provenance.hpp"
#include "scene/shear.hpp"
#include "scene/state_file.hpp"

namespace gs::scene {

enum class ShearStart { fresh, resume, resume_or_start };

// Option names (no dashes) whose values may differ on resume.
extern const std::set<std::string> kShearMayChangeOnResume;

struct ShearSession {
  ShearOptions options;  // out, state_out, ...
  StateOverrides overrides;
  std::string input;  // -i: required to start; checked against the checkpoint's record on resume
  int threads = 0;
  ShearStart start = ShearStart::fresh;
};

struct ShearMessages {
  std::function<void(const std::string&)> note;  // progress-level (silenced by --quiet)
  std::function<void(const std::string&)> warn;  // always shown
  std::function<void(const ShearProgress&)> progress;
};

// Whether opt's checkpoint can be continued by an invocation with provenance `now` (config
// and version; now.inputs the -i given, hashed, or empty). Empty: it can.
struct ResumePlan {
  std::string mismatch;
  bool missing = false;                // the mismatch is a missing checkpoint or row log
  io::Provenance provenance;           // the continued run's (when no mismatch)
  std::vector<std::string> changed;    // options applied with new values
  std::string where;                   // "t = 1.5 s, step 1500 of 6000 (25 %), 151 rows kept"
};
ResumePlan plan_resume(const ShearOptions& opt, const io::Provenance& now);

// `prov`: the invocation's provenance (config_text, command line); the input is added to it.
ShearResult run_shear_session(const ShearSession& s, io::Provenance& prov, const ShearMessages& msg);

}  // namespace gs::scene
