#!/usr/bin/env bash
# Bed 1 before and after its force rose (its heap outgrew the slider's face; docs/results-runs.md
# "Is each bed stationary?") beside bed 2, each stretch's segments pooled as one run and cut at
# the catalog's Udot_c: does the heap change the statistics or only their levels?
#
#   pipelines/heap-split.sh BIN "R FIRST LAST" "R FIRST LAST" "R FIRST LAST" OUT
#
# (make results-heap-split: bed 1's segments 12-22 and 23-33, bed 2's 11-28.) Reads the series
# under runs/results/rR/, writes OUT (results/base/heap-split.md): the levels and KS tests of
# pipelines/compare_dt_segment.py, then each stretch's own exponents and tests
# (pipelines/threshold_study.py --runs). Work files under build/results/heap-split/.
# HEAP_SPLIT_TITLE titles the table (default: the stretches, named from the arguments).
set -euo pipefail
[[ $# == 5 ]] || { echo "usage: $0 BIN 'R FIRST LAST' 'R FIRST LAST' 'R FIRST LAST' OUT" >&2; exit 2; }
bin=$1 out=$5
stretches=("$2" "$3" "$4")
work=build/results/heap-split
mkdir -p "$work"
from=results/base/parts/part-1.catalog.h5
thr=$("$bin/gs-info" "$from" | awk '$2 == "@threshold" { print $4 }')
[[ -n $thr ]] || { echo "heap-split: no @threshold in $from" >&2; exit 2; }

series=() catalogs=() names=() fits=()
for s in "${stretches[@]}"; do
  read -r bed first last <<< "$s"
  [[ $bed =~ ^[0-9]+$ && $first =~ ^[0-9]+$ && $last =~ ^[0-9]+$ && $first -le $last ]] ||
    { echo "heap-split: a stretch is 'R FIRST LAST' (numbers, FIRST <= LAST), not '$s'" >&2; exit 2; }
  segs=()
  for k in $(seq "$first" "$last"); do segs+=("$(printf 'runs/results/r%s/seg-%03d.series.h5' "$bed" "$k")"); done
  tag=r$bed-$first
  "$bin/gs-events" -q -i "${segs[@]}" --segments "${#segs[@]}" --threshold "$thr" -o "$work/$tag.h5"
  series+=("$(IFS=,; echo "${segs[*]}")")
  catalogs+=("$work/$tag.h5")
  names+=("bed $bed, segs $first–$last")
  python3 pipelines/threshold_study.py --bin "$bin" --runs "r$bed $first $last" --thresholds catalog \
    --shuffles 200 --out "$work/fits-$tag.md"
  fits+=("$work/fits-$tag.md")
done
python3 pipelines/compare_dt_segment.py --bin "$bin" --series "${series[@]}" --catalogs "${catalogs[@]}" \
  --names "${names[@]}" \
  --title "${HEAP_SPLIT_TITLE:-$(printf '%s; ' "${names[@]}")each stretch one run}" \
  --out "$work/levels.md"
{ cat "$work/levels.md"; echo
  echo "The exponents and tests of each stretch alone (\`pipelines/threshold_study.py --runs\`):"
  for f in "${fits[@]}"; do echo; cat "$f"; done; } > "$out.partial"
mv "$out.partial" "$out"
