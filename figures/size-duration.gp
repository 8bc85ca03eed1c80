# Avalanche duration and size (paper fig. EventSizeEventDuration): a) T vs S, every event
# and the bin means with the fitted T ~ S^(1/gamma) (paper gamma = 1.2); b) P(S) with the
# MLE power law S^-beta above x_min (paper beta = 1.5), inset S^beta P(S).
# Input: tables/{events,duration,sizes,summary}.txt (gs-export catalog, gs-stats).
W = 8.0; H = 3.6
load "figures/common.gp"
ev = tables."/events.txt"; du = tables."/duration.txt"; sz = tables."/sizes.txt"; su = tables."/summary.txt"
slope = hnum(du, 0, "slope"); pref = hnum(du, 0, "log10_prefactor")
glo = hnth(du, 0, "over", 1); ghi = hnth(du, 0, "over", 2)
gamma = sval(su, "gamma"); gerr = serr(su, "gamma")
beta = sval(su, "beta"); berr = serr(su, "beta"); xmin = hnth(sz, 0, "x_min", 2)
# anchor of the P(S) guide: the density at the first bin above x_min
stats sz using ($1 >= xmin ? $1 : NaN) nooutput; s0 = STATS_min
stats sz using ($1 >= xmin && $1 == s0 ? $2 : NaN) nooutput; p0 = STATS_max
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot
  set logscale xy
  set origin 0, 0; set size 0.5, 1; set lmargin 9; set rmargin 2; set tmargin 2.5; set bmargin 3.5
  set label 99 "{/:Bold a)}" at graph -0.15, graph 1.07 left
  set xlabel "S [J]"; set ylabel "T [s]"
  set key top left Left reverse
  plot ev using 3:2 with points pt 7 ps 0.3 lc rgb "#9ecae1" title "events", \
       du using 1:2:3 with yerrorbars pt 7 ps 0.7 lc rgb C[1] title "mean T per S bin", \
       (x >= glo && x <= ghi ? 10**pref * x**slope : 1/0) with lines ls 100 \
         title sprintf("T ∝ S^{1/γ}, γ = %.2f ± %.2g (paper 1.2)", gamma, gerr)
  set origin 0.5, 0; set size 0.5, 1
  set label 99 "{/:Bold b)}" at graph -0.15, graph 1.07 left
  set xlabel "S [J]"; set ylabel "P(S) [1/J]"
  set key bottom left Left reverse
  plot sz using 1:2:3 with yerrorbars pt 7 ps 0.7 lc rgb C[1] title "P(S)", \
       (x >= xmin ? p0 * (x/s0)**(-beta) : 1/0) with lines ls 100 \
         title sprintf("S^{-β}, β = %.2f ± %.2g (paper 1.5)", beta, berr)
  # inset: S^beta P(S)
  set origin 0.8, 0.62; set size 0.18, 0.3; set lmargin 0; set rmargin 0; set tmargin 0; set bmargin 0
  unset label 99; unset xlabel; unset ylabel; set label 98 "S^β P(S)" at graph 0.05, graph 0.9 left; set format y ""
  set object 1 rectangle from graph 0, 0 to graph 1, 1 behind fc rgb "white" fs solid noborder
  plot sz using 1:($2 * $1**beta) with linespoints pt 7 ps 0.4 lc rgb C[1]
  unset object 1; unset label 98; set format y "10^{%L}"
  unset multiplot
  set output
}
