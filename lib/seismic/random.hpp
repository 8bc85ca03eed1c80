// The seismic module draws its random numbers from granseis's one generator: core/random.hpp.
#pragma once

#include "core/random.hpp"

namespace gs::seismic {
using gs::derive_seed;
using gs::Rng;
using gs::splitmix64;
}  // namespace gs::seismic
