#include "io/atomic_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"

namespace gs::io {

std::string partial_path(const std::string& final_path) { return final_path + ".partial"; }

void make_parent_dirs(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) throw IoError(parent.string() + ": cannot create directory: " + ec.message());
}

void durable_rename(const std::string& from, const std::string& to) {
  const int fd = ::open(from.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw IoError(from + ": cannot sync to disk: " + why);
  }
  ::close(fd);
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    throw IoError(to + ": cannot rename finished output into place: " + std::strerror(errno));
  }
}

static File create_temp(const std::string& final_path, const std::string& temp_path) {
  make_parent_dirs(final_path);
  try {
    return File::open(temp_path, Mode::write);
  } catch (const IoError&) {
    // H5Fcreate can fail after open(2) created the file (no space left for the superblock);
    // no AtomicOutput exists yet to clean up, so do it here.
    std::remove(temp_path.c_str());
    throw;
  }
}

AtomicOutput::AtomicOutput(std::string final_path, File f)
    : final_path_(std::move(final_path)), temp_path_(f.path()), file_(std::move(f)) {}

AtomicOutput::AtomicOutput(std::string final_path)
    : AtomicOutput(final_path, create_temp(final_path, partial_path(final_path))) {}

AtomicOutput::AtomicOutput(std::string final_path, const std::string& temp_path)
    : AtomicOutput(final_path, create_temp(final_path, temp_path)) {}

AtomicOutput AtomicOutput::reopen(std::string final_path) {
  const std::string partial = partial_path(final_path);
  if (H5Fis_hdf5(partial.c_str()) <= 0) {
    throw InputError(partial + ": no resumable partial output here");
  }
  Handle h(H5Fopen(partial.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
  if (!h.valid()) throw InputError(partial + ": cannot reopen partial output for appending");
  return AtomicOutput(std::move(final_path), File::adopt(partial, std::move(h)));
}

AtomicOutput::AtomicOutput(AtomicOutput&& o) noexcept
    : final_path_(std::move(o.final_path_)),
      temp_path_(std::move(o.temp_path_)),
      file_(std::move(o.file_)),
      done_(o.done_),
      keep_(o.keep_) {
  o.done_ = true;
}

AtomicOutput::~AtomicOutput() {
  if (done_) return;
  file_.close_quietly();
  if (!keep_) std::remove(temp_path_.c_str());
}

void AtomicOutput::commit() {
  file_.close();
  durable_rename(temp_path_, final_path_);
  done_ = true;
}

}  // namespace gs::io
