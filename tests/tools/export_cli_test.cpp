// gs-export as a user runs it: states round-trip into XYZ and LAMMPS dumps, decimation keeps
// the extremes, catalogs never pair events across replicas, bad input gives the documented
// exit codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/hdf5.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "run_tool.hpp"
#include "synthetic_series.hpp"
#include "scene/state_file.hpp"

namespace {

// Rows of a text table's block `block` (blocks separated by two blank lines).
std::vector<std::vector<double>> read_block(const std::string& path, int block = 0) {
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  int b = 0, blank = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) {
      if (++blank == 2) ++b, blank = 0;
      continue;
    }
    blank = 0;
    if (line[0] == '#' || b != block) continue;
    std::istringstream s(line);
    std::vector<double> row;
    for (std::string w; s >> w;) row.push_back(w == "nan" ? std::nan("") : std::stod(w));
    rows.push_back(row);
  }
  return rows;
}

// A series of n samples: force a slow ramp with one spike up (at i_hi) and one down (at i_lo),
// vx = sin, power zero but for one isolated spike at i_p.
void write_series(const std::string& path, int n, int i_hi, int i_lo, int i_p) {
  synthetic::SeriesAttrs attrs;
  attrs.speed = 1e-4;
  synthetic::write_series(path, n, [&](int k, std::vector<double>& row) {
    row[synthetic::kT] = 1e-3 * k;
    row[synthetic::kForce] = 1e-6 * k + (k == i_hi ? 5.0 : 0.0) - (k == i_lo ? 7.0 : 0.0);
    row[synthetic::kVx] = std::sin(1e-3 * k);
    row[synthetic::kPower] = k == i_p ? 3.0 : 0.0;
  }, attrs);
}

class ExportCli : public ScratchDir {};

TEST_F(ExportCli, StatePositionsRoundTripIntoXyzDumpAndTable) {
  ASSERT_EQ(run_tool("gs-pack", "-q --grains 60 --length 0.12 --fill-fraction 0.4 --seed 7 -o " + path("p.h5"), path("")).exit_code, 0);
  const auto r = run_tool("gs-export", "state -q -i " + path("p.h5") + " -o " + path("t.txt") + " --xyz " +
                                           path("s.xyz") + " --lammps " + path("s.dump"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto scene = gs::scene::load_state(path("p.h5"), 1);
  const auto& p = scene.system.particles();
  ASSERT_EQ(p.size(), 60u);

  std::ifstream xyz(path("s.xyz"));
  std::size_t n = 0;
  std::string header;
  xyz >> n;
  std::getline(xyz, header);
  std::getline(xyz, header);
  ASSERT_EQ(n, p.size());
  EXPECT_NE(header.find("Properties=id:I:1:type:I:1:pos:R:3:radius:R:1:velo:R:3:omegaz:R:1"), std::string::npos);
  EXPECT_NE(header.find("pbc=\"T F F\""), std::string::npos);
  for (std::size_t i = 0; i < n; ++i) {
    long long id;
    int type, frozen;
    double x, y, z, rad, vx, vy, vz, om;
    ASSERT_TRUE(xyz >> id >> type >> x >> y >> z >> rad >> vx >> vy >> vz >> om >> frozen);
    EXPECT_EQ(frozen, 0);  // flat floor: no frozen grains
    EXPECT_EQ(id, p.id[i]);
    EXPECT_EQ(x, p.x[i]);  // %.17g: bit-exact
    EXPECT_EQ(y, p.y[i]);
    EXPECT_EQ(rad, p.radius[i]);
    EXPECT_EQ(type, p.radius[i] == 2.5e-3 ? 1 : 0);  // bi: size class 0 small, 1 big
    EXPECT_EQ(z, 0.0);
  }

  std::ifstream dump(path("s.dump"));
  std::stringstream all;
  all << dump.rdbuf();
  const std::string text = all.str();
  EXPECT_NE(text.find("ITEM: NUMBER OF ATOMS\n60\n"), std::string::npos);
  const auto pos = text.find("ITEM: ATOMS id type x y z radius vx vy vz omegaz frozen\n");
  ASSERT_NE(pos, std::string::npos);
  std::istringstream atoms(text.substr(pos));
  std::getline(atoms, header);
  long long id;
  int type;
  double x, y;
  ASSERT_TRUE(atoms >> id >> type >> x >> y);
  EXPECT_EQ(id, p.id[0] + 1);  // LAMMPS ids and types start at 1
  EXPECT_EQ(x, p.x[0]);

  const auto disks = read_block(path("t.txt"), 0);
  ASSERT_EQ(disks.size(), p.size());
  EXPECT_NEAR(disks[5][0], p.x[5], 1e-10);  // tables: %.10g
  EXPECT_NEAR(disks[5][2], p.radius[5], 1e-12);
  // A packed bed has no overlaps: no grain-grain contacts; the outline has the floor.
  EXPECT_TRUE(read_block(path("t.txt"), 1).empty());
  EXPECT_FALSE(read_block(path("t.txt"), 2).empty());
}

// The contacts of a bed at rest carry its weight: the Hertz normal forces of the floor
// contacts add up to (sum of grain masses + slider mass) g, and every grain-grain contact
// joins two disks that overlap.
TEST_F(ExportCli, ContactForcesOfARelaxedBedCarryItsWeight) {
  const ToolResult bed = make_small_bed(path("r.h5"), path(""));
  ASSERT_EQ(bed.exit_code, 0) << bed.err;
  const auto r = run_tool("gs-export", "state -q -i " + path("r.h5") + " -o " + path("t.txt"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto scene = gs::scene::load_state(path("r.h5"), 1);
  const auto& p = scene.system.particles();
  double weight = scene.info.slider.mass, rmin = 1;
  for (std::size_t i = 0; i < p.size(); ++i) weight += p.mass[i], rmin = std::min(rmin, p.radius[i]);
  weight *= 10.0;  // g of gs-pack's default
  double floor_load = 0;
  std::size_t pairs = 0;
  for (const auto& c : read_block(path("t.txt"), 1)) {
    ASSERT_EQ(c.size(), 5u);
    EXPECT_GT(c[4], 0.0);
    if (c[3] < 0.5 * rmin && c[1] < 2 * rmin) floor_load += c[4];  // contact point at the floor
    const double d = std::hypot(c[2] - c[0], c[3] - c[1]);
    if (d > 1.5 * rmin) {  // a grain pair: centres closer than R_i + R_j
      ++pairs;
      EXPECT_LT(d, 2 * 2.5e-3);
    }
  }
  EXPECT_GT(pairs, p.size() / 2);
  EXPECT_NEAR(floor_load, weight, 0.03 * weight);
}

TEST_F(ExportCli, MinmaxDecimationKeepsEveryExtremeAndTheRowBudget) {
  const int n = 200000, i_hi = 123457, i_lo = 5003, i_p = 177777;
  write_series(path("s.h5"), n, i_hi, i_lo, i_p);
  const auto r = run_tool("gs-export", "series -q -i " + path("s.h5") + " -o " + path("d.txt") +
                                           " --columns t,force,vx,power --max-rows 600", path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = read_block(path("d.txt"));
  ASSERT_LE(rows.size(), 600u);
  ASSERT_GE(rows.size(), 100u);  // fewer where one sample is the extreme of several columns
  double fmax = -1e300, fmin = 1e300, pmax = 0, tprev = -1;
  bool has_hi = false, has_lo = false;
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 4u);
    EXPECT_GT(row[0], tprev);  // time order, no duplicates
    tprev = row[0];
    fmax = std::max(fmax, row[1]), fmin = std::min(fmin, row[1]), pmax = std::max(pmax, row[3]);
    // Every row is a real sample: its columns belong together.
    const int k = static_cast<int>(std::lround(row[0] / 1e-3));
    EXPECT_NEAR(row[2], std::sin(1e-3 * k), 1e-9);
    has_hi |= k == i_hi, has_lo |= k == i_lo;
  }
  EXPECT_TRUE(has_hi && has_lo);
  EXPECT_DOUBLE_EQ(fmax, 1e-6 * i_hi + 5.0);
  EXPECT_DOUBLE_EQ(fmin, 1e-6 * i_lo - 7.0);
  EXPECT_DOUBLE_EQ(pmax, 3.0);  // the one-sample power spike survives
  // The first and last samples are bucket extremes of the ramp.
  EXPECT_DOUBLE_EQ(rows.front()[0], 0.0);
  EXPECT_DOUBLE_EQ(rows.back()[0], 1e-3 * (n - 1));
}

TEST_F(ExportCli, StrideAndWindowAndShortSeries) {
  write_series(path("s.h5"), 1000, 10, 20, 30);
  ASSERT_EQ(run_tool("gs-export", "series -q -i " + path("s.h5") + " -o " + path("a.txt") + " --columns t,force", path("")).exit_code, 0);
  EXPECT_EQ(read_block(path("a.txt")).size(), 1000u);  // under the budget: every sample
  ASSERT_EQ(run_tool("gs-export", "series -q -i " + path("s.h5") + " -o " + path("b.txt") +
                                      " --columns t --max-rows 100 --decimation stride", path("")).exit_code, 0);
  const auto b = read_block(path("b.txt"));
  ASSERT_EQ(b.size(), 100u);
  EXPECT_DOUBLE_EQ(b[1][0], 10e-3);
  ASSERT_EQ(run_tool("gs-export", "series -q -i " + path("s.h5") + " -o " + path("c.txt") +
                                      " --columns t,vx --t-min 0.1 --t-max 0.2", path("")).exit_code, 0);
  const auto c = read_block(path("c.txt"));
  ASSERT_EQ(c.size(), 101u);
  EXPECT_NEAR(c.front()[0], 0.1, 1e-12);
  EXPECT_NEAR(c.back()[0], 0.2, 1e-12);
}

TEST_F(ExportCli, CatalogRowsNeverPairAcrossReplicas) {
  ASSERT_EQ(run_tool("gs-synth", "-q --events 50 --replicas 3 --t0 0.01 -o " + path("c.h5"), path("")).exit_code, 0);
  const auto r = run_tool("gs-export", "catalog -q -i " + path("c.h5") + " -o " + path("e.txt"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = read_block(path("e.txt"));
  ASSERT_EQ(rows.size(), 150u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const bool first = i == 0 || rows[i][4] != rows[i - 1][4];
    const bool last = i + 1 == rows.size() || rows[i + 1][4] != rows[i][4];
    EXPECT_EQ(std::isnan(rows[i][5]), first) << i;   // tau
    EXPECT_EQ(std::isnan(rows[i][7]), last) << i;    // next_tau_w
    if (!last) {
      EXPECT_DOUBLE_EQ(rows[i][7], rows[i + 1][6]);
    }
  }
}

// A shuffled member is the catalog's events in another order (the null model permutes),
// read on its own (one row per dataset); a member past the end is a usage error.
TEST_F(ExportCli, ShuffleMemberIsAPermutationOfTheCatalog) {
  ASSERT_EQ(run_tool("gs-synth", "-q --events 60 -o " + path("c.h5"), path("")).exit_code, 0);
  ASSERT_EQ(run_tool("gs-shuffle", "-q -k 3 -i " + path("c.h5") + " -o " + path("s.h5"), path("")).exit_code, 0);
  auto sizes = [&](const std::string& args) {
    const auto r = run_tool("gs-export", "catalog -q --s-c 0 -o " + path("e.txt") + " " + args, path(""));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::vector<double> s;
    for (const auto& row : read_block(path("e.txt"))) s.push_back(row[2]);
    return s;
  };
  const auto original = sizes("-i " + path("c.h5"));
  const auto m0 = sizes("-i " + path("s.h5") + " --member 0");
  const auto m2 = sizes("-i " + path("s.h5") + " --member 2");
  ASSERT_EQ(original.size(), 60u);
  EXPECT_NE(m0, original);  // reordered ...
  EXPECT_NE(m0, m2);
  auto sorted = [](std::vector<double> v) { std::sort(v.begin(), v.end()); return v; };
  EXPECT_EQ(sorted(m0), sorted(original));  // ... but the same events
  EXPECT_EQ(sorted(m2), sorted(original));
  const auto r = run_tool("gs-export", "catalog -q -i " + path("s.h5") + " --member 3 -o " + path("e.txt"), path(""));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(is_one_line_error(r, "gs-export")) << r.err;
}

struct BadCase {
  const char* name;
  const char* args;  // {dir} is the scratch directory
  int code;
};

class ExportBadInput : public ScratchDir, public ::testing::WithParamInterface<BadCase> {};

TEST_P(ExportBadInput, ExitsWithTheDocumentedCode) {
  write_series(path("s.h5"), 100, 1, 2, 3);
  ASSERT_EQ(run_tool("gs-synth", "-q --events 20 -o " + path("c.h5"), path("")).exit_code, 0);
  std::ofstream(path("junk.h5")) << "not hdf5";
  std::string args = GetParam().args;
  for (std::size_t at; (at = args.find("{dir}")) != std::string::npos;) args.replace(at, 5, path(""));
  const auto r = run_tool("gs-export", args, path(""));
  EXPECT_EQ(r.exit_code, GetParam().code) << r.err;
  if (GetParam().code != 0) {
    EXPECT_TRUE(is_one_line_error(r, "gs-export")) << r.err;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ExportBadInput,
    ::testing::Values(
        BadCase{"missing_file", "series -i {dir}/none.h5 -o {dir}/o.txt", 2},
        BadCase{"not_hdf5", "series -i {dir}/junk.h5 -o {dir}/o.txt", 2},
        BadCase{"catalog_as_series", "series -i {dir}/c.h5 -o {dir}/o.txt", 2},
        BadCase{"series_as_state", "state -i {dir}/s.h5 -o {dir}/o.txt", 2},
        BadCase{"series_as_catalog", "catalog -i {dir}/s.h5 -o {dir}/o.txt", 2},
        BadCase{"unknown_column", "series -i {dir}/s.h5 -o {dir}/o.txt --columns t,nope", 1},
        BadCase{"empty_window", "series -i {dir}/s.h5 -o {dir}/o.txt --t-min 5 --t-max 6", 2},
        BadCase{"small_window_needs_no_budget", "series -i {dir}/s.h5 -o {dir}/o.txt --columns t,force,vx --max-rows 3 --t-max 0.002", 0},
        BadCase{"budget_below_one_bucket", "series -i {dir}/s.h5 -o {dir}/o.txt --columns t,force,vx --max-rows 3", 1},
        BadCase{"xyz_for_series", "series -i {dir}/s.h5 -o {dir}/o.txt --xyz {dir}/x.xyz", 1},
        BadCase{"unknown_kind", "movie -i {dir}/s.h5 -o {dir}/o.txt", 1},
        BadCase{"unwritable_output", "series -i {dir}/s.h5 -o /proc/granseis/o.txt", 4}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
