# Productivity across studies (paper fig. SliderProductivity): N̄_as vs S_ms, solid the
# actual catalogs, dotted the shuffled ones. Input: dirK/productivity_{actual,shuffled}.txt.
W = 5.0; H = 3.8
load "figures/common.gp"
do for [fmt in formats] {
  eval value("term_".fmt)
  set lmargin 9; set bmargin 3.5
  set logscale xy
  set xlabel "S_{ms} [J]"; set ylabel "N̄_{as}"
  set key top left Left reverse font ",9"
  plot for [k = 1:n] value("dir".k)."/productivity_actual.txt" using 1:2:3 with yerrorbars pt 7 ps 0.5 lc rgb C[k] \
         title sprintf("%s: α = %.2f", value("lab".k), hnum(value("dir".k)."/productivity_actual.txt", 0, "slope")), \
       for [k = 1:n] value("dir".k)."/productivity_actual.txt" using 1:2 with lines lc rgb C[k] notitle, \
       for [k = 1:n] value("dir".k)."/productivity_shuffled.txt" using 1:2 with lines lc rgb C[k] dt 3 lw 1.5 notitle, \
       NaN with lines lc rgb "black" dt 3 title "shuffled (dotted)"
  set output
}
