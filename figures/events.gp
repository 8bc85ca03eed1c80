# Event definitions (paper fig. EventDetails): a) the power Udot = F·v in a window, with the
# threshold Udot_c; an event is an excursion above it (size S = ∫(Udot - Udot_c) dt, duration
# T, inter-occurrence tau, rest tau_w); inset: the whole series. b) the magnitude series
# log10 S of the first replica's events. Input: run/zoom.txt and run/series.txt (gs-export
# series), tables/events.txt (gs-export catalog). udot: Udot_c [W] (default 1e-6).
W = 6.0; H = 6.0
load "figures/common.gp"
if (!exists("udot")) udot = 1e-6
zf = run."/zoom.txt"; sf = run."/series.txt"; ev = tables."/events.txt"
stats zf using 2 nooutput; pmax = STATS_max
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot
  set origin 0, 0.5; set size 1, 0.5; set lmargin 10; set rmargin 2; set tmargin 2.5; set bmargin 3.5
  set label 99 "{/:Bold a)}" at graph -0.12, graph 1.07 left
  unset logscale x; set logscale y; set format x "%g"; set mxtics
  set xlabel "t [s]"; set ylabel "Udot [W]"
  set yrange [udot / 100 : pmax * 300]  # room above the curve for the inset
  set key top left Left reverse
  plot zf using 1:($2 > 0 ? $2 : NaN) with lines lc rgb C[1] title "Udot = F·v (Udot > 0)", \
       udot with lines ls 100 title sprintf("Udot_c = %g W", udot)
  set origin 0.45, 0.8; set size 0.5, 0.13; set lmargin 0; set rmargin 0; set tmargin 0; set bmargin 0
  unset label 99; unset xlabel; unset ylabel; set format y ""; set format x "%g"; set xtics font ",8"
  set object 1 rectangle from graph 0, 0 to graph 1, 1 behind fc rgb "white" fs solid noborder
  plot sf using 1:($4 > 0 ? $4 : NaN) with lines lc rgb grey notitle, udot with lines ls 100 notitle
  unset object 1; set xtics font ""; set format y "10^{%L}"; set yrange [*:*]
  set origin 0, 0; set size 1, 0.5; set lmargin 10; set rmargin 2; set tmargin 2.5; set bmargin 3.5
  set label 99 "{/:Bold b)}" at graph -0.12, graph 1.07 left
  unset logscale y; set format y "%g"; set mytics
  set xlabel "t [s]"; set ylabel "log_{10} S [J]"
  b0 = log10(hnth(ev, 0, "S_c", 2))
  set yrange [b0 : *]
  plot ev using ($5 == 0 ? $1 : NaN):(b0):(0):(log10($3) - b0) with vectors nohead lc rgb C[1] notitle, \
       ev using ($5 == 0 ? $1 : NaN):(log10($3)) with points pt 7 ps 0.4 lc rgb C[1] notitle
  set yrange [*:*]
  unset multiplot
  set output
}
