// Runs a built gs-* binary as a user would, capturing exit code and stderr.
// The binaries are found in $GRANSEIS_BIN (set by `make test`), default bin/.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../io/test_dir.hpp"

struct ToolResult {
  int exit_code = -1;
  std::string err;  // stderr
  std::string out;  // stdout
};

inline std::string tool_path(const std::string& tool) {
  const char* bin = std::getenv("GRANSEIS_BIN");
  return std::string(bin ? bin : "bin") + "/" + tool;
}

// `args` is appended verbatim to the command line (the caller quotes); `env` ("NAME=value ")
// is prefixed to it.
inline ToolResult run_tool_env(const std::string& env, const std::string& tool, const std::string& args,
                               const std::string& scratch) {
  const std::string out = scratch + "/.stdout", err = scratch + "/.stderr";
  const std::string cmd = env + tool_path(tool) + " " + args + " >" + out + " 2>" + err + " </dev/null";
  const int status = std::system(cmd.c_str());
  ToolResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::stringstream e, o;
  e << std::ifstream(err).rdbuf();
  o << std::ifstream(out).rdbuf();
  r.err = e.str();
  r.out = o.str();
  return r;
}

inline ToolResult run_tool(const std::string& tool, const std::string& args, const std::string& scratch) {
  return run_tool_env("", tool, args, scratch);
}

// A diagnostic is one line naming the tool: "gs-x: error: ...\n".
inline bool is_one_line_error(const ToolResult& r, const std::string& tool) {
  return r.err.rfind(tool + ": error: ", 0) == 0 && r.err.find('\n') == r.err.size() - 1;
}

// The tools tests' small bed: 40 grains packed with `seed` in a 6 cm box and relaxed under a
// 3 cm slider into `relaxed` (the packing goes beside it, as relaxed + ".pack.h5"). Returns
// the first failing tool's result, else gs-relax's.
inline ToolResult make_small_bed(const std::string& relaxed, const std::string& scratch, int seed = 3) {
  const std::string packed = relaxed + ".pack.h5";
  ToolResult r = run_tool("gs-pack", "-q --grains 40 --length 0.06 --fill-fraction 0.8 --seed " + std::to_string(seed) +
                                         " -o " + packed, scratch);
  if (r.exit_code != 0) return r;
  return run_tool("gs-relax", "-q --slider-length 0.03 --threads 1 -i " + packed + " -o " + relaxed, scratch);
}

// The CI bed of configs/ci/ (tests run from the repository root), packed into scratch/bed.h5
// and relaxed into scratch/relaxed.h5.
inline ToolResult make_ci_bed(const std::string& scratch) {
  const std::string c = "configs/ci/";
  const std::string bed = (std::filesystem::path(scratch) / "bed.h5").string();
  const std::string relaxed = (std::filesystem::path(scratch) / "relaxed.h5").string();
  ToolResult r = run_tool("gs-pack", "-q --config " + c + "pack.toml -o " + bed, scratch);
  if (r.exit_code != 0) return r;
  return run_tool("gs-relax", "-q --config " + c + "relax.toml -i " + bed + " -o " + relaxed, scratch);
}
