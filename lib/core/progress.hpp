// Progress of a tool's long loops, and the poll that lets a signal stop them.
//
// A loop of the analysis library calls tick("shuffles", k, K) once per unit of work (a
// shuffled member, a bootstrap resample, a chunk of samples). tick() then
//   - throws Interrupted when SIGINT/SIGTERM has arrived (core/interrupt.hpp), so a tool that
//     keeps no checkpoint stops at its next unit of work, and
//   - hands "<phase>: 42 % (420/1000), ETA 0:01:10" to the sink the tool frame installed,
//     at most once per interval (the ETA from the phase's own rate so far).
// Without a sink (tests, library users) it only polls. Call it outside OpenMP regions (it may
// throw). Fault point "tick" (core/fault.hpp) lets tests deliver a signal at the n-th tick.
// One process-wide sink, like the interrupt flag it shares the poll with: a tool runs one
// body at a time.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace gs {

using ProgressSink = std::function<void(const std::string& line)>;

void set_progress_sink(ProgressSink sink, double interval_s);
void tick(const char* phase, std::uint64_t done, std::uint64_t total);

// "1:02:03" for seconds (h:mm:ss); "?" when not finite.
std::string format_hms(double seconds);

}  // namespace gs
