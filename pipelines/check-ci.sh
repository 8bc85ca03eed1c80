#!/usr/bin/env bash
# Checks what the ci pipeline produced (make ci-pipeline): file schemas, non-empty tables,
# PNG and PDF figures - not just exit codes. Usage: pipelines/check-ci.sh RUNS/ci [BIN]
set -eu -o pipefail
dir=$1 bin=${2:-bin}
fail=0
bad() { echo "check-ci: FAIL: $*" >&2; fail=1; }
schema() {  # file expected-schema
  [ -s "$1" ] || { bad "$1 missing or empty"; return; }
  local info; info=$("$bin/gs-info" "$1") || { bad "$1: gs-info failed"; return; }
  grep -q "^schema: $2 " <<<"$info" || bad "$1 is not $2"
}
rows() {  # data rows of a text table
  grep -cv '^#\|^$' "$1" 2>/dev/null || true
}
for r in "$dir"/r*; do
  schema "$r/packed.h5" granseis.state
  schema "$r/relaxed.h5" granseis.state
  schema "$r/final.h5" granseis.state
  schema "$r/series.h5" granseis.series
done
schema "$dir/catalog.h5" granseis.catalog
schema "$dir/shuffles.h5" granseis.shuffles
schema "$dir/stats.h5" granseis.stats
schema "$dir/r1/spectrum.h5" granseis.spectrum
replicas=$(ls -d "$dir"/r* | wc -l)
grep -q "@replicas = $replicas " <<<"$("$bin/gs-info" "$dir/catalog.h5")" || bad "catalog does not pool $replicas replicas"
for t in sizes duration interevent_tau interevent_tau_w ratio correlation size_rest productivity_actual \
         productivity_shuffled omori_actual omori_shuffled bath_actual events events_shuffled; do
  n=$(rows "$dir/tables/$t.txt")
  [ "${n:-0}" -gt 0 ] || bad "$dir/tables/$t.txt has no rows"
done
grep -q '^beta ' "$dir/tables/summary.txt" || bad "summary.txt has no beta"
# configs/analysis-ci is sized so that every statistic runs: none skipped, the fitted
# exponents and the member-by-member comparison are numbers (not nan; an Omori class may
# hold too few mainshocks for its own fit).
skipped=$(grep '^# skipped' "$dir/tables/summary.txt" || true)
[ -z "$skipped" ] || bad "summary.txt: statistics skipped: $skipped"
for q in beta gamma alpha alpha_shuffled productivity_vs_shuffled_chi2_p; do
  v=$(awk -v q=$q '$1 == q { print $2 }' "$dir/tables/summary.txt")
  [[ "$v" =~ ^-?[0-9] ]] || bad "summary.txt: $q is '${v:-missing}', not a number"
done
grep -q 'beta' "$dir/exponents.txt" || bad "exponents.txt has no beta"
schema "$dir/exponents.h5" granseis.exponents
for f in series spectrum setup; do
  [ "$(rows "$dir/r1/$f.txt")" -gt 0 ] || bad "$dir/r1/$f.txt has no rows"
done
head -1 "$dir/r1/setup.xyz" | grep -qE '^[0-9]+$' || bad "setup.xyz has no atom count"
grep -q '^ITEM: ATOMS id type x y z radius vx vy vz omegaz' "$dir/r1/setup.dump" || bad "setup.dump header"
for png in "$dir"/figures/*.png; do
  [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || bad "$png is not a PNG"
  [ "$(stat -c %s "$png")" -gt 10000 ] || bad "$png is suspiciously small"
  pdf=${png%.png}.pdf
  [ "$(head -c 5 "$pdf")" = "%PDF-" ] || bad "$pdf is not a PDF"
done
n=$(ls "$dir"/figures/*.png | wc -l)
[ "$n" -ge 11 ] || bad "only $n figures"
[ $fail = 0 ] && echo "check-ci: ok: $replicas replicas, $(awk '$1 == "events" { print $2 }' "$dir/tables/summary.txt") events, $n figures in $dir/figures"
exit $fail
