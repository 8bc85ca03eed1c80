#!/usr/bin/env bash
# The time step on the full bed (issue 15, docs/results-runs.md "The time step"): replica 1's
# segments 12..LAST again, from the same state (the end of segment 11, committed in 3409345 as
# results/base/r1/latest.state.h5), at DT_SCALE x dt (default 0.5; the states it writes carry
# the scaled dt, so later segments continue without scaling again), sampled at the same times
# as the base segments (--sample-every 10 / DT_SCALE), so that only the dynamics differ.
# Catalogs of the joined segments (at the base catalog's Udot_c, and by the floor rule) go to
# results/dt-check/, with pipelines/compare_dt_segment.py's table beside replica 1's own
# segments where their series are on this machine (compare.md).
# DT_SCALE may be a fraction: DT_SCALE=5/3 is the median-contact basis of this bed
# (omega_stiffest / omega_median = 1.660 in its state's /timescales), sampled every 6 steps.
# DAMPING=exact|stable|stable-implicit-walls runs the same segments under that damping mode
# (gs-shear --damping; DT_SCALE then defaults to 1): the scene's other open choice, e.g. the
# slider's contacts solved implicitly instead of with the stable cap (docs/contact-law.md).
#   scripts/results-dt-check.sh [LAST]     (default 12; ~40 min of one core per segment at dt/2)
set -euo pipefail
cd "$(dirname "$0")/.."
last=${1:-12}
DAMPING=${DAMPING:-}
case $DAMPING in
  '' | exact | stable | stable-implicit-walls) ;;
  *) echo "results-dt-check: DAMPING must be exact, stable or stable-implicit-walls, not $DAMPING" >&2; exit 1 ;;
esac
if [[ -n $DAMPING ]]; then DT_SCALE=${DT_SCALE:-1}; else DT_SCALE=${DT_SCALE:-0.5}; fi
BIN=${BIN:-bin}
export OMP_NUM_THREADS=1
[[ $DT_SCALE =~ ^[0-9.]+(/[0-9]+)?$ ]] || {
  echo "results-dt-check: DT_SCALE must be a number or a fraction a/b, not $DT_SCALE" >&2; exit 1; }
read -r factor every < <(awk -v s="$DT_SCALE" 'BEGIN {
  n = split(s, ab, "/"); f = (n == 2) ? ab[1] / ab[2] : s + 0
  e = (n == 2) ? 10 * ab[2] / ab[1] : 10 / f
  if (f <= 0 || e != int(e) || e < 1) exit 1; printf "%.17g %d\n", f, e }') || {
  echo "results-dt-check: 10 / DT_SCALE must be a whole number of steps (DT_SCALE = $DT_SCALE)" >&2; exit 1; }
[[ -n $DAMPING || $factor != 1 ]] || {
  echo "results-dt-check: DT_SCALE = 1 without DAMPING is the base run itself: nothing to compare" >&2; exit 1; }
work=runs/results/dt-check keep=results/dt-check
mkdir -p "$work" "$keep"
start=$work/r1-seg011.state.h5
[[ -f $start ]] || git show 3409345:results/base/r1/latest.state.h5 > "$start"
label=${DT_SCALE//\//over}${DAMPING:+-$DAMPING}   # file-name-safe (5over3, 1-stable-implicit-walls)
suffix=; [[ $label == 0.5 ]] || suffix=-dt$label   # dt/2's table keeps its first name
scale=()   # the first segment's changes; the states it writes carry them on
[[ $DT_SCALE == 1 ]] || scale+=(--dt-scale "$factor")
[[ -z $DAMPING ]] || scale+=(--damping "$DAMPING")
variant="dt x $DT_SCALE${DAMPING:+, $DAMPING}" origin=$start
ours=() base=()
for ((k = 12; k <= last; k++)); do
  name=r1-seg$(printf %03d "$k")-dt$label
  if [[ ! -f $work/$name.state.h5 ]]; then
    $BIN/gs-shear --config configs/paper/shear.toml --distance 0.01 --threads 1 "${scale[@]}" \
      --sample-every "$every" --resume-or-start -i "$start" -o "$work/$name.series.h5" \
      --state-out "$work/$name.state.h5" 2>>"$keep/$name.log"
  fi
  start=$work/$name.state.h5 scale=()
  ours+=("$work/$name.series.h5")
  base+=("runs/results/r1/seg-$(printf %03d "$k").series.h5")
done
tag=r1-seg012-$(printf %03d "$last")
threshold=$($BIN/gs-info results/base/parts/part-1.catalog.h5 | awk '$2 == "@threshold" { print $4 }')
$BIN/gs-events -i "${ours[@]}" --segments "${#ours[@]}" --threshold "$threshold" -o "$keep/$tag-dt$label.catalog.h5" -q
$BIN/gs-events -i "${ours[@]}" --segments "${#ours[@]}" --threshold-rule floor -o "$keep/$tag-dt$label.floor-catalog.h5" -q
# The base segments cut alike (their series are on the machine that ran them), then both side by side.
for s in "${base[@]}"; do [[ -f $s ]] || { echo "results-dt-check: $s is not here: no comparison table" >&2; exit 0; }; done
$BIN/gs-events -i "${base[@]}" --segments "${#base[@]}" --threshold "$threshold" -o "$keep/$tag-dt1.catalog.h5" -q
$BIN/gs-events -i "${base[@]}" --segments "${#base[@]}" --threshold-rule floor -o "$keep/$tag-dt1.floor-catalog.h5" -q
# One segment against one: the base run's later segments, each alone, give the spread that a
# difference must exceed (--spread; up to 10 of those this machine has).
spread=()
if ((last == 12)); then
  for ((k = 13; k <= 22; k++)); do
    s=runs/results/r1/seg-$(printf %03d "$k").series.h5
    [[ -f $s ]] && spread+=("$s")
  done
fi
base_name=dt   # with DAMPING, the base run's mode beside it
[[ -z $DAMPING ]] || base_name="dt, $($BIN/gs-info "$origin" | awk '$2 == "@damping_mode" { print $4 }')"
python3 pipelines/compare_dt_segment.py --bin "$BIN" --series "$(IFS=,; echo "${base[*]}")" "$(IFS=,; echo "${ours[*]}")" \
  --catalogs "$keep/$tag-dt1.catalog.h5" "$keep/$tag-dt$label.catalog.h5" --names "$base_name" "$variant" \
  --out "$keep/compare-$tag$suffix.md" ${spread[@]+--spread "${spread[@]}"}
