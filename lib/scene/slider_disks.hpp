// The disk sliders (slider.hpp, SliderKind lined-grooves and disk-row): where their member
// disks sit. Body frame: from the centre of mass, which for equal member masses is the mean
// of the centres; x along the base.
//
// lined-grooves: the liner centres follow the outline of the wall slider r_p inside it — the
// base line y_b + r_p, around each groove the circle of radius r_i + r_p about its centre
// (x_k, y_c), up the end caps x = ±(L_s/2 - r_p) and along the roof y_t - r_p — in pieces
// (lands, groove arcs, caps, roof), each divided evenly into the fewest intervals no longer
// than liner_spacing. A land liner meets a groove's circle where y_b + r_p crosses it,
// |x - x_k| = sqrt((r_i + r_p)^2 - (y_b + r_p - y_c)^2).
//
// disk-row: n disks of radius r_i at y = 0, centres s = 2w apart, w = sqrt(r_i^2 -
// (r_i - h_r)^2): two neighbours intersect at y = -(r_i - h_r), h_r above the row's bottom
// line y = -r_i, so the valley between them is h_r deep; n is the most that fit in L_s
// ((n - 1) s + 2 r_i <= L_s).
#pragma once

#include <vector>

#include "scene/slider.hpp"

namespace gs::scene {

struct SliderDisks {
  std::vector<double> x, y;  // member centres from the centre of mass [m]
  double radius = 0;         // every member's [m]
  double com_x = 0, com_y = 0;  // the centre of mass in the outline frame (rectangle centre) [m]
};

// Throws UsageError for the wall kind or a geometry the construction cannot line.
SliderDisks slider_disks(const SliderGeometry& g);

// The disk row's centre spacing s = 2w [m].
double disk_row_spacing(const SliderGeometry& g);

}  // namespace gs::scene
