#!/usr/bin/env bash
# Gathers what results/ keeps from the base case's work series (scripts/results-run.sh), so
# that `make results` can redraw docs/results.md without them:
#   results/base/catalog.h5        every replica, its segments from rN/analysed-from on joined
#                                  into one run (gs-events --segments), Udot_c by the floor rule
#   results/base/catalog-paper.h5  the same at the paper's Udot_c = 1e-6 W
#   results/base/series.txt        replica 1: t, force, vx, power, drive_x of one segment
#   results/base/zoom.txt          replica 1: t, power, vx around that segment's largest event
#                                  (at the catalog's Udot_c)
#   results/base/spectrum.txt      replica 1: force PSD of that segment
#   results/fast/series.txt, spectrum.txt   the same for the fast case (runs/results/fast/)
#   results/base/replicas.md       the replicas side by side after loading (compare_replicas.py)
#   results/base/rN/analysed-segments   the series joined for replica N, one per line
# analysed-from (a segment number; default 2) leaves out the loading transient: the first
# segments, in which the spring is still being loaded (docs/results-runs.md).
#   scripts/results-collect.sh [REPLICA...]     (default: every results/base/rN)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-bin}

replicas=("$@")
if [[ ${#replicas[@]} -eq 0 ]]; then
  for d in results/base/r*/; do replicas+=("$(basename "$d" | sed 's/^r//')"); done
fi

inputs=() counts=()
for r in "${replicas[@]}"; do
  from=$(cat "results/base/r$r/analysed-from" 2>/dev/null || echo 2)
  n=0
  for cat in results/base/r$r/seg-*.catalog.h5; do
    k=$(basename "$cat" .catalog.h5 | sed 's/^seg-0*//')
    (( k >= from )) || continue
    series=runs/results/r$r/$(basename "$cat" .catalog.h5).series.h5
    [[ -f $series ]] || { echo "results-collect: $series is gone (only its catalog is kept); cannot rejoin replica $r" >&2; exit 2; }
    inputs+=("$series"); n=$((n + 1))
  done
  (( n > 0 )) || { echo "results-collect: replica $r has no finished segment from $from on" >&2; exit 2; }
  counts+=("$n")
  # The segments joined, one series per line: compare_replicas.py reads them, never re-selects.
  printf '%s\n' "${inputs[@]: -$n}" > "results/base/r$r/analysed-segments"
done
segments=$(IFS=,; echo "${counts[*]}")
$BIN/gs-events -i "${inputs[@]}" --segments "$segments" --threshold-rule floor -o results/base/catalog.h5
$BIN/gs-events -i "${inputs[@]}" --segments "$segments" --threshold 1e-6 -q -o results/base/catalog-paper.h5

# Replica 1's first analysed segment stands for the series figures.
one=${inputs[0]}
$BIN/gs-export series -i "$one" -o results/base/series.txt --columns t,force,vx,power,drive_x --max-rows 20000 -q
$BIN/gs-spectrum -i "$one" -o runs/results/spectrum-slow.h5 --table results/base/spectrum.txt -q
# The zoom: the segment's largest event at the catalog's Udot_c (its own floor-rule threshold,
# not the paper's 1e-6 W, above which the creep between slips lies), from the previous event's
# onset (so that figures/events.gp can mark T, tau and tau_w) to a fifth of its duration after
# its end; 40 ms before it when there is no previous event near.
threshold=$($BIN/gs-info results/base/catalog.h5 | awk '$2 == "@threshold" { print $4 }')
$BIN/gs-events -i "$one" --threshold "$threshold" -o runs/results/zoom.catalog.h5 -q
$BIN/gs-export catalog -i runs/results/zoom.catalog.h5 -o runs/results/zoom-events.txt --s-c 0 -q
window=$(awk '!/^#/ && $3 > best { best = $3; t = $1; T = $2; tau = $6 }
              END { if (best > 0) { lo = (tau == "nan" || tau > 5) ? t - 0.04 : t - tau - 0.02; print lo, t + 1.2 * T + 0.06 } }' \
         runs/results/zoom-events.txt)
if [[ -n $window ]]; then
  read -r lo hi <<< "$window"
  $BIN/gs-export series -i "$one" -o results/base/zoom.txt --columns t,power,vx --max-rows 100000 --decimation stride \
    --t-min "$lo" --t-max "$hi" -q
fi

if [[ -f runs/results/fast/series.h5 ]]; then
  mkdir -p results/fast
  $BIN/gs-export series -i runs/results/fast/series.h5 -o results/fast/series.txt --columns t,force,vx,power,drive_x --max-rows 20000 -q
  $BIN/gs-spectrum -i runs/results/fast/series.h5 -o runs/results/fast/spectrum.h5 --table results/fast/spectrum.txt -q
fi

# The replicas side by side after loading, at the pooled catalog's Udot_c (the loading
# protocols compared: docs/results-runs.md).
python3 pipelines/compare_replicas.py --bin "$BIN" > /dev/null
