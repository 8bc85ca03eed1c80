// The rough floor through every tool that reads or writes states, run as a user runs them:
// gs-pack --floor frozen-grains -> gs-relax (floor load = weight) -> gs-shear interrupted and
// resumed -> gs-export. The frozen flag survives every file, the frozen grains' positions are
// the same bits in all of them, the resumed run equals the uninterrupted one, and the exports
// mark the frozen grains. An unknown floor is exit 1 with one line naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "io/hdf5.hpp"
#include "io/schemas.hpp"
#include "run_tool.hpp"

namespace {

namespace fs = std::filesystem;
using gs::io::File;
using gs::io::Mode;

const char* kPack = "-q --grains 60 --length 0.06 --fill-fraction 0.8 --seed 3 --floor frozen-grains";
const char* kShear = " --speed 1e-2 --duration 0.5 --threads 1 --sample-every 5";

// id -> (x, y) of the frozen grains of a state file.
std::map<long long, std::pair<double, double>> frozen_grains(const std::string& path) {
  const auto f = File::open(path, Mode::read);
  EXPECT_EQ(f.attr_int("/", "schema_version"), gs::io::kStateSchema.version) << path;
  const auto frozen = f.read_uint8("/particles/frozen");
  const auto id = f.read_int64("/particles/id");
  const auto x = f.read_doubles("/particles/x"), y = f.read_doubles("/particles/y");
  std::map<long long, std::pair<double, double>> out;
  for (std::size_t i = 0; i < frozen.size(); ++i)
    if (frozen[i]) out[id[i]] = {x[i], y[i]};
  return out;
}

class RoughFloorCli : public ScratchDir {};

TEST_F(RoughFloorCli, PackRelaxShearResumeExportKeepTheFrozenRow) {
  auto r = run_tool("gs-pack", std::string(kPack) + " -o " + path("pack.h5"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto row = frozen_grains(path("pack.h5"));
  ASSERT_GE(row.size(), 10u);  // 6 cm of 4.7 mm grains: 12
  {
    const auto f = File::open(path("pack.h5"), Mode::read);
    EXPECT_EQ(f.attr_string("/scene", "floor"), "frozen-grains");
    EXPECT_EQ(f.attr_int("/scene", "n"), 60);
    EXPECT_EQ(f.shape("/particles/x").at(0), 60 + row.size());
  }

  // gs-relax's note: "... floor load A N vs weight B N -> ..." (the frozen grains' load).
  r = run_tool("gs-relax", "--slider-length 0.03 --threads 1 -i " + path("pack.h5") + " -o " + path("relax.h5"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  double load = 0, weight = 0;
  const auto at = r.err.find("floor load ");
  ASSERT_NE(at, std::string::npos) << r.err;
  ASSERT_EQ(std::sscanf(r.err.c_str() + at, "floor load %lf N vs weight %lf N", &load, &weight), 2) << r.err;
  EXPECT_GT(weight, 0.0);
  EXPECT_NEAR(load, weight, 0.01 * weight);
  EXPECT_EQ(frozen_grains(path("relax.h5")), row);

  r = run_tool("gs-shear", "-q -i " + path("relax.h5") + " -o " + path("ref.h5") + " --state-out " + path("ref.state.h5") + kShear, path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_tool_env("GRANSEIS_FAULT=shear-row:137:INT ", "gs-shear",
                   "-q -i " + path("relax.h5") + " -o " + path("int.h5") + " --state-out " + path("int.state.h5") + kShear, path(""));
  ASSERT_EQ(r.exit_code, 5) << r.err;
  EXPECT_EQ(frozen_grains(path("int.h5.checkpoint.h5")), row);
  r = run_tool("gs-shear", "-q --resume -o " + path("int.h5") + " --state-out " + path("int.state.h5") + kShear, path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(frozen_grains(path("ref.state.h5")), row);
  EXPECT_EQ(frozen_grains(path("int.state.h5")), row);
  {
    const auto a = File::open(path("ref.state.h5"), Mode::read), b = File::open(path("int.state.h5"), Mode::read);
    EXPECT_EQ(a.read_doubles("/particles/x"), b.read_doubles("/particles/x"));
    EXPECT_EQ(a.read_doubles("/particles/vy"), b.read_doubles("/particles/vy"));
    EXPECT_EQ(a.read_uint8("/particles/frozen"), b.read_uint8("/particles/frozen"));
    const auto s = File::open(path("ref.h5"), Mode::read), t = File::open(path("int.h5"), Mode::read);
    EXPECT_EQ(s.read_doubles("/series/x"), t.read_doubles("/series/x"));
    EXPECT_EQ(s.read_doubles("/series/kinetic_energy"), t.read_doubles("/series/kinetic_energy"));
    EXPECT_EQ(s.attr_int("/series", "grains"), 60);
    EXPECT_EQ(s.attr_int("/series", "frozen_grains"), static_cast<long long>(row.size()));
  }

  r = run_tool("gs-export", "state -q -i " + path("ref.state.h5") + " -o " + path("t.txt") + " --xyz " + path("s.xyz") +
                                " --lammps " + path("s.dump"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Extended XYZ: the last property is frozen:I:1; count the grains marked 1.
  std::ifstream xyz(path("s.xyz"));
  std::size_t n = 0, marked = 0;
  std::string line;
  xyz >> n;
  std::getline(xyz, line);
  std::getline(xyz, line);
  EXPECT_NE(line.find(":omegaz:R:1:frozen:I:1 "), std::string::npos) << line;
  for (std::size_t i = 0; i < n && std::getline(xyz, line); ++i) {
    std::istringstream in(line);
    long long id;
    int type, frozen;
    double v[8];
    ASSERT_TRUE(in >> id >> type >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6] >> v[7] >> frozen) << line;
    EXPECT_EQ(frozen == 1, row.count(id) == 1) << "id " << id;
    if (frozen == 1) {
      EXPECT_EQ(v[0], row.at(id).first);  // %.17g: bit-exact
      ++marked;
    }
  }
  EXPECT_EQ(n, 60 + row.size());
  EXPECT_EQ(marked, row.size());
  // LAMMPS dump: a frozen column after omegaz.
  std::stringstream dump;
  dump << std::ifstream(path("s.dump")).rdbuf();
  EXPECT_NE(dump.str().find("ITEM: ATOMS id type x y z radius vx vy vz omegaz frozen\n"), std::string::npos);
}

TEST_F(RoughFloorCli, AnUnknownFloorIsExitOneNamingTheKey) {
  auto r = run_tool("gs-pack", "-o " + path("out.h5") + " --floor rough", path(""));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(is_one_line_error(r, "gs-pack")) << r.err;
  EXPECT_NE(r.err.find("--floor: rough not in {flat,frozen-grains}"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.h5")));
  std::ofstream(path("bad.toml")) << "floor = \"rough\"\n";
  r = run_tool("gs-pack", "-o " + path("out.h5") + " --config " + path("bad.toml"), path(""));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(is_one_line_error(r, "gs-pack")) << r.err;
  EXPECT_NE(r.err.find("--floor"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.h5")));
  // The config key works with the documented values.
  std::ofstream(path("good.toml")) << "grains = 40\nlength = 0.06\nfill-fraction = 0.8\nfloor = \"frozen-grains\"\n";
  r = run_tool("gs-pack", "-q -o " + path("out.h5") + " --config " + path("good.toml"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(frozen_grains(path("out.h5")).empty());
}

}  // namespace
