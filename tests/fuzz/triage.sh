#!/usr/bin/env bash
# Classifies fuzz reproducers by where they fail:   tests/fuzz/triage.sh HARNESS FILE...
#
# Each FILE is run once through HARNESS (a libFuzzer binary; 5 s timeout). Prints one line
# per file, "<class> <file> <frame>", where class is
#   clean     the readers returned or threw gs::Error
#   libhdf5   crash, sanitizer report or hang whose innermost non-runtime frame is in libhdf5
#   granseis  anything else: a harness FINDING or a fault in our code (must be fixed)
# and ends with a count per class. Exit status 1 if any file is "granseis".
set -uo pipefail
harness=$1; shift
export ASAN_OPTIONS=${ASAN_OPTIONS:-allocator_may_return_null=1:detect_leaks=0}
declare -A count=([clean]=0 [libhdf5]=0 [granseis]=0)
log=$(mktemp)
for f in "$@"; do
  "$harness" -timeout=5 -rss_limit_mb=2048 "$f" > "$log" 2>&1
  rc=$?
  if [ $rc = 0 ]; then class=clean frame=-
  else
    # The innermost frame that is either libhdf5's or ours (granseis code: gs:: symbols,
    # lib/ or tests/ sources); runtime, libc and C++ library frames are skipped.
    frame=$(grep -E '^ +#[0-9]+ ' "$log" | grep -vE 'fuzzer::|__sanitizer|__asan|__ubsan|__lsan' \
      | grep -E 'libhdf5|gs::|/lib/(io|cli|core|seismic)/|tests/fuzz/' \
      | head -1 | sed -E 's/^ +#[0-9]+ 0x[0-9a-f]+ (in )?//; s/ \(BuildId.*//' | cut -c1-120)
    if grep -q FINDING "$log"; then class=granseis frame=$(grep -m1 FINDING "$log" | cut -c1-120)
    elif [[ "$frame" == *libhdf5* || "$frame" == H5* ]]; then class=libhdf5
    else class=granseis
    fi
  fi
  count[$class]=$((count[$class] + 1))
  echo "$class $f $frame"
done
rm -f "$log"
echo "triage: ${count[clean]} clean, ${count[libhdf5]} inside libhdf5, ${count[granseis]} in granseis"
[ "${count[granseis]}" = 0 ]
