// Provenance: where a file came from, recorded in every granseis output.
//
// Group /provenance holds string attributes tool, granseis_version, command_line,
// started_utc, finished_utc, host, integer attribute seed (with has_seed = 1 when the tool
// is random), and string datasets config (the effective config, as TOML text) and inputs
// (one line per input file: "<sha256>  <path>", sha256sum's format, so
// `sha256sum -c` can check them).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/hdf5.hpp"

namespace gs::io {

struct InputRecord {
  std::string path;
  std::string sha256;
};

struct Provenance {
  std::string tool;
  std::string version;
  std::string command_line;
  std::string config_text;
  std::string started_utc;
  std::string host;
  bool has_seed = false;
  std::uint64_t seed = 0;
  std::vector<InputRecord> inputs;

  // Fills tool, version, command line (shell-quoted), host and start time.
  static Provenance begin(const std::string& tool, int argc, const char* const* argv);
  void add_input(const std::string& path);  // hashes the file's content now
  void set_seed(std::uint64_t s) { has_seed = true; seed = s; }
};

// Writes /provenance, stamping finished_utc with the current time.
void write_provenance(File& file, const Provenance& p);

std::string sha256_file(const std::string& path);  // hex digest; throws InputError
std::string utc_now();                             // ISO 8601, e.g. 2026-12-14T23:10:05Z
std::string granseis_version();                    // `git describe` at build time

}  // namespace gs::io
