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
stats zf using 1 nooutput; tz0 = STATS_min; tz1 = STATS_max
# The largest first-replica event inside the window whose predecessor is there too: its
# T, tau and tau_w are marked (onset, duration, size, replica, tau, tau_w = columns 1-7).
inwin(t, tau) = (t - tau >= tz0 && t <= tz1)
markable(t, T, r, tau) = (r == 0 && tau == tau && inwin(t, tau) && t + T <= tz1)
# Counted first (0/1 are always valid points): stats over no valid point would warn.
stats ev using (markable($1, $2, $5, $6) ? 1 : 0) nooutput
mark = (STATS_sum > 0)
t1 = NaN; T1 = NaN  # no event to mark: the shading below selects nothing
if (mark) {
  stats ev using (markable($1, $2, $5, $6) ? $3 : NaN) nooutput; smark = STATS_max
  stats ev using (($5 == 0 && $3 == smark) ? $1 : NaN) nooutput; t1 = STATS_min
  stats ev using (($5 == 0 && $3 == smark) ? $2 : NaN) nooutput; T1 = STATS_min
  stats ev using (($5 == 0 && $3 == smark) ? $6 : NaN) nooutput; tau1 = STATS_min
  stats ev using (($5 == 0 && $3 == smark) ? $7 : NaN) nooutput; tw1 = STATS_min
}
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot
  set origin 0, 0.5; set size 1, 0.5; set lmargin 10; set rmargin 2; set tmargin 2.5; set bmargin 3.5
  set label 99 "{/:Bold a)}" at graph -0.12, graph 1.07 left
  unset logscale x; set logscale y; set format x "%g"; set mxtics
  set xlabel "t [s]"; set ylabel "Udot [W]"
  set yrange [udot / 100 : pmax * 300]  # room above the curve for the inset
  set key top left Left reverse
  if (mark) {
    set arrow 1 from t1, udot * 0.3 to t1 + T1, udot * 0.3 heads size graph 0.01, 90 lc rgb C[2] lw 1.5 front
    set label 1 "T" at t1 + T1 / 2, udot * 0.2 center tc rgb C[2] front
    set arrow 2 from t1 - tau1, udot * 0.06 to t1, udot * 0.06 heads size graph 0.01, 90 lc rgb C[3] lw 1.5 front
    set label 2 "τ" at t1 - tau1 / 2, udot * 0.04 center tc rgb C[3] front
    set arrow 3 from t1 - tw1, udot * 0.015 to t1, udot * 0.015 heads size graph 0.01, 90 lc rgb C[4] lw 1.5 front
    set label 3 "τ_w" at t1 - tw1 / 2, udot * 0.01 center tc rgb C[4] front
    set label 4 sprintf(" S = %.2g J (shaded)", smark) at t1 + T1, udot * 0.3 left tc rgb C[2] front
  }
  plot zf using 1:(($1 >= t1 && $1 <= t1 + T1 && $2 > udot) ? $2 : udot):(udot) with filledcurves fc rgb "#f4a6a6" fs solid 0.6 notitle, \
       zf using 1:($2 > 0 ? $2 : NaN) with lines lc rgb C[1] title "Udot = F·v (Udot > 0)", \
       udot with lines ls 100 title sprintf("Udot_c = %g W", udot)
  unset arrow; unset label 1; unset label 2; unset label 3; unset label 4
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
