// gs-relax: pour the packed bed, drop the slider, attach the spring, relax to rest.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "cli/tool.hpp"
#include "core/progress.hpp"
#include "scene/loads.hpp"
#include "scene/relax.hpp"
#include "scene/renumber.hpp"
#include "scene/state_file.hpp"

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-relax",
                     "Pours a gs-pack bed under gravity with a temporary viscous drag (terminal speed "
                     "g tau), relaxes it to rest (kinetic energy per grain below the threshold), "
                     "measures omega_n and sets dt, drops the grooved slider on it, attaches the "
                     "spring and relaxes bed and slider to rest. Writes a granseis.state.");
  std::string in, out;
  int threads = 0;
  gs::scene::RelaxOptions o;
  auto& app = tool.app();
  tool.add_input(in, "granseis.state from gs-pack");
  tool.add_output(out, "granseis.state file to write");
  tool.add_threads(threads);
  app.add_option("--slider-length", o.slider.length, "slider length [m]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--slider-height", o.slider.height, "slider height h_s: its end faces and roof (what a heap of grains leans on) and its inertia [m]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--slider-mass", o.slider.mass, "slider mass [kg]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--groove-radius", o.slider.groove_radius, "groove radius r_i [m]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--groove-depth-ratio", o.slider.groove_depth_ratio, "groove depth h_r/r_i in (0, 1]")->check(gs::cli::finite_range(1e-6, 1))->capture_default_str();
  app.add_option("--groove-pitch", o.slider.pitch, "groove spacing [m]")->check(gs::cli::positive())->capture_default_str();
  app.add_flag("--lock-rotation", o.slider.lock_rotation, "keep the slider from rotating");
  std::string slider_kind = gs::scene::to_string(o.slider.kind);
  app.add_option("--slider-kind", slider_kind, "slider construction: walls (outline of wall elements) | lined-grooves (rigid body of liner disks r_p) | disk-row (rigid body of a row of r_i disks, valleys h_r deep); docs/scene.md")->check(CLI::IsMember({"walls", "lined-grooves", "disk-row"}))->capture_default_str();
  app.add_option("--liner-radius", o.slider.liner_radius, "lined-grooves: liner disk radius r_p [m]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--liner-spacing", o.slider.liner_spacing, "lined-grooves: largest liner centre spacing along the outline [m], <= 2 r_p")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--spring-k", o.spring_k, "spring stiffness [N/m]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--drag-time", o.drag_time, "pour drag time tau [s] (terminal speed g tau)")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--ke-threshold", o.ke_threshold, "rest: kinetic energy per grain below [J]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--check-every", o.check_every, "steps between rest checks")->check(CLI::Range(1, 100000000))->capture_default_str();
  app.add_option("--quiet-checks", o.quiet_checks, "consecutive checks at rest")->check(CLI::Range(1, 1000000))->capture_default_str();
  app.add_option("--max-phase-time", o.max_phase_time, "give up after this simulated time per phase [s]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--drop-gap", o.drop_gap, "slider base above the highest grain [m]")->check(gs::cli::finite_range(0, 10))->capture_default_str();
  app.add_option("--omega-basis", o.omega_basis, "contacts that set dt: stiffest | median")->check(CLI::IsMember({"stiffest", "median"}))->capture_default_str();
  app.add_option("--reference-speed", o.reference_speed, "c for the reported c/R_s [m/s]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--slider-rest-speed", o.slider_rest_speed, "rest and attach phases: slider speed below [m/s] (0: off)")->check(gs::cli::finite_range(0, 1e3))->capture_default_str();
  return tool.run(argc, argv, [&] {
    o.slider.kind = gs::scene::slider_kind_from_string(slider_kind);
    tool.provenance().add_input(in);
    auto scene = gs::scene::load_state(in, threads);
    tool.provenance().set_seed(scene.info.seed);
    const char* shown = "";
    auto last = std::chrono::steady_clock::now(), phase_start = last;
    double phase_t0 = 0;
    const auto rep = gs::scene::relax(scene, o, [&](const char* phase, double t, double ke) {
      const auto now = std::chrono::steady_clock::now();
      if (std::string(phase) == shown && now - last < std::chrono::seconds(10)) return;
      // A phase ends when the bed is at rest, which cannot be foreseen: the bound is the
      // phase's time limit (--max-phase-time), with the wall time that bound would take.
      if (std::string(phase) != shown) {
        phase_start = now;
        phase_t0 = t;
      }
      const double wall = std::chrono::duration<double>(now - phase_start).count(), done = t - phase_t0;
      const double bound = done > 0 ? wall * (o.max_phase_time - done) / done : NAN;
      const std::string eta = std::isfinite(bound) ? ", ETA at most " + gs::format_hms(bound) : "";
      char line[200];
      std::snprintf(line, sizeof line, "%s: %.4g s of at most %.3g s%s; kinetic energy per grain %.3g J", phase, done,
                    o.max_phase_time, eta.c_str(), ke);
      tool.note(line);
      shown = phase;
      last = now;
    });
    // The pour moved the grains: written in spatial order again (scene/renumber.hpp).
    gs::scene::renumber_spatially(scene);
    gs::scene::save_state(out, scene, tool.provenance());
    char line[256];
    std::snprintf(line, sizeof line,
                  "at rest after %lld steps: pour %.3g s, settle %.3g s, drop %.3g s, rest %.3g s, "
                  "attach %.3g s; KE/grain %.3g J, slider %.2g m/s; floor load %.4g N vs weight %.4g N -> %s",
                  static_cast<long long>(rep.steps), rep.pour_time, rep.settle_time, rep.drop_time,
                  rep.rest_time, rep.attach_time, rep.ke_per_grain, rep.slider_speed,
                  gs::scene::floor_load(scene.system),
                  gs::scene::bed_weight(scene.system) + o.slider.mass * std::fabs(scene.system.config().gravity_y),
                  out.c_str());
    tool.note(line);
    for (const auto& l : scene.info.timescales.describe()) tool.note(l);
  });
}
