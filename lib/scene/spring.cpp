#include "scene/spring.hpp"

#include "core/error.hpp"
#include "dem/system.hpp"

namespace gs::scene {

Spring attach_spring(dem::System& sys, int body, double k, double rest_length) {
  if (body < 0 || static_cast<std::size_t>(body) >= sys.body_count())
    throw UsageError("spring: no rigid body " + std::to_string(body) + " to attach to");
  Spring s;
  s.attached = true;
  s.body = body;
  s.k = k;
  s.rest_length = rest_length;
  s.t0 = sys.time();
  s.drive_x0 = sys.body(body).x + rest_length;
  s.speed = 0;
  install_spring(sys, s);
  return s;
}

void install_spring(dem::System& sys, const Spring& s) {
  if (!s.attached) {
    for (std::size_t b = 0; b < sys.body_count(); ++b) sys.body(static_cast<int>(b)).external = nullptr;
    return;
  }
  sys.body(s.body).external = [s](const dem::RigidBody& b, double t) {
    return dem::Wrench{s.force(b.x, t), 0.0, 0.0};
  };
}

Spring start_pulling(dem::System& sys, Spring s, double speed) {
  s.drive_x0 = s.drive_x(sys.time());
  s.t0 = sys.time();
  s.speed = speed;
  install_spring(sys, s);
  return s;
}

}  // namespace gs::scene
