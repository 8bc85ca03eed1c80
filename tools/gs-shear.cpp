// gs-shear: pull the spring at speed c and record the slider's time series.
#include <cstdio>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "dem/implicit_walls.hpp"
#include "core/progress.hpp"
#include "scene/shear_session.hpp"

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-shear",
                     "Pulls the spring's free end of a gs-relax state at constant speed c for a "
                     "distance or a duration. Writes the series (granseis.series, every k steps) "
                     "and the final state; checkpoints to <out>.checkpoint.h5; SIGINT/SIGTERM "
                     "checkpoint and exit 5; --resume continues bit-identically, and only the "
                     "run the checkpoint belongs to. On a numerical failure the series up to "
                     "the failing step and the state there are kept as <out>.failed.h5 and "
                     "<state-out>.failed.h5.");
  tool.set_resumable();
  std::string in, out;
  int threads = 0;
  gs::scene::ShearOptions o;
  auto& app = tool.app();
  app.add_option("-i,--in", in, "granseis.state from gs-relax (with --resume: checked against the checkpoint's record)");
  tool.add_output(out, "granseis.series file to write");
  app.add_option("--state-out", o.state_out, "final granseis.state file")->required();
  tool.declare("-i", gs::cli::PathRole::input, in);
  tool.declare("--state-out", gs::cli::PathRole::output, o.state_out);
  tool.declare("--checkpoint", gs::cli::PathRole::scratch, [&] {
    gs::scene::ShearOptions named = o;
    named.out = out;
    return std::vector<std::string>{named.checkpoint_path()};
  });
  tool.add_threads(threads);
  app.add_option("--speed", o.speed, "pulling speed c [m/s]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--distance", o.distance, "pull distance [m] (or --duration)")->check(gs::cli::positive());
  app.add_option("--duration", o.duration, "pull time [s] (or --distance)")->check(gs::cli::positive());
  app.add_option("--sample-every", o.sample_every, "steps between series rows")->check(CLI::Range(1l, 1000000000l))->capture_default_str();
  app.add_option("--chunk-rows", o.chunk_rows, "rows per HDF5 chunk")->check(CLI::Range(1ul, 100000000ul))->capture_default_str();
  app.add_option("--flush-every", o.flush_every_s, "wall seconds between flushes")->check(gs::cli::finite_range(0, 1e9))->capture_default_str();
  app.add_option("--checkpoint-every", o.checkpoint_every_s, "wall seconds between checkpoints (0: off)")->check(gs::cli::finite_range(0, 1e9))->capture_default_str();
  app.add_option("--checkpoint-every-steps", o.checkpoint_every_steps, "steps between checkpoints (0: off)")->check(CLI::Range(0l, 1000000000000l))->capture_default_str();
  app.add_option("--checkpoint", o.checkpoint, "checkpoint file (default <out>.checkpoint.h5)");
  app.add_option("--progress-every", o.progress_every_s, "wall seconds between progress lines")->check(gs::cli::finite_range(0, 1e9))->capture_default_str();
  app.add_flag("--resume", o.resume,
               "continue from the checkpoint and <out>.partial; refused, saying why, unless they are this run's "
               "(same version, options and -i content; --threads, progress and checkpoint cadence may change)");
  bool resume_or_start = false;
  app.add_flag("--resume-or-start", resume_or_start,
               "resume when the checkpoint is this run's, else say why and start afresh from -i (the Make stages)");
  double fraction = 1;
  app.add_option("--fraction", fraction, "pull only this fraction of --distance or --duration (trial runs; make paper-smoke)")
      ->check(gs::cli::finite_range(1e-9, 1))->capture_default_str();
  gs::scene::StateOverrides overrides;
  app.add_option("--max-overlap", overrides.max_overlap, "abort if an overlap exceeds this x min radius (default: the state's)")
      ->check(gs::cli::finite_range(1e-3, 1));
  std::string damping;
  auto* damping_opt = app.add_option("--damping", damping,
                                     "replace the state's damping mode: exact, stable or stable-implicit-walls "
                                     "(docs/contact-law.md; default: the state's)")
                         ->check(CLI::IsMember({"exact", "stable", "stable-implicit-walls"}));
  app.add_option("--dt-scale", overrides.dt_scale, "multiply the state's time step (default 1)")
                     ->check(gs::cli::finite_range(1e-6, 1e3));
  app.add_flag("--drop-history", overrides.drop_history,
               "start with no contact history (tangential and rolling springs at zero), "
               "as a LAMMPS run from a gs-to-lammps data file does: like for like");
  // A flag on the command line replaces its config counterpart: --duration given there drops
  // a config's distance (and the reverse).
  tool.alternatives("--distance", "--duration", [&] { o.distance = 0; }, [&] { o.duration = 0; });
  return tool.run(argc, argv, [&] {
    o.out = out;
    o.distance *= fraction;
    o.duration *= fraction;
    if (o.resume && resume_or_start) throw gs::UsageError("--resume and --resume-or-start: give one");
    if (damping_opt->count() > 0) overrides.damping_mode = gs::dem::damping_mode_from_string(damping);
    gs::scene::ShearSession session{o, overrides, in, threads,
                                    o.resume          ? gs::scene::ShearStart::resume
                                    : resume_or_start ? gs::scene::ShearStart::resume_or_start
                                                      : gs::scene::ShearStart::fresh};
    gs::scene::ShearMessages messages;
    messages.note = [&](const std::string& l) { tool.note(l); };
    messages.warn = [&](const std::string& l) { tool.warn(l); };
    messages.progress = [&](const gs::scene::ShearProgress& p) {
      char line[160];
      std::snprintf(line, sizeof line, "t = %.6g s (%.1f%%), %.0f steps/s, ETA %s", p.time, 100 * p.fraction,
                    p.steps_per_s, gs::format_hms(p.eta_s).c_str());
      tool.note(line);
    };
    const auto res = gs::scene::run_shear_session(session, tool.provenance(), messages);
    if (res.implicit_unconverged > 0) {
      tool.warn(std::to_string(res.implicit_unconverged) + " of " + std::to_string(res.steps) +
                " steps' implicit wall pass did not converge in " + std::to_string(gs::dem::kMaxImplicitSweeps) +
                " sweeps (stable-implicit-walls; docs/contact-law.md)");
    }
    if (res.status == gs::scene::ShearStatus::interrupted) {
      tool.checkpoint_written();
      tool.note("interrupted: checkpoint " + o.checkpoint_path() + " written; continue with --resume");
      return;
    }
    char line[200];
    std::snprintf(line, sizeof line, "%lld steps, %lld rows in %.1f s (%.0f steps/s) -> %s, %s",
                  static_cast<long long>(res.steps), static_cast<long long>(res.rows), res.wall_s,
                  res.wall_s > 0 ? static_cast<double>(res.steps) / res.wall_s : 0.0, out.c_str(),
                  o.state_out.c_str());
    tool.note(line);
  });
}
