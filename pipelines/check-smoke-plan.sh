#!/usr/bin/env bash
# The plan of make paper-smoke (make -n, nothing runs): every DEM study of make paper packed,
# relaxed and sheared once, each pull scaled by --fraction, all under RUNS/smoke, and no
# analysis (a 10 s pull has no catalog). 13 DEM studies: the base, the fast case, 3 frictions,
# 2 dampings, mono + 2 polydisperse beds (bi is the base), 3 groove depths; the threshold
# studies reuse the base's runs. Usage: check-smoke-plan.sh MAKE
set -eu -o pipefail
make=$1
plan=$($make -n RUNS=build/smoke-plan paper-smoke 2>&1)
fail=0
bad() { echo "check-smoke-plan: FAIL: $*" >&2; fail=1; }
n() { grep -c -- "$1" <<<"$plan" || true; }
[ "$(n 'bin/gs-pack ')" = 13 ] || bad "$(n 'bin/gs-pack ') packs, expected 13"
[ "$(n 'bin/gs-relax ')" = 13 ] || bad "$(n 'bin/gs-relax ') relaxes, expected 13"
shear=$(grep -- 'bin/gs-shear ' <<<"$plan" || true)
[ -n "$shear" ] || bad "no gs-shear"
grep -v -- '--fraction 0.02' <<<"$shear" | grep -q . && bad "a gs-shear without --fraction 0.02"
grep -E 'bin/gs-(pack|relax|shear) ' <<<"$plan" | grep -v 'build/smoke-plan/smoke/' | grep -q . && bad "a simulation outside RUNS/smoke"
grep -qE 'bin/gs-(events|shuffle|stats) ' <<<"$plan" && bad "paper-smoke runs the analysis"
[ $fail = 0 ] && echo "check-smoke-plan: ok (13 studies packed, relaxed and sheared at --fraction 0.02, no analysis)"
exit $fail
