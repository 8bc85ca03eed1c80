# Force and slider speed (paper fig. Transition): for each run, the spring force f(t) above
# and the slider velocity v(t)/c below; a) c = 0.1 mm/s, b) c = 1000 mm/s. Input:
# runK/series.txt (gs-export series, minmax-decimated: every extreme survives).
if (!exists("n")) { n = 1; run1 = run; lab1 = (exists("label") ? label : "") }
W = 4.0 * n; H = 5.0
load "figures/common.gp"
unset format; set format x "%g"; set format y "%g"; unset mxtics; unset mytics
set mxtics; set mytics
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot layout 2, n columnsfirst margins 0.1 + 0.02/n, 0.97, 0.1, 0.93 spacing 0.09, 0.04
  do for [k = 1:n] {
    f = value("run".k)."/series.txt"
    c = hnum(f, 0, "speed")
    # c from the series itself; the study label only where it says more than the speed
    lab = value("lab".k); lab = (strstrt(lab, "mm/s") > 0 ? "" : lab)
    set label 99 sprintf("{/:Bold %s)} c = %g mm/s   %s", substr("abcdefgh", k, k), c * 1e3, lab) at graph 0, graph 1.08 left
    set xlabel ""; set format x ""
    set ylabel "f [N]"
    plot f using 1:2 with lines lc rgb C[1] lw 1
    unset label 99
    set xlabel "t [s]"; set format x "%g"
    set ylabel "v / c"
    plot f using 1:($3/c) with lines lc rgb C[2] lw 1
  }
  unset multiplot
  set output
}
