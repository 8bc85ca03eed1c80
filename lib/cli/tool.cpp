#include "cli/tool.hpp"

#include <omp.h>
#include <sys/stat.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>

#include "core/error.hpp"
#include "core/fault.hpp"
#include "core/interrupt.hpp"
#include "core/progress.hpp"
#include "dem/state.hpp"

namespace gs::cli {

CLI::Validator finite_range(double lo, double hi) {
  std::ostringstream desc;
  desc << "FINITE in [" << lo << " - " << hi << "]";
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(s, v)) return "value " + s + " is not a number";
        if (!std::isfinite(v)) return "value " + s + " is not finite";
        if (v < lo || v > hi) {
          std::ostringstream m;
          m << "value " << s << " is outside [" << lo << ", " << hi << "]";
          return m.str();
        }
        return {};
      },
      desc.str());
}

CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(s, v)) return "value " + s + " is not a number";
        if (!std::isfinite(v) || v <= 0) return "value " + s + " must be finite and > 0";
        return {};
      },
      "POSITIVE");
}

CLI::Validator not_nan() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(s, v)) return "value " + s + " is not a number";
        if (std::isnan(v)) return "value " + s + " is not a number (NaN)";
        return {};
      },
      "NUMBER");
}

static const char* exit_code_help =
    "Exit codes: 0 ok, 1 usage or config error, 2 bad input file, 3 numerical failure\n"
    "(NaN, exploding overlap, escaped particle), 4 cannot write output, 130/143 stopped by\n"
    "SIGINT/SIGTERM (nothing written).";
static const char* exit_code_help_resumable =
    "Exit codes: 0 ok, 1 usage or config error, 2 bad input file, 3 numerical failure\n"
    "(NaN, exploding overlap, escaped particle), 4 cannot write output, 5 interrupted by\n"
    "SIGINT/SIGTERM after writing a checkpoint (resume with --resume), 130/143 stopped by\n"
    "SIGINT/SIGTERM before any checkpoint (nothing written).";

Tool::Tool(std::string name, std::string description) : name_(std::move(name)), app_(description, name_) {
  app_.set_config("--config", "", "Read options from a TOML file; unknown keys are an error", false);
  app_.allow_config_extras(CLI::config_extras_mode::error);
  app_.add_flag("-q,--quiet", quiet_, "No progress or notes on stderr");
  app_.set_version_flag("--version", io::granseis_version());
  app_.footer(exit_code_help);
  app_.get_formatter()->column_width(34);
}

CLI::Option* Tool::add_input(std::string& path, const std::string& what) {
  declare("-i", PathRole::input, path);
  return app_.add_option("-i,--in", path, what)->required();
}
CLI::Option* Tool::add_output(std::string& path, const std::string& what) {
  declare("-o", PathRole::output, path);
  return app_.add_option("-o,--out", path, what)->required();
}

// A seed is a whole number in [0, 2^64 - 1] written in decimal digits: CLI11 alone turns -1,
// 2^64 and 1e23 all into 2^64 - 1.
static CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos)
          return "seed " + s + " is not a whole number in [0, 18446744073709551615]";
        if (s.size() == 20 && s > "18446744073709551615") return "seed " + s + " exceeds 18446744073709551615";
        return {};
      },
      "UINT64");
}

CLI::Option* Tool::add_seed(std::uint64_t& seed) {
  return app_.add_option("--seed", seed, "Random seed (recorded in the output)")->check(seed_value())->capture_default_str();
}
CLI::Option* Tool::add_threads(int& threads) {
  return app_.add_option("--threads", threads,
                         "OpenMP threads (0: OpenMP's default); the DEM runs in parallel from " +
                             std::to_string(dem::kParallelMin) + " grains up (results do not depend on it)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
}

void Tool::declare(const std::string& flag, PathRole role, std::function<std::vector<std::string>()> paths) {
  declared_.push_back({flag, role, std::move(paths)});
}
void Tool::declare(const std::string& flag, PathRole role, const std::string& path) {
  declare(flag, role, [&path] { return std::vector<std::string>{path}; });
}
void Tool::declare(const std::string& flag, PathRole role, const std::vector<std::string>& paths) {
  declare(flag, role, [&paths] { return paths; });
}

void Tool::set_resumable() {
  resumable_ = true;
  app_.footer(exit_code_help_resumable);
}

bool Tool::on_command_line(const std::string& flag) const {
  for (std::size_t i = 1; i < argv_.size(); ++i)
    if (argv_[i] == flag || argv_[i].rfind(flag + "=", 0) == 0) return true;
  return false;
}

void Tool::alternatives(const std::string& a, const std::string& b, std::function<void()> reset_a,
                        std::function<void()> reset_b) {
  alternatives_.push_back({a, b, std::move(reset_a), std::move(reset_b)});
}

std::vector<PathUse> Tool::path_uses() const {
  std::vector<PathUse> uses;
  for (const auto& d : declared_)
    for (const auto& p : d.paths()) uses.push_back({d.flag, p, d.role});
  return uses;
}

// A flag set in a config file takes true/false (or 1/0, yes/no, on/off); CLI11 would read
// `resume = 3` as true.
void Tool::check_flag_values() const {
  for (const CLI::Option* opt : app_.get_options()) {
    if (opt->get_expected_min() != 0 || opt->count() == 0) continue;
    for (const auto& v : opt->results()) {
      static const char* ok[] = {"", "true", "false", "1", "0", "yes", "no", "on", "off", "+1", "-1"};
      bool known = false;
      for (const char* k : ok) known = known || v == k;
      if (!known) throw UsageError(opt->get_name() + ": '" + v + "' is not true or false");
    }
  }
}

// A --config that is not text (an HDF5 file given by mistake) is named as such; CLI11 would
// report its first bytes as an unknown key.
static void check_config_is_text(const std::vector<std::string>& argv) {
  for (std::size_t i = 1; i < argv.size(); ++i) {
    std::string file;
    if (argv[i] == "--config" && i + 1 < argv.size()) file = argv[i + 1];
    else if (argv[i].rfind("--config=", 0) == 0) file = argv[i].substr(9);
    if (file.empty()) continue;
    std::ifstream in(file, std::ios::binary);
    char head[512];
    in.read(head, sizeof head);
    const std::string bytes(head, static_cast<std::size_t>(in.gcount()));
    if (bytes.rfind("\x89HDF", 0) == 0) throw UsageError("--config " + file + ": an HDF5 file, not a TOML config");
    if (bytes.find('\0') != std::string::npos) throw UsageError("--config " + file + ": a binary file, not a TOML config");
  }
}

namespace {
// What an output path held before the run: removed after a failure only if the run made it.
struct Existing {
  bool exists = false;
  dev_t dev = 0;
  ino_t ino = 0;
  long long mtime_ns = 0;
  static Existing of(const std::string& p) {
    struct stat st {};
    Existing e;
    if (::stat(p.c_str(), &st) != 0) return e;
    e.exists = true;
    e.dev = st.st_dev;
    e.ino = st.st_ino;
    e.mtime_ns = static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
    return e;
  }
  bool same(const Existing& o) const {
    return exists == o.exists && dev == o.dev && ino == o.ino && mtime_ns == o.mtime_ns;
  }
};
}  // namespace

std::string Tool::effective_config() const {
  std::string text = app_.config_to_str(true, false);
  // The config file option itself is not part of the configuration.
  return text;
}

void Tool::note(const std::string& line) const {
  if (!quiet_) std::cerr << name_ << ": " << line << "\n";
}

void Tool::warn(const std::string& line) const { std::cerr << name_ << ": warning: " << line << "\n"; }

int Tool::run(int argc, const char* const* argv, const std::function<void()>& body) {
  argv_.assign(argv, argv + argc);
  try {
    check_config_is_text(argv_);
    app_.parse(argc, argv);
    check_flag_values();
    for (const auto& alt : alternatives_) {
      const bool a = on_command_line(alt.a), b = on_command_line(alt.b);
      if (a && !b && app_.get_option(alt.b)->count() > 0) {
        app_.get_option(alt.b)->clear();
        alt.reset_b();
      } else if (b && !a && app_.get_option(alt.a)->count() > 0) {
        app_.get_option(alt.a)->clear();
        alt.reset_a();
      }
    }
  } catch (const UsageError& e) {
    std::cerr << name_ << ": error: " << e.what() << " (see --help)\n";
    return static_cast<int>(Exit::usage);
  } catch (const CLI::CallForHelp&) {
    std::cout << app_.help();
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::cout << name_ << " " << io::granseis_version() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    if (dynamic_cast<const CLI::ConfigError*>(&e) && what.find("INI was not able to parse ") == 0) {
      what = "unknown config key '" + what.substr(26) + "'";
    }
    std::cerr << name_ << ": error: " << what << " (see --help)\n";
    return static_cast<int>(Exit::usage);
  }
  provenance_ = io::Provenance::begin(name_, argc, argv);
  provenance_.config_text = effective_config();
  install_interrupt_handlers();
  if (quiet_) {
    set_progress_sink({}, 0);
  } else {
    set_progress_sink([this](const std::string& line) { note(line); }, 2);
  }
  std::vector<std::pair<std::string, Existing>> outputs;
  auto remove_new_outputs = [&] {
    for (const auto& [p, before] : outputs) {
      const Existing now = Existing::of(p);
      if (now.exists && !now.same(before)) std::remove(p.c_str());
    }
  };
  auto fail = [&](const std::string& what, int code) {
    remove_new_outputs();
    std::cerr << name_ << ": error: " << what << "\n";
    return code;
  };
  try {
    const auto uses = path_uses();
    check_paths(uses);
    for (const auto& u : uses)
      if (u.role == PathRole::output && !u.path.empty() && u.path != "-") outputs.emplace_back(u.path, Existing::of(u.path));
    fault_point("body");
    body();
  } catch (const Error& e) {
    if (e.code() == Exit::interrupted) {
      // Raised, not returned: the tool stopped without a checkpoint.
      const int sig = interrupt_signal() ? interrupt_signal() : SIGINT;
      return fail(std::string(e.what()) + " (nothing written)", 128 + sig);
    }
    return fail(e.what(), static_cast<int>(e.code()));
  } catch (const std::bad_alloc&) {
    return fail("out of memory", static_cast<int>(Exit::numerical));
  } catch (const std::exception& e) {
    return fail(e.what(), static_cast<int>(Exit::bad_input));
  }
  if (!interrupt_requested()) return 0;
  if (resumable_ && checkpointed_) return static_cast<int>(Exit::interrupted);
  warn(std::string("a signal arrived after the outputs were complete; they are kept"));
  return 0;
}

}  // namespace gs::cli
