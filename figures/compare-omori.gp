# Omori rates across studies (paper fig. SliderOmori): one row per study, left the actual,
# right the shuffled catalog: lambda(t)/N̄_as per mainshock class with the t^-0.65 guide.
# Input: dirK/omori_{actual,shuffled}.txt.
W = 8.0; H = 2.8 * n
load "figures/common.gp"
array F[2] = ["omori_actual.txt", "omori_shuffled.txt"]
array NAME[2] = ["i: actual", "ii: shuffled"]
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot layout n, 2 margins 0.09, 0.98, 0.1, 0.95 spacing 0.08, 0.1
  set logscale xy
  do for [k = 1:n] {
    do for [p = 1:2] {
      f = value("dir".k)."/".F[p]
      m = blocks(f, "class")
      # guide anchor: the start of the first class's fitted range (classes without a fit skipped)
      kk = -1
      do for [j = 0:m-1] { if (kk < 0 && hnum(f, j, "slope") == hnum(f, j, "slope")) { kk = j } }
      t0 = (kk < 0 ? 1 : hnth(f, kk, "over", 1)); y0 = (kk < 0 ? 1 : 10**hnum(f, kk, "log10_prefactor") * t0**hnum(f, kk, "slope"))
      set label 99 sprintf("{/:Bold %s-%s)}  %s", substr("abcdefgh", k, k), NAME[p], value("lab".k)) at graph 0, graph 1.08 left
      set xlabel (k == n ? "t [s]" : ""); set ylabel "λ(t) / N̄_{as} [1/s]"
      plot for [j = 1:m] f index (j - 1) using 1:4 with linespoints pt 7 ps 0.3 lc rgb C[(j - 1) % 8 + 1] notitle, \
           (x > t0 && x < t0 * 1e3 ? 3 * y0 * (x/t0)**(-0.65) : 1/0) with lines ls 100 notitle
    }
  }
  unset multiplot
  set output
}
