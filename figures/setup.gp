# The set-up (paper fig. SliderSystem): a) the whole bed, disks by size class, the grooved
# slider and the spring; b) close-up under the slider, disks by speed, force chains with line
# width by normal force. Input: run/setup.txt (gs-export state: index 0 disks, 1 contacts,
# 2 outline, 3 spring).
W = 7.5; H = 5.5
load "figures/common.gp"
f = run."/setup.txt"
stats f index 0 using 1 nooutput; xlo = STATS_min; xhi = STATS_max
stats f index 0 using 2 nooutput; yhi = STATS_max
stats f index 2 using 2 nooutput; ytop = STATS_max
stats f index 2 using 1 nooutput
stats f index 1 using 5 nooutput; fmean = STATS_mean
# slider extent: the outline's chords above the floor
stats f index 2 using ($2 > 1e-9 ? $1 : NaN) nooutput; sx0 = STATS_min; sx1 = STATS_max
stats f index 2 using ($2 > 1e-9 ? $2 : NaN) nooutput; sy0 = STATS_min; sy1 = STATS_max
unset format; set format x "%g"; set format y "%g"
unset mxtics; unset mytics
set border 15; set tics nomirror; unset x2tics; unset y2tics
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot layout 2,1 margins 0.08, 0.86, 0.08, 0.94 spacing 0, 0.12
  # a) whole bed
  set label 98 "{/:Bold a)} the bed by size class, the slider and its grooves" at graph 0, graph 1.08 left
  set size ratio -1
  set xrange [xlo - 0.01 : xhi + 0.01]; set yrange [-0.005 : ytop + 0.01]
  set xlabel "x [m]"; set ylabel "y [m]"
  set palette defined (0 "#9ecae1", 1 "#08519c")
  set cbrange [0 : *]; set cblabel "size class"; set cbtics 1
  plot f index 0 using 1:2:3:4 with circles fs solid 0.9 noborder lc palette, \
       f index 2 using 1:2:($3-$1):($4-$2) with vectors nohead lc rgb "black" lw 1.5, \
       f index 3 using 1:2:($3-$1):($4-$2) with vectors nohead lc rgb "#d62728" dt 2 lw 1.5
  # b) close-up: speed and force chains
  unset label 98
  set label 98 "{/:Bold b)} under the slider: speed, and force chains (line width by normal force)" at graph 0, graph 1.05 left
  dx = (sx1 - sx0 < 0.08 ? sx1 - sx0 : 0.08)  # the left end of the slider, at most 8 cm
  set xrange [sx0 - 0.1*dx : sx0 + dx]; set yrange [(sy0 - 0.4*dx > -0.002 ? sy0 - 0.4*dx : -0.002) : sy1 + 0.05*dx]
  set palette defined (0 "#fff5eb", 0.5 "#fd8d3c", 1 "#7f2704")
  set cbrange [*:*]; set cblabel "speed [m/s]"; set cbtics auto
  set format cb "%.1e"
  plot f index 0 using 1:2:3:5 with circles fs solid 0.8 border lc rgb "#bbbbbb" lc palette, \
       for [k=1:5] f index 1 using (r = $5/fmean, r >= 2**(k-3) && (k == 5 || r < 2**(k-2)) ? $1 : NaN):2:($3-$1):($4-$2) \
         with vectors nohead lc rgb "black" lw 0.4*k, \
       f index 2 using 1:2:($3-$1):($4-$2) with vectors nohead lc rgb "#08519c" lw 2
  unset multiplot
  unset label 98
  set output
}
