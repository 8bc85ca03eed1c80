// An output that appears under its final name only once it is complete.
//
// Data go to "<path>.partial"; commit() closes the file, fsyncs it and renames it over
// <path>. A run that is killed leaves at most a *.partial file, which no Make rule and no
// granseis reader mistakes for a finished output. Destroying an uncommitted output removes
// the partial file (an exception unwound the tool), unless keep_partial() was called (a
// checkpointed run that may be resumed).
#pragma once

#include <string>

#include "io/hdf5.hpp"

namespace gs::io {

std::string partial_path(const std::string& final_path);

class AtomicOutput {
 public:
  explicit AtomicOutput(std::string final_path);
  // The same with an explicit temporary name (when <path>.partial is taken by something else,
  // e.g. gs-shear's row log).
  AtomicOutput(std::string final_path, const std::string& temp_path);
  // Re-opens an existing partial file for appending (resume).
  static AtomicOutput reopen(std::string final_path);
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  AtomicOutput(AtomicOutput&&) noexcept;
  ~AtomicOutput();

  File& file() { return file_; }
  const std::string& final_path() const { return final_path_; }
  void commit();
  void keep_partial() { keep_ = true; }

 private:
  AtomicOutput(std::string final_path, File f);
  std::string final_path_;
  std::string temp_path_;
  File file_;
  bool done_ = false;
  bool keep_ = false;
};

// Makes the parent directory of `path` (like mkdir -p); throws IoError naming it.
void make_parent_dirs(const std::string& path);

// fsync + rename of an already-closed file; throws IoError.
void durable_rename(const std::string& from, const std::string& to);

}  // namespace gs::io
