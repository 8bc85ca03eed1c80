#!/usr/bin/env bash
# make results on a stand-in results folder (make test): the ci bed's two replicas (make's own
# ci rules: pack, relax, 20 s of shear each; gs-events pools them) stand in for the base case,
# replica 1's exports for results/base, replica 2's for results/fast. Then it checks what
# make results must guarantee:
#   1. every figure of docs/results.md exists as a PNG drawn from data (no placeholder);
#   2. the page has no token left and every figure it links exists;
#   3. the page's numbers equal the analysis outputs, read independently of the generator:
#      gs-info of the catalog (events, replicas, Udot_c, span, time above Udot_c), the
#      exponents table against each null model's summary.txt (value ± error as %.3g ± %.2g),
#      the tests table's p-values, the spectra's delta;
#   4. those comparisons catch a page that drifted (a tampered copy must fail them);
#   5. incremental: a second make does nothing; a removed figure is redrawn alone; a new
#      spectrum table redraws the spectra and rewrites the page, runs no analysis tool;
#   6. a missing input is an error naming results/README.md.
# Usage: pipelines/check-results.sh MAKE. About 30 s on 2 cores (the two 40-disk shears).
set -eu -o pipefail
make=$1
bin=bin
tmp=$(mktemp -d build/check-results.XXXXXX)
fail=0
bad() { echo "check-results: FAIL: $*" >&2; fail=1; }
is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }

# --- the stand-in ----------------------------------------------------------------------------
runs=$tmp/runs
$make RUNS=$runs $runs/ci/catalog.h5 $runs/ci/r1/series.txt $runs/ci/r1/zoom.txt $runs/ci/r1/spectrum.txt \
  $runs/ci/r2/series.txt $runs/ci/r2/spectrum.txt > $tmp/standin.log 2>&1 ||
  { tail -n 20 $tmp/standin.log; echo "check-results: FAIL: the stand-in (ci runs) did not build (log $tmp/standin.log)" >&2; exit 1; }
res=$tmp/results
mkdir -p $res/base $res/fast
cp $runs/ci/catalog.h5 $runs/ci/r1/series.txt $runs/ci/r1/zoom.txt $runs/ci/r1/spectrum.txt $res/base/
cp $runs/ci/r2/series.txt $runs/ci/r2/spectrum.txt $res/fast/

page=$tmp/docs/results.md
figs=$tmp/docs/results
out=$tmp/build
vars=(RESULTS=$res RESULTS_BUILD=$out RESULTS_PAGE=$page RESULTS_STUDY=ci)
$make "${vars[@]}" results > $tmp/results.log 2>&1 ||
  { tail -n 30 $tmp/results.log; echo "check-results: FAIL: make results (log $tmp/results.log)" >&2; exit 1; }

# --- 1. figures --------------------------------------------------------------------------------
expected=(transition events size-duration waiting spectra)
for f in ratio correlation productivity omori bath; do expected+=("$f" "$f-whole-event"); done
for f in "${expected[@]}"; do
  png=$figs/$f.png
  [ -f "$png" ] || { bad "$png missing"; continue; }
  is_png "$png" || bad "$png is not a PNG"
  [ "$(stat -c %s "$png")" -gt 10000 ] || bad "$png is suspiciously small"
done
grep 'drawing a placeholder' $tmp/results.log && bad "a figure was drawn as a placeholder (a table was empty)"
grep 'results_page: warning' $tmp/results.log && bad "the page generator warned (a template token names no quantity?)"
[ "$(ls $figs/*.png | wc -l)" = ${#expected[@]} ] || bad "$(ls $figs/*.png | wc -l) figures, expected ${#expected[@]}"

# --- 2. tokens and links -------------------------------------------------------------------------
[ -s $page ] || { bad "$page missing"; exit 1; }
grep -n '{{' $page && bad "tokens left in the page"
for l in $(grep -o '](results/[^)]*\.png)' $page | sed -e 's/^](//' -e 's/)$//'); do
  [ -f "$tmp/docs/$l" ] || bad "the page links $l, which does not exist"
done
for f in "${expected[@]}"; do grep -q "](results/$f.png)" $page || bad "the page does not show $f.png"; done

# --- 3. numbers ------------------------------------------------------------------------------------
info=$($bin/gs-info $res/base/catalog.h5)
attr() { awk -v a="@$1" '$1 == "/events" && $2 == a { print $4 }' <<<"$info"; }
sum() { awk -v q="$2" '$1 == q { print; f = 1 } END { if (!f) print q, "nan nan nan nan" }' $out/$1/tables/summary.txt; }
ve() { awk '{ if ($2 == "nan") print "-"; else if ($3 == "nan") printf "%.3g\n", $2; else printf "%.3g ± %.2g\n", $2, $3 }'; }
pv() { awk '{ if ($2 == "nan") print "nan"; else printf "%.2g\n", $2 }'; }
# cell PAGE ROW-KEY COLUMN: the trimmed COLUMN-th cell (1-based) of the table row whose first
# cell is ROW-KEY
cell() { awk -F'|' -v k="$2" -v c="$3" '{ x = $2; gsub(/^ +| +$/, "", x) } x == k { y = $(c + 1); gsub(/^ +| +$/, "", y); print y; exit }' "$1"; }
same() { [ "$1" = "$2" ] && echo "= ${3%%:*}" || echo "! $3"; }
check_page() {  # PAGE: one line per number compared: "= what" when equal, "! what: ..." when not
  local p=$1 q want got m col
  want=$(attr count); got=$(cell $p 'events in the pooled catalog (`results/base/catalog.h5`)' 2)
  same "$got" "$want" "events: page $got, catalog $want"
  want=$(sum paper events | awk '{ printf "%.0f", $2 }'); got=$(cell $p 'events gs-stats analysed' 2)
  same "$got" "$want" "stats events: page $got, summary $want"
  got=$(cell $p 'statistics gs-stats skipped' 2)
  same "$got" none "skipped: page '$got', expected none (configs/analysis-ci runs every statistic)"
  want=$(attr replicas); got=$(cell $p 'runs in the catalog (independent beds, pack seeds 1..R, or pieces of one: results/base/parts/)' 2)
  same "$got" "$want" "replicas: page $got, catalog $want"
  want=$(awk -v u="$(attr threshold)" 'BEGIN { printf "%.4g W", u }'); got=$(cell $p 'threshold Udot_c' 2)
  same "$got" "$want" "threshold: page $got, catalog $want"
  want=$(awk -v s="$(attr span)" 'BEGIN { printf "%.6g s", s }'); got=$(cell $p 'simulated time the catalog covers (sum over replicas)' 2)
  same "$got" "$want" "span: page $got, catalog $want"
  want=$(awk -v a="$(attr active_fraction)" 'BEGIN { printf "%.3g %%", 100 * a }'); got=$(cell $p 'time with Udot > Udot_c (censored events included)' 2)
  same "$got" "$want" "active: page $got, catalog $want"
  # every row of the exponents table whose quantity gs-stats fitted, under both null models
  for q in $(awk -F'|' '/^\| `[a-z]/ { x = $2; gsub(/[ `]/, "", x); print x }' $p | sort -u); do
    for m in paper whole-event; do
      [ $m = paper ] && col=4 || col=6
      got=$(awk -F'|' -v k="\`$q\`" -v c=$col '{ x = $2; gsub(/^ +| +$/, "", x) } x == k && NF >= 8 { y = $(c + 1); gsub(/^ +| +$/, "", y); print y; exit }' $p)
      [ -n "$got" ] || continue  # a row of the tests table (below)
      case $q in events) want=$(sum $m events | awk '{ printf "%.0f", $2 }') ;; delta) want=- ;; *) want=$(sum $m $q | ve) ;; esac
      same "$got" "$want" "exponents $q ($m): page '$got', summary '$want'"
    done
  done
  # the tests table: p-values as %.2g, the rest as value ± error
  for q in ratio_R_ks_uniform_p ratio_R_ks_shuffled_p ratio_Rw_ks_shuffled_p ratio_R_ks_rank_p \
           ratio_Rw_ks_rank_p productivity_vs_shuffled_rank_p \
           omori_vs_shuffled_rank_p_all_classes c0_shuffled alpha_shuffled; do
    for m in paper whole-event; do
      [ $m = paper ] && col=3 || col=4
      got=$(awk -F'|' -v k="\`$q\`" -v c=$col '{ x = $2; gsub(/^ +| +$/, "", x) } x == k && NF == 6 { y = $(c + 1); gsub(/^ +| +$/, "", y); print y; exit }' $p)
      case $q in *_p|*_p_*) want=$(sum $m $q | pv) ;; *) want=$(sum $m $q | ve) ;; esac
      same "$got" "$want" "tests $q ($m): page '$got', summary '$want'"
    done
  done
  # the figures' "Here:" lines ({{q:...}} and {{p:...}} tokens)
  want="γ = $(sum paper gamma | ve), β = $(sum paper beta | ve)"
  grep -qF "$want" $p && echo "= here: gamma, beta" || echo "! here: '$want' not on the page"
  want="shuffled α = $(sum paper alpha_shuffled | ve) (the paper's shuffle),"
  grep -qF "$want" $p && echo "= here: alpha_shuffled" || echo "! here: '$want' not on the page"
  want="$(sum whole-event omori_vs_shuffled_rank_p_all_classes | pv) (whole events)."
  grep -qF "$want" $p && echo "= here: omori rank p (whole events)" || echo "! here: '$want' not on the page"
  for c in base fast; do
    want=$(grep -o 'fit delta = [^ ]* +- [^ ]*' $res/$c/spectrum.txt | awk '{ printf "δ = %.3g ± %.2g", $4, $6 }')
    grep -qF "$want over" $p && echo "= delta ($c)" || echo "! delta ($c): '$want' not on the page"
  done
}
compared=$(check_page $page)
diffs=$(grep '^!' <<<"$compared" || true)
[ -z "$diffs" ] || bad "the page differs from the outputs: $diffs"
n=$(grep -c '^=' <<<"$compared" || true)
[ "$n" -ge 40 ] || bad "only $n numbers of the page compared (the table parsing broke?): $compared"
# the exponents table must hold the main quantities (the loop above checks what it finds)
for q in beta gamma alpha alpha_shuffled c0; do grep -q "^| \`$q\` |" $page || bad "the exponents table has no $q row"; done

# --- 4. the comparisons can fail ------------------------------------------------------------------
sed -e "s/^| events in the pooled catalog (\`results\/base\/catalog.h5\`) | [0-9]*/&1/" \
    -e "/^| \`beta\` |/s/| \([0-9.]*\) ± /| 9\1 ± /" $page > $tmp/tampered.md
t=$(check_page $tmp/tampered.md)
grep -q '^! events: ' <<<"$t" && grep -q '^! exponents beta (paper)' <<<"$t" ||
  bad "a tampered page (events and beta changed) passes the comparisons: '$t'"

# --- 5. incremental --------------------------------------------------------------------------------
targets=("$page"); for f in "${expected[@]}"; do targets+=("$figs/$f.png"); done
plan() { $make "${vars[@]}" -n "${targets[@]}" 2>/dev/null | grep -E '^(bin/gs-|pipelines/|python3|cp )' || true; }
$make "${vars[@]}" -q "${targets[@]}" || bad "a second make results would do something: $(plan | head -3)"
rm $figs/omori.png
p=$(plan)
[ "$(grep -c '^pipelines/draw.sh' <<<"$p")" = 1 ] && grep -q 'figures/omori.gp' <<<"$p" && ! grep -qE '^(bin/gs-|python3)' <<<"$p" ||
  bad "a removed omori.png plans: $p"
$make "${vars[@]}" -s "${targets[@]}" > /dev/null
touch $res/base/spectrum.txt
p=$(plan)
grep -q 'figures/spectra.gp' <<<"$p" && grep -q '^python3 pipelines/results_page.py' <<<"$p" ||
  bad "a new spectrum table does not redraw the spectra and the page: $p"
grep -qE '^bin/gs-' <<<"$p" && bad "a new spectrum table runs an analysis tool: $p"
[ "$(grep -c '^pipelines/draw.sh' <<<"$p")" = 1 ] || bad "a new spectrum table redraws more than the spectra: $p"

# --- 6. a missing input ------------------------------------------------------------------------------
if $make RESULTS=$tmp/none RESULTS_BUILD=$tmp/none-build RESULTS_PAGE=$tmp/none-docs/results.md results > $tmp/none.log 2>&1; then
  bad "make results without inputs succeeded"
else
  grep -q "results/README.md" $tmp/none.log || bad "a missing input does not name results/README.md: $(tail -2 $tmp/none.log)"
fi

if [ $fail = 0 ]; then
  echo "check-results: ok: ${#expected[@]} figures; $n numbers of the page equal the outputs ($(attr count) events, $(attr replicas) replicas); a tampered page fails; incremental"
  rm -rf $tmp
else
  echo "check-results: files kept in $tmp" >&2
fi
exit $fail
