#include "cli/paths.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"

namespace gs::cli {

namespace fs = std::filesystem;

std::string resolved_path(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  if (ec) return path;
  const fs::path c = fs::weakly_canonical(p, ec);
  return (ec ? p.lexically_normal() : c).string();
}

namespace {

bool skipped(const PathUse& u) { return u.path.empty() || u.path == "-"; }
bool writes(const PathUse& u) { return u.role != PathRole::input; }

std::string describe(const PathUse& u) { return u.flag + " " + u.path; }

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec) && !ec;
}

// The directory a write into `dir` would create files in: `dir` itself if it exists, else its
// nearest existing ancestor (the tool makes the rest, like mkdir -p).
fs::path existing_dir(fs::path dir) {
  std::error_code ec;
  if (dir.empty()) dir = ".";
  while (!fs::exists(dir, ec)) {
    if (!dir.has_parent_path() || dir.parent_path() == dir) break;
    dir = dir.parent_path();
  }
  return dir;
}

void probe_writable(const fs::path& dir, const PathUse& u) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw IoError(dir.string() + ": not a directory (for " + describe(u) + ")");
  const std::string probe = (dir / (".gs-write-probe." + std::to_string(::getpid()))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) {
    const std::string why = std::strerror(errno);
    throw IoError(dir.string() + ": cannot write here (" + describe(u) + "): " + why);
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

void check_writable(const PathUse& u) {
  std::error_code ec;
  if (u.role == PathRole::output_dir) {
    probe_writable(existing_dir(fs::absolute(u.path, ec)), u);
    return;
  }
  if (fs::is_directory(u.path, ec)) throw IoError(u.path + ": is a directory (" + u.flag + " names a file to write)");
  probe_writable(existing_dir(fs::absolute(u.path, ec).parent_path()), u);
}

}  // namespace

void check_paths(const std::vector<PathUse>& uses) {
  std::vector<std::string> key(uses.size());
  for (std::size_t i = 0; i < uses.size(); ++i)
    if (!skipped(uses[i])) key[i] = resolved_path(uses[i].path);
  for (std::size_t i = 0; i < uses.size(); ++i) {
    if (skipped(uses[i]) || !writes(uses[i]) || uses[i].role == PathRole::output_dir) continue;
    for (std::size_t j = 0; j < uses.size(); ++j) {
      if (j == i || skipped(uses[j]) || uses[j].role == PathRole::output_dir) continue;
      const bool clash = key[i] == key[j] || key[i] + ".partial" == key[j] || same_file(uses[i].path, uses[j].path);
      if (!clash) continue;
      if (!writes(uses[j])) {
        throw UsageError(describe(uses[i]) + " is the input " + describe(uses[j]) +
                         ": an output must not overwrite an input");
      }
      if (key[i] != key[j] && !same_file(uses[i].path, uses[j].path)) {
        throw UsageError(describe(uses[j]) + " is the name " + describe(uses[i]) +
                         " is written under until complete: each output needs its own path");
      }
      if (j < i) {
        throw UsageError(describe(uses[i]) + " and " + describe(uses[j]) +
                         " are the same file: each output needs its own path");
      }
    }
  }
  for (const auto& u : uses)
    if (!skipped(u) && writes(u)) check_writable(u);
}

}  // namespace gs::cli
