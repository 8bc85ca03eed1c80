# Båth's relation (paper fig. Bath): S_ms / S_as^max vs S_ms for a) the actual and b) one
# shuffled catalog: each sequence with at least one aftershock, the geometric bin mean
# (error bars), the median and the ratio of means, the independence prediction for the
# geometric mean (finite size, per bin) and its asymptote e^(1/(beta-1)); insets S_as^max vs
# S_ms with the Båth line S_as^max ∝ S_ms. Input: tables/events{,_shuffled}.txt,
# bath_{actual,shuffled}.txt.
W = 8.0; H = 3.8
load "figures/common.gp"
array EV[2] = [tables."/events.txt", tables."/events_shuffled.txt"]
array BA[2] = [tables."/bath_actual.txt", tables."/bath_shuffled.txt"]
array NAME[2] = ["actual", "shuffled"]
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot
  do for [p = 1:2] {
    ba = BA[p]; ev = EV[p]
    pred = hnth(ba, 0, "=", 1)
    set logscale xy
    set origin (p - 1) * 0.5, 0; set size 0.5, 1; set lmargin 9; set rmargin 2; set tmargin 2.5; set bmargin 3.5
    set label 99 sprintf("{/:Bold %s)} %s", p == 1 ? "a" : "b", NAME[p]) at graph -0.15, graph 1.07 left
    set xlabel "S_{ms} [J]"; set ylabel "S_{ms} / S_{as}^{max}"
    set key top left Left reverse font ",9"
    set yrange [1 : *]
    plot ev using ($11 == 0 && $9 > 0 ? $3 : NaN):($3 / $10) with points pt 7 ps 0.3 lc rgb "#9ecae1" title "sequences", \
         ba using 1:2:3 with yerrorbars pt 7 ps 0.6 lc rgb C[1] title "geometric mean", \
         ba using 1:2 with lines lc rgb C[1] notitle, \
         ba using 1:4 with lines lc rgb C[3] lw 1.5 title "median", \
         ba using 1:5 with lines lc rgb C[4] lw 1.5 title "ratio of means", \
         ba using 1:6 with lines lc rgb C[2] lw 1.5 dt 2 title "independent events (finite size)", \
         pred with lines ls 100 title sprintf("e^{1/(β-1)} = %.2f", pred)
    set yrange [*:*]
    set origin (p - 1) * 0.5 + 0.33, 0.58; set size 0.15, 0.3; set lmargin 0; set rmargin 0; set tmargin 0; set bmargin 0
    unset label 99; unset xlabel; unset ylabel; set format x ""; set format y ""
    set label 98 "S_{as}^{max} vs S_{ms}" at graph 0.05, graph 0.88 left font ",8"
    set object 1 rectangle from graph 0, 0 to graph 1, 1 behind fc rgb "white" fs solid noborder
    plot ev using ($11 == 0 && $9 > 0 ? $3 : NaN):10 with points pt 7 ps 0.1 lc rgb C[1] notitle, \
         x / pred with lines ls 100 notitle
    unset object 1; unset label 98; set format x "10^{%L}"; set format y "10^{%L}"
  }
  unset multiplot
  set output
}
