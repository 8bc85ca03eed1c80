# Aftershock productivity (paper fig. Productivity): N_as vs mainshock size S_ms for a) the
# actual and b) one shuffled catalog: every mainshock (those with no aftershock at the base),
# the bin means N̄_as (blue) with the fitted S^alpha (paper alpha = 0.7), the independence
# prediction F/(1 - F) (red) and S^(beta - 1). Input: tables/events{,_shuffled}.txt,
# productivity_{actual,shuffled}.txt, summary.txt.
W = 8.0; H = 3.6
load "figures/common.gp"
su = tables."/summary.txt"
bm1 = sval(su, "alpha_independent_beta_minus_1")
array EV[2] = [tables."/events.txt", tables."/events_shuffled.txt"]
array PR[2] = [tables."/productivity_actual.txt", tables."/productivity_shuffled.txt"]
array NAME[2] = ["actual", "shuffled"]
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot layout 1, 2 margins 0.08, 0.98, 0.15, 0.88 spacing 0.08, 0
  do for [p = 1:2] {
    pr = PR[p]
    al = hnum(pr, 0, "slope"); ale = hnth(pr, 0, "slope", 3); pf = hnum(pr, 0, "log10_prefactor")
    lo = hnth(pr, 0, "over", 1); hi = hnth(pr, 0, "over", 2)
    # slope guides over 1.5 decades around the fit range's centre: alpha below the data,
    # beta - 1 above it (as the paper draws them)
    xc = sqrt(lo * hi); yc = 10**pf * xc**al
    set logscale xy
    set label 99 sprintf("{/:Bold %s)} %s", p == 1 ? "a" : "b", NAME[p]) at graph -0.12, graph 1.07 left
    set xlabel "S_{ms} [J]"; set ylabel "N_{as}"
    set yrange [0.3 : *]
    set key top left Left reverse
    plot EV[p] using ($11 == 0 ? $3 : NaN):($9 > 0 ? $9 : 0.4) with points pt 7 ps 0.3 lc rgb "#9ecae1" title "mainshocks (N_{as} = 0 at the base)", \
         pr using 1:2:3 with yerrorbars pt 7 ps 0.6 lc rgb C[1] title "N̄_{as}", \
         pr using 1:2 with lines lc rgb C[1] notitle, \
         pr using 1:5 with lines lc rgb C[2] lw 1.5 title "F/(1 - F)", \
         (x >= xc / 10**0.75 && x <= xc * 10**0.75 ? 0.5 * yc * (x/xc)**al : 1/0) with lines ls 100 dt 2 title sprintf("S^{α}, α = %.2f ± %.2g (paper 0.7)", al, ale), \
         (x >= xc / 10**0.75 && x <= xc * 10**0.75 ? 2 * yc * (x/xc)**bm1 : 1/0) with lines ls 100 dt 4 title sprintf("S^{β-1}, β - 1 = %.2f", bm1)
    set yrange [*:*]
  }
  unset multiplot
  set output
}
