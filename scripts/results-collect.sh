#!/usr/bin/env bash
# Gathers what results/ keeps from the base case's work series (scripts/results-run.sh), so
# that `make results` can redraw docs/results.md without them:
#   results/base/catalog.h5        every replica's segments from rN/analysed-from on: the
#                                  parts below joined (gs-join), each a gs-events --segments
#                                  of the series that were on one machine, at one Udot_c
#   results/base/catalog-paper.h5  the same at the paper's Udot_c = 1e-6 W
#   results/base/series.txt        replica 1: t, force, vx, power, drive_x of one segment
#   results/base/zoom.txt          replica 1: t, power, vx around that segment's largest event
#                                  (at the catalog's Udot_c)
#   results/base/spectrum.txt      replica 1: force PSD of that segment
#   results/fast/series.txt, spectrum.txt   the same for the fast case (runs/results/fast/)
#   results/base/replicas.md       the replicas side by side after loading (compare_replicas.py)
# analysed-from (a segment number; default 2) leaves out the loading transient: the first
# segments, in which the spring is still being loaded (docs/results-runs.md).
#   scripts/results-collect.sh [--parts-only] [REPLICA...]     (default: every results/base/rN)
#   scripts/results-collect.sh --freeze
# --parts-only refreshes results/base/parts/live.* alone and leaves the published catalog,
# excerpts and replicas.md as they are: at a session's end it keeps the segments finished
# after the last publication safe (joinable from their catalog on a new machine, where their
# series will be gone) without changing what docs/results.md was written from.
# --freeze makes the live part the next part-K now, its series still here, and does nothing
# else: the segments finished after it form a new live part, a sample of their own (the
# Omori confirmation, docs/results-runs.md, reads only those).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-bin}
# One collect at a time: the replicas' results-run.sh call it after each segment, and a user
# may run make results-collect beside them; two would write the same parts.
mkdir -p runs/results
exec 9> runs/results/.collect.lock
flock 9

parts_only=0 freeze=0
if [[ ${1:-} == --parts-only ]]; then parts_only=1; shift; fi
if [[ ${1:-} == --freeze ]]; then
  (( parts_only == 0 && $# == 1 )) || { echo "results-collect: --freeze takes nothing else" >&2; exit 1; }
  freeze=1; shift
fi
replicas=("$@")
if [[ ${#replicas[@]} -eq 0 ]]; then
  for d in results/base/r*/; do replicas+=("$(basename "$d" | sed 's/^r//')"); done
fi

# The catalog is joined (gs-join) from parts, results/base/parts/:
#   part-K.catalog.h5, part-K.catalog-paper.h5, part-K.segments   frozen parts: runs whose
#       series were on an earlier machine; .segments lists their pieces, one line per
#       replica of the part, "rN FIRST LAST" (segment numbers)
#   live.*   the same for the series on this machine, remade by every collect; when its series
#       are gone (a new machine) an existing live part is frozen as the next part-K first
# Each replica's live piece is its last contiguous block of finished segments whose series are
# here, after what the parts cover; finished segments with neither (their series gone before
# they were joined) are listed in parts/not-joined. Every part is cut at one Udot_c: the
# floor rule's on the first part (part-1, the 1 400 s published first), kept so that an event
# means the same in all; the live part's own floor-rule value is printed beside it.
parts=results/base/parts
mkdir -p "$parts"
if (( freeze )) && [[ ! -f $parts/live.catalog.h5 ]]; then
  echo "results-collect: --freeze: there is no live part ($parts/live.catalog.h5) to freeze" >&2; exit 2
fi
if [[ -f $parts/live.catalog.h5 ]]; then
  gone=$freeze
  while read -r s; do [[ -f $s ]] || gone=1; done < "$parts/live.series"
  if (( gone )); then
    k=1; while [[ -f $parts/part-$k.catalog.h5 ]]; do k=$((k + 1)); done
    for x in catalog.h5 catalog-paper.h5 segments; do mv "$parts/live.$x" "$parts/part-$k.$x"; done
    rm -f "$parts/live.series"
    if (( freeze )); then
      echo "results-collect: --freeze: the live part is now $parts/part-$k ($(paste -sd, "$parts/part-$k.segments"))" >&2
      exit 0
    fi
    echo "results-collect: the live part's series are gone: frozen as $parts/part-$k" >&2
  fi
fi
[[ -f $parts/part-1.catalog.h5 ]] || {
  echo "results-collect: $parts/part-1.catalog.h5 is missing (the first part sets Udot_c)" >&2; exit 2; }
threshold=$($BIN/gs-info "$parts/part-1.catalog.h5" | awk '$2 == "@threshold" { print $4 }')

inputs=() counts=() live_lines=()
: > "$parts/not-joined.partial"
for r in "${replicas[@]}"; do
  from=$(cat "results/base/r$r/analysed-from" 2>/dev/null || echo 2)
  covered=$((from - 1)) ranges=()
  for f in "$parts"/part-*.segments; do
    [[ -f $f ]] || continue
    while read -r name first last; do
      [[ $name == "r$r" ]] || continue
      ranges+=("$first $last")
      (( last > covered )) && covered=$last
    done < "$f"
  done
  block=()
  for cat in results/base/r$r/seg-*.catalog.h5; do
    k=$(basename "$cat" .catalog.h5 | sed 's/^seg-0*//')
    (( k >= from )) || continue
    if (( k <= covered )); then  # before the live block: in a part, or never joined
      joined=0
      for range in "${ranges[@]}"; do
        read -r first last <<< "$range"
        (( k >= first && k <= last )) && joined=1
      done
      (( joined )) || echo "r$r $k (series gone before it was joined)" >> "$parts/not-joined.partial"
      continue
    fi
    series=runs/results/r$r/$(basename "$cat" .catalog.h5).series.h5
    if [[ -f $series ]]; then
      block+=("$k:$series")
    else
      for b in "${block[@]}"; do echo "r$r ${b%%:*} (series gone before it was joined)"; done >> "$parts/not-joined.partial"
      echo "r$r $k (series gone before it was joined)" >> "$parts/not-joined.partial"
      block=()
    fi
  done
  (( ${#block[@]} > 0 )) || continue
  for b in "${block[@]}"; do inputs+=("${b#*:}"); done
  counts+=("${#block[@]}")
  live_lines+=("r$r ${block[0]%%:*} ${block[-1]%%:*}")
done
mv "$parts/not-joined.partial" "$parts/not-joined"
if (( ${#inputs[@]} > 0 )); then
  segments=$(IFS=,; echo "${counts[*]}")
  $BIN/gs-events -i "${inputs[@]}" --segments "$segments" --threshold "$threshold" -q -o "$parts/live.catalog.h5"
  $BIN/gs-events -i "${inputs[@]}" --segments "$segments" --threshold 1e-6 -q -o "$parts/live.catalog-paper.h5"
  # For comparison only (never used): what the floor rule alone would give on the live series.
  own="n/a (the floor rule failed on these series)"
  if $BIN/gs-events -i "${inputs[@]}" --segments "$segments" --threshold-rule floor -q \
       -o runs/results/live-floor.catalog.h5 2>/dev/null; then
    own="$($BIN/gs-info runs/results/live-floor.catalog.h5 | awk '$2 == "@threshold" { print $4 }') W"
  fi
  echo "results-collect: live part at Udot_c = $threshold W (part-1's); its own floor rule gives $own" >&2
  printf '%s\n' "${live_lines[@]}" > "$parts/live.segments"
  printf '%s\n' "${inputs[@]}" > "$parts/live.series"
fi
if (( parts_only )); then
  echo "results-collect: --parts-only: results/base/parts/live.* refreshed; catalog.h5 and the page left as published" >&2
  exit 0
fi
# In part order (part-1, part-2, ..., live): compare_replicas.py maps the runs back to beds so.
joined=() joined_paper=()
for ((k = 1; ; k++)); do
  [[ -f $parts/part-$k.catalog.h5 ]] || break
  joined+=("$parts/part-$k.catalog.h5"); joined_paper+=("$parts/part-$k.catalog-paper.h5")
done
if [[ -f $parts/live.catalog.h5 ]]; then joined+=("$parts/live.catalog.h5"); joined_paper+=("$parts/live.catalog-paper.h5"); fi
$BIN/gs-join -i "${joined[@]}" -o results/base/catalog.h5
$BIN/gs-join -i "${joined_paper[@]}" -q -o results/base/catalog-paper.h5
# Which bed and segments each run of catalog.h5 is, in run order, as joined (a later
# --parts-only changes parts/live.segments, not this).
for f in "${joined[@]}"; do cat "${f%.catalog.h5}.segments"; done > results/base/catalog.segments

# Replica 1's first analysed segment stands for the series figures; where its series is gone
# the committed excerpts stay as they are.
one=runs/results/r1/seg-$(printf %03d "$(cat results/base/r1/analysed-from 2>/dev/null || echo 2)").series.h5
if [[ ! -f $one ]]; then
  echo "results-collect: $one is gone: results/base/{series,zoom,spectrum}.txt kept as committed" >&2
else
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
fi

if [[ -f runs/results/fast/series.h5 ]]; then
  mkdir -p results/fast
  $BIN/gs-export series -i runs/results/fast/series.h5 -o results/fast/series.txt --columns t,force,vx,power,drive_x --max-rows 20000 -q
  $BIN/gs-spectrum -i runs/results/fast/series.h5 -o runs/results/fast/spectrum.h5 --table results/fast/spectrum.txt -q
fi

# The replicas side by side after loading, at the pooled catalog's Udot_c (the loading
# protocols compared: docs/results-runs.md).
# SEGMENT_S: simulated seconds per segment (results-run.sh's SEGMENT_M at c; 1 cm at 0.1 mm/s).
python3 pipelines/compare_replicas.py --bin "$BIN" --segment-s "${SEGMENT_S:-100}" > /dev/null
