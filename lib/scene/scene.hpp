// A scene: the DEM System plus what the experiment adds to it (which body is the slider, its
// geometry, the spring, how the bed was made, the time scales). Everything here is written to
// and read back from a granseis.state file (state_file.hpp).
//
// Conventions of every scene built by gs-pack:
//   material 0  substrate/substrate (paper's table, type i) — grain pairs and the floor
//   material 1  slider/substrate (type ii) — the slider's walls
//   type 0      every grain
//   type 1      the member disks of a disk slider (kind lined-grooves or disk-row)
//   wall 0      the floor: a static line through (0, 0) with normal +y (under a rough floor,
//               the safety net below its row of frozen grains; bed.hpp)
#pragma once

#include <cstdint>
#include <string>

#include "dem/system.hpp"
#include "scene/size_distribution.hpp"
#include "scene/slider.hpp"
#include "scene/spring.hpp"
#include "scene/timescales.hpp"

namespace gs::scene {

inline constexpr int kSubstrateMaterial = 0;
inline constexpr int kSliderMaterial = 1;
inline constexpr int kGrainType = 0;
// The member disks of a disk slider (slider.hpp); their pairs with grains use material 1.
inline constexpr int kSliderType = 1;

struct SceneInfo {
  std::string stage = "packed";  // packed | relaxed | sheared (and "checkpoint" files)
  std::uint64_t seed = 0;        // gs-pack's seed
  std::string floor = "flat";    // flat: static line wall at y = 0; frozen-grains: a row of
                                 // frozen grains above it (bed.hpp)
  double density = 2.5e4;        // grain density [kg/m^3]
  std::size_t n = 0;             // number of grains of the bed (frozen floor grains apart)
  SizeDistribution sizes;        // how the radii were drawn (informational)
  double r_small = 0;            // smallest grain radius [m]
  bool has_slider = false;
  int slider_body = -1;
  SliderGeometry slider;
  Spring spring;
  Timescales timescales;
};

struct Scene {
  dem::System system;
  SceneInfo info;
};

}  // namespace gs::scene
