// An append-only log of fixed-width rows of float64: the crash-safe store of a running
// time series.
//
// Why not append to the HDF5 file directly: HDF5 (1.10, no SWMR) rewrites metadata in place,
// and a SIGKILL in the middle of that leaves a file no library call can open or truncate, so a
// killed run could not be resumed (seen: "cannot truncate dataset" after kill -9). A plain
// append-only file has no metadata to corrupt: a kill can only cut the last row short, and
// resuming truncates the log to the row count its checkpoint recorded, which every row up to
// the checkpoint survived (flush() fsyncs before a checkpoint is written).
//
// Format: a 64-byte header — magic "GSROWLOG", uint32 version = 1, uint32 columns, then zero
// padding — followed by rows of `columns` little-endian IEEE-754 doubles. The log is an
// intermediate file of a running tool (<out>.rows); the finished output is HDF5.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace gs::io {

class RowLog {
 public:
  // Creates (truncates) a log of `columns` columns.
  static RowLog create(const std::string& path, std::size_t columns);
  // Opens an existing log for appending after truncating it to `keep_rows` rows; throws
  // InputError if it has fewer complete rows, another column count, or is not a row log.
  static RowLog resume(const std::string& path, std::size_t columns, std::uint64_t keep_rows);
  RowLog(RowLog&& o) noexcept;
  RowLog& operator=(RowLog&& o) noexcept;
  RowLog(const RowLog&) = delete;
  RowLog& operator=(const RowLog&) = delete;
  ~RowLog();

  void append(const double* row);  // buffered
  void flush();                    // write the buffer and fsync; throws IoError
  std::uint64_t rows() const { return rows_; }
  const std::string& path() const { return path_; }

  // Calls visit(rows, n) with consecutive blocks of at most `block_rows` complete rows
  // (row-major, `columns` doubles each). A cut-short last row is ignored.
  static void read(const std::string& path, std::size_t columns, std::size_t block_rows,
                   const std::function<void(const double*, std::size_t)>& visit);
  static std::uint64_t count_rows(const std::string& path, std::size_t columns);
  // Row `index` (InputError if the log has no such complete row).
  static std::vector<double> read_row(const std::string& path, std::size_t columns, std::uint64_t index);

 private:
  RowLog(std::string path, std::FILE* f, std::size_t columns, std::uint64_t rows);
  std::string path_;
  std::FILE* file_ = nullptr;
  std::size_t columns_ = 0;
  std::uint64_t rows_ = 0;
  std::vector<double> buffer_;
};

}  // namespace gs::io
