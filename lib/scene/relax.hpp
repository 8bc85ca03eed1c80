// gs-relax's protocol: pour the bed, drop the slider, attach the spring, relax to rest
// (paper: "Slider-substrate setup"; docs/scene.md, "Pouring").
//
// The contacts are very soft (k_n = 1e6 N/m^2): a free fall of tens of centimetres drives
// grains through the floor. The pour therefore runs with a temporary viscous drag on every
// grain: after each step v, omega <- v, omega · exp(-dt/tau_drag), which caps the fall speed
// at the terminal velocity g·tau_drag (default tau_drag = 5 ms: 5 cm/s, an impact overlap of
// ~1e-2 R). Phases, each ending when the bed is "at rest" — kinetic energy per mobile grain
// (frozen floor grains are not counted) below ke_threshold (paper: 1e-10 J) at `quiet_checks`
// consecutive checks `check_every` steps apart (default 25 x 200 steps, ~0.2 s: with 5
// checks, ~0.04 s, a 600-grain bed passed the test during a lull and then crept by 0.7 R in a
// quiet 2 s, KE/N peaking at 2e-10 J; with 25 it moves < 0.03 R, KE/N < 1e-13 J) — and
// each failing with gs::NumericalError if it takes longer than max_phase_time:
//   1 pour     drag on, grains fall from the packing and settle;
//   2 settle   drag off, the bed relaxes; omega_n is measured on its contacts and
//              dt = dt_factor/omega_n (stiffest contact by default) replaces the estimate;
//   3 drop     the slider is placed with its base drop_gap above the highest grain, centred
//              in x, and falls with the drag applied to it too (terminal speed g·tau_drag);
//              ends when it has landed: the bed carries more than half its weight and it
//              moves slower than 0.1 g·tau_drag;
//   4 rest     drag off until bed and slider are at rest;
//   5 attach   the spring (k, F = 0) is attached at the slider's centre; relax until at rest;
//   then omega_n and dt are measured again and recorded (the shear's dt).
// In phases 4 and 5 "at rest" also requires the slider's speed |(V_x, V_y)| below
// slider_rest_speed (default 1e-5 m/s, a tenth of the paper's c = 0.1 mm/s) at the same
// checks: the kinetic-energy test alone lets the slider (8.5e-2 kg) move at up to 4.9e-5 m/s,
// half the paper's drive speed. On the full-size bed (seed 1) it ended the attach phase with
// the slider at 1.5e-5 m/s; left alone, the slider slowed to ~2e-6 m/s within 0.7 s, then a
// spontaneous rearrangement of the bed took it to 8.8e-5 m/s and back to 6e-6 m/s within 2 s
// (grains up to 2.4e-3 m/s). Such a bed is never strictly at rest, so the limit is a tenth of
// c, not a tighter one that might not be met between two rearrangements within
// max_phase_time. 0 switches the speed test off.
// A grain that leaves the box (below the floor by more than R_max, above the box top) or an
// exploding overlap is a gs::NumericalError from the DEM naming the particle and the step.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "scene/scene.hpp"

namespace gs::scene {

struct RelaxOptions {
  SliderGeometry slider;
  double spring_k = 70.0;          // [N/m]
  double drag_time = 5e-3;         // tau_drag [s]
  double ke_threshold = 1e-10;     // per grain [J]
  int check_every = 200;           // steps between rest checks
  int quiet_checks = 25;           // consecutive checks below threshold (~0.2 s)
  double max_phase_time = 60.0;    // simulated seconds per phase before giving up
  double drop_gap = 1e-3;          // slider base above the highest grain [m]
  std::string omega_basis = "stiffest";  // stiffest | median
  double reference_speed = 1e-4;   // c for the recorded c/R_s [m/s]
  double slider_rest_speed = 1e-5; // rest and attach phases: slider speed below [m/s]; 0 = off
  bool with_slider = true;         // false: pour and settle only (tests)

  void validate() const;  // throws UsageError
};

struct RelaxReport {
  double pour_time = 0, settle_time = 0, drop_time = 0, rest_time = 0, attach_time = 0;  // [s]
  std::int64_t steps = 0;
  double ke_per_grain = 0;       // at the end [J]
  double slider_ke = 0;          // at the end [J]
  double slider_speed = 0;       // at the end [m/s]
  double bed_top = 0;            // highest grain top before the slider [m]
  ContactStats contacts;         // at the end
};

// Called every check with the phase name, simulated time and KE per grain.
using RelaxProgress = std::function<void(const char* phase, double t, double ke_per_grain)>;

RelaxReport relax(Scene& s, const RelaxOptions& opt, const RelaxProgress& progress = {});

}  // namespace gs::scene
