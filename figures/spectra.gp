# Power spectra of the spring force (paper fig. powerSpectra): a) c = 0.1 mm/s with the
# fitted f^-delta (paper: delta = 2.2), b) c = 1000 mm/s with a lin-lin inset showing the
# peak. Input: runK/spectrum.txt (gs-spectrum --table: index 0 the PSD, index 1 log-binned
# with the fit in its header).
if (!exists("n")) { n = 1; run1 = run; lab1 = (exists("label") ? label : "") }
W = 4.0 * n; H = 3.6
load "figures/common.gp"
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot
  do for [k = 1:n] {
    f = value("run".k)."/spectrum.txt"
    d = hnth(f, 1, "delta", 2); de = hnth(f, 1, "delta", 4)
    a = hnth(f, 1, "intercept_log10", 2)
    flo = hnth(f, 1, "over", 1); fhi = hnth(f, 1, "over", 2)
    set origin (k - 1.0)/n, 0; set size 1.0/n, 1
    set lmargin 9; set rmargin 2; set tmargin 2.5; set bmargin 3.5
    set label 99 sprintf("{/:Bold %s)} %s", substr("abcdefgh", k, k), value("lab".k)) at graph 0, graph 1.07 left
    set logscale xy
    set format x "10^{%L}"; set format y "10^{%L}"
    set xlabel "f [Hz]"; set ylabel "|f(ω)|^2 [N^2/Hz]"
    set key bottom left Left reverse
    plot f index 0 using 1:2 with lines lc rgb "#cccccc" lw 0.5 title "PSD", \
         f index 1 using 1:2 with linespoints lc rgb C[1] pt 7 ps 0.5 lw 1.5 title "log-binned", \
         (x >= flo && x <= fhi ? 10**a * x**(-d) * 3 : 1/0) with lines ls 100 \
           title sprintf("f^{-δ}, δ = %.2f ± %.2g (paper 2.2)", d, de)
    unset label 99
    if (k > 1) {  # lin-lin inset: the quasi-periodic peak
      set origin (k - 1.0)/n + 0.5/n, 0.5; set size 0.45/n, 0.36
      set lmargin 0; set rmargin 0; set tmargin 0; set bmargin 0
      unset logscale; set format x "%g"; set format y ""; unset xlabel; set ylabel "lin-lin" offset 2,0
      set object 1 rectangle from graph 0, 0 to graph 1, 1 behind fc rgb "white" fs solid noborder
      stats f index 1 using 1:2 nooutput  # the inset spans 4x the frequency of the highest bin
      set xrange [0 : 4 * STATS_pos_max_y]
      plot f index 0 using 1:2 with lines lc rgb C[1] lw 1
      set xrange [*:*]; unset object 1
    }
  }
  unset multiplot
  set output
}
