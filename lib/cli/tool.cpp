#include "cli/tool.hpp"

#include <omp.h>

#include <cmath>
#include <iostream>

#include "core/error.hpp"
#include "core/interrupt.hpp"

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

static const char* exit_code_help =
    "Exit codes: 0 ok, 1 usage or config error, 2 bad input file, 3 numerical failure\n"
    "(NaN, exploding overlap, escaped particle), 4 cannot write output, 5 interrupted by\n"
    "SIGINT/SIGTERM after writing a checkpoint (resume with --resume).";

Tool::Tool(std::string name, std::string description) : name_(std::move(name)), app_(description, name_) {
  app_.set_config("--config", "", "Read options from a TOML file; unknown keys are an error", false);
  app_.allow_config_extras(CLI::config_extras_mode::error);
  app_.add_flag("-q,--quiet", quiet_, "No progress or notes on stderr");
  app_.set_version_flag("--version", io::granseis_version());
  app_.footer(exit_code_help);
  app_.get_formatter()->column_width(34);
}

CLI::Option* Tool::add_input(std::string& path, const std::string& what) {
  return app_.add_option("-i,--in", path, what)->required();
}
CLI::Option* Tool::add_output(std::string& path, const std::string& what) {
  return app_.add_option("-o,--out", path, what)->required();
}
CLI::Option* Tool::add_seed(std::uint64_t& seed) {
  return app_.add_option("--seed", seed, "Random seed (recorded in the output)")->capture_default_str();
}
CLI::Option* Tool::add_threads(int& threads) {
  return app_.add_option("--threads", threads, "OpenMP threads (results do not depend on it)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
}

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
  try {
    app_.parse(argc, argv);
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
  try {
    body();
  } catch (const Error& e) {
    std::cerr << name_ << ": error: " << e.what() << "\n";
    return static_cast<int>(e.code());
  } catch (const std::bad_alloc&) {
    std::cerr << name_ << ": error: out of memory\n";
    return static_cast<int>(Exit::numerical);
  } catch (const std::exception& e) {
    std::cerr << name_ << ": error: " << e.what() << "\n";
    return static_cast<int>(Exit::bad_input);
  }
  return interrupt_requested() ? static_cast<int>(Exit::interrupted) : 0;
}

}  // namespace gs::cli
