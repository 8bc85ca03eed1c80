#include "scene/relax.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "scene/bed.hpp"

namespace gs::scene {

void RelaxOptions::validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (with_slider) slider.validate();
  if (!positive(spring_k)) throw UsageError("relax: spring_k must be finite and > 0");
  if (!positive(drag_time)) throw UsageError("relax: drag_time must be finite and > 0");
  if (!positive(ke_threshold)) throw UsageError("relax: ke_threshold must be finite and > 0");
  if (check_every < 1) throw UsageError("relax: check_every must be >= 1");
  if (quiet_checks < 1) throw UsageError("relax: quiet_checks must be >= 1");
  if (!positive(max_phase_time)) throw UsageError("relax: max_phase_time must be finite and > 0");
  if (!(std::isfinite(drop_gap) && drop_gap >= 0)) throw UsageError("relax: drop_gap must be >= 0");
  if (!(std::isfinite(slider_rest_speed) && slider_rest_speed >= 0))
    throw UsageError("relax: slider_rest_speed must be finite and >= 0");
  if (omega_basis != "stiffest" && omega_basis != "median")
    throw UsageError("relax: omega_basis must be stiffest or median");
}

namespace {

double body_ke(const dem::RigidBody& b) {
  return 0.5 * b.mass * (b.vx * b.vx + b.vy * b.vy) + 0.5 * b.inertia * b.omega * b.omega;
}

double body_speed(const dem::RigidBody& b) { return std::hypot(b.vx, b.vy); }

class Relaxer {
 public:
  Relaxer(Scene& s, const RelaxOptions& o, const RelaxProgress& p) : s_(s), o_(o), progress_(p) {}

  // The default end of a phase: grains (and the slider, by its kinetic energy and its speed)
  // at rest.
  double phase(const char* name, bool drag, bool watch_slider) {
    return phase(name, drag, watch_slider, [&](double ke, double ske) {
      return ke < o_.ke_threshold && ske < o_.ke_threshold &&
             (!watch_slider || o_.slider_rest_speed <= 0 || slider_speed() < o_.slider_rest_speed);
    });
  }

  double slider_speed() const { return body_speed(s_.system.body(s_.info.slider_body)); }

  // Runs one phase until done(KE per grain, slider KE) holds at quiet_checks consecutive
  // checks; returns its simulated duration.
  template <class Done>
  double phase(const char* name, bool drag, bool watch_slider, Done done) {
    dem::System& sys = s_.system;
    const double t_begin = sys.time();
    const double n = static_cast<double>(mobile_count(sys.particles()));  // frozen: KE 0
    int quiet = 0;
    while (quiet < o_.quiet_checks) {
      if (interrupt_requested()) throw Error(Exit::interrupted, "relax: interrupted during the " + std::string(name) + " phase (no output written)");
      const double factor = std::exp(-sys.config().dt / o_.drag_time);
      for (int k = 0; k < o_.check_every; ++k) {
        sys.step();
        if (drag) apply_drag(factor, watch_slider);
      }
      steps_ += o_.check_every;
      const double ke = sys.kinetic_energy() / n;
      const double ske = watch_slider ? body_ke(sys.body(s_.info.slider_body)) : 0.0;
      quiet = done(ke, ske) ? quiet + 1 : 0;
      if (progress_) progress_(name, sys.time(), ke);
      if (sys.time() - t_begin > o_.max_phase_time) {
        std::ostringstream m;
        m << "relax: the " << name << " phase did not come to rest within " << o_.max_phase_time
          << " s of simulated time (kinetic energy per grain " << ke << " J, slider " << ske
          << " J, threshold " << o_.ke_threshold << " J";
        if (watch_slider)
          m << "; slider speed " << slider_speed() << " m/s, slider_rest_speed " << o_.slider_rest_speed << " m/s";
        m << "); raise max_phase_time or check the parameters";
        throw NumericalError(m.str());
      }
    }
    return sys.time() - t_begin;
  }

  void measure_and_set_dt() {
    const auto c = measure_contacts(s_.system);
    const double g = std::hypot(s_.system.config().gravity_x, s_.system.config().gravity_y);
    auto ts = timescales_from_contacts(c, o_.omega_basis, s_.info.timescales.dt_factor,
                                       s_.info.r_small, g, o_.reference_speed);
    s_.info.timescales = ts;
    s_.system.set_dt(ts.dt);
    contacts_ = c;
  }

  std::int64_t steps() const { return steps_; }
  const ContactStats& contacts() const { return contacts_; }

 private:
  void apply_drag(double f, bool slider) {
    auto& p = s_.system.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.vx[i] *= f;
      p.vy[i] *= f;
      p.omega[i] *= f;
    }
    if (slider) {
      auto& b = s_.system.body(s_.info.slider_body);
      b.vx *= f;
      b.vy *= f;
      b.omega *= f;
    }
  }

  Scene& s_;
  const RelaxOptions& o_;
  const RelaxProgress& progress_;
  std::int64_t steps_ = 0;
  ContactStats contacts_;
};

}  // namespace

RelaxReport relax(Scene& s, const RelaxOptions& opt, const RelaxProgress& progress) {
  opt.validate();
  if (s.info.has_slider) throw InputError("relax: the input already has a slider (relax a packed bed)");
  dem::System& sys = s.system;
  if (mobile_count(sys.particles()) == 0) throw InputError("relax: the input bed has no grains");
  if (!(std::hypot(sys.config().gravity_x, sys.config().gravity_y) > 0))
    throw InputError("relax: the input bed has no gravity to pour it (gs-pack --gravity)");
  if (opt.with_slider && !(opt.slider.length < sys.box().length))
    throw UsageError("relax: the slider (" + std::to_string(opt.slider.length) +
                     " m) is longer than the box (" + std::to_string(sys.box().length) + " m)");
  RelaxReport rep;
  Relaxer r(s, opt, progress);
  rep.pour_time = r.phase("pour", /*drag=*/true, false);
  rep.settle_time = r.phase("settle", false, false);
  r.measure_and_set_dt();

  if (opt.with_slider) {
    const auto& p = sys.particles();
    double top = -1e300;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!p.frozen[i]) top = std::max(top, p.y[i] + p.radius[i]);
    rep.bed_top = top;
    const SliderGeometry& g = opt.slider;
    const double yc = top + opt.drop_gap + slider_base_depth(g);
    // The box bounds grains only (bodies may sit above it; the DEM clamps their cells); a disk
    // slider's disks are particles and must lie inside it.
    const dem::Box& box = sys.box();
    if (g.made_of_disks()) {
      sys.set_pair_material(kGrainType, kSliderType, kSliderMaterial);
      sys.set_pair_material(kSliderType, kSliderType, kSliderMaterial);  // excluded pairs
    }
    const int body = add_slider(sys, g, box.x0 + 0.5 * box.length, yc, kSliderMaterial, kSliderType);
    s.info.has_slider = true;
    s.info.slider_body = body;
    s.info.slider = g;
    sys.setup();
    // Landed: the bed carries the slider's weight and the slider moves slower than a tenth
    // of the terminal speed; the drag is then switched off (creeping into the bed under the
    // drag would take seconds).
    const double weight = g.mass * std::hypot(sys.config().gravity_x, sys.config().gravity_y);
    const double v_land = 0.1 * opt.drag_time * std::hypot(sys.config().gravity_x, sys.config().gravity_y);
    rep.drop_time = r.phase("drop", true, true, [&](double, double) {
      const auto& b = sys.body(body);
      return b.contact_fy > 0.5 * weight && std::hypot(b.vx, b.vy) < v_land;
    });
    rep.rest_time = r.phase("rest", false, true);
    s.info.spring = attach_spring(sys, body, opt.spring_k);
    rep.attach_time = r.phase("attach", false, true);
    rep.slider_ke = body_ke(sys.body(body));
    rep.slider_speed = body_speed(sys.body(body));
  }
  r.measure_and_set_dt();
  sys.setup();  // forces at the recorded dt (the stable damping caps depend on it)
  rep.steps = r.steps();
  rep.ke_per_grain = sys.kinetic_energy() / static_cast<double>(mobile_count(sys.particles()));
  rep.contacts = r.contacts();
  s.info.stage = "relaxed";
  return rep;
}

}  // namespace gs::scene
