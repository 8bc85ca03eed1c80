# A figure that could not be drawn: its name and why (pipelines/draw.sh passes `msg`), so that
# one statistic the data could not support does not stop a long pipeline. Input: none.
W = 6.0; H = 2.0
load "figures/common.gp"
if (!exists("msg")) msg = "no data"
do for [fmt in formats] {
  eval value("term_".fmt)
  unset border; unset tics; unset key; unset xlabel; unset ylabel
  set label 1 "not drawn" at graph 0.5, graph 0.7 center font ",16"
  set label 2 msg at graph 0.5, graph 0.4 center noenhanced
  set xrange [0:1]; set yrange [0:1]
  plot NaN notitle
  set output
}
