// The grains a pulled slider pushes ahead of it, drags behind it and carries on its roof
// (docs/results-runs.md, "Is each bed stationary?"). The slider lands in the bed's rough free
// surface (it sits lower than the ridges around it), so a slider that advances scrapes every
// grain above its base off the bed ahead and heaps them against its leading face: a bow wave
// whose size is set by the surface it has crossed, not by the driving. A growing heap is extra
// resistance (a higher force level) and, once it overtops the face, load on the roof.
//
// Every coordinate here is in the slider's body frame (x along its base, y up from it), so a
// height is measured from the slider's lowest point and stays one whatever its tilt; x across
// the periodic seam is taken the short way round. A grain is a disk that is neither frozen nor
// a member of a rigid body.
//   leading face  the face toward which the spring pulls (+x for c >= 0)
//   heap          grains whose centre lies within `window` beyond a face (measured from the
//                 face) and whose lowest point is above the slider's base
//   roof grains   grains whose centre lies above the roof, between the two faces
//   surface ahead the mean over bins of width `bin`, from `window` to `window + ahead` beyond
//                 the leading face, of the highest grain top in each bin, above the base: how
//                 much bed stands in the slider's way (< 0: the slider stands above it)
// Each face sees half the periodic box's free length: in a box too short for the options the
// window, then the stretch ahead, are cut to it (BowWave records what was used).
#pragma once

#include <cstddef>

#include "scene/scene.hpp"

namespace gs::scene {

struct BowWaveOptions {
  double window = 0.04;  // the heap's reach beyond a face [m]: about twice the face's height
                         // (a heap at the repose angle of these beds, ~25°, is ~2 h_s long)
  double ahead = 0.10;   // the stretch of surface ahead of the heap that is averaged [m]
  double bin = 0.01;     // surface bins [m], about two grain diameters

  void validate() const;  // throws UsageError
};

struct BowWave {
  int direction = 1;              // +1: the leading face is the +x one; -1 the -x one
  double face_height = 0;         // the roof above the base [m]
  std::size_t front_grains = 0;   // the heap against the leading face
  double front_peak = 0;          // its highest grain top above the base [m]; 0: no heap
  std::size_t back_grains = 0;    // the heap against the trailing face
  double back_peak = 0;           // [m]
  std::size_t roof_grains = 0;    // grains riding on the roof
  double surface_ahead = 0;       // [m], see above; NaN when no bin held a grain
  std::size_t surface_bins = 0;   // bins that held a grain (the mean is over these)
  double window = 0, ahead = 0;   // what was used [m] (the options', or cut to the box)
};

// InputError when the scene has no slider.
BowWave measure_bow_wave(const Scene& s, const BowWaveOptions& o = {});

}  // namespace gs::scene
