# Inter-occurrence and rest times (paper fig. WaitingTime): a) tau_bar P(tau) vs tau/tau_bar,
# b) the same for rest times tau_w, one curve per size threshold S_c, with the fitted slopes
# and the paper's tau^-1.1 guide; insets P x u^1.1. Input: tables/interevent_tau{,_w}.txt
# (gs-stats: one block per S_c, actual first, then shuffled).
W = 8.0; H = 3.6
load "figures/common.gp"
guide = 1.1
array F[2] = [tables."/interevent_tau.txt", tables."/interevent_tau_w.txt"]
array X[2] = ["τ/τ̄", "τ_w/τ̄_w"]
array Y[2] = ["τ̄ P(τ)", "τ̄_w P(τ_w)"]
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot
  do for [p = 1:2] {
    f = F[p]
    m = blocks(f, "(actual)")
    a0 = hnum(f, 0, "log10_prefactor")
    set logscale xy
    set origin (p - 1) * 0.5, 0; set size 0.5, 1; set lmargin 9; set rmargin 2; set tmargin 2.5; set bmargin 3.5
    set label 99 sprintf("{/:Bold %s)}", p == 1 ? "a" : "b") at graph -0.15, graph 1.07 left
    set xlabel X[p]; set ylabel Y[p]
    set key bottom left Left reverse
    plot for [k = 1:m] f index (k - 1) using 1:2:3 with yerrorbars pt 7 ps 0.5 lc rgb C[k] \
           title sprintf("S_c = %g J: slope %.2f ± %.2g", hnth(f, k - 1, "S_c", 2), hnum(f, k - 1, "slope"), hnth(f, k - 1, "slope", 3)), \
         for [k = 1:m] f index (k - 1) using 1:2 with lines lc rgb C[k] lw 0.8 notitle, \
         (x > 1e-2 && x < 1 ? 3 * 10**a0 * x**(-guide) : 1/0) with lines ls 100 title sprintf("∝ u^{-%.1f} (paper)", guide)
    # inset: P u^1.1
    set origin (p - 1) * 0.5 + 0.3, 0.6; set size 0.18, 0.32; set lmargin 0; set rmargin 0; set tmargin 0; set bmargin 0
    unset label 99; unset xlabel; unset ylabel; set format x ""; set format y ""
    set label 98 sprintf("× u^{%.1f}", guide) at graph 0.6, graph 0.12 left
    set object 1 rectangle from graph 0, 0 to graph 1, 1 behind fc rgb "white" fs solid noborder
    plot for [k = 1:m] f index (k - 1) using 1:($2 * $1**guide) with lines lc rgb C[k]
    unset object 1; unset label 98; set format x "10^{%L}"; set format y "10^{%L}"
  }
  unset multiplot
  set output
}
