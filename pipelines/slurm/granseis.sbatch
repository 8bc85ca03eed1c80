#!/usr/bin/env bash
# A granseis make target as one Slurm batch job that requeues itself until the target is made.
#
#   cd granseis && sbatch -N4 --ntasks-per-node=32 -c2 -t 2-00:00:00 pipelines/slurm/granseis.sbatch paper
#   sbatch -n8 -c1 -t 12:00:00 pipelines/slurm/granseis.sbatch DEMO_R=8 study-demo
#
# Submit from the repository root (the job runs make there, in $SLURM_SUBMIT_DIR). The
# arguments are make's (targets, VAR=value). The job runs
#   make -j$SLURM_NTASKS LAUNCH='srun --exclusive -n1 -c$THREADS' THREADS=$THREADS ARGS...
# (THREADS defaults to --cpus-per-task), each simulation a job step and each analysis a
# one-CPU step, each stage logging to its own file through pipelines/slurm/stage-log.sh.
#
# Time limit and pre-emption: --signal=B:TERM@300 makes Slurm send SIGTERM to this script
# 300 s before the time limit. It then stops starting stages, sends SIGTERM to the running
# steps (gs-shear checkpoints and exits 5, gs-relax and the analysis stop without output),
# waits for make, and requeues the job (`scontrol requeue`; --requeue, same job id, the log
# appended). The next run's make continues: gs-shear resumes from its checkpoint
# (bit-identical to an uninterrupted run), finished stages are not re-run. A job pre-empted
# or requeued by the scheduler (its steps get SIGTERM from Slurm, then SIGKILL after
# KillWait) is requeued by Slurm itself and continues the same way. It ends when make
# succeeds (exit 0) or fails for another reason than an interruption (make's exit code,
# no requeue: fix the cause and submit again), or after $GS_MAX_RESTARTS requeues (default 100).
#
# Logs: the job's own (make's commands, this script's lines) in slurm-<name>-<jobid>.log
# in the submit directory; one per stage, appended across requeues, in
# $GS_LOG_DIR (default slurm-logs/<name>-<jobid>/), named after the stage's output
# (runs_paper_r3_series.h5.log), with each run's exit code; `exits` there lists them.
#
# Environment: THREADS, GS_LOG_DIR, GS_MAX_RESTARTS, MAKE (default make).
#SBATCH --job-name=granseis
#SBATCH --requeue
#SBATCH --signal=B:TERM@300
#SBATCH --open-mode=append
#SBATCH --output=slurm-%x-%j.log
set -u -o pipefail

cd "${SLURM_SUBMIT_DIR:-.}"
[ -f Makefile ] && [ -x pipelines/slurm/stage-log.sh ] ||
  { echo "granseis.sbatch: error: submit from the granseis repository root (no Makefile in $PWD)" >&2; exit 1; }
[ $# -gt 0 ] || { echo "granseis.sbatch: error: no make target given" >&2; exit 1; }
job=${SLURM_JOB_ID:?granseis.sbatch: not inside a Slurm job (submit it with sbatch)}
restart=${SLURM_RESTART_COUNT:-0}
threads=${THREADS:-${SLURM_CPUS_PER_TASK:-1}}
ntasks=${SLURM_NTASKS:-1}
logs=${GS_LOG_DIR:-slurm-logs/${SLURM_JOB_NAME:-granseis}-$job}
max_restarts=${GS_MAX_RESTARTS:-100}
mkdir -p "$logs"
rm -f "$logs/stop" "$logs/exits"
say() { echo "granseis.sbatch: $(date -u +%FT%TZ) job $job restart $restart: $*"; }

say "on ${SLURM_JOB_NODELIST:-?}: make -j$ntasks ... $* ($ntasks tasks, $threads threads per simulation); stage logs in $logs"
stage="$PWD/pipelines/slurm/stage-log.sh"
export GS_STAGE_LOGS=$logs

stopping=0
on_term() {
  stopping=1
  say "SIGTERM (time limit near, or pre-empted): no new stages; SIGTERM to the running steps"
  touch "$logs/stop"
  scancel --signal=TERM "$job" 2>/dev/null || true
}
trap on_term TERM

${MAKE:-make} --no-print-directory -j"$ntasks" \
  LAUNCH="$stage srun --exclusive -n1 -c$threads" ANALYSE="$stage srun --exclusive -n1 -c1" \
  THREADS="$threads" VERBOSE=1 "$@" &
make_pid=$!
# wait returns early (> 128) when the trap runs; wait again until make itself has ended.
while :; do
  rc=0; wait "$make_pid" || rc=$?
  kill -0 "$make_pid" 2>/dev/null || break
done

if [ $rc = 0 ]; then
  say "done: make $* is up to date"
  exit 0
fi
interrupted=$stopping
grep -q '^5 ' "$logs/exits" 2>/dev/null && interrupted=1
if [ $interrupted = 0 ]; then
  say "make failed (exit $rc), not interrupted: not requeued (see the stage logs in $logs)"
  exit "$rc"
fi
if [ "$restart" -ge "$max_restarts" ]; then
  say "interrupted, but requeued $restart times already (GS_MAX_RESTARTS): giving up; submit again to continue"
  exit 5
fi
say "interrupted (checkpoints written): requeueing to continue"
scontrol requeue "$job" || { say "scontrol requeue failed: submit the same sbatch command again to continue"; exit 5; }
# Slurm now ends this run (SIGTERM, as a requeue) and starts the next one.
exit 5
