# Inter-occurrence and rest times across studies (paper fig. WaitingLaw, groove depth):
# a) tau_bar P(tau), b) tau_w_bar P(tau_w), primary S_c, one colour per study, with the
# paper's u^-1.1 guide. Input: dirK/interevent_tau{,_w}.txt, K = 1..n (block 0 = actual,
# primary S_c).
W = 8.0; H = 3.6
load "figures/common.gp"
array F[2] = ["interevent_tau.txt", "interevent_tau_w.txt"]
array X[2] = ["τ/τ̄", "τ_w/τ̄_w"]
array Y[2] = ["τ̄ P(τ)", "τ̄_w P(τ_w)"]
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot layout 1, 2 margins 0.08, 0.98, 0.15, 0.88 spacing 0.09, 0
  set logscale xy
  do for [p = 1:2] {
    a0 = hnum(value("dir1")."/".F[p], 0, "log10_prefactor")
    set label 99 sprintf("{/:Bold %s)}", p == 1 ? "a" : "b") at graph -0.15, graph 1.07 left
    set xlabel X[p]; set ylabel Y[p]
    set key bottom left Left reverse font ",9"
    plot for [k = 1:n] value("dir".k)."/".F[p] index 0 using 1:2:3 with yerrorbars pt 7 ps 0.5 lc rgb C[k] \
           title sprintf("%s: slope %.2f", value("lab".k), hnum(value("dir".k)."/".F[p], 0, "slope")), \
         for [k = 1:n] value("dir".k)."/".F[p] index 0 using 1:2 with lines lc rgb C[k] notitle, \
         (x > 1e-2 && x < 1 ? 3 * 10**a0 * x**(-1.1) : 1/0) with lines ls 100 title "∝ u^{-1.1} (paper)"
  }
  unset multiplot
  set output
}
