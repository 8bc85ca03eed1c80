#!/usr/bin/env bash
# Profile the DEM engine on the settled paper bed (bench/PROFILE.md has the findings).
#
#   bench/profile.sh [STEPS] [MODE]     (default 2000 steps, stable; needs `make bench-build`
#                                        and the cached bed build/bench/paper7770.relaxed.state,
#                                        which `make bench` or `make bench-quick` creates)
#
# perf with the software clock (this VM exposes no hardware counters: `perf stat -e
# instructions true` says <not supported>), 1 thread, call graphs; the OpenMP outlined bodies
# of System::compute_forces (pair loop, wall loop, per-particle gather) show up as separate
# symbols (compute_forces._omp_fn.N). Falls back to valgrind --tool=callgrind (200 steps)
# where perf is missing. Output: build/bench/profile/{perf.data,report.txt}.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
steps="${1:-2000}"
mode="${2:-stable}"
bed="$root/build/bench/paper7770.relaxed.state"
drv="$root/build/release/bench/dem_bench"
out="$root/build/bench/profile"
[ -f "$bed" ] || { echo "profile.sh: no cached bed $bed (run make bench-quick first)" >&2; exit 2; }
[ -x "$drv" ] || { echo "profile.sh: no $drv (make bench-build)" >&2; exit 2; }
mkdir -p "$out"
export OMP_NUM_THREADS=1
run=("$drv" run --state "$bed" --steps "$steps" --warmup 20 --threads 1 --mode "$mode")
if command -v perf >/dev/null && perf record -e cpu-clock -o /dev/null true 2>/dev/null; then
  perf record -e cpu-clock -F 2000 -g -o "$out/perf.data" "${run[@]}" > "$out/run.json"
  {
    echo "# perf report --no-children (self time), $steps steps, mode $mode, 1 thread"
    perf report -i "$out/perf.data" --no-children --sort symbol --stdio -g none 2>/dev/null | grep -v '^$' | head -40
    echo
    echo "# perf report --children (inclusive time)"
    perf report -i "$out/perf.data" --children --sort symbol --stdio -g none 2>/dev/null | grep -v '^$' | head -40
  } > "$out/report.txt"
else
  valgrind --tool=callgrind --callgrind-out-file="$out/callgrind.out" \
    "$drv" run --state "$bed" --steps 200 --warmup 5 --threads 1 --mode "$mode" > "$out/run.json"
  callgrind_annotate "$out/callgrind.out" | head -60 > "$out/report.txt"
fi
cat "$out/run.json"
cat "$out/report.txt"
