#!/usr/bin/env bash
# A deterministic companion to fuzz_hdf5: every real seed file, damaged systematically.
#   tests/fuzz/sweep.sh BUILD_DIR [STRIDE]      (make fuzz-sweep)
# For each seed in BUILD_DIR/seeds/fuzz_hdf5 (made by make-corpus.sh): a 64-byte window of
# zeros at every STRIDE-th offset (default 256) and a cut at every STRIDE-th byte; each
# variant goes through the harness once and is classified by triage.sh.
set -euo pipefail
build=$1 stride=${2:-256}
out=$build/sweep
rm -rf "$out" && mkdir -p "$out"
for seed in "$build"/seeds/fuzz_hdf5/*.h5; do
  name=$(basename "$seed" .h5) size=$(stat -c %s "$seed")
  for ((at = 0; at < size; at += stride)); do
    cp "$seed" "$out/$name-zero$at"
    dd if=/dev/zero of="$out/$name-zero$at" bs=1 seek=$at count=64 conv=notrunc status=none
    head -c $at "$seed" > "$out/$name-cut$at"
  done
done
echo "sweep: $(ls "$out" | wc -l) variants of $(ls "$build"/seeds/fuzz_hdf5/*.h5 | wc -l) seed files"
tests/fuzz/triage.sh "$build/fuzz_hdf5" "$out"/* > "$build/sweep.log" || rc=$?
grep -vE '^(clean|triage)' "$build/sweep.log" | awk '{print $1, $3}' | sort | uniq -c | sort -rn
tail -1 "$build/sweep.log"
exit ${rc:-0}
