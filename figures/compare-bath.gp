# Båth's ratio across studies (paper fig. SliderBath): geometric mean of S_ms/S_as^max per
# S_ms bin, solid the actual catalogs, dotted the shuffled ones; dash-dotted the asymptotic
# independence value e^(1/(beta-1)) of the first study. Input: dirK/bath_{actual,shuffled}.txt.
W = 5.0; H = 3.8
load "figures/common.gp"
do for [fmt in formats] {
  eval value("term_".fmt)
  set lmargin 9; set bmargin 3.5
  set logscale xy
  set xlabel "S_{ms} [J]"; set ylabel "S_{ms} / S_{as}^{max}"
  set key top left Left reverse font ",9"
  pred = hnth(value("dir1")."/bath_actual.txt", 0, "=", 1)
  plot for [k = 1:n] value("dir".k)."/bath_actual.txt" using 1:2:3 with yerrorbars pt 7 ps 0.5 lc rgb C[k] title value("lab".k), \
       for [k = 1:n] value("dir".k)."/bath_actual.txt" using 1:2 with lines lc rgb C[k] notitle, \
       for [k = 1:n] value("dir".k)."/bath_shuffled.txt" using 1:2 with lines lc rgb C[k] dt 3 lw 1.5 notitle, \
       NaN with lines lc rgb "black" dt 3 title "shuffled (dotted)", \
       pred with lines ls 100 title sprintf("e^{1/(β-1)} = %.2f", pred)
  set output
}
