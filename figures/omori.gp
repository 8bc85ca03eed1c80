# Omori-Utsu rates (paper fig. Omori): the aftershock rate lambda(t) / N̄_as after mainshocks
# of each size class, vs the delay t, for a) the actual and b) the shuffled catalogs, with the
# paper's t^-0.65 guide and each class's fitted p; insets rescaled by t^0.65.
# Input: tables/omori_{actual,shuffled}.txt (gs-stats: one block per S_ms class).
W = 8.0; H = 3.8
load "figures/common.gp"
guide = 0.65
pstr(p) = (p == p ? sprintf("p = %.2f", p) : "no fit")
array F[2] = [tables."/omori_actual.txt", tables."/omori_shuffled.txt"]
array NAME[2] = ["actual", "shuffled"]
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot
  do for [p = 1:2] {
    f = F[p]
    m = blocks(f, "class")
    set logscale xy
    set origin (p - 1) * 0.5, 0; set size 0.5, 1; set lmargin 9; set rmargin 2; set tmargin 2.5; set bmargin 3.5
    set label 99 sprintf("{/:Bold %s)} %s", p == 1 ? "a" : "b", NAME[p]) at graph -0.15, graph 1.07 left
    set xlabel "t [s]"; set ylabel "λ(t) / N̄_{as} [1/s]"
    set key bottom left Left reverse font ",9"
    # guide anchor: the start of the first class's fitted range (classes without a fit skipped)
    kk = -1
    do for [j = 0:m-1] { if (kk < 0 && hnum(f, j, "slope") == hnum(f, j, "slope")) { kk = j } }
    t0 = (kk < 0 ? 1 : hnth(f, kk, "over", 1)); y0 = (kk < 0 ? 1 : 10**hnum(f, kk, "log10_prefactor") * t0**hnum(f, kk, "slope"))
    plot for [k = 1:m] f index (k - 1) using 1:4 with linespoints pt 7 ps 0.4 lc rgb C[(k - 1) % 8 + 1] \
           title sprintf("S_{ms} ∈ [%.0e, %.0e) J: %s", hnth(f, k - 1, "in", 1), hnth(f, k - 1, "in", 2), pstr(-hnum(f, k - 1, "slope"))), \
         (x > t0 && x < t0 * 1e3 ? 3 * y0 * (x/t0)**(-guide) : 1/0) with lines ls 100 title sprintf("t^{-%.2f} (paper)", guide)
    set origin (p - 1) * 0.5 + 0.33, 0.66; set size 0.15, 0.26; set lmargin 0; set rmargin 0; set tmargin 0; set bmargin 0
    unset label 99; unset xlabel; unset ylabel; set format x ""; set format y ""
    set label 98 sprintf("× t^{%.2f}", guide) at graph 0.05, graph 0.12 left
    set object 1 rectangle from graph 0, 0 to graph 1, 1 behind fc rgb "white" fs solid noborder
    plot for [k = 1:m] f index (k - 1) using 1:($4 * $1**guide) with lines lc rgb C[(k - 1) % 8 + 1] notitle
    unset object 1; unset label 98; set format x "10^{%L}"; set format y "10^{%L}"
  }
  unset multiplot
  set output
}
