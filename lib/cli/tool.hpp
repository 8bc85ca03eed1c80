// The frame every gs-<stage> tool runs in: shared flags, config files, provenance, errors.
//
// A tool's main() is:
//   gs::cli::Tool tool("gs-events", "Extracts avalanches from a power series.");
//   tool.app().add_option("--threshold", threshold, "...")->check(gs::cli::finite_range(0, 1e3));
//   return tool.run(argc, argv, [&] { ... library call ... });
//
// Shared flags, defined here once: --config FILE (TOML; unknown keys are an error),
// --quiet, --version, -h/--help; optionally --in/--out/--seed/--threads via add_*().
// Every exception becomes one line "gs-<tool>: error: <message>" on stderr and the exit code
// of lib/core/error.hpp; --help lists those codes.
//
// Paths: every path a tool reads or writes is declared (add_input/add_output do it; other
// flags call declare()), and run() checks them all before the body starts (cli/paths.hpp:
// no output equal to an input or another output, every output location writable). If the
// body then fails or is interrupted, the outputs it had already put in place are removed, so
// that a failed run leaves nothing that looks finished (a checkpoint, PathRole::scratch, is
// kept). A signal stops a tool at its next poll (core/progress.hpp tick()) with exit 128 +
// signal; only a tool that declared set_resumable() and reported checkpoint_written() exits
// 5. Long loops report progress with an ETA on stderr, silenced by --quiet.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>

#include "cli/paths.hpp"
#include "io/provenance.hpp"

namespace gs::cli {

// A range check that also refuses NaN and infinities (CLI::Range lets NaN through).
CLI::Validator finite_range(double lo, double hi);
CLI::Validator positive();  // finite and > 0
CLI::Validator not_nan();   // a number, infinities allowed (an open fit bound), NaN refused

class Tool {
 public:
  Tool(std::string name, std::string description);
  CLI::App& app() { return app_; }
  const std::string& name() const { return name_; }

  // Shared flags; each tool adds those it needs.
  CLI::Option* add_input(std::string& path, const std::string& what);
  CLI::Option* add_output(std::string& path, const std::string& what);
  CLI::Option* add_seed(std::uint64_t& seed);
  CLI::Option* add_threads(int& threads);
  bool quiet() const { return quiet_; }

  // A path (or paths) the run reads or writes, read after parsing (so derived names work).
  void declare(const std::string& flag, PathRole role, std::function<std::vector<std::string>()> paths);
  void declare(const std::string& flag, PathRole role, const std::string& path);
  void declare(const std::string& flag, PathRole role, const std::vector<std::string>& paths);

  // The tool checkpoints and takes --resume: --help then documents exit 5.
  void set_resumable();
  // The body wrote a checkpoint it stopped at: an interrupted run exits 5.
  void checkpoint_written() { checkpointed_ = true; }

  // Whether `flag` (e.g. "--duration") was given on the command line, not only in --config.
  bool on_command_line(const std::string& flag) const;
  // `a` and `b` are alternatives (--distance, --duration): the one given on the command line
  // replaces the other's config value, which is dropped (reset() restores its variable) before
  // the effective configuration is recorded.
  void alternatives(const std::string& a, const std::string& b, std::function<void()> reset_a,
                    std::function<void()> reset_b);

  // Parses argv (and --config), then calls body; maps exceptions to exit codes.
  int run(int argc, const char* const* argv, const std::function<void()>& body);

  // The effective configuration (defaults included) as TOML, for provenance.
  std::string effective_config() const;
  // Provenance prefilled with tool, version, command line and effective config.
  io::Provenance& provenance() { return provenance_; }

  // Progress and notes go to stderr unless --quiet.
  void note(const std::string& line) const;
  // "gs-<tool>: warning: <line>" on stderr, --quiet or not: a result the user should doubt.
  void warn(const std::string& line) const;

 private:
  std::string name_;
  CLI::App app_;
  bool quiet_ = false;
  bool resumable_ = false;
  bool checkpointed_ = false;
  std::vector<std::string> argv_;
  struct Declared {
    std::string flag;
    PathRole role;
    std::function<std::vector<std::string>()> paths;
  };
  std::vector<Declared> declared_;
  struct Alternative {
    std::string a, b;
    std::function<void()> reset_a, reset_b;
  };
  std::vector<Alternative> alternatives_;
  io::Provenance provenance_;

  std::vector<PathUse> path_uses() const;
  void check_flag_values() const;
};

}  // namespace gs::cli
