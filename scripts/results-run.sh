#!/usr/bin/env bash
# The base case's long replicas (issue 15, docs/results.md): pack, relax, load, then pull in
# segments of SEGMENT_M metres, each a finished series + state, so a session that stops
# mid-run loses at most one segment and the next one continues from the last state.
#
#   scripts/results-run.sh REPLICA SEGMENTS [standard|fast]
#
# Work files (series: ~25 MB per simulated 100 s) go to runs/results/rREPLICA/ (not in git);
# what is needed to continue and to analyse goes to results/base/rREPLICA/ (in git): the
# latest segment's state, each segment's catalog at the paper's Udot_c, and run.log.
# Running it again continues after the last finished segment (a segment killed mid-way
# resumes from its checkpoint when the work folder still has it, else starts again). After
# each base segment, results-collect.sh --parts-only refreshes results/base/parts/live.*.
#
# Loading protocols (docs/results.md, "Cheaper loading"):
#   standard  the paper's: pull at c from rest (~150 s of elastic loading before slips)
#   fast      pull FAST_SPEED for FAST_DISTANCE first, then at c
#
# SLIDER_KIND=disk-row|walls runs the same bed (same pack seed) under another slider than the
# paper configs' lined-grooves (issue 13, item 5: the default slider chosen from the full bed);
# its files go to runs/results/KIND/rN and results/KIND/rN.
set -euo pipefail
cd "$(dirname "$0")/.."

replica=${1:?replica number (the pack seed)}
segments=${2:?number of segments to have when done}
protocol=${3:-standard}
[[ $protocol == standard || $protocol == fast ]] || {
  echo "results-run: protocol must be standard or fast, not $protocol" >&2; exit 1; }
SEGMENT_M=${SEGMENT_M:-0.01}        # 100 s at c = 0.1 mm/s
FAST_SPEED=${FAST_SPEED:-1e-3}      # 10 c
FAST_DISTANCE=${FAST_DISTANCE:-0.01}
BIN=${BIN:-bin}
# Extra gs-shear flags for the segments (e.g. --checkpoint-every-steps N to check a new build
# against an old checkpoint at its step; cadence flags do not change the run's identity).
read -r -a shear_flags <<< "${SHEAR_FLAGS:-}"
export OMP_NUM_THREADS=1

SLIDER_KIND=${SLIDER_KIND:-}
if [[ -z $SLIDER_KIND ]]; then
  work=runs/results/r$replica keep=results/base/r$replica slider_flag=()
else
  work=runs/results/$SLIDER_KIND/r$replica keep=results/$SLIDER_KIND/r$replica
  slider_flag=(--slider-kind "$SLIDER_KIND")
fi
mkdir -p "$work" "$keep"
log=$keep/run.log
say() { echo "$(date -u +%FT%TZ) $*" | tee -a "$log" >&2; }

if [[ -f $keep/protocol ]]; then
  [[ $(cat "$keep/protocol") == "$protocol" ]] || {
    echo "results-run: $keep was loaded with protocol $(cat "$keep/protocol"), not $protocol" >&2; exit 1; }
else
  echo "$protocol" > "$keep/protocol"
fi

# Pack, relax and load only for a replica with no finished segment: after that every segment
# starts from the last one's state (a new machine need not redo them).
start=$work/relaxed.h5
if [[ ! -f $keep/seg-001.catalog.h5 ]]; then
  if [[ ! -f $work/packed.h5 ]]; then
    say "pack r$replica (seed $replica)"
    $BIN/gs-pack --config configs/paper/pack.toml --seed "$replica" -o "$work/packed.h5" -q
  fi
  if [[ ! -f $work/relaxed.h5 ]]; then
    say "relax r$replica"
    $BIN/gs-relax --config configs/paper/relax.toml --threads 1 "${slider_flag[@]}" \
      -i "$work/packed.h5" -o "$work/relaxed.h5" -q
  fi

  if [[ $protocol == fast ]]; then
    if [[ ! -f $work/load.state.h5 ]]; then
      say "fast loading: $FAST_DISTANCE m at $FAST_SPEED m/s"
      $BIN/gs-shear --config configs/paper/shear.toml --speed "$FAST_SPEED" --distance "$FAST_DISTANCE" \
        --threads 1 --resume-or-start -i "$start" -o "$work/load.series.h5" --state-out "$work/load.state.h5" 2>>"$log"
      $BIN/gs-events -i "$work/load.series.h5" -o "$keep/load.catalog.h5" -q
    fi
    start=$work/load.state.h5
  fi
fi

# A state committed by an earlier session stands in for a work folder that is gone.
for ((k = 1; k <= segments; k++)); do
  seg=$(printf 'seg-%03d' "$k")
  if [[ -f $keep/$seg.catalog.h5 ]]; then
    [[ -f $work/$seg.state.h5 ]] && start=$work/$seg.state.h5 || start=$keep/latest.state.h5
    continue
  fi
  # A segment stopped at a session's end (SIGTERM: exit 5 with a checkpoint) left its
  # checkpoint and partial series in $keep/resume/; they resume it where the work folder is gone
  # (gs-shear accepts them only from the same binary, else it starts the segment afresh).
  if [[ -f $keep/resume/$seg.series.h5.checkpoint.h5 && ! -f $work/$seg.series.h5.checkpoint.h5 ]]; then
    cp "$keep/resume/$seg.series.h5.checkpoint.h5" "$keep/resume/$seg.series.h5.partial" "$work/"
  fi
  say "r$replica $seg: $SEGMENT_M m at c from $start"
  $BIN/gs-shear --config configs/paper/shear.toml --distance "$SEGMENT_M" --threads 1 --resume-or-start \
    "${shear_flags[@]}" -i "$start" -o "$work/$seg.series.h5" --state-out "$work/$seg.state.h5" 2>>"$log"
  cp "$work/$seg.state.h5" "$keep/latest.state.h5.partial"
  mv "$keep/latest.state.h5.partial" "$keep/latest.state.h5"
  $BIN/gs-events -i "$work/$seg.series.h5" -o "$keep/$seg.catalog.h5" -q   # marks the segment done
  rm -rf "$keep/resume"
  say "r$replica $seg done"
  # Cut the base replicas' finished segments into results/base/parts/live.* at once, not only
  # at the session's end: a machine lost mid-session (its work folder with it) then loses no
  # finished segment's events at the catalog's Udot_c (the script takes its own lock).
  if [[ -z $SLIDER_KIND ]]; then
    scripts/results-collect.sh --parts-only 2>>"$log" ||
      say "r$replica $seg: warning: results-collect.sh --parts-only failed (run it by hand)"
  fi
  start=$work/$seg.state.h5
done
