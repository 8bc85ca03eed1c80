#!/usr/bin/env bash
# The time step on the full bed (issue 15, docs/results-runs.md "The time step"): replica 1's
# segment 12 again, from the same state (the end of segment 11, committed in 3409345 as
# results/base/r1/latest.state.h5), at DT_SCALE x dt (default 0.5), sampled at the same
# times as the base segment (--sample-every 10 / DT_SCALE), so that only the dynamics differ.
# Its catalogs (at the base catalog's Udot_c, and by the floor rule) go to results/dt-check/;
# pipelines/compare_dt_segment.py sets them beside segment 12's.
#   scripts/results-dt-check.sh            (~40 min of one core here at dt/2)
set -euo pipefail
cd "$(dirname "$0")/.."
DT_SCALE=${DT_SCALE:-0.5}
BIN=${BIN:-bin}
export OMP_NUM_THREADS=1
work=runs/results/dt-check keep=results/dt-check
mkdir -p "$work" "$keep"
start=$work/r1-seg011.state.h5
[[ -f $start ]] || git show 3409345:results/base/r1/latest.state.h5 > "$start"
every=$(awk -v s="$DT_SCALE" 'BEGIN { e = 10 / s; if (e != int(e) || e < 1) exit 1; print e }') || {
  echo "results-dt-check: 10 / DT_SCALE must be a whole number of steps (DT_SCALE = $DT_SCALE)" >&2; exit 1; }
name=r1-seg012-dt$DT_SCALE
$BIN/gs-shear --config configs/paper/shear.toml --distance 0.01 --threads 1 --dt-scale "$DT_SCALE" \
  --sample-every "$every" --resume-or-start -i "$start" -o "$work/$name.series.h5" \
  --state-out "$work/$name.state.h5" 2>>"$keep/$name.log"
threshold=$($BIN/gs-info results/base/catalog.h5 | awk '$2 == "@threshold" { print $4 }')
$BIN/gs-events -i "$work/$name.series.h5" --threshold "$threshold" -o "$keep/$name.catalog.h5" -q
$BIN/gs-events -i "$work/$name.series.h5" --threshold-rule floor -o "$keep/$name.floor-catalog.h5" -q
# The base segment cut alike (its series is on the machine that ran it), then both side by side.
base=runs/results/r1/seg-012.series.h5
if [[ -f $base ]]; then
  $BIN/gs-events -i "$base" --threshold "$threshold" -o "$keep/r1-seg012-dt1.catalog.h5" -q
  $BIN/gs-events -i "$base" --threshold-rule floor -o "$keep/r1-seg012-dt1.floor-catalog.h5" -q
  python3 pipelines/compare_dt_segment.py --bin "$BIN" --series "$base" "$work/$name.series.h5" \
    --catalogs "$keep/r1-seg012-dt1.catalog.h5" "$keep/$name.catalog.h5" --names dt "dt x $DT_SCALE" \
    --out "$keep/compare.md"
fi
