// The driving spring (paper: "Slider-substrate setup"): horizontal, stiffness k, anchored at
// the slider's centre (so it exerts no torque), its free end pulled at constant speed c:
//
//   X_drive(t) = X_drive0 + c · (t - t0)                                  [m]
//   F_x        = k · (X_drive(t) - X_slider - l0),   F_y = 0, torque = 0   [N]
//   Udot       = F_x · V_x                                                 [W]
//
// X_drive is evaluated from the stored constants (X_drive0, c, t0) at the System's time, never
// accumulated step by step, so a run resumed from a state file follows the same bits. The
// spring is attached with F = 0: X_drive0 = X_slider + l0 at t0. X_slider is the body's x as
// the DEM integrates it (not wrapped; the body's walls are minimum-imaged by the DEM).
#pragma once

namespace gs::dem { class System; }

namespace gs::scene {

struct Spring {
  bool attached = false;
  int body = -1;            // rigid body it pulls
  double k = 70.0;          // [N/m]
  double drive_x0 = 0;      // X_drive at t0 [m]
  double t0 = 0;            // [s]
  double speed = 0;         // c [m/s]
  double rest_length = 0;   // l0 [m]

  double drive_x(double t) const { return drive_x0 + speed * (t - t0); }
  double force(double slider_x, double t) const {
    return k * (drive_x(t) - slider_x - rest_length);
  }
};

// Attaches a spring of stiffness k to body `body` at the System's current time with F = 0
// (drive end at rest, c = 0), installs it and returns it.
Spring attach_spring(dem::System& sys, int body, double k, double rest_length = 0);
// Installs `s` as the body's external wrench callback (replacing any previous one); a spring
// that is not attached removes the callback.
void install_spring(dem::System& sys, const Spring& s);
// Starts pulling at speed c from now: keeps the drive end where it is at the current time.
Spring start_pulling(dem::System& sys, Spring s, double speed);

}  // namespace gs::scene
