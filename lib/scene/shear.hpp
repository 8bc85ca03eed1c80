// gs-shear's protocol: pull the spring's free end at speed c and record the slider's series
// (paper: "Stick-slip dynamics vs. stable sliding"; docs/scene.md, "Shearing, checkpoints").
//
// The run lasts `steps = round(distance / (c dt))` steps (or round(duration/dt)), counted from
// the relaxed state. A row of io::kSeriesColumns is recorded at the start and every
// `sample_every` steps after it (rows at steps s0, s0 + k, s0 + 2k, ...):
//   t, F = k (X_drive - X - l0), X, Y, V_x, V_y, theta, Omega, Udot = F V_x, bed KE, X_drive.
// While the run lasts the rows go to an append-only row log at <out>.partial (io/row_log.hpp:
// a kill can only cut its last row short; HDF5 appended in place could be left unopenable),
// flushed every `flush_every_s` seconds of wall time; at the end the granseis.series file is
// assembled from it (chunked, compressed /series datasets) and committed atomically.
//
// Checkpoints: every `checkpoint_every_s` seconds of wall time (and every
// `checkpoint_every_steps` steps, if > 0 — the tests' deterministic trigger) the log is
// flushed (fsync) and a granseis.state file is written atomically to `checkpoint` (default
// <out>.checkpoint.h5) with a /checkpoint group: series_rows, start_step, end_step,
// sample_every. `resume` truncates the row log to series_rows, loads the checkpoint and
// continues; because the state file holds the full state (forces and contact history
// included) and the drive position is a function of the stored time, the resumed series and
// final state are bit-identical to an uninterrupted run.
//
// SIGINT/SIGTERM (gs::interrupt_requested) end the run at the next step with a checkpoint;
// run_shear then returns ShearStatus::interrupted and leaves <out>.partial in place. Blow-ups
// (NaN, overlap, a grain leaving the box) are gs::NumericalError from the DEM naming the
// particle and the step; a slider leaving the box's y range is reported the same way. Such a
// failure keeps the evidence under names no stage takes for a finished run: the rows so far
// as <out stem>.failed.h5 (a complete series, /series@ended = "numerical failure: ...") and
// the state at the failing step as <state_out stem>.failed.h5; the row log and checkpoint
// are kept if a checkpoint was written, removed otherwise. On success the final state is
// written, the series committed (renamed to <out>) and the row log and checkpoint removed.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "io/provenance.hpp"
#include "scene/scene.hpp"

namespace gs::scene {

struct ShearOptions {
  double speed = 1e-4;                  // c [m/s]
  double distance = 0;                  // pull distance [m]; or
  double duration = 0;                  // pull time [s] (exactly one of the two > 0)
  std::int64_t sample_every = 10;       // steps between series rows
  std::size_t chunk_rows = 4096;        // HDF5 chunk of the assembled series
  double flush_every_s = 10;            // wall seconds between flushes
  double checkpoint_every_s = 600;      // wall seconds between checkpoints (0: never)
  std::int64_t checkpoint_every_steps = 0;  // steps between checkpoints (0: never)
  double progress_every_s = 10;         // wall seconds between progress reports
  std::string out;                      // series file
  std::string checkpoint;               // default out + ".checkpoint.h5"
  std::string state_out;                // final state file (granseis.state)
  bool resume = false;

  void validate() const;  // throws UsageError
  std::string checkpoint_path() const { return checkpoint.empty() ? out + ".checkpoint.h5" : checkpoint; }
};

struct ShearProgress {
  double time = 0;            // simulated time since the shear started [s]
  double fraction = 0;        // of the run [0, 1]
  double steps_per_s = 0;     // wall-clock throughput of this process
  double eta_s = 0;           // estimated wall seconds left
  std::int64_t step = 0;      // the System's step count
  std::int64_t run_step = 0;  // steps since the shear started (checkpoints count from here)
};

enum class ShearStatus { finished, interrupted };

struct ShearResult {
  ShearStatus status = ShearStatus::finished;
  std::int64_t steps = 0;         // steps run by this call
  std::int64_t rows = 0;          // series rows in the output
  double wall_s = 0;              // wall time of this call
  std::int64_t checkpoints = 0;   // written by this call
  // stable-implicit-walls: force evaluations of this call whose implicit pass did not converge.
  std::int64_t implicit_unconverged = 0;
};

// A fresh run from the relaxed `scene` (advanced in place). The final state goes to
// opt.state_out, then the series is committed and the checkpoint removed.
ShearResult run_shear(Scene& scene, const ShearOptions& opt, const io::Provenance& prov,
                      const std::function<void(const ShearProgress&)>& progress = {});

struct ShearRun;
// Resume from opt.checkpoint_path() and the row log <out>.partial; returns the final (or again
// interrupted) scene with the result.
ShearRun resume_shear(const ShearOptions& opt, const io::Provenance& prov, int threads,
                      const std::function<void(const ShearProgress&)>& progress = {});

struct ShearRun {
  Scene scene;
  ShearResult result;
};

}  // namespace gs::scene
