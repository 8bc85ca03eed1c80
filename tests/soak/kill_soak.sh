#!/usr/bin/env bash
# Kill soak (not part of `make test`): gs-shear on the ci bed is SIGKILLed at random wall-clock
# moments — inside writes, fsyncs and renames as much as between steps — and resumed, until it
# finishes; the series and final state must equal an uninterrupted run exactly (h5diff without
# tolerance). Complements tests/tools/kill_test.cpp, whose kill points are seeded and exact.
#   tests/soak/kill_soak.sh [attempts=200]
set -euo pipefail
cd "$(dirname "$0")/../.."
attempts=${1:-200}
bin=bin; dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
args=(--config configs/ci/shear.toml -q --duration 10 --checkpoint-every-steps 500 --flush-every 0)
$bin/gs-pack --config configs/ci/pack.toml -q -o "$dir/bed.h5"
$bin/gs-relax --config configs/ci/relax.toml -q -i "$dir/bed.h5" -o "$dir/relaxed.h5"
$bin/gs-shear "${args[@]}" -i "$dir/relaxed.h5" -o "$dir/ref.h5" --state-out "$dir/ref.state.h5"
kills=0
for ((k = 0; k < attempts; ++k)); do
  if [ -f "$dir/run.h5.checkpoint.h5" ]; then io=(--resume); else io=(-i "$dir/relaxed.h5"); fi
  $bin/gs-shear "${args[@]}" "${io[@]}" -o "$dir/run.h5" --state-out "$dir/run.state.h5" & pid=$!
  sleep "$((RANDOM % 2)).$((RANDOM % 10))"
  if kill -9 "$pid" 2>/dev/null; then kills=$((kills + 1)); fi
  wait "$pid" 2>/dev/null || true
  [ -f "$dir/run.h5" ] && break
done
h5diff "$dir/ref.h5" "$dir/run.h5" /series
h5diff "$dir/ref.state.h5" "$dir/run.state.h5" /particles
echo "kill soak: $kills random SIGKILLs survived, series and state identical"
