#!/usr/bin/env bash
# Profile the DEM engine on the settled paper bed (bench/PROFILE.md has the findings).
#
#   bench/profile.sh [STEPS] [ORDER] [BED]   (default 2000 steps, order `state`, the cached bed
#                                        build/bench/paper7770.relaxed.state, which
#                                        `make bench` or `make bench-quick` creates)
#
# Builds its own copy of dem_bench against lib/dem compiled with the release flags plus -g
# (build/bench/proflib/), so perf can attribute samples to source lines; lib/dem itself and
# the release build are untouched.
#
# perf with the software clock (this VM exposes no hardware counters: `perf stat -e
# instructions true` says <not supported>), 1 thread, call graphs; the OpenMP outlined bodies
# of System::compute_forces (pair loop, wall loop, per-particle gather) show up as separate
# symbols (compute_forces._omp_fn.N). Falls back to valgrind --tool=callgrind (200 steps)
# where perf is missing. Output: build/bench/profile/{perf.data,report.txt}.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
steps="${1:-2000}"
order="${2:-state}"
bed="${3:-$root/build/bench/paper7770.relaxed.state}"
out="$root/build/bench/profile"
lib="$root/build/bench/proflib"
[ -f "$bed" ] || { echo "profile.sh: no bed $bed (run make bench-quick first)" >&2; exit 2; }
[ -f "$root/build/release/libgranseis.a" ] || { echo "profile.sh: make first" >&2; exit 2; }
mkdir -p "$out" "$lib"
flags=(-Ilib -isystem /usr/include/eigen3 -isystem /usr/include/hdf5/serial -std=c++17 -O3
       -march=native -fno-math-errno -DNDEBUG -ffp-contract=off -fopenmp -g -fno-omit-frame-pointer)
cd "$root"
objs=()
for f in lib/dem/*.cpp bench/dem_bench.cpp; do
  o="$lib/$(basename "$f" .cpp).o"
  g++ "${flags[@]}" -c "$f" -o "$o"
  objs+=("$o")
done
# The -g objects come first, so the archive's copies of lib/dem are never pulled in.
g++ -fopenmp "${objs[@]}" build/release/libgranseis.a -L/usr/lib/x86_64-linux-gnu/hdf5/serial \
  -lhdf5 -lfftw3 -lcrypto -lm -o "$lib/dem_bench_g"
drv="$lib/dem_bench_g"
export OMP_NUM_THREADS=1
run=("$drv" run --state "$bed" --steps "$steps" --warmup 20 --threads 1 --mode stable --safety 12
     --keep-history --order "$order")
if command -v perf >/dev/null && perf record -e cpu-clock -o /dev/null true 2>/dev/null; then
  perf record -e cpu-clock -F 2000 -g -o "$out/perf.data" "${run[@]}" > "$out/run.json"
  {
    echo "# perf report --no-children (self time), $steps steps, stable mode, order $order, 1 thread"
    perf report -i "$out/perf.data" --no-children --sort symbol --stdio -g none 2>/dev/null | grep -v '^$' | head -40 || true
    echo
    echo "# perf report --children (inclusive time)"
    perf report -i "$out/perf.data" --children --sort symbol --stdio -g none 2>/dev/null | grep -v '^$' | head -40 || true
    echo
    echo "# hottest source lines (self time)"
    perf report -i "$out/perf.data" --no-children --sort srcline --stdio -g none 2>/dev/null | grep -v '^$' | head -60 || true
  } > "$out/report.txt"
else
  valgrind --tool=callgrind --callgrind-out-file="$out/callgrind.out" \
    "$drv" run --state "$bed" --steps 200 --warmup 5 --threads 1 --mode stable --safety 12 \
    --keep-history --order "$order" > "$out/run.json"
  callgrind_annotate "$out/callgrind.out" | head -60 > "$out/report.txt" || true
fi
cat "$out/run.json"
cat "$out/report.txt"
