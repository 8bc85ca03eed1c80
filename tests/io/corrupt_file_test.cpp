// Corrupt and hostile HDF5 files: every reader fails with gs::InputError naming the file,
// never with another exception, an out-of-memory abort or a crash. The first two tests are
// regression tests for what fuzzing found (tests/fuzz/fuzz_hdf5.cpp, docs/reliability.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/describe.hpp"
#include "io/hdf5.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "test_dir.hpp"

using gs::io::File;
using gs::io::Mode;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void spill(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// Passes if f returns or throws gs::InputError with a one-line message naming `file`.
::testing::AssertionResult fails_cleanly(const std::function<void()>& f, const std::string& file) {
  try {
    f();
  } catch (const gs::InputError& e) {
    const std::string m = e.what();
    if (m.find(file) == std::string::npos || m.find('\n') != std::string::npos)
      return ::testing::AssertionFailure() << "message does not name the file in one line: " << m;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "not a gs::InputError: " << typeid(e).name() << ": " << e.what();
  }
  return ::testing::AssertionSuccess();
}

void describe(const std::string& path) {
  std::ostringstream out;
  gs::io::describe(File::open(path, Mode::read), out);
}

// A small granseis-like file: a group with a numeric attribute (and its unit) and datasets.
void write_sample(const std::string& path) {
  auto prov = gs::io::Provenance::begin("test", 0, nullptr);
  gs::io::write_output(path, gs::io::kCatalogSchema, prov, [](File& f) {
    f.write("/events/onset", std::vector<double>{0.0, 1.0, 2.5}, "s");
    f.write("/events/replica", std::vector<std::int32_t>{0, 0, 0}, "1");
    f.set_attr("/events", "count", std::int64_t{3}, "1");
  });
}

class CorruptFile : public ScratchDir {};

// Fuzz finding 1: a zeroed attribute message made H5Aget_name return -1, and
// File::attrs() built a std::string of size (size_t)-1: std::length_error out of gs-info.
TEST_F(CorruptFile, UnreadableAttributeNameIsABadInput) {
  write_sample(path("a.h5"));
  std::string bytes = slurp(path("a.h5"));
  // The window the fuzzer zeroed: from 44 bytes before the attribute name "count.unit" in
  // the /events object header to 188 bytes after it.
  const auto at = bytes.find("count.unit");
  ASSERT_NE(at, std::string::npos);
  ASSERT_GT(at, 44u);
  for (std::size_t k = at - 44; k < std::min(bytes.size(), at + 188); ++k) bytes[k] = '\0';
  spill(path("zeroed.h5"), bytes);
  EXPECT_TRUE(fails_cleanly([&] { describe(path("zeroed.h5")); }, path("zeroed.h5")));
  EXPECT_TRUE(fails_cleanly([&] { File::open(path("zeroed.h5"), Mode::read).attrs("/events"); },
                            path("zeroed.h5")));
}

// Fuzz finding 2 (class): a shape the file holds no data for. A chunked dataset extended to
// 2^50 rows without writing any is a valid HDF5 file of a few KiB; reading it used to
// allocate 8 PiB (std::length_error / bad_alloc, or an out-of-memory kill).
TEST_F(CorruptFile, ShapeWithoutStoredDataIsRefusedBeforeAllocating) {
  {
    auto f = File::open(path("huge.h5"), Mode::write);
    const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = 1024, huge = hsize_t{1} << 50;
    gs::io::Handle space(H5Screate_simple(1, &zero, &unlimited));
    gs::io::Handle props(H5Pcreate(H5P_DATASET_CREATE));
    H5Pset_chunk(props.get(), 1, &chunk);
    gs::io::Handle d(H5Dcreate2(f.id(), "/x", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                props.get(), H5P_DEFAULT));
    ASSERT_TRUE(d.valid());
    ASSERT_GE(H5Dset_extent(d.get(), &huge), 0);
    // And a contiguous dataset that was declared but never written.
    const hsize_t n = 1000000;
    gs::io::Handle s2(H5Screate_simple(1, &n, nullptr));
    gs::io::Handle c(H5Dcreate2(f.id(), "/y", H5T_IEEE_F64LE, s2.get(), H5P_DEFAULT,
                                H5P_DEFAULT, H5P_DEFAULT));
    ASSERT_TRUE(c.valid());
    f.set_attr("/x", "unit", "1");
    f.set_attr("/y", "unit", "1");
    f.close();
  }
  const auto f = File::open(path("huge.h5"), Mode::read);
  EXPECT_EQ(f.shape("/x"), (std::vector<std::size_t>{std::size_t{1} << 50}));  // shapes still describe
  try {
    f.read_doubles("/x");
    ADD_FAILURE() << "read a dataset whose data are not in the file";
  } catch (const gs::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path("huge.h5") + ": /x: shape (1125899906842624) needs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(truncated or corrupt file?)"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fails_cleanly([&] { f.read_doubles("/y"); }, path("huge.h5")));
  EXPECT_TRUE(fails_cleanly([&] { gs::io::ColumnReader r(f, "/x"); }, path("huge.h5")));
  EXPECT_TRUE(fails_cleanly([&] { describe(path("huge.h5")); }, path("huge.h5")));
}

// Fuzz finding 3: describe() (gs-info) recursed without end into a group that links to
// itself or an ancestor (legal HDF5; also what a zeroed link turned into): stack overflow.
TEST_F(CorruptFile, DescribeSurvivesAGroupCycle) {
  {
    auto f = File::open(path("loop.h5"), Mode::write);
    f.write("/g/x", std::vector<double>{1}, "m");
    ASSERT_GE(H5Lcreate_hard(f.id(), "/g", f.id(), "/g/again", H5P_DEFAULT, H5P_DEFAULT), 0);
    ASSERT_GE(H5Lcreate_hard(f.id(), "/", f.id(), "/g/root", H5P_DEFAULT, H5P_DEFAULT), 0);
    f.close();
  }
  std::ostringstream out;
  gs::io::describe(File::open(path("loop.h5"), Mode::read), out);
  EXPECT_NE(out.str().find("/g/x"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("/g/again (a link to a group listed above)"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("/g/root (a link to a group listed above)"), std::string::npos) << out.str();
}

// Fuzz finding 4: the single-value readers (attr_double/attr_int/attr_string, read_string)
// passed HDF5 a one-element buffer whatever the object's dataspace said; a 1-D attribute or
// string dataset of many elements made HDF5 write past it (a slow unit in fuzz_hdf5: a
// corrupt /provenance/inputs declaring millions of strings). Now refused first.
TEST_F(CorruptFile, SingleValueReadersRefuseArrays) {
  {
    auto f = File::open(path("arr.h5"), Mode::write);
    f.create_group("/g");
    const hsize_t n = 1000;
    gs::io::Handle space(H5Screate_simple(1, &n, nullptr));
    const std::vector<double> values(n, 1.0);
    gs::io::Handle a(H5Acreate2(f.id(), "count", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT));
    ASSERT_GE(H5Awrite(a.get(), H5T_NATIVE_DOUBLE, values.data()), 0);
    gs::io::Handle type(H5Tcopy(H5T_C_S1));
    H5Tset_size(type.get(), H5T_VARIABLE);
    const std::vector<const char*> text(n, "x");
    gs::io::Handle s(H5Acreate2(f.id(), "schema", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
    ASSERT_GE(H5Awrite(s.get(), type.get(), text.data()), 0);
    gs::io::Handle d(H5Dcreate2(f.id(), "/note", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    ASSERT_GE(H5Dwrite(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()), 0);
    f.close();
  }
  const auto f = File::open(path("arr.h5"), Mode::read);
  const std::string p = path("arr.h5");
  EXPECT_TRUE(fails_cleanly([&] { f.attr_double("/", "count"); ADD_FAILURE(); }, p));
  EXPECT_TRUE(fails_cleanly([&] { f.attr_int("/", "count"); ADD_FAILURE(); }, p));
  EXPECT_TRUE(fails_cleanly([&] { f.attr_string("/", "schema"); ADD_FAILURE(); }, p));
  EXPECT_TRUE(fails_cleanly([&] { f.read_string("/note"); ADD_FAILURE(); }, p));
  try {
    f.attr_double("/", "count");
  } catch (const gs::InputError& e) {
    EXPECT_EQ(std::string(e.what()), p + ": /: attribute count holds 1000 values, expected one");
  }
  EXPECT_TRUE(fails_cleanly([&] { gs::io::require_schema(f, gs::io::kCatalogSchema); ADD_FAILURE(); }, p));
}

// A real file survives being read back: the storage check accepts what granseis writes,
// including compressed, chunked columns of constant data (deflate's best case).
TEST_F(CorruptFile, StorageCheckAcceptsCompressedConstantColumns) {
  const std::size_t n = 200000;
  {
    auto f = File::open(path("ts.h5"), Mode::write);
    gs::io::AppendableTable t(f, "/series", {{"t", "s"}}, 4096, 9);
    const double zero = 0;
    for (std::size_t i = 0; i < n; ++i) t.append(&zero);
    t.flush();
    f.close();
  }
  const auto f = File::open(path("ts.h5"), Mode::read);
  EXPECT_EQ(f.read_doubles("/series/t").size(), n);
  EXPECT_EQ(gs::io::ColumnReader(f, "/series/t").size(), n);
}

// Truncation, the commonest real corruption (a copy cut short, a full disk): cut a real file
// at every 64th byte; each variant must fail cleanly. (Zeroed windows are swept by
// tests/fuzz/sweep.sh instead: many of those crash or hang inside libhdf5 1.10 itself, which
// an in-process test cannot survive; see docs/reliability.md.)
TEST_F(CorruptFile, EveryTruncationFailsCleanly) {
  write_sample(path("a.h5"));
  const std::string good = slurp(path("a.h5"));
  int variants = 0;
  for (std::size_t cut = 0; cut < good.size(); cut += 64) {
    spill(path("v.h5"), good.substr(0, cut));
    ++variants;
    EXPECT_TRUE(fails_cleanly([&] { describe(path("v.h5")); }, path("v.h5"))) << "cut at " << cut;
    EXPECT_TRUE(fails_cleanly(
        [&] {
          const auto f = File::open(path("v.h5"), Mode::read);
          gs::io::require_schema(f, gs::io::kCatalogSchema);
          f.read_doubles("/events/onset");
          f.read_int32("/events/replica");
          f.attr_int("/events", "count");
        },
        path("v.h5"))) << "cut at " << cut;
  }
  EXPECT_GT(variants, 50);
}

}  // namespace
