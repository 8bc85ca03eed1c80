# Each bed segment by segment (docs/results-runs.md, "Is each bed stationary?"): the spring
# force's mean ± sd and the heap against the slider's leading face at each segment's end.
# Input: table (pipelines/segment_drift.py --table: one block per bed, r1 then r2).
W = 7.5; H = 5.0
load "figures/common.gp"
unset format; set format x "%g"; set format y "%g"; set format y2 "%g"
unset mxtics; unset mytics
set border 11; set tics nomirror
set ytics nomirror; set y2tics
set xlabel "segment (100 s each)"
set ylabel "spring force [N]"; set y2label "grains heaped at the leading face"
# One scale for both beds (stats before the multiplot).
stats table using ($2 + $3) nooutput; fmax = STATS_max
stats table using 8 nooutput; hmax = STATS_max
set yrange [0 : 1.15 * fmax]; set y2range [0 : 1.15 * hmax]
set key top left horizontal samplen 1.5
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot layout 2,1 margins 0.1, 0.88, 0.1, 0.95 spacing 0, 0.14
  do for [b=0:1] {
    set label 98 sprintf("bed %d", b + 1) at graph 1, graph 1.05 right
    plot table index b using 1:2:3 with yerrorbars lc rgb C[1] pt 7 ps 0.6 title "force, mean ± sd", \
         table index b using 1:8 axes x1y2 with linespoints lc rgb C[2] pt 5 ps 0.6 title "heap [grains]"
    unset label 98
  }
  unset multiplot
  set output
}
