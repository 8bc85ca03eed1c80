// Typed, unit-carrying HDF5 access on top of the HDF5 C API.
//
// Contract
// - Every dataset written through this layer carries a string attribute "unit" (SI, "1" for
//   dimensionless, "" is refused). Every numeric attribute `name` on a group carries a sibling
//   string attribute "name.unit".
// - Every failure throws gs::InputError (reading) or gs::IoError (writing) with a one-line
//   message "FILE: /path/to/dataset: what went wrong"; HDF5's own error stack printing is
//   switched off so the user sees exactly one line.
// - Reading checks rank, shape and type class; a float dataset is never read as integer or
//   the reverse.
// - Appendable datasets (time series) are chunked, deflate-compressed and extendible along
//   their first axis; File::flush() pushes finished chunks to disk so a crash loses at most
//   the rows not yet flushed.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace gs::io {

// Owns one HDF5 identifier and closes it with the right H5?close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle();
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
};

enum class Mode { read, write };

class File {
 public:
  // Read: the file must exist and be HDF5. Write: creates (truncates) `path`.
  static File open(const std::string& path, Mode mode);
  const std::string& path() const { return path_; }
  hid_t id() const { return file_.get(); }
  Mode mode() const { return mode_; }
  void flush();
  void close();  // explicit close so write errors surface as exceptions, not in a destructor
  void close_quietly() noexcept;  // for unwinding: drop the handle, ignore errors
  // Wraps an already-open HDF5 file id opened read-write (resume of a partial output).
  static File adopt(const std::string& path, Handle h) { return File(path, Mode::write, std::move(h)); }
  File(File&&) = default;
  File& operator=(File&&) = default;

  bool exists(const std::string& object) const;  // group or dataset, any depth
  void create_group(const std::string& group);   // creates parents as needed
  bool is_dataset(const std::string& object) const;
  // Names of the attributes of an object, sorted.
  std::vector<std::string> attrs(const std::string& object) const;

  // Datasets. Shapes are row-major; 1-D vectors have shape {n}.
  void write(const std::string& name, const std::vector<double>& v, const std::string& unit);
  void write(const std::string& name, const std::vector<std::int32_t>& v, const std::string& unit);
  void write(const std::string& name, const std::vector<std::int64_t>& v, const std::string& unit);
  void write(const std::string& name, const std::vector<std::uint8_t>& v, const std::string& unit);
  // 2-D: `rows` x `cols`, row-major in v.
  void write_matrix(const std::string& name, const std::vector<double>& v, std::size_t rows,
                    std::size_t cols, const std::string& unit);
  void write_matrix(const std::string& name, const std::vector<std::int64_t>& v,
                    std::size_t rows, std::size_t cols, const std::string& unit);
  void write_string(const std::string& name, const std::string& text);  // unit-less text
  // A rows x cols float dataset filled one row at a time (an ensemble written member by
  // member): create_matrix, then write_matrix_row for each row; same layout as write_matrix.
  void create_matrix(const std::string& name, std::size_t rows, std::size_t cols, const std::string& unit);
  void write_matrix_row(const std::string& name, std::size_t row, const std::vector<double>& v);

  // expected_size < 0: any length.
  std::vector<double> read_doubles(const std::string& name, long long expected_size = -1) const;
  std::vector<std::int32_t> read_int32(const std::string& name, long long expected_size = -1) const;
  std::vector<std::int64_t> read_int64(const std::string& name, long long expected_size = -1) const;
  std::vector<std::uint8_t> read_uint8(const std::string& name, long long expected_size = -1) const;
  // Requires rank 2 with `cols` columns (cols < 0: any); returns rows via out-parameter.
  std::vector<double> read_matrix(const std::string& name, long long cols, std::size_t* rows) const;
  std::vector<std::int64_t> read_matrix_int64(const std::string& name, long long cols,
                                              std::size_t* rows) const;
  // Row `row` of a rank-2 float dataset (a hyperslab read: only that row is loaded).
  std::vector<double> read_matrix_row(const std::string& name, std::size_t row) const;
  std::string read_string(const std::string& name) const;
  std::vector<std::size_t> shape(const std::string& name) const;
  std::string unit(const std::string& dataset) const;

  // Attributes on a group or dataset `object` ("/" for the root); setting one on a missing
  // object creates it as a group.
  void set_attr(const std::string& object, const std::string& attr, double value,
                const std::string& unit);
  void set_attr(const std::string& object, const std::string& attr, std::int64_t value,
                const std::string& unit);
  void set_attr(const std::string& object, const std::string& attr, const std::string& value);
  bool has_attr(const std::string& object, const std::string& attr) const;
  double attr_double(const std::string& object, const std::string& attr) const;
  std::int64_t attr_int(const std::string& object, const std::string& attr) const;
  std::string attr_string(const std::string& object, const std::string& attr) const;
  // The unit stored with a numeric attribute (its "attr.unit" sibling).
  std::string attr_unit(const std::string& object, const std::string& attr) const;

  // Names of the direct members of a group, sorted.
  std::vector<std::string> list(const std::string& group) const;

 private:
  File(std::string path, Mode mode, Handle h) : path_(std::move(path)), mode_(mode), file_(std::move(h)) {}
  [[noreturn]] void fail(const std::string& object, const std::string& what) const;
  Handle open_dataset(const std::string& name) const;
  Handle open_object(const std::string& object) const;
  Handle open_single_attr(const std::string& object, const std::string& attr) const;
  void ensure_parent(const std::string& name);
  void write_raw(const std::string& name, hid_t mem_type, hid_t file_type, const void* data,
                 const std::vector<hsize_t>& dims, const std::string& unit);
  void read_raw(const std::string& name, hid_t mem_type, H5T_class_t want, void* out) const;
  std::vector<hsize_t> checked_dims(const std::string& name, int rank, long long last) const;
  // Refuses a shape the file cannot hold data for (before a reader allocates for it).
  void check_stored(const std::string& name, hid_t dset, const std::vector<hsize_t>& dims) const;

  std::string path_;
  Mode mode_ = Mode::read;
  Handle file_;
  friend class AppendableTable;
  friend class ColumnReader;
};

// Rows of doubles appended to a set of 1-D extendible datasets of one group (a time series:
// one dataset per column, all of one length). Rows are buffered and written one chunk at a
// time; flush() writes a partial chunk too.
class AppendableTable {
 public:
  struct Column {
    std::string name;
    std::string unit;
  };
  // Creates group/<column> datasets; chunk_rows rows per HDF5 chunk, gzip level `deflate`.
  AppendableTable(File& file, const std::string& group, std::vector<Column> columns,
                  std::size_t chunk_rows = 4096, int deflate = 4);
  // Re-opens existing datasets for appending (resume); their lengths must agree.
  static AppendableTable reopen(File& file, const std::string& group,
                                std::vector<Column> columns, std::size_t chunk_rows = 4096);
  AppendableTable(AppendableTable&&) = default;
  ~AppendableTable() = default;

  void append(const double* row);  // one value per column, in column order
  void flush();                    // write buffered rows to the file (does not H5Fflush)
  // Truncate to `rows` rows (used by resume to drop rows written after the checkpoint).
  void truncate(std::size_t rows);
  std::size_t rows() const { return written_ + buffered_; }

 private:
  AppendableTable(File& file, std::string group, std::vector<Column> columns, std::size_t chunk_rows,
                  std::size_t written);
  File* file_;
  std::string group_;
  std::vector<Column> columns_;
  std::size_t chunk_rows_;
  std::size_t written_ = 0;
  std::size_t buffered_ = 0;
  std::vector<std::vector<double>> buffer_;  // per column
};

// Reads a column of an appendable table chunk by chunk without loading it whole.
class ColumnReader {
 public:
  ColumnReader(const File& file, const std::string& dataset);
  std::size_t size() const { return size_; }
  // Reads up to n values from `offset` into out (resized); returns the number read.
  std::size_t read(std::size_t offset, std::size_t n, std::vector<double>& out) const;

 private:
  const File* file_;
  std::string name_;
  Handle dset_;
  std::size_t size_ = 0;
};

}  // namespace gs::io
