#include "io/hdf5.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <limits>

#include "core/error.hpp"
#include "io/atomic_output.hpp"
#include "io/provenance.hpp"
#include "io/schema.hpp"
#include "test_dir.hpp"

using gs::io::File;
using gs::io::Mode;

class Hdf5 : public ScratchDir {};

TEST_F(Hdf5, RoundTripsTypedDatasetsWithUnits) {
  const std::vector<double> x = {1.5, -2.25, std::numeric_limits<double>::denorm_min()};
  const std::vector<std::int32_t> type = {0, 1, 1};
  const std::vector<std::int64_t> id = {7, 8, (std::int64_t{1} << 40)};
  {
    auto f = File::open(path("a.h5"), Mode::write);
    f.write("/particles/x", x, "m");
    f.write("/particles/type", type, "1");
    f.write("/particles/id", id, "1");
    f.write_matrix("/m", std::vector<double>{1, 2, 3, 4, 5, 6}, 2, 3, "N");
    f.set_attr("/particles", "density", 2.5e4, "kg/m^3");
    f.set_attr("/particles", "count", std::int64_t{3}, "1");
    f.write_string("/note", "héllo");
    f.close();
  }
  auto f = File::open(path("a.h5"), Mode::read);
  EXPECT_EQ(f.read_doubles("/particles/x"), x);
  EXPECT_EQ(f.read_int32("/particles/type"), type);
  EXPECT_EQ(f.read_int64("/particles/id", 3), id);
  std::size_t rows = 0;
  EXPECT_EQ(f.read_matrix("/m", 3, &rows), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(rows, 2u);
  EXPECT_EQ(f.unit("/particles/x"), "m");
  EXPECT_EQ(f.attr_double("/particles", "density"), 2.5e4);
  EXPECT_EQ(f.attr_unit("/particles", "density"), "kg/m^3");
  EXPECT_EQ(f.attr_int("/particles", "count"), 3);
  EXPECT_EQ(f.read_string("/note"), "héllo");
  EXPECT_EQ(f.list("/particles"), (std::vector<std::string>{"id", "type", "x"}));
}

TEST_F(Hdf5, RefusesUnitlessData) {
  auto f = File::open(path("a.h5"), Mode::write);
  EXPECT_THROW(f.write("/x", std::vector<double>{1}, ""), gs::IoError);
  EXPECT_THROW(f.set_attr("/", "g", 10.0, ""), gs::IoError);
}

// The message must name the file and the dataset, and say what was wrong.
void expect_input_error(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no error thrown; expected one mentioning " << needle;
  } catch (const gs::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "message is not one line";
  }
}

TEST_F(Hdf5, WrongShapeTypeOrMissingDatasetNamesFileAndDataset) {
  {
    auto f = File::open(path("a.h5"), Mode::write);
    f.write("/x", std::vector<double>{1, 2, 3}, "m");
    f.write("/n", std::vector<std::int64_t>{1, 2, 3}, "1");
    f.close();
  }
  const auto f = File::open(path("a.h5"), Mode::read);
  const std::string p = path("a.h5");
  expect_input_error([&] { f.read_doubles("/x", 4); }, p + ": /x: expected 4 elements");
  expect_input_error([&] { f.read_int64("/x"); }, p + ": /x: expected integer data, found float");
  expect_input_error([&] { f.read_doubles("/n"); }, p + ": /n: expected float data, found integer");
  expect_input_error([&] { f.read_doubles("/y/z"); }, p + ": /y/z: missing dataset");
  expect_input_error([&] { f.read_matrix("/x", 2, nullptr); }, "expected rank 2");
}

TEST_F(Hdf5, TruncatedOrForeignFileIsABadInput) {
  {
    auto f = File::open(path("a.h5"), Mode::write);
    f.write("/x", std::vector<double>(10000, 1.0), "m");
    f.close();
  }
  const auto size = std::filesystem::file_size(path("a.h5"));
  std::filesystem::copy_file(path("a.h5"), path("cut.h5"));
  std::filesystem::resize_file(path("cut.h5"), size / 2);
  expect_input_error(
      [&] {
        auto f = File::open(path("cut.h5"), Mode::read);
        f.read_doubles("/x");
      },
      path("cut.h5"));
  std::ofstream(path("text.h5")) << "not hdf5\n";
  expect_input_error([&] { File::open(path("text.h5"), Mode::read); }, "not an HDF5 file");
  expect_input_error([&] { File::open(path("missing.h5"), Mode::read); }, "missing.h5");
}

TEST_F(Hdf5, AppendableTableStreamsChunksAndTruncates) {
  const std::size_t n = 10007;  // not a multiple of the chunk
  {
    auto f = File::open(path("ts.h5"), Mode::write);
    gs::io::AppendableTable t(f, "/series", {{"t", "s"}, {"force", "N"}}, 1000);
    for (std::size_t i = 0; i < n; ++i) {
      const double row[2] = {0.5 * i, std::sin(0.01 * i)};
      t.append(row);
    }
    t.flush();
    EXPECT_EQ(t.rows(), n);
    f.close();
  }
  auto f = File::open(path("ts.h5"), Mode::read);
  EXPECT_EQ(f.unit("/series/force"), "N");
  gs::io::ColumnReader r(f, "/series/force");
  ASSERT_EQ(r.size(), n);
  std::vector<double> buf;
  std::size_t seen = 0;
  for (std::size_t off = 0; off < n; off += 333) {
    const auto got = r.read(off, 333, buf);
    for (std::size_t k = 0; k < got; ++k) ASSERT_EQ(buf[k], std::sin(0.01 * (off + k)));
    seen += got;
  }
  EXPECT_EQ(seen, n);
}

TEST_F(Hdf5, SchemaIsCheckedByNameAndVersion) {
  {
    auto f = File::open(path("s.h5"), Mode::write);
    gs::io::write_schema(f, {"granseis.catalog", 3});
    f.close();
  }
  const auto f = File::open(path("s.h5"), Mode::read);
  EXPECT_EQ(gs::io::require_schema(f, {"granseis.catalog", 3}), 3);
  expect_input_error([&] { gs::io::require_schema(f, {"granseis.state", 1}); },
                     "is a granseis.catalog file, expected granseis.state");
  expect_input_error([&] { gs::io::require_schema(f, {"granseis.catalog", 2}); },
                     "schema version 3 is not readable");
}

TEST_F(Hdf5, AtomicOutputAppearsOnlyWhenCommitted) {
  const std::string out = path("sub/dir/out.h5");
  {
    gs::io::AtomicOutput o(out);
    o.file().write("/x", std::vector<double>{1}, "m");
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_TRUE(std::filesystem::exists(gs::io::partial_path(out)));
    o.commit();
  }
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(gs::io::partial_path(out)));

  const std::string failed = path("failed.h5");
  try {
    gs::io::AtomicOutput o(failed);
    o.file().write("/x", std::vector<double>{1}, "m");
    throw gs::NumericalError("simulated failure");
  } catch (const gs::NumericalError&) {
  }
  EXPECT_FALSE(std::filesystem::exists(failed));
  EXPECT_FALSE(std::filesystem::exists(gs::io::partial_path(failed)));
}

TEST_F(Hdf5, ProvenanceRecordsInputsWithTheirSha256) {
  std::ofstream(path("in.txt")) << "abc";
  const char* argv[] = {"gs-test", "--seed", "42", "it's"};
  auto p = gs::io::Provenance::begin("gs-test", 4, argv);
  p.add_input(path("in.txt"));
  p.set_seed(42);
  p.config_text = "seed = 42\n";
  {
    auto f = File::open(path("p.h5"), Mode::write);
    gs::io::write_provenance(f, p);
    f.close();
  }
  const auto f = File::open(path("p.h5"), Mode::read);
  // FIPS 180-2 test vector for "abc".
  EXPECT_EQ(f.read_string("/provenance/inputs"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad  " + path("in.txt") +
                "\n");
  EXPECT_EQ(f.attr_string("/provenance", "command_line"), "gs-test --seed 42 'it'\\''s'");
  EXPECT_EQ(f.attr_int("/provenance", "seed"), 42);
  EXPECT_EQ(f.read_string("/provenance/config"), "seed = 42\n");
}
