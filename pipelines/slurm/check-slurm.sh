#!/usr/bin/env bash
# make test-slurm (pipelines/slurm.mk): the pipelines under a one-node Slurm on this machine.
# Usage: pipelines/slurm/check-slurm.sh "MAKE" [BIN]   (as root; from the repository root)
#   1. the ci pipeline in an allocation, `make LAUNCH='srun -n1 -c1' -j2 ci-pipeline`: the
#      same bits as the same pipeline without Slurm (pipelines/slurm/same-bits.sh);
#   2. pre-emption of a job step: the slurm-preempt study's gs-shear stage runs as a step,
#      gets `scancel --signal=TERM` once its first checkpoint exists, make fails with the
#      stage's exit 5, checkpoint and row log are left; the same make again resumes it
#      (--resume in the series' provenance) and the series and final state are the same
#      bits as an uninterrupted run's;
#   3. pipelines/slurm/granseis.sbatch on that stage: the batch shell gets the time-limit
#      signal (scancel -b --signal=TERM, what --signal=B:TERM@lead sends), the job
#      checkpoints, requeues itself and, in its second run, finishes: same bits again, and
#      the stage's own log holds both runs (exit 5, then exit 0).
# Waiting is polling with a deadline ($CHECK_SLURM_DEADLINE s each, default 120; each run
# waited for takes ~15 s on 2 busy cores), never a
# timing assertion. Files in build/test-slurm.XXXXXX, removed when every check passes.
set -eu -o pipefail
deadline=${CHECK_SLURM_DEADLINE:-120}

# poll: wait until CMD succeeds; fail after the deadline, or as soon as process $pid (if
# given, "-" for none) has ended. Usage: poll WHAT PID CMD...
poll() {
  local what=$1 pid=$2; shift 2
  local end=$((SECONDS + deadline))
  until "$@"; do
    if [ "$pid" != - ] && ! kill -0 "$pid" 2>/dev/null; then echo "check-slurm: FAIL: $what: its process ended first" >&2; return 1; fi
    [ $SECONDS -lt $end ] || { echo "check-slurm: FAIL: $what: not after ${deadline} s" >&2; return 1; }
    sleep 0.1
  done
}

# Did the run that wrote FILE resume? Its provenance says so: a /provenance@resumed line per
# resume (since issue 16's --resume-or-start, whose command line is the same either way), or
# before that a command line with --resume.
resumed() {
  h5dump -a /provenance/resumed "$1" > /dev/null 2>&1 ||
    h5dump -a /provenance/command_line "$1" 2>/dev/null | grep -qE -- '--resume( |"|$)'
}

# --- inside an allocation (salloc): the pre-emption of a job step ----------------------------
if [ "${1:-}" = --preempt ]; then
  work=$2 make_cmd=$3 bin=$4
  runs=$work/preempt d=$work/preempt/slurm-preempt/r1
  $make_cmd RUNS="$runs" LAUNCH='srun -n1 -c1' "$d/final.h5" > "$work/preempt-1.log" 2>&1 &
  pid=$!
  poll "the first checkpoint of the gs-shear step" $pid test -s "$d/series.h5.checkpoint.h5"
  squeue -h -s -j "$SLURM_JOB_ID" -o '%i %j' || true   # the step being signalled
  scancel --signal=TERM "$SLURM_JOB_ID"
  rc=0; wait $pid || rc=$?
  [ $rc != 0 ] || { echo "check-slurm: FAIL: make succeeded: the step ended before SIGTERM reached it" >&2; exit 1; }
  grep -q 'Error 5' "$work/preempt-1.log" || { tail -n 5 "$work/preempt-1.log" >&2; echo "check-slurm: FAIL: the gs-shear stage did not end with exit 5 ($work/preempt-1.log)" >&2; exit 1; }
  for f in series.h5.checkpoint.h5 series.h5.partial; do
    [ -s "$d/$f" ] || { echo "check-slurm: FAIL: interrupted stage left no $f" >&2; exit 1; }
  done
  for f in series.h5 final.h5; do
    [ ! -e "$d/$f" ] || { echo "check-slurm: FAIL: interrupted stage left $f" >&2; exit 1; }
  done
  echo "check-slurm: step $SLURM_JOB_ID: SIGTERM -> exit 5, checkpoint and row log left; make again:"
  $make_cmd RUNS="$runs" LAUNCH='srun -n1 -c1' "$d/final.h5" > "$work/preempt-2.log" 2>&1 ||
    { tail -n 5 "$work/preempt-2.log" >&2; echo "check-slurm: FAIL: the re-run stage failed ($work/preempt-2.log)" >&2; exit 1; }
  resumed "$d/series.h5" ||
    { echo "check-slurm: FAIL: the re-run stage did not resume (the series' provenance records no resume)" >&2; exit 1; }
  for f in series.h5.checkpoint.h5 series.h5.partial; do
    [ ! -e "$d/$f" ] || { echo "check-slurm: FAIL: the finished stage left $f" >&2; exit 1; }
  done
  exit 0
fi

make_cmd=$1 bin=${2:-bin}
here=pipelines/slurm
t0=$SECONDS
fail=0
bad() { echo "check-slurm: FAIL: $*" >&2; fail=1; }
ok() { echo "check-slurm: ok: $* ($((SECONDS - t0)) s)"; }

scripts/slurm-local.sh up
work=$(mktemp -d build/test-slurm.XXXXXX)
ok "one-node cluster up ($(sinfo -h -o '%N, %c CPUs, partition %P'))"

# 1. the ci pipeline with and without Slurm ------------------------------------------------------
if $make_cmd RUNS="$work/plain" -j2 ci-pipeline > "$work/plain.log" 2>&1; then :; else
  tail -n 5 "$work/plain.log" >&2; bad "the ci pipeline without Slurm failed ($work/plain.log)"; fi
if salloc -n2 -c1 -t 20 -J gs-test-slurm $make_cmd RUNS="$work/slurm" LAUNCH='srun -n1 -c1' -j2 ci-pipeline > "$work/slurm.log" 2>&1; then
  # pack, relax, shear of 2 replicas: 6 job steps (make echoes the shear's if-command whole)
  steps=$(grep -cE '(^|then +)srun -n1 -c1 bin/gs-(pack|relax|shear) ' "$work/slurm.log" || true)
  if ! grep -q 'salloc: Granted job allocation' "$work/slurm.log"; then bad "no allocation granted ($work/slurm.log)"
  elif [ "$steps" != 6 ]; then bad "$steps simulation commands ran through srun, not 6 ($work/slurm.log)"
  elif $here/same-bits.sh "$work/plain" "$work/slurm"; then
    ok "ci pipeline in an allocation ($steps simulations as job steps): the same bits as without Slurm"
  else bad "the ci pipeline under Slurm differs from the one without"; fi
else
  tail -n 5 "$work/slurm.log" >&2; bad "the ci pipeline under Slurm failed ($work/slurm.log)"
fi

# The comparison is not vacuous: two replicas' series (different seeds) must differ.
if $here/same-bits.sh "$work/plain/ci/r1" "$work/plain/ci/r2" series.h5 > /dev/null 2>&1; then
  bad "same-bits.sh finds no difference between two replicas' series"; fi

# 2. pre-emption of a job step ----------------------------------------------------------------
ref=slurm-preempt/r1
if $make_cmd RUNS="$work/plain" "$work/plain/$ref/final.h5" > "$work/preempt-ref.log" 2>&1; then :; else
  tail -n 5 "$work/preempt-ref.log" >&2; bad "the uninterrupted slurm-preempt run failed"; fi
if salloc -n1 -c1 -t 20 -J gs-test-preempt "$0" --preempt "$work" "$make_cmd" "$bin" > "$work/preempt.log" 2>&1; then
  if $here/same-bits.sh "$work/plain/$ref" "$work/preempt/$ref" series.h5 final.h5; then
    ok "gs-shear step: scancel --signal=TERM -> exit 5 + checkpoint; make again resumed it to the same bits"
  else bad "the resumed run differs from the uninterrupted one"; fi
else
  cat "$work/preempt.log" >&2; bad "pre-emption of a job step ($work/preempt*.log)"
fi

# 3. granseis.sbatch: time-limit signal, requeue, finish -------------------------------------------
sb=$work/sbatch d=$work/sbatch/$ref logs=$work/sbatch-logs
job=$(GS_LOG_DIR=$logs sbatch --parsable -n1 -c1 -t 20 -J gs-test-requeue -o "$work/sbatch-job.log" \
        $here/granseis.sbatch RUNS="$sb" "$d/final.h5")
jobstate() { scontrol show job "$job" 2>/dev/null | grep -oP "\b$1=\K\S+" | head -1; }
# requeued: Restarts counted and out of the transient states of the requeue (completing)
running_again() { [ "$(jobstate Restarts)" -ge 1 ] 2>/dev/null && [[ "$(jobstate JobState)" =~ ^(PENDING|RUNNING|COMPLETED)$ ]]; }
finished() { case $(jobstate JobState) in COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY) return 0;; esac; return 1; }
if poll "job $job: the first checkpoint" - test -s "$d/series.h5.checkpoint.h5"; then
  scancel -b --signal=TERM "$job"
  if poll "job $job: requeued" - running_again; then
    # Slurm holds a requeued job for ~2 min (its begin time); release it in 2 s, not now:
    # slurmd refuses a batch job whose credential is no newer, to the second, than the
    # revocation of its last run's ("Killing non-startable batch job: Job credential
    # revoked"), which a requeue in the same second as that run's end met once.
    [ "$(jobstate JobState)" != PENDING ] || scontrol update jobid="$job" StartTime=now+2 || true
    if poll "job $job: finished" - finished; then
      state=$(jobstate JobState)
      [ "$state" = COMPLETED ] || bad "job $job ended $state ($work/sbatch-job.log)"
      grep -q 'restart 0: interrupted (checkpoints written): requeueing' "$work/sbatch-job.log" || bad "job $job: no requeue after the signal ($work/sbatch-job.log)"
      grep -q 'restart 1: done' "$work/sbatch-job.log" || bad "job $job: its second run did not finish the target ($work/sbatch-job.log)"
      slog=$logs/$(echo "$d/series.h5" | tr / _).log
      [ "$(grep -c '^== .* exit 5$' "$slog" 2>/dev/null)" = 1 ] && [ "$(grep -c '^== .* exit 0$' "$slog")" = 1 ] ||
        bad "stage log $slog does not hold an interrupted (exit 5) and a finished (exit 0) run"
      if $here/same-bits.sh "$work/plain/$ref" "$d" series.h5 final.h5 relaxed.h5; then
        ok "granseis.sbatch: time-limit signal -> checkpoint, requeue, resumed to the same bits; a log per stage"
      else bad "the requeued job's results differ from the uninterrupted run"; fi
    else bad "job $job did not finish"; fi
  else bad "job $job was not requeued ($work/sbatch-job.log)"; fi
else bad "job $job: no checkpoint ($work/sbatch-job.log)"; fi
finished || scancel "$job" 2>/dev/null || true

if [ $fail = 0 ]; then
  rm -rf "$work"
  echo "check-slurm: ok: all in $((SECONDS - t0)) s"
else
  echo "check-slurm: FAILED (files in $work)" >&2
fi
exit $fail
