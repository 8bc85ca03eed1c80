// Schema evolution (docs/schemas.md: versions only add, never redefine): a reader accepts
// every version up to its own, refuses newer ones and foreign files with a message that
// says exactly why, and ignores what it does not know.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/hdf5.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "test_dir.hpp"

using gs::io::File;
using gs::io::Mode;

namespace {

class SchemaVersions : public ScratchDir {
 protected:
  std::string write(const std::string& name, const gs::io::Schema& schema,
                    const std::function<void(File&)>& extra = {}) {
    auto prov = gs::io::Provenance::begin("test", 0, nullptr);
    gs::io::write_output(path(name), schema, prov, [&](File& f) {
      f.write("/events/onset", std::vector<double>{0.5, 1.5}, "s");
      if (extra) extra(f);
    });
    return path(name);
  }
  std::string refusal(const std::string& file, const gs::io::Schema& expected) {
    try {
      gs::io::require_schema(File::open(file, Mode::read), expected);
    } catch (const gs::InputError& e) {
      return e.what();
    }
    return "(accepted)";
  }
};

TEST_F(SchemaVersions, EveryKindWrittenTodayIsReadBack) {
  for (const auto* s : {&gs::io::kStateSchema, &gs::io::kSeriesSchema, &gs::io::kCatalogSchema,
                        &gs::io::kShufflesSchema, &gs::io::kStatsSchema, &gs::io::kSpectrumSchema}) {
    const auto f = write(s->name + ".h5", *s);
    EXPECT_EQ(gs::io::require_schema(File::open(f, Mode::read), *s), s->version) << s->name;
    // A new version needs a reader test for the older ones: granseis.state v2 (added
    // /particles/frozen) reads v1 in tests/scene/rough_floor_test.cpp
    // (AVersionOneFileLoadsWithEveryGrainMobile), v3 (disk sliders) reads v2 in
    // tests/scene/disk_slider_test.cpp (StateV3.AVersionTwoFileHasNoMembersAndTheWallSlider).
    EXPECT_EQ(s->version, s == &gs::io::kStateSchema ? 3 : 1) << s->name << ": a new version needs a reader test for the older ones";
  }
}

TEST_F(SchemaVersions, NewerVersionIsRefusedWithTheExactMessage) {
  const auto f = write("v2.h5", {"granseis.catalog", 2});
  EXPECT_EQ(refusal(f, gs::io::kCatalogSchema),
            f + ": granseis.catalog schema version 2 is not readable by this granseis (reads versions 1..1)");
  const auto g = write("v0.h5", {"granseis.catalog", 0});
  EXPECT_EQ(refusal(g, gs::io::kCatalogSchema),
            g + ": granseis.catalog schema version 0 is not readable by this granseis (reads versions 1..1)");
}

// What a version-2 reader will do with version-1 files: accept them.
TEST_F(SchemaVersions, OlderVersionIsAcceptedByANewerReader) {
  const auto f = write("v1.h5", {"granseis.catalog", 1});
  EXPECT_EQ(gs::io::require_schema(File::open(f, Mode::read), {"granseis.catalog", 2}), 1);
}

TEST_F(SchemaVersions, OtherKindAndForeignFilesAreRefusedWithTheExactMessage) {
  const auto f = write("series.h5", gs::io::kSeriesSchema);
  EXPECT_EQ(refusal(f, gs::io::kCatalogSchema), f + ": is a granseis.series file, expected granseis.catalog");
  {
    auto h = File::open(path("foreign.h5"), Mode::write);
    h.write("/events/onset", std::vector<double>{1}, "s");
    h.close();
  }
  EXPECT_EQ(refusal(path("foreign.h5"), gs::io::kCatalogSchema),
            path("foreign.h5") + ": not a granseis file (no schema attribute), expected granseis.catalog");
  EXPECT_EQ(gs::io::schema_of(File::open(path("foreign.h5"), Mode::read)), "");
}

TEST_F(SchemaVersions, MalformedVersionAttributeIsRefused) {
  const auto f = write("text.h5", gs::io::kCatalogSchema,
                       [](File& h) { h.set_attr("/", "schema_version", std::string("1")); });
  EXPECT_EQ(refusal(f, gs::io::kCatalogSchema), f + ": /: attribute schema_version is not an integer");
  const auto g = write("real.h5", gs::io::kCatalogSchema,
                       [](File& h) { h.set_attr("/", "schema_version", 1.0, "1"); });
  EXPECT_EQ(refusal(g, gs::io::kCatalogSchema), g + ": /: attribute schema_version is not an integer");
}

// Forward-compatible additions: unknown datasets, groups and attributes are ignored, and
// what the reader knows reads as before.
TEST_F(SchemaVersions, UnknownAdditionsToAVersionOneFileAreIgnored) {
  const auto f = write("extended.h5", gs::io::kCatalogSchema, [](File& h) {
    h.write("/events/new_column", std::vector<double>{7, 8}, "1");
    h.write_matrix("/future/table", std::vector<double>{1, 2, 3, 4}, 2, 2, "m");
    h.set_attr("/events", "added_later", 3.0, "s");
    h.set_attr("/", "schema_extensions", std::string("new_column"));
  });
  const auto file = File::open(f, Mode::read);
  EXPECT_EQ(gs::io::require_schema(file, gs::io::kCatalogSchema), 1);
  EXPECT_EQ(file.read_doubles("/events/onset", 2), (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(file.unit("/events/onset"), "s");
}

}  // namespace
