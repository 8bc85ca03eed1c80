// Fault injection for the crash tests: GRANSEIS_FAULT="<point>:<n>[:<signal>]" makes the
// process send itself <signal> (KILL, the default, INT or TERM) the n-th time it passes fault
// point <point> (n counted from 1). Unset, a fault point costs one predictable branch. Used
// by tests/tools/kill_test.cpp and scene_cli_test.cpp to crash or pre-empt gs-shear at
// seeded, reproducible moments instead of racing a timer.
#pragma once

#include <cstdint>

namespace gs {

void fault_point(const char* point);

}  // namespace gs
