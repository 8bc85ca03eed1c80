#include "io/row_log.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace gs::io {
namespace {

constexpr char kMagic[8] = {'G', 'S', 'R', 'O', 'W', 'L', 'O', 'G'};
constexpr std::uint32_t kVersion = 1;
constexpr long kHeaderBytes = 64;

std::string why() { return std::strerror(errno); }

// Validates the header of an open log; returns the number of complete rows.
std::uint64_t check_header(std::FILE* f, const std::string& path, std::size_t columns) {
  unsigned char h[kHeaderBytes];
  if (std::fseek(f, 0, SEEK_SET) != 0 || std::fread(h, 1, kHeaderBytes, f) != kHeaderBytes ||
      std::memcmp(h, kMagic, 8) != 0) {
    throw InputError(path + ": not a granseis row log");
  }
  std::uint32_t version = 0, cols = 0;
  std::memcpy(&version, h + 8, 4);
  std::memcpy(&cols, h + 12, 4);
  if (version != kVersion) throw InputError(path + ": row log version " + std::to_string(version) + " unknown");
  if (cols != columns) {
    throw InputError(path + ": row log has " + std::to_string(cols) + " columns, expected " + std::to_string(columns));
  }
  if (std::fseek(f, 0, SEEK_END) != 0) throw InputError(path + ": cannot seek: " + why());
  const long size = std::ftell(f);
  return static_cast<std::uint64_t>(size - kHeaderBytes) / (columns * sizeof(double));
}

}  // namespace

RowLog::RowLog(std::string path, std::FILE* f, std::size_t columns, std::uint64_t rows)
    : path_(std::move(path)), file_(f), columns_(columns), rows_(rows) {
  buffer_.reserve(columns_ * 1024);
}

RowLog::RowLog(RowLog&& o) noexcept
    : path_(std::move(o.path_)), file_(o.file_), columns_(o.columns_), rows_(o.rows_), buffer_(std::move(o.buffer_)) {
  o.file_ = nullptr;
}

RowLog& RowLog::operator=(RowLog&& o) noexcept {
  if (this != &o) {
    if (file_) std::fclose(file_);
    path_ = std::move(o.path_);
    file_ = o.file_;
    columns_ = o.columns_;
    rows_ = o.rows_;
    buffer_ = std::move(o.buffer_);
    o.file_ = nullptr;
  }
  return *this;
}

RowLog::~RowLog() {
  if (file_) std::fclose(file_);  // unflushed rows are dropped: only flush() promises anything
}

RowLog RowLog::create(const std::string& path, std::size_t columns) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw IoError(path + ": cannot create row log: " + why());
  unsigned char h[kHeaderBytes] = {};
  std::memcpy(h, kMagic, 8);
  const auto cols = static_cast<std::uint32_t>(columns);
  std::memcpy(h + 8, &kVersion, 4);
  std::memcpy(h + 12, &cols, 4);
  if (std::fwrite(h, 1, kHeaderBytes, f) != kHeaderBytes || std::fflush(f) != 0 || ::fsync(fileno(f)) != 0) {
    std::fclose(f);
    throw IoError(path + ": cannot write row log header: " + why());
  }
  return RowLog(path, f, columns, 0);
}

RowLog RowLog::resume(const std::string& path, std::size_t columns, std::uint64_t keep_rows) {
  std::FILE* f = std::fopen(path.c_str(), "r+b");
  if (!f) throw InputError(path + ": cannot reopen row log: " + why());
  const std::uint64_t have = check_header(f, path, columns);
  if (have < keep_rows) {
    std::fclose(f);
    throw InputError(path + ": row log holds " + std::to_string(have) + " rows, the checkpoint needs " +
                     std::to_string(keep_rows));
  }
  const auto bytes = static_cast<off_t>(kHeaderBytes + keep_rows * columns * sizeof(double));
  if (::ftruncate(fileno(f), bytes) != 0 || std::fseek(f, 0, SEEK_END) != 0) {
    std::fclose(f);
    throw IoError(path + ": cannot truncate row log: " + why());
  }
  return RowLog(path, f, columns, keep_rows);
}

void RowLog::append(const double* row) {
  buffer_.insert(buffer_.end(), row, row + columns_);
  ++rows_;
  if (buffer_.size() >= columns_ * 1024) {
    if (std::fwrite(buffer_.data(), sizeof(double), buffer_.size(), file_) != buffer_.size()) {
      throw IoError(path_ + ": write failed: " + why());
    }
    buffer_.clear();
  }
}

void RowLog::flush() {
  if (!buffer_.empty() && std::fwrite(buffer_.data(), sizeof(double), buffer_.size(), file_) != buffer_.size()) {
    throw IoError(path_ + ": write failed: " + why());
  }
  buffer_.clear();
  if (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0) throw IoError(path_ + ": cannot sync: " + why());
}

std::uint64_t RowLog::count_rows(const std::string& path, std::size_t columns) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path + ": cannot open row log: " + why());
  const auto n = check_header(f, path, columns);
  std::fclose(f);
  return n;
}

std::vector<double> RowLog::read_row(const std::string& path, std::size_t columns, std::uint64_t index) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path + ": cannot open row log: " + why());
  std::vector<double> row(columns);
  const std::uint64_t total = check_header(f, path, columns);
  const bool ok = index < total &&
                  std::fseek(f, static_cast<long>(kHeaderBytes + index * columns * sizeof(double)), SEEK_SET) == 0 &&
                  std::fread(row.data(), sizeof(double), columns, f) == columns;
  std::fclose(f);
  if (!ok) throw InputError(path + ": row log has no row " + std::to_string(index) + " (" + std::to_string(total) + " rows)");
  return row;
}

void RowLog::read(const std::string& path, std::size_t columns, std::size_t block_rows,
                  const std::function<void(const double*, std::size_t)>& visit) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path + ": cannot open row log: " + why());
  const std::uint64_t total = check_header(f, path, columns);
  std::fseek(f, kHeaderBytes, SEEK_SET);
  std::vector<double> block(block_rows * columns);
  for (std::uint64_t done = 0; done < total;) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(block_rows, total - done));
    if (std::fread(block.data(), sizeof(double) * columns, n, f) != n) {
      std::fclose(f);
      throw InputError(path + ": row log ends early");
    }
    visit(block.data(), n);
    done += n;
  }
  std::fclose(f);
}

}  // namespace gs::io
