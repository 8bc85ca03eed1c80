# c(n) across studies (paper fig. crRoughness): the size / next-rest-time cross-correlation
# of each study with one standard error, and the zero line. Input: dirK/correlation.txt.
W = 5.0; H = 3.6
load "figures/common.gp"
unset logscale; set format x "%g"; set format y "%g"; unset mxtics; set mytics 2; set xtics 1
do for [fmt in formats] {
  eval value("term_".fmt)
  set lmargin 9; set bmargin 3.5
  set xlabel "n"; set ylabel "c(n)"
  set key bottom right Left reverse font ",9"
  plot for [k = 1:n] value("dir".k)."/correlation.txt" using ($1 + 0.06 * (k - (n + 1) / 2.0)):2:3 with yerrorbars pt 7 ps 0.6 lc rgb C[k] title value("lab".k), \
       for [k = 1:n] value("dir".k)."/correlation.txt" using ($1 + 0.06 * (k - (n + 1) / 2.0)):2 with lines lc rgb C[k] notitle, \
       0 with lines ls 101 notitle
  set output
}
