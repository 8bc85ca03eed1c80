#!/usr/bin/env bash
# Draws one figure: gnuplot runs SCRIPT with ARGS, unless one of its text tables holds no data
# row at all (gs-stats writes the table of a statistic it skipped empty, the reason in its
# title); then figures/placeholder.gp draws OUT.{png,pdf} saying which table and why, with a
# warning on stderr, so that one unsupported statistic does not stop a days-long make paper.
# Usage: pipelines/draw.sh OUT SCRIPT ARGS TABLE...
set -eu -o pipefail
out=$1 script=$2 args=$3
shift 3
gnuplot=${GNUPLOT:-gnuplot}
for t in "$@"; do
  [[ $t == *.txt ]] || continue
  if ! grep -qv -e '^#' -e '^[[:space:]]*$' "$t"; then
    why=$(grep -m1 '^# ' "$t" | sed -e 's/^# //')
    echo "draw: warning: $out: $t has no data (${why:-empty}); drawing a placeholder" >&2
    # gnuplot double-quoted string: escape \ and ", wrap at 70 columns with \n.
    msg=$(printf '%s: %s' "$(basename "$t")" "${why:-empty}" | sed -e 's/[\\"]/\\&/g' | fold -s -w 70 | sed -e ':a;N;$!ba;s/\n/\\n/g')
    exec "$gnuplot" -e "out='$out'; msg=\"$msg\"" figures/placeholder.gp
  fi
done
exec "$gnuplot" -e "$args" "$script"
