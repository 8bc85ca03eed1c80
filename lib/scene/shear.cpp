#include "scene/shear.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "core/error.hpp"
#include "core/fault.hpp"
#include "core/interrupt.hpp"
#include "io/atomic_output.hpp"
#include "io/output.hpp"
#include "io/row_log.hpp"
#include "io/schemas.hpp"
#include "scene/bed.hpp"
#include "scene/state_file.hpp"

namespace gs::scene {

void ShearOptions::validate() const {
  auto finite_nonneg = [](double v) { return std::isfinite(v) && v >= 0; };
  if (!(std::isfinite(speed) && speed > 0)) throw UsageError("shear: speed must be finite and > 0");
  if (!finite_nonneg(distance) || !finite_nonneg(duration) || (distance > 0) == (duration > 0))
    throw UsageError("shear: give exactly one of distance and duration, finite and > 0");
  if (sample_every < 1) throw UsageError("shear: sample_every must be >= 1");
  if (chunk_rows < 1) throw UsageError("shear: chunk_rows must be >= 1");
  if (!finite_nonneg(flush_every_s) || !finite_nonneg(checkpoint_every_s) || !finite_nonneg(progress_every_s))
    throw UsageError("shear: wall-clock intervals must be finite and >= 0");
  if (checkpoint_every_steps < 0) throw UsageError("shear: checkpoint_every_steps must be >= 0");
  if (out.empty()) throw UsageError("shear: no output path");
  if (state_out.empty()) throw UsageError("shear: no final-state path");
}

namespace {

using Clock = std::chrono::steady_clock;

std::vector<io::AppendableTable::Column> series_columns() {
  std::vector<io::AppendableTable::Column> cols;
  for (const auto& c : io::kSeriesColumns) cols.push_back({c.name, c.unit});
  return cols;
}

// series.h5 -> series.failed.h5 (a name no pipeline stage makes or reads).
std::string failed_path(const std::string& p) {
  const std::string ext = ".h5";
  if (p.size() > ext.size() && p.compare(p.size() - ext.size(), ext.size(), ext) == 0)
    return p.substr(0, p.size() - ext.size()) + ".failed.h5";
  return p + ".failed.h5";
}

struct Plan {
  std::int64_t start_step = 0, end_step = 0, sample_every = 1;
};

class Shear {
 public:
  // Rows go to an append-only row log at <out>.partial while the run lasts (io/row_log.hpp:
  // a kill can only cut its last row short); the HDF5 series is assembled from it at the end.
  Shear(Scene& s, const ShearOptions& o, const io::Provenance& prov, const Plan& plan, bool resumed,
        std::size_t rows)
      : s_(s),
        o_(o),
        prov_(prov),
        plan_(plan),
        log_(resumed ? io::RowLog::resume(io::partial_path(o.out), io::kSeriesColumns.size(), rows)
                     : io::RowLog::create(io::partial_path(o.out), io::kSeriesColumns.size())),
        resumable_(resumed),
        solid_(s.info.slider) {
    if (!resumed) row();
  }

  ~Shear() {
    // A run that failed before its first checkpoint cannot be resumed: leave nothing behind.
    if (!resumable_ && !finished_) std::remove(log_.path().c_str());
  }

  ShearResult run(const std::function<void(const ShearProgress&)>& progress) {
    dem::System& sys = s_.system;
    const auto t_start = Clock::now();
    auto t_flush = t_start, t_ckpt = t_start, t_prog = t_start;
    const std::int64_t first = sys.step_count();
    const std::int64_t unconverged_before = sys.implicit_unconverged();
    ShearResult res;
    while (sys.step_count() < plan_.end_step) {
      if (interrupt_requested()) {
        checkpoint();
        ++res.checkpoints;
        res.status = ShearStatus::interrupted;
        break;
      }
      sys.step();
      const std::int64_t k = sys.step_count() - plan_.start_step;
      check_slider();
      if (k % plan_.sample_every == 0) row();
      if (o_.checkpoint_every_steps > 0 && k % o_.checkpoint_every_steps == 0 &&
          sys.step_count() < plan_.end_step) {
        checkpoint();
        ++res.checkpoints;
        t_ckpt = t_flush = Clock::now();
      }
      if ((k & 63) == 0) {
        const auto now = Clock::now();
        if (o_.checkpoint_every_s > 0 && seconds(t_ckpt, now) >= o_.checkpoint_every_s) {
          checkpoint();
          ++res.checkpoints;
          t_ckpt = t_flush = now;
        } else if (seconds(t_flush, now) >= o_.flush_every_s) {
          flush();
          t_flush = now;
        }
        if (progress && seconds(t_prog, now) >= o_.progress_every_s) {
          progress(report(first, t_start, now));
          t_prog = now;
        }
      }
    }
    res.steps = sys.step_count() - first;
    res.implicit_unconverged = sys.implicit_unconverged() - unconverged_before;
    res.wall_s = seconds(t_start, Clock::now());
    if (res.status == ShearStatus::finished) {
      if (progress) progress(report(first, t_start, Clock::now()));
      finish();
    }
    res.rows = static_cast<std::int64_t>(log_.rows());
    return res;
  }

 private:
  static double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  }

  ShearProgress report(std::int64_t first, Clock::time_point t0, Clock::time_point now) const {
    const dem::System& sys = s_.system;
    ShearProgress p;
    p.step = sys.step_count();
    p.run_step = sys.step_count() - plan_.start_step;
    p.time = sys.time() - s_.info.spring.t0;
    const double total = static_cast<double>(plan_.end_step - plan_.start_step);
    p.fraction = total > 0 ? static_cast<double>(sys.step_count() - plan_.start_step) / total : 1;
    const double el = seconds(t0, now);
    p.steps_per_s = el > 0 ? static_cast<double>(sys.step_count() - first) / el : 0;
    p.eta_s = p.steps_per_s > 0 ? static_cast<double>(plan_.end_step - sys.step_count()) / p.steps_per_s : 0;
    return p;
  }

  void check_slider() const {
    const dem::RigidBody& b = s_.system.body(s_.info.slider_body);
    const dem::Box& box = s_.system.box();
    if (!(b.y >= box.y_lo && b.y <= box.y_hi)) {
      std::ostringstream m;
      m << "shear: step " << s_.system.step_count() << ": the slider (body " << s_.info.slider_body
        << ") left the box at y = " << b.y << " m";
      throw NumericalError(m.str());
    }
    // A grain inside the slider went through its surface (a wall outline lets a fast grain
    // through); nothing after that is the experiment. Cheap at this cadence: a grain, once
    // in, cannot leave within a few steps.
    if (s_.system.step_count() % kInsideCheckEvery != 0) return;
    const std::size_t i = first_grain_inside(s_.system, s_.info.slider_body, solid_);
    if (i < s_.system.particles().size()) {
      const dem::Particles& p = s_.system.particles();
      std::ostringstream m;
      m << "shear: step " << s_.system.step_count() << ": grain " << p.id[i] << " (index " << i
        << ") is inside the slider (" << to_string(s_.info.slider.kind) << ") at (" << p.x[i]
        << ", " << p.y[i] << ") m: it went through the slider's surface";
      throw NumericalError(m.str());
    }
  }

  void row() {
    const dem::System& sys = s_.system;
    const dem::RigidBody& b = sys.body(s_.info.slider_body);
    const Spring& sp = s_.info.spring;
    const double t = sys.time();
    const double f = sp.force(b.x, t);
    const double r[] = {t, f, b.x, b.y, b.vx, b.vy, b.theta, b.omega, f * b.vx,
                        sys.kinetic_energy(), sp.drive_x(t)};
    static_assert(sizeof r / sizeof r[0] == io::kSeriesColumns.size(), "one value per series column");
    log_.append(r);
    fault_point("shear-row");
  }

  void flush() { log_.flush(); }

  void checkpoint() {
    flush();  // every row the checkpoint counts is on disk before the checkpoint exists
    fault_point("shear-checkpoint");
    const auto rows = static_cast<std::int64_t>(log_.rows());
    s_.info.stage = "checkpoint";
    io::write_output(o_.checkpoint_path(), io::kStateSchema, prov_, [&](io::File& f) {
      write_state(f, s_);
      f.create_group("/checkpoint");
      f.set_attr("/checkpoint", "series_rows", rows, "1");
      f.set_attr("/checkpoint", "start_step", plan_.start_step, "1");
      f.set_attr("/checkpoint", "end_step", plan_.end_step, "1");
      f.set_attr("/checkpoint", "sample_every", plan_.sample_every, "1");
      f.set_attr("/checkpoint", "series", o_.out);
    });
    s_.info.stage = "shearing";
    resumable_ = true;
  }

  void finish() {
    log_.flush();
    io::AtomicOutput out = assemble(o_.out, "finished");
    s_.info.stage = "sheared";
    save_state(o_.state_out, s_, prov_);
    out.commit();
    finished_ = true;
    std::remove(log_.path().c_str());
    std::remove(o_.checkpoint_path().c_str());
  }

 public:
  // A numerical failure (issue 16): the rows so far become <out>.failed.h5, a complete series
  // whose /series@ended says what happened, and the state at the failing step
  // <state_out>.failed.h5 (stage "failed"); names no stage takes for a finished run. The row
  // log and checkpoint stay as they were. Returns what was kept, for the error message.
  std::string keep_failure(const std::string& what) noexcept {
    try {
      log_.flush();
      io::AtomicOutput out = assemble(failed_path(o_.out), "numerical failure: " + what);
      s_.info.stage = "failed";
      save_state(failed_path(o_.state_out), s_, prov_);
      out.commit();
      return "kept the series so far in " + failed_path(o_.out) + " and the state in " + failed_path(o_.state_out);
    } catch (const std::exception& e) {
      return std::string("could not keep the series so far: ") + e.what();
    }
  }

 private:
  // The granseis.series of the rows logged so far, not yet committed; /series@ended says how
  // the run ended ("finished" or the failure).
  io::AtomicOutput assemble(const std::string& path, const std::string& ended) {
    const std::string log_path = log_.path();
    io::AtomicOutput out(path, path + ".assembling");
    io::File& f = out.file();
    io::write_schema(f, io::kSeriesSchema);
    {
      io::AppendableTable table(f, "/series", series_columns(), o_.chunk_rows);
      io::RowLog::read(log_path, io::kSeriesColumns.size(), o_.chunk_rows,
                       [&](const double* rows, std::size_t n) {
                         for (std::size_t k = 0; k < n; ++k) table.append(rows + k * io::kSeriesColumns.size());
                       });
      table.flush();
      if (table.rows() != log_.rows()) {
        throw IoError(log_path + ": row log holds " + std::to_string(table.rows()) + " rows, expected " +
                      std::to_string(log_.rows()));
      }
    }
    const Spring& sp = s_.info.spring;
    f.set_attr("/series", "speed", sp.speed, "m/s");
    f.set_attr("/series", "spring_k", sp.k, "N/m");
    f.set_attr("/series", "dt", s_.system.config().dt, "s");
    f.set_attr("/series", "sample_every", plan_.sample_every, "1");
    f.set_attr("/series", "sample_interval", s_.system.config().dt * static_cast<double>(plan_.sample_every), "s");
    f.set_attr("/series", "start_step", plan_.start_step, "1");
    f.set_attr("/series", "start_time", sp.t0, "s");
    f.set_attr("/series", "slider_mass", s_.info.slider.mass, "kg");
    // Mobile grains (the bed); the rough floor's frozen grains are counted apart.
    f.set_attr("/series", "grains", static_cast<std::int64_t>(mobile_count(s_.system.particles())), "1");
    f.set_attr("/series", "frozen_grains", static_cast<std::int64_t>(frozen_count(s_.system.particles())), "1");
    f.set_attr("/series", "ended", ended);
    io::write_provenance(f, prov_);
    return out;
  }

  Scene& s_;
  const ShearOptions& o_;
  const io::Provenance& prov_;
  Plan plan_;
  io::RowLog log_;
  bool resumable_ = false;
  bool finished_ = false;
  static constexpr std::int64_t kInsideCheckEvery = 100;  // steps
  SliderSolid solid_;
};

}  // namespace

ShearResult run_shear(Scene& s, const ShearOptions& opt, const io::Provenance& prov,
                      const std::function<void(const ShearProgress&)>& progress) {
  opt.validate();
  if (!s.info.has_slider || !s.info.spring.attached)
    throw InputError("shear: the input state has no slider with a spring (run gs-relax first)");
  dem::System& sys = s.system;
  s.info.spring = start_pulling(sys, s.info.spring, opt.speed);
  s.info.stage = "shearing";
  Plan plan;
  plan.start_step = sys.step_count();
  plan.sample_every = opt.sample_every;
  const double dt = sys.config().dt;
  const double steps = opt.distance > 0 ? opt.distance / (opt.speed * dt) : opt.duration / dt;
  if (!(steps >= 1 && steps < 9e18)) throw UsageError("shear: the run is shorter than one step (or absurdly long)");
  plan.end_step = plan.start_step + static_cast<std::int64_t>(std::llround(steps));
  io::make_parent_dirs(opt.out);
  Shear run(s, opt, prov, plan, /*resumed=*/false, 0);
  try {
    return run.run(progress);
  } catch (const NumericalError& e) {
    throw NumericalError(std::string(e.what()) + "; " + run.keep_failure(e.what()));
  }
}

ShearRun resume_shear(const ShearOptions& opt, const io::Provenance& prov, int threads,
                      const std::function<void(const ShearProgress&)>& progress) {
  const std::string ck = opt.checkpoint_path();
  Plan plan;
  std::size_t rows = 0;
  std::unique_ptr<Scene> scene;
  {
    const io::File f = io::File::open(ck, io::Mode::read);
    io::require_schema(f, io::kStateSchema);
    if (!f.exists("/checkpoint")) throw InputError(ck + ": not a gs-shear checkpoint (no /checkpoint)");
    rows = static_cast<std::size_t>(f.attr_int("/checkpoint", "series_rows"));
    plan.start_step = f.attr_int("/checkpoint", "start_step");
    plan.end_step = f.attr_int("/checkpoint", "end_step");
    plan.sample_every = f.attr_int("/checkpoint", "sample_every");
    scene = std::make_unique<Scene>(read_state(f, threads));
  }
  scene->info.stage = "shearing";
  ShearOptions o = opt;
  o.sample_every = plan.sample_every;
  ShearResult res;
  {
    Shear run(*scene, o, prov, plan, /*resumed=*/true, rows);
    try {
      res = run.run(progress);
    } catch (const NumericalError& e) {
      throw NumericalError(std::string(e.what()) + "; " + run.keep_failure(e.what()));
    }
  }
  return ShearRun{std::move(*scene), res};
}

}  // namespace gs::scene
