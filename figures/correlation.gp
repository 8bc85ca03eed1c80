# Size / rest-time correlation (paper fig. crltnFunction): a) S_i vs the next rest time
# tau_w,i+1 (each event) with its binning average (geometric mean per S bin, one standard
# error; gs-stats' size_rest table); b) c(n) = <x_i y_(i+1+n)>, x = log10 S, y = log10 tau_w, for the
# actual catalog (error bars: one standard error) and the shuffled ensemble (mean ± sd).
# Input: tables/{events,size_rest,correlation,summary}.txt.
W = 8.0; H = 3.4
load "figures/common.gp"
ev = tables."/events.txt"; co = tables."/correlation.txt"; su = tables."/summary.txt"
sr = tables."/size_rest.txt"
c0 = sval(su, "c0"); c0e = serr(su, "c0")
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot layout 1, 2 margins 0.08, 0.98, 0.15, 0.88 spacing 0.1, 0
  set logscale xy; set format x "10^{%L}"; set format y "10^{%L}"
  set label 99 "{/:Bold a)}" at graph -0.15, graph 1.07 left
  set xlabel "S_i [J]"; set ylabel "τ_{w,i+1} [s]"
  set key top right
  plot ev using 3:8 with points pt 7 ps 0.12 lc rgb "#6baed6" notitle, \
       sr using 1:3:4:5 with yerrorbars pt 7 ps 0.5 lc rgb "#08306b" title "binned (geometric mean)", \
       sr using 1:3 with lines lc rgb "#08306b" notitle
  unset logscale; set format x "%g"; set format y "%g"; set mxtics 1; set mytics 2
  set label 99 sprintf("{/:Bold b)}  c(0) = %.2f ± %.2g (paper ≈ -0.3)", c0, c0e) at graph -0.15, graph 1.07 left
  set xlabel "n"; set ylabel "c(n)"; set xtics 1
  set key bottom right Left reverse
  plot co using 1:($4 - $5):($4 + $5) with filledcurves fc rgb "#dddddd" fs solid title "shuffled mean ± sd", \
       co using 1:2:3 with yerrorbars pt 7 ps 0.7 lc rgb C[1] title "actual", \
       co using 1:2 with lines lc rgb C[1] notitle, \
       0 with lines ls 101 notitle
  set xtics autofreq
  unset multiplot
  set output
}
