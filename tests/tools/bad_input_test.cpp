// Hostile inputs and hostile surroundings for the analysis tools (issue 7).
//
// - BadCatalogs: malformed files built here with lib/io (or cut from real ones): each gives
//   the documented exit code, one line naming the problem, no output file, no hang.
// - SchemaEvolution: newer versions refused with the exact message; v1 with unknown
//   additions read; foreign HDF5 refused.
// - OutputFailures: a read-only directory and a full file system (a tmpfs of a few KiB in a
//   private mount namespace) give exit 4, one line, and leave neither the output nor its
//   .partial behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <limits>
#include <set>

#include "io/hdf5.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "run_tool.hpp"
#include "seismic/catalog_file.hpp"

namespace fs = std::filesystem;

namespace {

std::string expand(std::string s, const std::string& dir) {
  for (auto p = s.find("{d}"); p != std::string::npos; p = s.find("{d}")) s.replace(p, 3, dir);
  return s;
}

gs::seismic::Catalog sample_catalog(std::size_t n) {
  gs::seismic::Catalog c;
  for (std::size_t i = 0; i < n; ++i) c.push_back(1.0 + 2.0 * i, 0.5, 1e-3 * (1 + i % 7), 0.1, 0);
  return c;
}

// Writes a granseis.catalog through the real writer, then lets `tamper` change it.
void write_catalog_file(const std::string& path, const gs::seismic::Catalog& c,
                        const std::function<void(gs::io::File&)>& tamper = {},
                        gs::io::Schema schema = gs::io::kCatalogSchema) {
  auto prov = gs::io::Provenance::begin("test", 0, nullptr);
  gs::io::write_output(path, schema, prov, [&](gs::io::File& f) {
    gs::seismic::write_catalog(f, "/events", c);
    if (tamper) tamper(f);
  });
}

// The catalog columns written by hand so one can be wrong.
void write_columns(const std::string& path, const std::function<void(gs::io::File&)>& columns) {
  auto prov = gs::io::Provenance::begin("test", 0, nullptr);
  gs::io::write_output(path, gs::io::kCatalogSchema, prov, columns);
}

void cut(const std::string& from, const std::string& to, double fraction) {
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  fs::resize_file(to, static_cast<std::uintmax_t>(fraction * static_cast<double>(fs::file_size(from))));
}

// Every malformed input of the matrix, in one scratch directory.
void make_fixtures(const std::string& d) {
  const auto good = sample_catalog(12);
  const auto n = good.count();
  write_catalog_file(d + "/good.h5", good);
  for (double f : {0.1, 0.5, 0.9, 0.99}) cut(d + "/good.h5", d + "/cut" + std::to_string(int(f * 100)) + ".h5", f);
  write_catalog_file(d + "/empty.h5", sample_catalog(0));
  write_catalog_file(d + "/one.h5", sample_catalog(1));
  auto bad = good;
  bad.size[3] = std::nan("");
  // write_catalog does not validate, so the NaN reaches the file as a buggy producer would.
  write_catalog_file(d + "/nan.h5", bad);
  bad = good;
  bad.onset[5] = std::numeric_limits<double>::infinity();
  write_catalog_file(d + "/inf.h5", bad);
  bad = good;
  bad.duration[2] = -1;
  write_catalog_file(d + "/negative.h5", bad);
  bad = good;
  std::swap(bad.onset[7], bad.onset[8]);
  write_catalog_file(d + "/unsorted.h5", bad);
  auto columns = [&](const std::string& path, const std::string& skip,
                     const std::function<void(gs::io::File&)>& instead) {
    write_columns(path, [&](gs::io::File& f) {
      if (skip != "onset") f.write("/events/onset", good.onset, "s");
      if (skip != "duration") f.write("/events/duration", good.duration, "s");
      if (skip != "size") f.write("/events/size", good.size, "J");
      if (skip != "peak") f.write("/events/peak", good.peak, "W");
      if (skip != "replica") f.write("/events/replica", good.replica, "1");
      if (instead) instead(f);
    });
  };
  columns(d + "/int_size.h5", "size", [&](gs::io::File& f) {
    f.write("/events/size", std::vector<std::int64_t>(n, 1), "J");
  });
  columns(d + "/float_replica.h5", "replica", [&](gs::io::File& f) {
    f.write("/events/replica", std::vector<double>(n, 0.0), "1");
  });
  columns(d + "/short_size.h5", "size", [&](gs::io::File& f) {
    f.write("/events/size", std::vector<double>(good.size.begin(), good.size.end() - 1), "J");
  });
  columns(d + "/matrix_onset.h5", "onset", [&](gs::io::File& f) {
    f.write_matrix("/events/onset", std::vector<double>(2 * n, 1.0), n, 2, "s");
  });
  columns(d + "/no_replica.h5", "replica", {});
  columns(d + "/size_in_watts.h5", "size", [&](gs::io::File& f) { f.write("/events/size", good.size, "W"); });
  write_catalog_file(d + "/newer.h5", good, {}, {gs::io::kCatalogSchema.name, gs::io::kCatalogSchema.version + 1});
  write_catalog_file(d + "/v0.h5", good, {}, {gs::io::kCatalogSchema.name, 0});
  write_catalog_file(d + "/version_text.h5", good,
                     [](gs::io::File& f) { f.set_attr("/", "schema_version", std::string("1")); });
  {
    auto f = gs::io::File::open(d + "/foreign.h5", gs::io::Mode::write);
    f.write("/events/onset", good.onset, "s");
    f.close();
  }
  std::ofstream(d + "/empty_file.h5");
}

struct BadCase {
  const char* name;
  const char* tool;
  const char* args;     // {f}: the fixtures directory, {d}: this case's scratch directory
  int exit_code;
  const char* message;  // must appear in the one-line diagnostic ({f}, {d} expanded)
};

// The fixtures are made once for the whole table ({f}); each case writes into its own
// scratch directory ({d}).
class BadCatalogs : public ScratchDir, public ::testing::WithParamInterface<BadCase> {
 protected:
  static void SetUpTestSuite() {
    fixtures_ = fs::temp_directory_path() / ("granseis-" + std::to_string(::getpid()) + "-bad-catalogs");
    fs::remove_all(fixtures_);
    fs::create_directories(fixtures_);
    make_fixtures(fixtures_.string());
  }
  static void TearDownTestSuite() { fs::remove_all(fixtures_); }
  std::string expand_all(const std::string& s) const {
    std::string t = s;
    for (auto p = t.find("{f}"); p != std::string::npos; p = t.find("{f}")) t.replace(p, 3, fixtures_.string());
    return expand(t, path(""));
  }
  static fs::path fixtures_;
};
fs::path BadCatalogs::fixtures_;

TEST_P(BadCatalogs, FailLoudlyAndLeaveNoOutput) {
  const auto& c = GetParam();
  const auto r = run_tool(c.tool, expand_all(c.args), path(""));
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  EXPECT_TRUE(is_one_line_error(r, c.tool)) << r.err;
  EXPECT_NE(r.err.find(expand_all(c.message)), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.h5")));
  EXPECT_FALSE(fs::exists(path("out.h5.partial")));
}

const BadCase kBadCatalogs[] = {
    // Truncated files (a copy cut short, a full disk on the producer's side).
    {"cut_to_10_percent", "gs-shuffle", "-i {f}/cut10.h5 -o {d}/out.h5", 2, "{f}/cut10.h5: "},
    {"cut_to_50_percent", "gs-shuffle", "-i {f}/cut50.h5 -o {d}/out.h5", 2, "{f}/cut50.h5: "},
    {"cut_to_90_percent", "gs-shuffle", "-i {f}/cut90.h5 -o {d}/out.h5", 2, "{f}/cut90.h5: "},
    {"cut_to_99_percent", "gs-shuffle", "-i {f}/cut99.h5 -o {d}/out.h5", 2, "{f}/cut99.h5: "},
    {"info_on_truncated", "gs-info", "{f}/cut50.h5", 2, "{f}/cut50.h5: "},
    {"zero_byte_file", "gs-shuffle", "-i {f}/empty_file.h5 -o {d}/out.h5", 2, "not an HDF5 file"},
    // Wrong dtype and shape.
    {"size_is_integer", "gs-shuffle", "-i {f}/int_size.h5 -o {d}/out.h5", 2, "/events/size: expected float data, found integer"},
    {"replica_is_float", "gs-shuffle", "-i {f}/float_replica.h5 -o {d}/out.h5", 2, "/events/replica: expected integer data, found float"},
    {"size_too_short", "gs-shuffle", "-i {f}/short_size.h5 -o {d}/out.h5", 2, "/events/size: expected 12 elements, found shape (11)"},
    {"onset_is_2d", "gs-shuffle", "-i {f}/matrix_onset.h5 -o {d}/out.h5", 2, "/events/onset: expected rank 1, found shape (12,2)"},
    {"replica_missing", "gs-shuffle", "-i {f}/no_replica.h5 -o {d}/out.h5", 2, "/events/replica: missing dataset"},
    {"size_in_wrong_unit", "gs-shuffle", "-i {f}/size_in_watts.h5 -o {d}/out.h5", 2, "/events/size: unit is not J"},
    // Values.
    {"nan_size", "gs-shuffle", "-i {f}/nan.h5 -o {d}/out.h5", 2, "non-finite value at event 3"},
    {"inf_onset", "gs-shuffle", "-i {f}/inf.h5 -o {d}/out.h5", 2, "non-finite value at event 5"},
    {"negative_duration", "gs-shuffle", "-i {f}/negative.h5 -o {d}/out.h5", 2, "negative duration or size at event 2"},
    {"onsets_out_of_order", "gs-shuffle", "-i {f}/unsorted.h5 -o {d}/out.h5", 2, "onsets decrease at event 8"},
    {"empty_catalog", "gs-shuffle", "-i {f}/empty.h5 -o {d}/out.h5", 2, "{f}/empty.h5: /events: fewer than 2 events"},
    {"single_event", "gs-shuffle", "-i {f}/one.h5 -o {d}/out.h5", 2, "fewer than 2 events"},
    // Schemas (exact messages: SchemaEvolution below).
    {"newer_version", "gs-shuffle", "-i {f}/newer.h5 -o {d}/out.h5", 2, "schema version 2 is not readable"},
    {"version_zero", "gs-shuffle", "-i {f}/v0.h5 -o {d}/out.h5", 2, "schema version 0 is not readable"},
    {"version_is_text", "gs-shuffle", "-i {f}/version_text.h5 -o {d}/out.h5", 2, "attribute schema_version is not an integer"},
    {"foreign_hdf5", "gs-shuffle", "-i {f}/foreign.h5 -o {d}/out.h5", 2, "not a granseis file (no schema attribute)"},
    {"catalog_to_gs_events", "gs-events", "-i {f}/good.h5 -o {d}/out.h5", 2, "is a granseis.catalog file, expected granseis.series"},
    {"catalog_to_gs_spectrum", "gs-spectrum", "-i {f}/good.h5 -o {d}/out.h5", 2, "is a granseis.catalog file, expected granseis.series"},
    {"catalog_to_gs_bow_wave", "gs-bow-wave", "-i {f}/good.h5 -o {d}/out.txt", 2, "is a granseis.catalog file, expected granseis.state"},
    // Zero and negative thresholds and counts.
    {"zero_threshold", "gs-events", "-i {f}/good.h5 -o {d}/out.h5 --threshold 0", 1, "must be finite and > 0"},
    {"inf_threshold", "gs-events", "-i {f}/good.h5 -o {d}/out.h5 --threshold inf", 1, "must be finite and > 0"},
    {"zero_chunk", "gs-events", "-i {f}/good.h5 -o {d}/out.h5 --chunk 0", 1, "--chunk"},
    {"negative_shuffles", "gs-shuffle", "-i {f}/good.h5 -o {d}/out.h5 -k -1", 1, "--count"},
    {"negative_block", "gs-shuffle", "-i {f}/good.h5 -o {d}/out.h5 --block -1", 1, "--block"},
    {"negative_drift_sigma", "gs-synth", "-o {d}/out.h5 --drift-block 100 --drift-sigma -1", 1, "--drift-sigma"},
    {"zero_s_min", "gs-synth", "-o {d}/out.h5 --s-min 0", 1, "--s-min"},
    {"negative_rest_mean", "gs-synth", "-o {d}/out.h5 --rest-mean -2", 1, "--rest-mean"},
    {"zero_events", "gs-synth", "-o {d}/out.h5 --events 0", 1, "--events"},
    {"zero_t_end", "gs-synth", "-o {d}/out.h5 --model etas --t-end 0", 1, "--t-end"},
    {"zero_band_lo", "gs-spectrum", "-i {f}/good.h5 -o {d}/out.h5 --band-lo 0", 1, "--band-lo"},
    {"tiny_segment", "gs-spectrum", "-i {f}/good.h5 -o {d}/out.h5 --segment 8", 1, "--segment"},
    {"text_for_number", "gs-synth", "-o {d}/out.h5 --beta two", 1, "--beta"},
    {"unknown_model", "gs-synth", "-o {d}/out.h5 --model poisson", 1, "--model"},
    // Contradictory flags.
    {"s_max_equals_s_min", "gs-synth", "-o {d}/out.h5 --s-min 2 --s-max 2", 1, "--s-max must exceed --s-min"},
    {"empty_band", "gs-spectrum", "-i {f}/good.h5 -o {d}/out.h5 --band-lo 5 --band-hi 5", 1, "--band-hi must exceed --band-lo"},
    {"seed_given_twice", "gs-synth", "-o {d}/out.h5 --seed 1 --seed 2", 1, "--seed"},
    {"output_given_twice", "gs-shuffle", "-i {f}/good.h5 -o {d}/out.h5 -o {d}/out2.h5", 1, "--out"},
};
INSTANTIATE_TEST_SUITE_P(Analysis, BadCatalogs, ::testing::ValuesIn(kBadCatalogs),
                         [](const auto& p) { return std::string(p.param.name); });

// ---- schema evolution ----------------------------------------------------------------------

class SchemaEvolution : public ScratchDir {};

TEST_F(SchemaEvolution, NewerVersionIsRefusedWithTheExactMessage) {
  write_catalog_file(path("newer.h5"), sample_catalog(5), {}, {"granseis.catalog", 2});
  const auto r = run_tool("gs-shuffle", "-i " + path("newer.h5") + " -o " + path("out.h5"), path(""));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "gs-shuffle: error: " + path("newer.h5") +
                       ": granseis.catalog schema version 2 is not readable by this granseis "
                       "(reads versions 1..1)\n");
  EXPECT_FALSE(fs::exists(path("out.h5")));
}

TEST_F(SchemaEvolution, ForeignHdf5IsRefusedWithTheExactMessage) {
  {
    auto f = gs::io::File::open(path("foreign.h5"), gs::io::Mode::write);
    f.write("/events/onset", std::vector<double>{1, 2}, "s");
    f.close();
  }
  const auto r = run_tool("gs-shuffle", "-i " + path("foreign.h5") + " -o " + path("out.h5"), path(""));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "gs-shuffle: error: " + path("foreign.h5") +
                       ": not a granseis file (no schema attribute), expected granseis.catalog\n");
}

// Versions only add: a v1 file with datasets, groups and attributes this granseis does not
// know is read, and gives the same result as the plain file.
TEST_F(SchemaEvolution, VersionOneWithUnknownAdditionsIsRead) {
  const auto c = sample_catalog(9);
  write_catalog_file(path("plain.h5"), c);
  write_catalog_file(path("extended.h5"), c, [&](gs::io::File& f) {
    f.write("/events/moment_magnitude", std::vector<double>(c.count(), 2.5), "1");
    f.write("/future/index", std::vector<std::int64_t>{1, 2, 3}, "1");
    f.set_attr("/events", "detector", std::string("a future one"));
    f.set_attr("/", "schema_note", std::string("written by a later granseis"));
  });
  for (const char* in : {"plain.h5", "extended.h5"}) {
    const auto r = run_tool("gs-shuffle", std::string("-q -k 4 --seed 5 -i ") + path(in) + " -o " +
                                              path(std::string("shuf-") + in), path(""));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto a = gs::seismic::load_shuffles(path("shuf-plain.h5"));
  const auto b = gs::seismic::load_shuffles(path("shuf-extended.h5"));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].onset, b[k].onset);
    EXPECT_EQ(a[k].size, b[k].size);
  }
  const auto info = run_tool("gs-info", path("extended.h5"), path(""));
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("/events/moment_magnitude"), std::string::npos) << info.out;
}

// ---- output failures -------------------------------------------------------------------------

// Runs `script` (sh) in a private mount namespace, so it may mount a tmpfs or a read-only
// bind mount that nobody else sees and that vanishes with it. Empty result: not possible here.
std::string unshare_command() {
  static const std::string cmd = [] {
    const std::string c = ::geteuid() == 0 ? "unshare -m" : "unshare -rm";
    const std::string probe = c + " sh -c 'mount --make-rprivate / && mount -t tmpfs -o size=4k tmpfs /mnt' >/dev/null 2>&1";
    return std::system(probe.c_str()) == 0 ? c : std::string();
  }();
  return cmd;
}

ToolResult run_in_namespace(const std::string& setup, const std::string& command, const std::string& dir) {
  std::ofstream(dir + "/ns.sh") << "set -e\nmount --make-rprivate /\n" << setup << "\nset +e\n"
                                << "( " << command << " ) >" << dir << "/.stdout 2>" << dir << "/.stderr </dev/null\n"
                                << "rc=$?\nls -A " << dir << "/mnt > " << dir << "/listing\n"
                                << "exit $rc\n";
  const int status = std::system((unshare_command() + " sh " + dir + "/ns.sh").c_str());
  ToolResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::stringstream e;
  e << std::ifstream(dir + "/.stderr").rdbuf();
  r.err = e.str();
  return r;
}

std::string listing(const std::string& dir) {
  std::stringstream s;
  s << std::ifstream(dir + "/listing").rdbuf();
  return s.str();
}

class OutputFailures : public ScratchDir {
 protected:
  void SetUp() override {
    ScratchDir::SetUp();
    if (unshare_command().empty()) GTEST_SKIP() << "needs unshare -m and mount (a private mount namespace)";
    fs::create_directories(path("mnt"));
    write_catalog_file(path("c.h5"), sample_catalog(30));
  }
};

TEST_F(OutputFailures, ReadOnlyDirectoryIsExitFourAndLeavesNothing) {
  const std::string ro = "mount --bind " + path("mnt") + " " + path("mnt") + "\nmount -o remount,bind,ro " + path("mnt");
  for (const auto& [tool, args] : std::vector<std::pair<std::string, std::string>>{
           {"gs-synth", "-o " + path("mnt/out.h5")},
           {"gs-shuffle", "-k 3 -i " + path("c.h5") + " -o " + path("mnt/out.h5")},
           {"gs-synth", "-o " + path("mnt/new/dir/out.h5")}}) {
    const auto r = run_in_namespace(ro, tool_path(tool) + " -q " + args, path(""));
    EXPECT_EQ(r.exit_code, 4) << tool << " " << args << ": " << r.err;
    EXPECT_TRUE(is_one_line_error(r, tool)) << r.err;
    EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
    EXPECT_EQ(listing(path("")), "") << "left behind in the read-only directory";
  }
}

// A full disk at every point of the write: tmpfs sizes from one page up to one that fits
// (a 20000-event catalog is about 0.8 MiB), and one already full when the tool starts.
// Each run either succeeds with a complete, readable file or exits 4 leaving no file at all.
// Every output location is tried before the work starts (issue 16): a read-only --state-out
// or --tables directory is exit 4 before gs-shear or gs-relax even reads its input (which,
// here a catalog, would be exit 2), and before gs-stats writes its primary output (the fault
// point would kill it, exit 137, when it commits one).
TEST_F(OutputFailures, UnwritableOutputIsFoundBeforeTheWork) {
  const std::string ro = "mount --bind " + path("mnt") + " " + path("mnt") + "\nmount -o remount,bind,ro " + path("mnt");
  for (const auto& [tool, args] : std::vector<std::pair<std::string, std::string>>{
           {"gs-shear", "-i " + path("c.h5") + " -o " + path("s.h5") + " --state-out " + path("mnt/f.h5") + " --distance 1e-3"},
           {"gs-shear", "-i " + path("c.h5") + " -o " + path("s.h5") + " --state-out " + path("f.h5") + " --checkpoint " +
                            path("mnt/ck.h5") + " --distance 1e-3"},
           {"gs-relax", "-i " + path("c.h5") + " -o " + path("mnt/r.h5")},
           {"gs-stats", "-i " + path("c.h5") + " -o " + path("st.h5") + " --tables " + path("mnt/t")},
           {"gs-spectrum", "-i " + path("c.h5") + " -o " + path("p.h5") + " --table " + path("mnt/p.txt")},
           {"gs-export", "state -i " + path("c.h5") + " -o " + path("t.txt") + " --xyz " + path("mnt/t.xyz")}}) {
    const auto r = run_in_namespace(ro, "GRANSEIS_FAULT=output-commit:1 " + tool_path(tool) + " -q " + args, path(""));
    EXPECT_EQ(r.exit_code, 4) << tool << " " << args << ": " << r.err;
    EXPECT_TRUE(is_one_line_error(r, tool)) << r.err;
    EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
    EXPECT_EQ(listing(path("")), "");
    for (const char* f : {"s.h5", "s.h5.partial", "f.h5", "st.h5", "p.h5", "t.txt"}) EXPECT_FALSE(fs::exists(path(f))) << f;
  }
}

// A secondary output that fails after the primary one was committed (a full disk under
// --tables): exit 4, and the primary output is removed too (docs/reliability.md: exit 4
// leaves no output), for gs-stats and gs-exponents.
TEST_F(OutputFailures, FailedSecondaryOutputTakesThePrimaryWithIt) {
  const std::string full = "mount -t tmpfs -o size=64k tmpfs " + path("mnt") + "\ndd if=/dev/zero of=" + path("mnt/filler") +
                           " bs=4k 2>/dev/null || true";
  auto r = run_in_namespace(full, tool_path("gs-stats") + " -q --min-tail 5 -i " + path("c.h5") + " -o " + path("st.h5") +
                                      " --tables " + path("mnt/t"), path(""));
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_TRUE(is_one_line_error(r, "gs-stats")) << r.err;
  EXPECT_FALSE(fs::exists(path("st.h5"))) << "the primary output outlived the failed tables";
  ASSERT_EQ(run_tool("gs-stats", "-q --min-tail 5 -i " + path("c.h5") + " -o " + path("st.h5"), path("")).exit_code, 0);
  r = run_in_namespace(full, tool_path("gs-exponents") + " -q -i " + path("st.h5") + " -o " + path("e.h5") + " --table " +
                                 path("mnt/e.txt"), path(""));
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_FALSE(fs::exists(path("e.h5"))) << "the primary output outlived the failed table";
}

TEST_F(OutputFailures, FullDiskIsExitFourAndLeavesNoFileAtAnyFillLevel) {
  int failed = 0, succeeded = 0;
  std::set<std::string> messages;
  for (int kib : {0, 4, 16, 64, 128, 256, 384, 512, 640, 768, 2048}) {
    // 0: a 64 KiB tmpfs filled up beforehand by another file.
    std::string setup = "mount -t tmpfs -o size=" + std::to_string(kib ? kib : 64) + "k tmpfs " + path("mnt");
    if (kib == 0) setup += "\ndd if=/dev/zero of=" + path("mnt/filler") + " bs=4k 2>/dev/null || true";
    const std::string run = tool_path("gs-synth") + " -q --events 20000 --seed 3 -o " + path("mnt/out.h5") +
                            " && cp " + path("mnt/out.h5") + " " + path("copied.h5");
    const auto r = run_in_namespace(setup, run, path(""));
    const std::string others = kib == 0 ? "filler\n" : "";
    if (r.exit_code == 0) {
      ++succeeded;
      EXPECT_EQ(gs::seismic::load_catalog(path("copied.h5")).count(), 20000u);
      continue;
    }
    ++failed;
    EXPECT_EQ(r.exit_code, 4) << kib << " KiB: " << r.err;
    ASSERT_TRUE(is_one_line_error(r, "gs-synth")) << kib << " KiB: " << r.err;
    EXPECT_NE(r.err.find(path("mnt/out.h5.partial")), std::string::npos) << r.err;
    EXPECT_EQ(listing(path("")), others) << kib << " KiB: a file was left on the full disk";
    messages.insert(r.err.substr(r.err.find(".partial: ") + 10));
  }
  EXPECT_GT(failed, 5);
  EXPECT_GT(succeeded, 0) << "the largest tmpfs should have fit the catalog";
  // The failure surfaced at different stages of the write (create, data, flush/close).
  EXPECT_GE(messages.size(), 3u) << ::testing::PrintToString(messages);
}

TEST_F(OutputFailures, OutputThatIsADirectoryIsExitFourAndKeepsIt) {
  fs::create_directories(path("adir"));
  const auto r = run_tool("gs-synth", "-q -o " + path("adir"), path(""));
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_TRUE(is_one_line_error(r, "gs-synth")) << r.err;
  EXPECT_TRUE(fs::is_directory(path("adir")));
  EXPECT_FALSE(fs::exists(path("adir.partial")));
}

}  // namespace
