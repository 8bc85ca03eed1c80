# Robustness of the avalanche statistics across studies (paper figs. avlFriction, avlDamping,
# avlThresholds, Polydis, Slider): a) bin means of T vs S, b) the non-normalised size
# distribution N P(S) (N = the study's event count, summary.txt), one colour per study,
# with the paper's slopes (gamma = 1.2, beta = 1.5) as guides. Input: dirK/{duration,sizes}.txt
# and summary.txt for K = 1..n, legends labK.
W = 8.0; H = 3.6
load "figures/common.gp"
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot layout 1, 2 margins 0.08, 0.98, 0.15, 0.88 spacing 0.09, 0
  set logscale xy
  d1 = value("dir1")
  pref = hnum(d1."/duration.txt", 0, "log10_prefactor")
  array NEV[n]
  do for [k = 1:n] { NEV[k] = sval(value("dir".k)."/summary.txt", "events") }
  stats d1."/sizes.txt" using 1:($2 * NEV[1]) nooutput; s0 = STATS_min_x; p0 = STATS_max_y
  set label 99 "{/:Bold a)}" at graph -0.15, graph 1.07 left
  set xlabel "S [J]"; set ylabel "T̄ [s]"
  set key top left Left reverse font ",9"
  plot for [k = 1:n] value("dir".k)."/duration.txt" using 1:2:3 with yerrorbars pt 7 ps 0.5 lc rgb C[k] title value("lab".k), \
       for [k = 1:n] value("dir".k)."/duration.txt" using 1:2 with lines lc rgb C[k] notitle, \
       3 * 10**pref * x**(1/1.2) with lines ls 100 title "S^{1/γ}, γ = 1.2 (paper)"
  set label 99 "{/:Bold b)}" at graph -0.15, graph 1.07 left
  set xlabel "S [J]"; set ylabel "N P(S) [1/J]"
  set key bottom left Left reverse font ",9"
  plot for [k = 1:n] value("dir".k)."/sizes.txt" using 1:($2 * NEV[k]):($3 * NEV[k]) with yerrorbars pt 7 ps 0.5 lc rgb C[k] title value("lab".k), \
       for [k = 1:n] value("dir".k)."/sizes.txt" using 1:($2 * NEV[k]) with lines lc rgb C[k] notitle, \
       3 * p0 * (x/s0)**(-1.5) with lines ls 100 title "S^{-β}, β = 1.5 (paper)"
  unset multiplot
  set output
}
