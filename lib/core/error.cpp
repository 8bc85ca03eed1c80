// Anchors the core module in the library (error.hpp is header-only today).
#include "core/error.hpp"
