// Provenance: where a file came from, recorded in every granseis output.
//
// Group /provenance holds string attributes tool, granseis_version, binary_sha256 (of the
// executable; the version is that of the code it was built from: scripts/code-version.sh),
// command_line, started_utc, finished_utc, host, integer attribute seed (with has_seed = 1 when the tool
// is random), and string datasets config (the effective config, as TOML text) and inputs
// (one line per input file: "<sha256>  <path>", sha256sum's format, so
// `sha256sum -c` can check them). A run continued from a checkpoint keeps the provenance of
// the run it continues (its command line, config, inputs, seed, start) and adds string
// attribute resumed: one line "<utc>  <command line>" per --resume that continued it.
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
  std::string binary_sha256;  // of /proc/self/exe; empty where it cannot be read
  bool has_seed = false;
  std::uint64_t seed = 0;
  std::vector<InputRecord> inputs;
  std::vector<std::string> resumed;  // "<utc>  <command line>" of each resume

  // The provenance a resumed run writes: `recorded` (the checkpoint's), with `now`'s
  // command line appended to resumed and now's tool version.
  static Provenance continued(const Provenance& recorded, const Provenance& now);

  // Fills tool, version, command line (shell-quoted), host and start time.
  static Provenance begin(const std::string& tool, int argc, const char* const* argv);
  void add_input(const std::string& path);  // hashes the file's content now
  void set_seed(std::uint64_t s) { has_seed = true; seed = s; }
};

// Writes /provenance, stamping finished_utc with the current time.
void write_provenance(File& file, const Provenance& p);
// Reads /provenance back (InputError naming the file when it is missing or malformed).
Provenance read_provenance(const File& file);

std::string sha256_file(const std::string& path);  // hex digest; throws InputError
std::string utc_now();                             // ISO 8601, e.g. 2026-12-14T23:10:05Z
std::string granseis_version();                    // scripts/code-version.sh at build time

}  // namespace gs::io
