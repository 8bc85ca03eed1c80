// Runs a built gs-* binary as a user would, capturing exit code and stderr.
// The binaries are found in $GRANSEIS_BIN (set by `make test`), default bin/.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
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
