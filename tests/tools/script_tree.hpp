// For the tests of the pipelines' scripts (results-collect.sh, threshold_study.py, ...) on a
// made-up tree in a scratch directory: the scripts copied in from the repository, run there
// with the built tools, and their outputs read back.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

#include "run_tool.hpp"

namespace script_tree {

inline std::string slurp(const std::string& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

// The absolute folder of the built gs-* tools (the scripts' --bin / BIN).
inline std::string bin() {
  return std::filesystem::absolute(std::filesystem::path(tool_path("gs-events")).parent_path()).string();
}

// Repository files (paths relative to its root, the tests' working directory) into `dir`.
inline void copy_in(const std::string& dir, std::initializer_list<const char*> files) {
  for (const char* f : files) {
    const auto to = std::filesystem::path(dir) / f;
    std::filesystem::create_directories(to.parent_path());
    std::filesystem::copy_file(f, to, std::filesystem::copy_options::overwrite_existing);
  }
}

// `command` run by the shell in `dir`; its stdout and stderr kept in dir/.out and dir/.err.
inline ToolResult run_in(const std::string& dir, const std::string& command) {
  const std::string cmd = "cd " + dir + " && " + command + " >" + dir + "/.out 2>" + dir + "/.err </dev/null";
  const int status = std::system(cmd.c_str());
  ToolResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(dir + "/.out");
  r.err = slurp(dir + "/.err");
  return r;
}

}  // namespace script_tree
