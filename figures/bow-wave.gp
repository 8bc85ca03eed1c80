# The heap each bed's slider pushes (docs/scene.md, "The bow wave"): the bed around the slider
# at each replica's latest state, disks by size class (the slider's liners are the smallest),
# centred on the slider. Input: dir, holding rN.txt (gs-export state: index 0 disks, 3 the
# spring from the slider's centre) and rN-heap.txt (gs-bow-wave's row) for N = 1, 2.
W = 9.0; H = 3.6
load "figures/common.gp"
unset format; set format x "%g"; set format y "%g"
unset mxtics; unset mytics
set border 15; set tics nomirror
set xlabel "x − slider centre [mm]"; set ylabel "y [mm]"
set size ratio -1
set palette defined (0 "#08306b", 1 "#9ecae1", 2 "#2ca02c")
set cbrange [0:2]; unset colorbox
# (stats before the multiplot: inside one gnuplot refuses them)
array XC[2]; array YC[2]; array LAB[2]
do for [k=1:2] {
  f = dir."/r".k.".txt"; h = dir."/r".k."-heap.txt"
  stats f index 3 using 1 nooutput; XC[k] = STATS_min
  stats f index 3 using 2 nooutput; YC[k] = STATS_min
  # gs-bow-wave's columns: t ... face_height(5) front_grains(6) front_peak(7) ... surface_ahead(11)
  row = system("awk '!/^#/ { print $1, $5, $6, $7, $11 }' '".h."'")
  LAB[k] = sprintf("bed %d at t = %.0f s: %d grains heaped against the leading face, top %.1f mm above the base (face %.0f mm), bed ahead %.1f mm", \
                   k, real(word(row, 1)), int(word(row, 3)), 1e3*real(word(row, 4)), 1e3*real(word(row, 2)), 1e3*real(word(row, 5)))
}
do for [fmt in formats] {
  eval value("term_".fmt)
  set multiplot layout 2,1 margins 0.07, 0.98, 0.1, 0.93 spacing 0, 0.1
  do for [k=1:2] {
    f = dir."/r".k.".txt"; xc = XC[k]; yc = YC[k]
    set xrange [-170 : 250]; set yrange [1e3*yc - 30 : 1e3*yc + 22]
    set label 98 LAB[k] at graph 0, graph 1.06 left font ",10"
    plot f index 0 using (1e3*($1 - xc)):(1e3*$2):(1e3*$3):4 with circles fs solid 0.9 noborder lc palette
    unset label 98
  }
  unset multiplot
  set output
}
