// libFuzzer harness: the flag parser and TOML config reader every tool runs in
// (gs::cli::Tool over CLI11), fed a fuzzed config file and a fuzzed argv.
//
// Input layout: byte 0 picks which tool's option set is registered (the option set of
// gs-events, gs-shuffle, gs-synth or gs-spectrum, copied from tools/ — a tool is a main()
// and cannot be linked); the rest is split at the first "\n%%\n" into argv tokens (one per
// line) and the text of a config file that is always passed as the last "--config FILE".
//
// Promise checked: Tool::run returns (no crash, no escaped exception, no hang), with an exit
// code of the documented table, and every failure is exactly one line on stderr,
// "gs-<tool>: error: ...". The body does only the tool's cheap cross-flag checks; no I/O.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/tool.hpp"
#include "core/error.hpp"

namespace {

struct Options {
  std::vector<std::string> inputs;
  std::string in, out, table, model = "independent", rest = "exponential", mode = "welch",
                           column = "force";
  double threshold = 1e-6, beta = 2, s_min = 1, s_max = 1e300, t0 = 0, gamma = 1, sigma = 0,
         rest_mean = 1, band_lo = 1, band_hi = 10, etas_K = 0.5;
  std::size_t chunk = 1 << 20, count = 100, replicas = 1, events = 100, segment = 4096,
              bins = 10;
  std::uint64_t seed = 1;
};

// The option sets of the real tools (tools/gs-*.cpp), registered on `tool`; returns the
// body's cross-flag checks.
void register_options(int which, gs::cli::Tool& tool, Options& o) {
  auto& app = tool.app();
  switch (which) {
    case 0:  // gs-events
      app.add_option("-i,--in", o.inputs, "series")->required();
      tool.add_output(o.out, "catalog");
      app.add_option("--threshold", o.threshold, "W")->check(gs::cli::positive())->capture_default_str();
      app.add_option("--chunk", o.chunk, "samples")->check(CLI::Range(1ul, 1ul << 30))->capture_default_str();
      break;
    case 1:  // gs-shuffle
      tool.add_input(o.in, "catalog");
      tool.add_output(o.out, "shuffles");
      tool.add_seed(o.seed);
      app.add_option("-k,--count", o.count, "K")->check(CLI::Range(1ul, 100000ul))->capture_default_str();
      break;
    case 2:  // gs-synth
      tool.add_output(o.out, "catalog");
      tool.add_seed(o.seed);
      app.add_option("--model", o.model, "")->check(CLI::IsMember({"independent", "etas"}))->capture_default_str();
      app.add_option("--replicas", o.replicas, "")->check(CLI::Range(1ul, 10000ul))->capture_default_str();
      app.add_option("--beta", o.beta, "")->check(gs::cli::finite_range(1.0001, 10))->capture_default_str();
      app.add_option("--s-min", o.s_min, "")->check(gs::cli::positive())->capture_default_str();
      app.add_option("--s-max", o.s_max, "")->capture_default_str();
      app.add_option("--t0", o.t0, "")->check(gs::cli::finite_range(0, 1e9))->capture_default_str();
      app.add_option("--gamma", o.gamma, "")->check(gs::cli::positive())->capture_default_str();
      app.add_option("--duration-scatter", o.sigma, "")->check(gs::cli::finite_range(0, 10))->capture_default_str();
      app.add_option("--events", o.events, "")->check(CLI::Range(1ul, 100000000ul))->capture_default_str();
      app.add_option("--rest", o.rest, "")->check(CLI::IsMember({"exponential", "pareto"}))->capture_default_str();
      app.add_option("--rest-mean", o.rest_mean, "")->check(gs::cli::positive())->capture_default_str();
      app.add_option("--K", o.etas_K, "")->check(gs::cli::finite_range(0, 1e6))->capture_default_str();
      break;
    default:  // gs-spectrum
      tool.add_input(o.in, "series");
      tool.add_output(o.out, "spectrum");
      app.add_option("--table", o.table, "");
      app.add_option("--column", o.column, "")->capture_default_str();
      app.add_option("--mode", o.mode, "")->check(CLI::IsMember({"welch", "full"}))->capture_default_str();
      app.add_option("--segment", o.segment, "")->check(CLI::Range(16ul, 1ul << 30))->capture_default_str();
      app.add_option("--band-lo", o.band_lo, "")->check(gs::cli::positive())->capture_default_str();
      app.add_option("--band-hi", o.band_hi, "")->check(gs::cli::positive())->capture_default_str();
      app.add_option("--bins-per-decade", o.bins, "")->check(CLI::Range(1ul, 1000ul))->capture_default_str();
      break;
  }
}

void body(int which, const Options& o) {
  if (which == 2 && !(o.s_max > o.s_min)) throw gs::UsageError("--s-max must exceed --s-min");
  if (which == 3 && o.band_hi <= o.band_lo) throw gs::UsageError("--band-hi must exceed --band-lo");
}

const char* const kNames[] = {"gs-events", "gs-shuffle", "gs-synth", "gs-spectrum"};

std::string config_path() {
  static const std::string p = "/tmp/gs-fuzz-config-" + std::to_string(::getpid()) + ".toml";
  return p;
}

[[noreturn]] void finding(const std::string& what, const std::string& err) {
  std::fprintf(stderr, "FINDING: %s\n--- stderr of the tool ---\n%s\n---\n", what.c_str(), err.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int which = data[0] % 4;
  const std::string rest(reinterpret_cast<const char*>(data + 1), size - 1);
  const auto sep = rest.find("\n%%\n");
  const std::string args = rest.substr(0, sep);
  const std::string config = sep == std::string::npos ? std::string() : rest.substr(sep + 4);
  {
    std::FILE* f = std::fopen(config_path().c_str(), "wb");
    if (!f) std::abort();
    std::fwrite(config.data(), 1, config.size(), f);
    std::fclose(f);
  }
  std::vector<std::string> tokens{kNames[which]};
  std::size_t pos = 0;
  while (pos <= args.size() && !args.empty()) {
    const auto nl = args.find('\n', pos);
    tokens.push_back(args.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos));
    if (nl == std::string::npos) break;
    pos = nl + 1;
  }
  // A token naming another config file would make the harness read the machine's files.
  for (std::size_t i = 0; i + 1 < tokens.size(); ++i)
    if (tokens[i].find("config") != std::string::npos) tokens[i + 1] = config_path();
  tokens.push_back("--config");
  tokens.push_back(config_path());
  std::vector<const char*> argv;
  for (const auto& t : tokens) argv.push_back(t.c_str());

  std::ostringstream err, out;
  auto* old_err = std::cerr.rdbuf(err.rdbuf());
  auto* old_out = std::cout.rdbuf(out.rdbuf());
  int rc = -1;
  {
    gs::cli::Tool tool(kNames[which], "fuzzed");
    Options o;
    register_options(which, tool, o);
    try {
      rc = tool.run(static_cast<int>(argv.size()), argv.data(), [&] { body(which, o); });
    } catch (const std::exception& e) {
      std::cerr.rdbuf(old_err);
      finding(std::string("exception escaped Tool::run: ") + e.what(), err.str());
    }
  }
  std::cerr.rdbuf(old_err);
  std::cout.rdbuf(old_out);

  const std::string e = err.str();
  if (rc != 0 && rc != 1) finding("exit code " + std::to_string(rc) + " for a pure flag/config problem", e);
  if (rc == 0 && !e.empty()) finding("success with a diagnostic", e);
  if (rc != 0) {
    const std::string prefix = std::string(kNames[which]) + ": error: ";
    if (e.rfind(prefix, 0) != 0) finding("diagnostic does not start with '" + prefix + "'", e);
    if (e.find('\n') != e.size() - 1) finding("diagnostic is not exactly one line", e);
  }
  return 0;
}
