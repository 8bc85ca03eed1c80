#!/usr/bin/env bash
# pipelines/draw.sh: a figure whose table has data is drawn by its script; one whose table is
# empty (a statistic gs-stats skipped) becomes a placeholder PNG/PDF and a warning, exit 0.
set -eu -o pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
bad() { echo "check-draw: FAIL: $*" >&2; fail=1; }
is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }
printf '# skipped (no data for this table): duration: only 0 usable point(s)\n# columns:\n' > "$tmp/empty.txt"
printf '# a table\n# columns: x [1]\n1\n' > "$tmp/full.txt"
pipelines/draw.sh "$tmp/a" figures/size-duration.gp "out='$tmp/a'" "$tmp/full.txt" "$tmp/empty.txt" 2> "$tmp/a.err" ||
  bad "placeholder: exit $?"
grep -q "empty.txt has no data (skipped (no data for this table): duration: only 0 usable point(s))" "$tmp/a.err" ||
  bad "placeholder: no warning naming the table and the reason: $(cat "$tmp/a.err")"
is_png "$tmp/a.png" || bad "placeholder: no PNG"
[ "$(head -c 5 "$tmp/a.pdf")" = "%PDF-" ] || bad "placeholder: no PDF"
# With data, the figure's own script runs (here the placeholder script itself, with its msg).
pipelines/draw.sh "$tmp/b" figures/placeholder.gp "out='$tmp/b'; msg='drawn'" "$tmp/full.txt" 2> "$tmp/b.err" || bad "drawn: exit $?"
[ -s "$tmp/b.err" ] && bad "drawn: unexpected warning: $(cat "$tmp/b.err")"
is_png "$tmp/b.png" || bad "drawn: no PNG"
[ $fail = 0 ] && echo "check-draw: ok (an empty table gives a placeholder figure and a warning; data gives the figure)"
exit $fail
