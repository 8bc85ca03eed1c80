#include "io/hdf5.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <sstream>

#include "core/error.hpp"

namespace gs::io {
namespace {

// HDF5 prints its error stack to stderr by default; granseis reports one line of its own.
// And no atexit clean-up: a file whose close failed (disk full) stays registered, and
// libhdf5 1.10's exit-time H5F__close_cb then segfaults on it, turning "exit 4 with one
// line" into a SIGSEGV. Every file we keep is closed explicitly (File::close, commit); one
// still open at exit is a failed partial output that is being discarded anyway.
struct SilenceHdf5 {
  SilenceHdf5() {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
};
const SilenceHdf5 silence_hdf5_once;

std::string parent_of(const std::string& name) {
  const auto slash = name.find_last_of('/');
  if (slash == std::string::npos || slash == 0) return "/";
  return name.substr(0, slash);
}

const char* class_name(H5T_class_t c) {
  switch (c) {
    case H5T_INTEGER: return "integer";
    case H5T_FLOAT: return "float";
    case H5T_STRING: return "string";
    default: return "other";
  }
}

std::string shape_text(const std::vector<hsize_t>& dims) {
  std::string s = "(";
  for (std::size_t i = 0; i < dims.size(); ++i) s += (i ? "," : "") + std::to_string(dims[i]);
  return s + ")";
}

// The single-value readers hand HDF5 a buffer for one element; a corrupt or foreign object
// holding more would make HDF5 write past it.
bool holds_one_value(hid_t space) {
  return space >= 0 && H5Sget_simple_extent_npoints(space) == 1;
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    this->~Handle();
    id_ = o.id_;
    o.id_ = -1;
  }
  return *this;
}

Handle::~Handle() {
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
    case H5I_FILE: H5Fclose(id_); break;
    case H5I_GROUP: H5Gclose(id_); break;
    case H5I_DATASET: H5Dclose(id_); break;
    case H5I_DATASPACE: H5Sclose(id_); break;
    case H5I_DATATYPE: H5Tclose(id_); break;
    case H5I_ATTR: H5Aclose(id_); break;
    case H5I_GENPROP_LST: H5Pclose(id_); break;
    default: break;
  }
  id_ = -1;
}

File File::open(const std::string& path, Mode mode) {
  if (mode == Mode::read) {
    if (::access(path.c_str(), F_OK) != 0) throw InputError(path + ": no such file");
    if (H5Fis_hdf5(path.c_str()) <= 0) {
      throw InputError(path + ": not an HDF5 file (missing, unreadable or truncated)");
    }
    Handle h(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    if (!h.valid()) throw InputError(path + ": cannot open HDF5 file for reading");
    return File(path, mode, std::move(h));
  }
  errno = 0;
  Handle h(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (!h.valid()) {
    // errno is open(2)'s reason (read-only file system, permission denied, ...), if any.
    throw IoError(path + ": cannot create HDF5 file" + (errno ? std::string(": ") + std::strerror(errno) : ""));
  }
  return File(path, mode, std::move(h));
}

void File::fail(const std::string& object, const std::string& what) const {
  const std::string msg = path_ + ": " + object + ": " + what;
  if (mode_ == Mode::read) throw InputError(msg);
  throw IoError(msg);
}

void File::flush() {
  if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) fail("/", "flush failed (disk full?)");
}

void File::close() {
  if (!file_.valid()) return;
  if (mode_ == Mode::write) flush();
  file_ = Handle();
}

void File::close_quietly() noexcept { file_ = Handle(); }

bool File::exists(const std::string& object) const {
  if (object == "/") return true;
  // H5Lexists fails on missing intermediate groups, so walk the path.
  std::size_t pos = 1;
  while (true) {
    const auto next = object.find('/', pos);
    const std::string prefix = object.substr(0, next);
    if (H5Lexists(file_.get(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) return true;
    pos = next + 1;
  }
}

bool File::is_dataset(const std::string& object) const {
  if (!exists(object)) return false;
  H5O_info_t info;
  if (H5Oget_info_by_name(file_.get(), object.c_str(), &info, H5P_DEFAULT) < 0) return false;
  return info.type == H5O_TYPE_DATASET;
}

std::vector<std::string> File::attrs(const std::string& object) const {
  Handle o = open_object(object);
  H5O_info_t info;
  if (H5Oget_info(o.get(), &info) < 0) fail(object, "cannot list attributes");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.num_attrs; ++i) {
    Handle a(H5Aopen_by_idx(o.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, H5P_DEFAULT, H5P_DEFAULT));
    const ssize_t n = a.valid() ? H5Aget_name(a.get(), 0, nullptr) : -1;
    if (n < 0) fail(object, "cannot read the name of attribute " + std::to_string(i) + " (corrupt file?)");
    std::string s(static_cast<std::size_t>(n), '\0');
    H5Aget_name(a.get(), s.size() + 1, s.data());
    names.push_back(s);
  }
  std::sort(names.begin(), names.end());
  return names;
}

void File::create_group(const std::string& group) {
  if (exists(group)) return;
  ensure_parent(group);
  Handle g(H5Gcreate2(file_.get(), group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!g.valid()) fail(group, "cannot create group");
}

void File::ensure_parent(const std::string& name) {
  const std::string parent = parent_of(name);
  if (parent != "/") create_group(parent);
}

void File::write_raw(const std::string& name, hid_t mem_type, hid_t file_type, const void* data,
                     const std::vector<hsize_t>& dims, const std::string& unit) {
  if (unit.empty()) fail(name, "refusing to write a dataset without a unit (use \"1\")");
  ensure_parent(name);
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  Handle dset(H5Dcreate2(file_.get(), name.c_str(), file_type, space.get(), H5P_DEFAULT,
                         H5P_DEFAULT, H5P_DEFAULT));
  if (!dset.valid()) fail(name, "cannot create dataset (exists already?)");
  bool empty = false;
  for (auto d : dims) empty = empty || d == 0;
  if (!empty && H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    fail(name, "write failed (disk full?)");
  }
  set_attr(name, "unit", unit);
}

void File::write(const std::string& name, const std::vector<double>& v, const std::string& unit) {
  write_raw(name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, v.data(), {v.size()}, unit);
}
void File::write(const std::string& name, const std::vector<std::int32_t>& v,
                 const std::string& unit) {
  write_raw(name, H5T_NATIVE_INT32, H5T_STD_I32LE, v.data(), {v.size()}, unit);
}
void File::write(const std::string& name, const std::vector<std::int64_t>& v,
                 const std::string& unit) {
  write_raw(name, H5T_NATIVE_INT64, H5T_STD_I64LE, v.data(), {v.size()}, unit);
}
void File::write(const std::string& name, const std::vector<std::uint8_t>& v,
                 const std::string& unit) {
  write_raw(name, H5T_NATIVE_UINT8, H5T_STD_U8LE, v.data(), {v.size()}, unit);
}
void File::write_matrix(const std::string& name, const std::vector<double>& v, std::size_t rows,
                        std::size_t cols, const std::string& unit) {
  if (v.size() != rows * cols) fail(name, "matrix data does not match its shape");
  write_raw(name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, v.data(), {rows, cols}, unit);
}
void File::write_matrix(const std::string& name, const std::vector<std::int64_t>& v,
                        std::size_t rows, std::size_t cols, const std::string& unit) {
  if (v.size() != rows * cols) fail(name, "matrix data does not match its shape");
  write_raw(name, H5T_NATIVE_INT64, H5T_STD_I64LE, v.data(), {rows, cols}, unit);
}

void File::create_matrix(const std::string& name, std::size_t rows, std::size_t cols,
                         const std::string& unit) {
  if (unit.empty()) fail(name, "refusing to write a dataset without a unit (use \"1\")");
  ensure_parent(name);
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(2, dims, nullptr));
  Handle dset(H5Dcreate2(file_.get(), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                         H5P_DEFAULT, H5P_DEFAULT));
  if (!dset.valid()) fail(name, "cannot create dataset (exists already?)");
  set_attr(name, "unit", unit);
}

void File::write_matrix_row(const std::string& name, std::size_t row, const std::vector<double>& v) {
  Handle d = open_dataset(name);
  Handle file_space(H5Dget_space(d.get()));
  hsize_t dims[2] = {0, 0};
  if (H5Sget_simple_extent_ndims(file_space.get()) != 2) fail(name, "not a matrix");
  H5Sget_simple_extent_dims(file_space.get(), dims, nullptr);
  if (row >= dims[0] || v.size() != dims[1]) fail(name, "row " + std::to_string(row) + " of " + std::to_string(v.size()) +
                                                          " values does not fit shape " + shape_text({dims[0], dims[1]}));
  if (v.empty()) return;
  const hsize_t start[2] = {static_cast<hsize_t>(row), 0}, count[2] = {1, dims[1]};
  Handle mem_space(H5Screate_simple(2, count, nullptr));
  if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
      H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, v.data()) < 0) {
    fail(name, "write failed (disk full?)");
  }
}

void File::write_string(const std::string& name, const std::string& text) {
  ensure_parent(name);
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR));
  Handle dset(H5Dcreate2(file_.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                         H5P_DEFAULT, H5P_DEFAULT));
  if (!dset.valid()) fail(name, "cannot create string dataset");
  const char* p = text.c_str();
  if (H5Dwrite(dset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p) < 0) {
    fail(name, "write failed (disk full?)");
  }
}

Handle File::open_dataset(const std::string& name) const {
  if (!exists(name)) fail(name, "missing dataset");
  Handle d(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT));
  if (!d.valid()) fail(name, "not a dataset");
  return d;
}

Handle File::open_object(const std::string& object) const {
  if (!exists(object)) fail(object, "missing group or dataset");
  Handle o(H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT));
  if (!o.valid()) fail(object, "cannot open object");
  return o;
}

std::vector<std::size_t> File::shape(const std::string& name) const {
  Handle d = open_dataset(name);
  Handle space(H5Dget_space(d.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return {dims.begin(), dims.end()};
}

std::vector<hsize_t> File::checked_dims(const std::string& name, int rank, long long last) const {
  const auto s = shape(name);
  std::vector<hsize_t> dims(s.begin(), s.end());
  if (static_cast<int>(dims.size()) != rank) {
    fail(name, "expected rank " + std::to_string(rank) + ", found shape " + shape_text(dims));
  }
  if (last >= 0 && dims.back() != static_cast<hsize_t>(last)) {
    fail(name, "expected " + std::to_string(last) + (rank == 1 ? " elements" : " columns") +
                   ", found shape " + shape_text(dims));
  }
  check_stored(name, open_dataset(name).get(), dims);
  return dims;
}

// Deflate's largest possible expansion (a stream of maximal matches): no chunk granseis
// writes can decompress to more than this many times its stored size.
constexpr double kMaxDeflateRatio = 1032;

void File::check_stored(const std::string& name, hid_t dset, const std::vector<hsize_t>& dims) const {
  // Checked before anything is allocated: a corrupt or hostile shape ("10^18 doubles" in a
  // 2 KiB file) must be a bad input, not an out-of-memory abort or an endless read.
  Handle type(H5Dget_type(dset));
  double declared = type.valid() ? static_cast<double>(H5Tget_size(type.get())) : 0;
  for (auto d : dims) declared *= static_cast<double>(d);
  if (declared == 0) return;
  Handle plist(H5Dget_create_plist(dset));
  const bool chunked = plist.valid() && H5Pget_layout(plist.get()) == H5D_CHUNKED;
  const double stored = static_cast<double>(H5Dget_storage_size(dset));
  if (declared > stored * (chunked ? kMaxDeflateRatio : 1.0)) {
    std::ostringstream m;
    m << "shape " << shape_text(dims) << " needs " << declared << " bytes but the file stores "
      << stored << " bytes of it (truncated or corrupt file?)";
    fail(name, m.str());
  }
}

void File::read_raw(const std::string& name, hid_t mem_type, H5T_class_t want, void* out) const {
  Handle d = open_dataset(name);
  Handle type(H5Dget_type(d.get()));
  const H5T_class_t have = H5Tget_class(type.get());
  if (have != want) {
    fail(name, std::string("expected ") + class_name(want) + " data, found " + class_name(have));
  }
  if (H5Dread(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0) {
    fail(name, "read failed (truncated or corrupt file?)");
  }
}

std::vector<double> File::read_doubles(const std::string& name, long long expected) const {
  const auto dims = checked_dims(name, 1, expected);
  std::vector<double> v(dims[0]);
  if (!v.empty()) read_raw(name, H5T_NATIVE_DOUBLE, H5T_FLOAT, v.data());
  return v;
}
std::vector<std::int32_t> File::read_int32(const std::string& name, long long expected) const {
  const auto dims = checked_dims(name, 1, expected);
  std::vector<std::int32_t> v(dims[0]);
  if (!v.empty()) read_raw(name, H5T_NATIVE_INT32, H5T_INTEGER, v.data());
  return v;
}
std::vector<std::int64_t> File::read_int64(const std::string& name, long long expected) const {
  const auto dims = checked_dims(name, 1, expected);
  std::vector<std::int64_t> v(dims[0]);
  if (!v.empty()) read_raw(name, H5T_NATIVE_INT64, H5T_INTEGER, v.data());
  return v;
}
std::vector<std::uint8_t> File::read_uint8(const std::string& name, long long expected) const {
  const auto dims = checked_dims(name, 1, expected);
  std::vector<std::uint8_t> v(dims[0]);
  if (!v.empty()) read_raw(name, H5T_NATIVE_UINT8, H5T_INTEGER, v.data());
  return v;
}
std::vector<double> File::read_matrix(const std::string& name, long long cols,
                                      std::size_t* rows) const {
  const auto dims = checked_dims(name, 2, cols);
  std::vector<double> v(dims[0] * dims[1]);
  if (!v.empty()) read_raw(name, H5T_NATIVE_DOUBLE, H5T_FLOAT, v.data());
  if (rows) *rows = dims[0];
  return v;
}
std::vector<std::int64_t> File::read_matrix_int64(const std::string& name, long long cols,
                                                  std::size_t* rows) const {
  const auto dims = checked_dims(name, 2, cols);
  std::vector<std::int64_t> v(dims[0] * dims[1]);
  if (!v.empty()) read_raw(name, H5T_NATIVE_INT64, H5T_INTEGER, v.data());
  if (rows) *rows = dims[0];
  return v;
}

std::vector<double> File::read_matrix_row(const std::string& name, std::size_t row) const {
  const auto dims = checked_dims(name, 2, -1);
  if (row >= dims[0]) fail(name, "row " + std::to_string(row) + " of " + std::to_string(dims[0]) + " rows");
  Handle d = open_dataset(name);
  Handle type(H5Dget_type(d.get()));
  if (H5Tget_class(type.get()) != H5T_FLOAT)
    fail(name, std::string("expected ") + class_name(H5T_FLOAT) + " data, found " + class_name(H5Tget_class(type.get())));
  std::vector<double> v(dims[1]);
  if (v.empty()) return v;
  Handle file_space(H5Dget_space(d.get()));
  const hsize_t start[2] = {static_cast<hsize_t>(row), 0}, count[2] = {1, dims[1]};
  Handle mem_space(H5Screate_simple(2, count, nullptr));
  if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
      H5Dread(d.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, v.data()) < 0) {
    fail(name, "read of row " + std::to_string(row) + " failed (truncated or corrupt file?)");
  }
  return v;
}

std::string File::read_string(const std::string& name) const {
  Handle d = open_dataset(name);
  Handle ftype(H5Dget_type(d.get()));
  if (H5Tget_class(ftype.get()) != H5T_STRING) fail(name, "expected a string dataset");
  Handle space(H5Dget_space(d.get()));
  if (!holds_one_value(space.get())) {
    fail(name, "expected a single string, found " +
                   std::to_string(H5Sget_simple_extent_npoints(space.get())) + " values");
  }
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  char* p = nullptr;
  if (H5Dread(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p) < 0 || !p) {
    fail(name, "cannot read string (not a variable-length string?)");
  }
  std::string s(p);
  H5free_memory(p);
  return s;
}

std::string File::unit(const std::string& dataset) const {
  if (!has_attr(dataset, "unit")) fail(dataset, "dataset carries no unit attribute");
  return attr_string(dataset, "unit");
}

namespace {
void write_attr(hid_t obj, const std::string& attr, hid_t mem_type, hid_t file_type,
                const void* value) {
  if (H5Aexists(obj, attr.c_str()) > 0) H5Adelete(obj, attr.c_str());
  Handle space(H5Screate(H5S_SCALAR));
  Handle a(H5Acreate2(obj, attr.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!a.valid() || H5Awrite(a.get(), mem_type, value) < 0) {
    throw IoError("cannot write attribute " + attr);
  }
}
}  // namespace

void File::set_attr(const std::string& object, const std::string& attr, double value,
                    const std::string& unit) {
  if (unit.empty()) fail(object, "attribute " + attr + " written without a unit");
  if (!exists(object)) create_group(object);
  Handle o = open_object(object);
  write_attr(o.get(), attr, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, &value);
  set_attr(object, attr + ".unit", unit);
}

void File::set_attr(const std::string& object, const std::string& attr, std::int64_t value,
                    const std::string& unit) {
  if (unit.empty()) fail(object, "attribute " + attr + " written without a unit");
  if (!exists(object)) create_group(object);
  Handle o = open_object(object);
  write_attr(o.get(), attr, H5T_NATIVE_INT64, H5T_STD_I64LE, &value);
  set_attr(object, attr + ".unit", unit);
}

void File::set_attr(const std::string& object, const std::string& attr, const std::string& value) {
  if (!exists(object)) create_group(object);
  Handle o = open_object(object);
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  const char* p = value.c_str();
  try {
    write_attr(o.get(), attr, type.get(), type.get(), &p);
  } catch (const IoError&) {
    fail(object, "cannot write attribute " + attr);
  }
}

bool File::has_attr(const std::string& object, const std::string& attr) const {
  if (!exists(object)) return false;
  return H5Aexists_by_name(file_.get(), object.c_str(), attr.c_str(), H5P_DEFAULT) > 0;
}

double File::attr_double(const std::string& object, const std::string& attr) const {
  if (!has_attr(object, attr)) fail(object, "missing attribute " + attr);
  Handle a = open_single_attr(object, attr);
  Handle type(H5Aget_type(a.get()));
  const auto cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail(object, "attribute " + attr + " is not numeric");
  double v = 0;
  if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail(object, "cannot read attribute " + attr);
  return v;
}

std::int64_t File::attr_int(const std::string& object, const std::string& attr) const {
  if (!has_attr(object, attr)) fail(object, "missing attribute " + attr);
  Handle a = open_single_attr(object, attr);
  Handle type(H5Aget_type(a.get()));
  if (H5Tget_class(type.get()) != H5T_INTEGER) fail(object, "attribute " + attr + " is not an integer");
  std::int64_t v = 0;
  if (H5Aread(a.get(), H5T_NATIVE_INT64, &v) < 0) fail(object, "cannot read attribute " + attr);
  return v;
}

std::string File::attr_string(const std::string& object, const std::string& attr) const {
  if (!has_attr(object, attr)) fail(object, "missing attribute " + attr);
  Handle a = open_single_attr(object, attr);
  Handle ftype(H5Aget_type(a.get()));
  if (H5Tget_class(ftype.get()) != H5T_STRING) fail(object, "attribute " + attr + " is not a string");
  if (H5Tis_variable_str(ftype.get()) > 0) {
    Handle type(H5Tcopy(H5T_C_S1));
    H5Tset_size(type.get(), H5T_VARIABLE);
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
    char* p = nullptr;
    if (H5Aread(a.get(), type.get(), &p) < 0 || !p) fail(object, "cannot read attribute " + attr);
    std::string s(p);
    H5free_memory(p);
    return s;
  }
  const std::size_t n = H5Tget_size(ftype.get());
  std::string s(n, '\0');
  if (H5Aread(a.get(), ftype.get(), s.data()) < 0) fail(object, "cannot read attribute " + attr);
  s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
  return s;
}

Handle File::open_single_attr(const std::string& object, const std::string& attr) const {
  Handle a(H5Aopen_by_name(file_.get(), object.c_str(), attr.c_str(), H5P_DEFAULT, H5P_DEFAULT));
  if (!a.valid()) fail(object, "cannot open attribute " + attr);
  Handle space(H5Aget_space(a.get()));
  if (!holds_one_value(space.get())) {
    fail(object, "attribute " + attr + " holds " +
                     std::to_string(H5Sget_simple_extent_npoints(space.get())) + " values, expected one");
  }
  return a;
}

std::string File::attr_unit(const std::string& object, const std::string& attr) const {
  return attr_string(object, attr + ".unit");
}

std::vector<std::string> File::list(const std::string& group) const {
  Handle g = open_object(group);
  H5G_info_t info;
  if (H5Gget_info(g.get(), &info) < 0) fail(group, "not a group");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t n = H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0,
                                         H5P_DEFAULT);
    if (n < 0) fail(group, "cannot read the name of member " + std::to_string(i) + " (corrupt file?)");
    std::string s(static_cast<std::size_t>(n), '\0');
    H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, s.data(), s.size() + 1,
                       H5P_DEFAULT);
    names.push_back(s);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// ------------------------------------------------------------------------------------------

AppendableTable::AppendableTable(File& file, std::string group, std::vector<Column> columns,
                                 std::size_t chunk_rows, std::size_t written)
    : file_(&file),
      group_(std::move(group)),
      columns_(std::move(columns)),
      chunk_rows_(chunk_rows),
      written_(written),
      buffer_(columns_.size()) {
  for (auto& b : buffer_) b.reserve(chunk_rows_);
}

AppendableTable::AppendableTable(File& file, const std::string& group, std::vector<Column> columns,
                                 std::size_t chunk_rows, int deflate)
    : AppendableTable(file, std::string(group), std::move(columns), chunk_rows, std::size_t{0}) {
  file.create_group(group);
  for (const auto& c : columns_) {
    const std::string name = group + "/" + c.name;
    if (c.unit.empty()) file.fail(name, "column without a unit");
    const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = chunk_rows_;
    Handle space(H5Screate_simple(1, &zero, &unlimited));
    Handle props(H5Pcreate(H5P_DATASET_CREATE));
    H5Pset_chunk(props.get(), 1, &chunk);
    if (deflate > 0) {
      H5Pset_shuffle(props.get());
      H5Pset_deflate(props.get(), static_cast<unsigned>(deflate));
    }
    Handle d(H5Dcreate2(file.id(), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                        props.get(), H5P_DEFAULT));
    if (!d.valid()) file.fail(name, "cannot create extendible dataset");
    file.set_attr(name, "unit", c.unit);
  }
}

AppendableTable AppendableTable::reopen(File& file, const std::string& group,
                                        std::vector<Column> columns, std::size_t chunk_rows) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::string name = group + "/" + columns[i].name;
    const auto s = file.shape(name);
    if (s.size() != 1) file.fail(name, "expected a 1-D column");
    if (i == 0) n = s[0];
    if (s[0] != n) file.fail(name, "column length differs from " + columns[0].name);
  }
  return AppendableTable(file, group, std::move(columns), chunk_rows, n);
}

void AppendableTable::append(const double* row) {
  for (std::size_t c = 0; c < columns_.size(); ++c) buffer_[c].push_back(row[c]);
  if (++buffered_ == chunk_rows_) flush();
}

void AppendableTable::flush() {
  if (buffered_ == 0) return;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    const std::string name = group_ + "/" + columns_[c].name;
    Handle d = file_->open_dataset(name);
    const hsize_t new_size = written_ + buffered_;
    if (H5Dset_extent(d.get(), &new_size) < 0) file_->fail(name, "cannot extend dataset");
    Handle fspace(H5Dget_space(d.get()));
    const hsize_t start = written_, count = buffered_;
    H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr);
    Handle mspace(H5Screate_simple(1, &count, nullptr));
    if (H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, mspace.get(), fspace.get(), H5P_DEFAULT,
                 buffer_[c].data()) < 0) {
      file_->fail(name, "write failed (disk full?)");
    }
    buffer_[c].clear();
  }
  written_ += buffered_;
  buffered_ = 0;
}

void AppendableTable::truncate(std::size_t rows) {
  flush();
  if (rows > written_) file_->fail(group_, "cannot truncate a table to more rows than it has");
  for (const auto& c : columns_) {
    const std::string name = group_ + "/" + c.name;
    Handle d = file_->open_dataset(name);
    const hsize_t n = rows;
    if (H5Dset_extent(d.get(), &n) < 0) file_->fail(name, "cannot truncate dataset");
  }
  written_ = rows;
}

ColumnReader::ColumnReader(const File& file, const std::string& dataset)
    : file_(&file), name_(dataset), dset_(file.open_dataset(dataset)) {
  const auto s = file.shape(dataset);
  if (s.size() != 1) file.fail(dataset, "expected a 1-D column");
  Handle type(H5Dget_type(dset_.get()));
  if (H5Tget_class(type.get()) != H5T_FLOAT) file.fail(dataset, "expected float data");
  file.check_stored(dataset, dset_.get(), {s[0]});
  size_ = s[0];
}

std::size_t ColumnReader::read(std::size_t offset, std::size_t n, std::vector<double>& out) const {
  if (offset >= size_) {
    out.clear();
    return 0;
  }
  const hsize_t count = std::min(n, size_ - offset), start = offset;
  out.resize(count);
  Handle fspace(H5Dget_space(dset_.get()));
  H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr);
  Handle mspace(H5Screate_simple(1, &count, nullptr));
  if (H5Dread(dset_.get(), H5T_NATIVE_DOUBLE, mspace.get(), fspace.get(), H5P_DEFAULT,
              out.data()) < 0) {
    file_->fail(name_, "read failed (truncated or corrupt file?)");
  }
  return count;
}

}  // namespace gs::io
