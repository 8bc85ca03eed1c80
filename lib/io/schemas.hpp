// The file kinds granseis writes, in one place. Documented in docs/schemas.md; a version
// only ever adds datasets (readers accept every version up to theirs).
#pragma once

#include <array>

#include "io/schema.hpp"

namespace gs::io {

inline const Schema kStateSchema{"granseis.state", 3};      // gs-pack, gs-relax, gs-shear; v2: /particles/frozen; v3: /particles/body, body_x, body_y (disk sliders)
inline const Schema kSeriesSchema{"granseis.series", 1};    // gs-shear time series
inline const Schema kCatalogSchema{"granseis.catalog", 1};  // gs-events, gs-synth
inline const Schema kShufflesSchema{"granseis.shuffles", 2};  // gs-shuffle; v2: /shuffles@model
inline const Schema kStatsSchema{"granseis.stats", 1};      // gs-stats
inline const Schema kSpectrumSchema{"granseis.spectrum", 1};  // gs-spectrum
inline const Schema kExponentsSchema{"granseis.exponents", 1};  // gs-exponents

// Columns of /series in a granseis.series file, in this order, with their units.
struct SeriesColumn {
  const char* name;
  const char* unit;
  const char* meaning;
};
inline constexpr std::array<SeriesColumn, 11> kSeriesColumns{{
    {"t", "s", "simulated time"},
    {"force", "N", "spring force on the slider, x component (positive pulls forward)"},
    {"x", "m", "slider centre x (unwrapped)"},
    {"y", "m", "slider centre y"},
    {"vx", "m/s", "slider velocity x"},
    {"vy", "m/s", "slider velocity y"},
    {"angle", "rad", "slider rotation angle, counter-clockwise"},
    {"omega", "rad/s", "slider angular velocity, counter-clockwise"},
    {"power", "W", "Udot = F·v, spring force times slider velocity"},
    {"kinetic_energy", "J", "kinetic energy of the bed (translation + rotation)"},
    {"drive_x", "m", "position of the spring's pulled end"},
}};

}  // namespace gs::io
