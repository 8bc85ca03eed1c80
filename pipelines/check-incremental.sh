#!/usr/bin/env bash
# Incremental-rebuild checks on a finished ci pipeline (make test-pipeline):
#   1. a second make has nothing to do (make -q);
#   2. touching a figure script redraws that figure only;
#   3. touching the events config re-runs gs-events and what follows, never a simulation;
#   4. touching the shared figure style redraws figures only.
# Each step then rebuilds, so the tree ends up to date. The touched sources get their
# modification times back at the end (a `make test` must not leave every other study's
# figures looking out of date). Usage: check-incremental.sh MAKE TARGETS...
set -eu -o pipefail
make=$1; shift
targets=("$@")
fail=0
touched=(figures/omori.gp configs/analysis-ci/events.toml figures/common.gp)
saved=$(mktemp -d)
for f in "${touched[@]}"; do touch -r "$f" "$saved/$(basename "$f")"; done
restore() { for f in "${touched[@]}"; do touch -r "$saved/$(basename "$f")" "$f"; done; rm -rf "$saved"; }
trap restore EXIT
bad() { echo "check-incremental: FAIL: $*" >&2; fail=1; }
plan() { $make -n "${targets[@]}" 2>/dev/null | grep -E '^(bin/gs-|gnuplot|pipelines/)' || true; }

$make -q all >/dev/null 2>&1 ||
  echo "check-incremental: note: bin/ is out of date, so a source changed while the pipeline ran (an edit in this tree?): the checks below fail for that reason" >&2
$make -q "${targets[@]}" || bad "a second make would do something: $(plan | head -3)"

touch figures/omori.gp
p=$(plan)
[ "$(echo "$p" | grep -c .)" = 1 ] && echo "$p" | grep -q "figures/omori.gp" || bad "touching figures/omori.gp plans: $p"
$make -s "${targets[@]}" >/dev/null

touch configs/analysis-ci/events.toml
p=$(plan)
echo "$p" | grep -q 'bin/gs-events' || bad "events config change does not re-run gs-events"
echo "$p" | grep -q 'bin/gs-stats' || bad "events config change does not re-run gs-stats"
echo "$p" | grep -qE 'bin/gs-(pack|relax|shear)' && bad "events config change re-runs a simulation: $p"
$make -s "${targets[@]}" >/dev/null

touch figures/common.gp
p=$(plan)
echo "$p" | grep -qE '^bin/gs-' && bad "figure style change runs a tool: $p"
echo "$p" | grep -q "pipelines/draw.sh" || bad "figure style change redraws nothing"
$make -s "${targets[@]}" >/dev/null

$make -q "${targets[@]}" || bad "not up to date after the checks"
[ $fail = 0 ] && echo "check-incremental: ok (make -q clean; script edit redraws one figure; events config re-runs events..stats only; style redraws only)"
exit $fail
