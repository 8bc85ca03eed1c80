# A flat TOML file (key = value lines, # comments) as long options: `key = value` ->
# --key=value; arrays `key = [a, b]` -> --key=a --key=b; quotes dropped. Tables ([section])
# are refused: the tools' configs are flat. Used for study overlays (pipelines/mk/config.mk).
/^[ \t]*(#|$)/ { next }
/^[ \t]*\[/ { print "toml-flags: " FILENAME ": sections are not supported" > "/dev/stderr"; exit 1 }
{
  eq = index($0, "=")
  if (eq == 0) { print "toml-flags: " FILENAME ":" NR ": not key = value" > "/dev/stderr"; exit 1 }
  k = substr($0, 1, eq - 1); v = substr($0, eq + 1)
  sub(/[ \t]+#.*$/, "", v); gsub(/^[ \t]+|[ \t]+$/, "", k); gsub(/^[ \t]+|[ \t]+$/, "", v)
  gsub(/"/, "", v); gsub(/'/, "", v)
  if (v ~ /^\[/) {
    gsub(/[][]/, "", v); n = split(v, a, ",")
    for (i = 1; i <= n; i++) { x = a[i]; gsub(/[ \t]/, "", x); if (x != "") printf "--%s=%s ", k, x }
  } else printf "--%s=%s ", k, v
}
