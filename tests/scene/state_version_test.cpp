// granseis.state v3 added /particles/body, body_x, body_y (the member disks of a disk slider;
// docs/schemas.md): a v2 file, written before them, loads with every disk free and otherwise
// the same bits, and steps exactly as the v3 file of the same state; a v3 file without them
// is refused naming the dataset. (The reader test that tests/io/schema_evolution_test.cpp
// asks of every new version.)
#include <gtest/gtest.h>
#include <hdf5.h>

#include <string>
#include <vector>

#include "../io/test_dir.hpp"
#include "core/error.hpp"
#include "fixtures.hpp"
#include "io/hdf5.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "scene/state_file.hpp"

namespace gs::scene {
namespace {

using testing::kSmall;
using testing::relaxed_state;

class StateVersions : public ScratchDir {
 protected:
  // What a writer of `version` without the v3 datasets wrote: every dataset of today but those.
  void save_without_bodies(const std::string& path, const Scene& s, int version) {
    io::write_output(path, {io::kStateSchema.name, version}, io::Provenance::begin("test", 0, nullptr),
                     [&](io::File& f) {
                       write_state(f, s);
                       for (const char* d : {"/particles/body", "/particles/body_x", "/particles/body_y"})
                         ASSERT_GE(H5Ldelete(f.id(), d, H5P_DEFAULT), 0) << d;
                     });
  }
};

TEST_F(StateVersions, TodayWritesVersionThree) {
  EXPECT_EQ(io::kStateSchema.version, 3);
  const Scene a = load_state(relaxed_state(kSmall));
  save_state(path("a.h5"), a, io::Provenance::begin("test", 0, nullptr));
  const auto f = io::File::open(path("a.h5"), io::Mode::read);
  EXPECT_EQ(f.attr_int("/", "schema_version"), 3);
  EXPECT_EQ(f.read_int32("/particles/body", static_cast<long long>(a.system.particles().size())),
            a.system.particles().body);
}

TEST_F(StateVersions, AVersionTwoFileLoadsWithEveryDiskFree) {
  const Scene a = load_state(relaxed_state(kSmall));
  save_without_bodies(path("v2.h5"), a, 2);
  const Scene b = load_state(path("v2.h5"));
  EXPECT_EQ(b.system.particles().body, std::vector<std::int32_t>(a.system.particles().size(), -1));
  EXPECT_EQ(b.system.particles().x, a.system.particles().x);
  EXPECT_EQ(b.system.particles().fy, a.system.particles().fy);
  EXPECT_EQ(b.system.particles().frozen, a.system.particles().frozen);
  // And it steps exactly as the v3 file of the same state (a wall slider: no members).
  Scene c = load_state(path("v2.h5"), 1);
  Scene d = load_state(relaxed_state(kSmall), 1);
  c.system.run(50);
  d.system.run(50);
  EXPECT_EQ(c.system.particles().x, d.system.particles().x);
  EXPECT_EQ(c.system.particles().vy, d.system.particles().vy);
}

TEST_F(StateVersions, AVersionThreeFileWithoutTheBodyDatasetsIsRefused) {
  const Scene a = load_state(relaxed_state(kSmall));
  save_without_bodies(path("v3.h5"), a, 3);
  try {
    load_state(path("v3.h5"));
    FAIL() << "a v3 file without /particles/body loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path("v3.h5") + ": /particles/body is missing (required in granseis.state v3)");
  }
}

}  // namespace
}  // namespace gs::scene
