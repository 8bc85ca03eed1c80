# Shared style of every granseis figure. A figure script only draws what the C++ tools
# computed; it reads fitted values from the tables' '#' headers and from summary.txt.
#
# Every script is run as  gnuplot -e "out='DIR/NAME'; ..." figures/NAME.gp  and writes
# DIR/NAME.png (pngcairo) and DIR/NAME.pdf (pdfcairo). Sizes: W x H in inches; the PNG is
# drawn at 150 dpi.
if (!exists("out")) out = "figure"
if (!exists("W")) W = 6.0
if (!exists("H")) H = 4.5
set encoding utf8
set termoption enhanced
term_png = "set terminal pngcairo size W*150,H*150 font 'Sans,13' linewidth 1.5 enhanced; set output out.'.png'"
term_pdf = "set terminal pdfcairo size W,H font 'Sans,8' linewidth 1 enhanced; set output out.'.pdf'"
formats = "png pdf"

# Colours (one per study or threshold), point types, the grey of shuffled ensembles.
array C[8] = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"]
grey = "#999999"
set style line 100 lc rgb "black" dt 4 lw 1.5      # slope guides
set style line 101 lc rgb "black" dt 1 lw 0.8      # base lines
set key samplen 2 spacing 1.1 noautotitle
set tics nomirror out scale 0.6
set border 3
set format x "10^{%L}"; set format y "10^{%L}"
set mxtics 10; set mytics 10

# gnuplot's real() reads 1e-06 only as 1.0e-06: awk's num() prints every number that way.
AWKNUM = "function num(v) { if (v ~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/) printf \"%.12e\\n\", v; else print \"nan\" } "
# Header and summary readers (awk over the text tables; no arithmetic on data).
# hnth(file, block, key, k): the k-th word after "key" on the title line of block `block`
# (0-based), brackets and commas stripped; hnum(...) = the first. NaN when absent.
hnth(f, b, key, k) = real(system(sprintf("awk -v b=%d -v k='%s' -v j=%d '%s /^# / && $2 != \"columns:\" { if (n++ == b) { for (i = 1; i + j <= NF; i++) if ($i == k) { v = $(i+j); gsub(/[(),;\\[\\]]/, \"\", v); num(v); exit } } }' '%s' | grep . || echo nan", b, key, k, AWKNUM, f)))
hnum(f, b, key) = hnth(f, b, key, 1)
# hstr(file, block): the title line of block `block`.
hstr(f, b) = system(sprintf("awk -v b=%d '/^# / && $2 != \"columns:\" { if (n++ == b) { sub(/^# /, \"\"); print; exit } }' '%s'", b, f))
# blocks(file, pattern): how many block titles match pattern.
blocks(f, pat) = int(system(sprintf("grep -c '^# .*%s' '%s' || true", pat, f)))
# sval(summary, name) / serr(summary, name): a fitted value and its error from summary.txt.
sval(f, name) = real(system(sprintf("awk '%s $1 == \"%s\" { num($2); f = 1 } END { if (!f) print \"nan\" }' '%s'", AWKNUM, name, f)))
serr(f, name) = real(system(sprintf("awk '%s $1 == \"%s\" { num($3); f = 1 } END { if (!f) print \"nan\" }' '%s'", AWKNUM, name, f)))
# Panel letter at the top left.
panel(s) = sprintf("set label 99 '{/:Bold %s)}' at graph -0.14, graph 1.06 left front", s)
fmt2(x) = sprintf("%.2f", x)
