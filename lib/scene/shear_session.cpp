#include "scene/shear_session.hpp"

#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "io/atomic_output.hpp"
#include "io/row_log.hpp"
#include "io/run_identity.hpp"
#include "io/schemas.hpp"

namespace gs::scene {

const std::set<std::string> kShearMayChangeOnResume = {
    "threads",   "quiet",  "progress-every", "flush-every", "checkpoint-every", "checkpoint-every-steps",
    "checkpoint", "state-out", "out",         "resume",      "resume-or-start",  "config"};

namespace {

namespace fs = std::filesystem;

std::size_t column_of(const char* name) {
  for (std::size_t k = 0; k < io::kSeriesColumns.size(); ++k)
    if (std::string(io::kSeriesColumns[k].name) == name) return k;
  throw std::logic_error(std::string("no series column ") + name);
}

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

}  // namespace

ResumePlan plan_resume(const ShearOptions& opt, const io::Provenance& now) {
  ResumePlan plan;
  const std::string ck = opt.checkpoint_path(), log = io::partial_path(opt.out);
  std::error_code ec;
  if (!fs::exists(ck, ec)) {
    plan.mismatch = "no checkpoint " + ck;
    plan.missing = true;
    return plan;
  }
  if (!fs::exists(log, ec)) {
    plan.mismatch = "no row log " + log + " beside the checkpoint";
    plan.missing = true;
    return plan;
  }
  const io::File f = io::File::open(ck, io::Mode::read);
  io::require_schema(f, io::kStateSchema);
  if (!f.exists("/checkpoint")) throw InputError(ck + ": not a gs-shear checkpoint (no /checkpoint)");
  const io::Provenance recorded = io::read_provenance(f);
  const auto id = io::compare_run_identity(recorded, now, kShearMayChangeOnResume, {"in"});
  if (!id.mismatch.empty()) {
    plan.mismatch = ck + ": " + id.mismatch;
    return plan;
  }
  const std::int64_t rows = f.attr_int("/checkpoint", "series_rows");
  const std::int64_t start = f.attr_int("/checkpoint", "start_step"), end = f.attr_int("/checkpoint", "end_step");
  const Scene scene = read_state(f, 1);
  const std::uint64_t logged = io::RowLog::count_rows(log, io::kSeriesColumns.size());
  if (rows < 1 || logged < static_cast<std::uint64_t>(rows)) {
    plan.mismatch = log + ": holds " + std::to_string(logged) + " rows, the checkpoint counts " + std::to_string(rows) +
                    ": the row log is not the checkpoint's (overwritten by another run?)";
    return plan;
  }
  const auto row = io::RowLog::read_row(log, io::kSeriesColumns.size(), static_cast<std::uint64_t>(rows - 1));
  const double t = row[column_of("t")], drive = row[column_of("drive_x")];
  const double expected = scene.info.spring.drive_x(t);
  if (!(drive == expected) || !(t <= scene.system.time())) {
    plan.mismatch = log + ": row " + std::to_string(rows - 1) +
                    fmt(" (t = %.9g s, drive_x = %.9g m) is not the checkpoint's run (its spring is at %.9g m then): "
                        "the row log was overwritten by another run",
                        t, drive, expected);
    return plan;
  }
  plan.provenance = io::Provenance::continued(recorded, now);
  plan.changed = id.changed;
  const std::int64_t step = scene.system.step_count();
  plan.where = fmt("t = %.6g s of the shear, ", scene.system.time() - scene.info.spring.t0) + "step " +
               std::to_string(step - start) + " of " + std::to_string(end - start) +
               fmt(" (%.1f %%), ", 100.0 * static_cast<double>(step - start) / static_cast<double>(end - start)) +
               std::to_string(rows) + " rows kept";
  return plan;
}

ShearResult run_shear_session(const ShearSession& s, io::Provenance& prov, const ShearMessages& msg) {
  const ShearOptions& o = s.options;
  const std::string ck = o.checkpoint_path(), log = io::partial_path(o.out);
  std::error_code ec;
  const bool have_checkpoint = fs::exists(ck, ec);
  if (s.start == ShearStart::resume || (s.start == ShearStart::resume_or_start && have_checkpoint)) {
    io::Provenance now = prov;
    if (!s.input.empty()) now.add_input(s.input);
    const ResumePlan plan = plan_resume(o, now);
    if (plan.mismatch.empty()) {
      msg.note("resuming " + ck + " at " + plan.where);
      for (const auto& c : plan.changed)
        if (c.rfind("--resume", 0) != 0 && c.rfind("--quiet", 0) != 0) msg.note("applied on resume: " + c);
      if (s.input.empty()) msg.note("input not checked against the checkpoint's record (give -i to check it)");
      prov = plan.provenance;
      ShearOptions resumed = o;
      resumed.resume = true;
      return resume_shear(resumed, prov, s.threads, msg.progress).result;
    }
    if (s.start == ShearStart::resume && plan.missing) throw InputError("--resume: " + plan.mismatch);
    if (s.start == ShearStart::resume)
      throw UsageError("--resume refused: " + plan.mismatch + " (start afresh without --resume after removing " + ck + ")");
    msg.warn("not resuming: " + plan.mismatch + "; starting afresh");
    std::remove(ck.c_str());
    std::remove(log.c_str());
  } else if (s.start == ShearStart::fresh && have_checkpoint) {
    throw UsageError(ck + ": the checkpoint of an unfinished run is here (its rows are in " + log +
                     "): continue it with --resume, or remove it to start afresh");
  }
  if (s.input.empty()) throw UsageError("--in is required (unless --resume)");
  prov.add_input(s.input);
  auto scene = load_state(s.input, s.threads, s.overrides);
  prov.set_seed(scene.info.seed);
  ShearOptions fresh = o;
  fresh.resume = false;
  return run_shear(scene, fresh, prov, msg.progress);
}

}  // namespace gs::scene
