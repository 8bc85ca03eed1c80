# Ratio test (paper fig. Rthresholds): a) P(R), R = tau_{i+1}/(tau_{i+1} + tau_i), b) P(R_w)
# for rest times; actual catalog with standard errors, the shuffled ensemble's mean ± sd, and
# the flat line of a (non-homogeneous) Poisson process. Input: tables/ratio.txt (gs-stats:
# index 0 R, index 1 R_w; the KS p-values and the calibrated rank p in the titles).
W = 8.0; H = 3.4
load "figures/common.gp"
f = tables."/ratio.txt"
unset logscale; unset format; set format x "%g"; set format y "%g"; unset mxtics; unset mytics
set xrange [0:1]; set yrange [0:*]
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot layout 1, 2 margins 0.08, 0.98, 0.15, 0.88 spacing 0.08, 0
  do for [b = 0:1] {
    set label 99 sprintf("{/:Bold %s)}  KS p: uniform %.2g, shuffled %.2g; rank p %.2g", b == 0 ? "a" : "b", hnth(f, b, "uniform", 3), hnth(f, b, "shuffled", 3), hnth(f, b, "rank", 3)) at graph 0, graph 1.07 left
    set xlabel (b == 0 ? "R" : "R_w"); set ylabel (b == 0 ? "P(R)" : "P(R_w)")
    set key top center Left reverse
    plot f index b using 1:($4 - $5):($4 + $5) with filledcurves fc rgb "#dddddd" fs solid title "shuffled mean ± sd", \
         f index b using 1:4 with lines lc rgb grey lw 1.5 notitle, \
         f index b using 1:2:3 with yerrorbars pt 7 ps 0.6 lc rgb C[1] title "actual", \
         f index b using 1:2 with lines lc rgb C[1] notitle, \
         1 with lines ls 100 title "Poisson"
  }
  unset multiplot
  set output
}
