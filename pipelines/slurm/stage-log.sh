#!/usr/bin/env bash
# One pipeline stage with its own log: pipelines/slurm/stage-log.sh COMMAND... runs COMMAND
# (e.g. `srun --exclusive -n1 -c2 bin/gs-shear ... -o runs/paper/r3/series.h5 ...`) with its
# stdout and stderr appended to $GS_STAGE_LOGS/<its -o file, / as _>.log between a header
# (time, job, restart, command) and its exit code, and one line per stage to
# $GS_STAGE_LOGS/exits ("<exit> <output>"), which granseis.sbatch reads to tell an
# interrupted stage (exit 5) from a failed one. Returns COMMAND's exit code.
# Used as the prefix of LAUNCH and ANALYSE by pipelines/slurm/granseis.sbatch.
#
# Once $GS_STAGE_LOGS/stop exists (granseis.sbatch creates it when its time is up) no new
# stage starts: it exits 1 at once, so make stops instead of starting work that the time
# limit would kill without a checkpoint.
set -u
logs=${GS_STAGE_LOGS:-slurm-logs/stages}
# The stage's name: its output, the -o after the gs-* tool (srun's own -o is its --output).
out=stage prev= tool=
for a in "$@"; do
  case ${a##*/} in gs-*) [ -z "$tool" ] && tool=${a##*/} ;; esac
  [ -n "$tool" ] && [ "$prev" = -o ] && { out=$a; break; }
  prev=$a
done
mkdir -p "$logs"
log=$logs/${out//\//_}.log
if [ -e "$logs/stop" ]; then
  echo "stage-log: $out not started: the job is stopping ($logs/stop)" | tee -a "$log" >&2
  exit 1
fi
{
  echo "== $(date -u +%FT%TZ) job ${SLURM_JOB_ID:-none} restart ${SLURM_RESTART_COUNT:-0} on $(hostname -s): $*"
} >> "$log"
# A job requeued or pre-empted by Slurm sends SIGTERM to this script too: note it and wait for
# the command (srun forwards the signal to the step, gs-shear checkpoints), so that its exit
# code is still logged. (A trapped signal is reset for the command, which gets it as usual.)
trap 'echo "== $(date -u +%FT%TZ) SIGTERM" >> "$log"' TERM
rc=0
"$@" >> "$log" 2>&1 || rc=$?
echo "== $(date -u +%FT%TZ) exit $rc" >> "$log"
echo "$rc $out" >> "$logs/exits"
[ $rc = 0 ] || echo "stage-log: $out: exit $rc (log $log)" >&2
exit $rc
