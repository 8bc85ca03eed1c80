// Errors and exit codes: the one interface every granseis tool shares.
//
// A library function never prints or exits; it throws one of these, carrying the exit code
// the tool will return and a one-line message that names the file, key, dataset or particle.
// tools/ catch them in cli::run_tool (lib/cli/tool.hpp) and print "gs-<tool>: error: <msg>".
#pragma once

#include <stdexcept>
#include <string>

namespace gs {

// Exit codes are documented in README.md and in every tool's --help; never renumber.
enum class Exit : int {
  ok = 0,
  usage = 1,        // bad flags, unknown or out-of-range config keys
  bad_input = 2,    // missing, truncated, wrong-schema or invalid input file
  numerical = 3,    // NaN, exploding overlap, particle escaped
  io = 4,           // cannot write output (disk full, read-only, ...)
  interrupted = 5,  // SIGINT/SIGTERM: checkpoint written, run can be resumed
};

class Error : public std::runtime_error {
 public:
  Error(Exit code, const std::string& what) : std::runtime_error(what), code_(code) {}
  Exit code() const { return code_; }

 private:
  Exit code_;
};

struct UsageError : Error {
  explicit UsageError(const std::string& w) : Error(Exit::usage, w) {}
};
// One rule of a config, as a line of a list: with `const UsageCheck require{"slider"};`,
// `require(r > 0, "radius must be > 0")` throws UsageError("slider: radius must be > 0").
struct UsageCheck {
  const char* subject;
  void operator()(bool ok, const std::string& what) const {
    if (!ok) throw UsageError(std::string(subject) + ": " + what);
  }
};
struct InputError : Error {
  explicit InputError(const std::string& w) : Error(Exit::bad_input, w) {}
};
struct NumericalError : Error {
  explicit NumericalError(const std::string& w) : Error(Exit::numerical, w) {}
};
struct IoError : Error {
  explicit IoError(const std::string& w) : Error(Exit::io, w) {}
};
// A signal stopped a tool that writes no checkpoint: nothing is kept, and the tool frame exits
// 128 + the signal's number (130 SIGINT, 143 SIGTERM), as a shell reports a killed command;
// Exit::interrupted (5) is returned only by a tool that wrote a checkpoint.
struct Interrupted : Error {
  explicit Interrupted(const std::string& w) : Error(Exit::interrupted, w) {}
};

}  // namespace gs
