// gs-synth -> gs-shuffle -> gs-stats, run as a user runs them: the shuffle test must find no
// difference for independent events and a clear one for genuine (ETAS) triggering.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>
#include <sstream>
#include <iterator>

#include "io/hdf5.hpp"
#include "run_tool.hpp"
#include "seismic/catalog_file.hpp"
#include "seismic/random.hpp"
#include "seismic/shuffle.hpp"

namespace {

class StatsCli : public ScratchDir {
 protected:
  // z of c(0) against the shuffled ensemble's mean and spread.
  double c0_z(const std::string& synth_args) {
    EXPECT_EQ(run_tool("gs-synth", "-q --seed 5 -o " + path("c.h5") + " " + synth_args, path("")).exit_code, 0);
    EXPECT_EQ(run_tool("gs-shuffle", "-q -k 30 --seed 6 -i " + path("c.h5") + " -o " + path("s.h5"), path("")).exit_code, 0);
    const auto r = run_tool("gs-stats", "-q --bootstrap 20 --s-c 1e-6 -i " + path("c.h5") + " --shuffles " +
                                            path("s.h5") + " -o " + path("st.h5") + " --tables " + path("tables"),
                            path(""));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const auto f = gs::io::File::open(path("st.h5"), gs::io::Mode::read);
    omori_p0 = f.attr_double("/significance/omori/class_0", "p");
    const auto lag = f.read_doubles("/correlation/lag");
    const auto c = f.read_doubles("/correlation/c");
    const auto mean = f.read_doubles("/correlation/shuffled_mean");
    const auto sd = f.read_doubles("/correlation/shuffled_sd");
    for (std::size_t k = 0; k < lag.size(); ++k)
      if (lag[k] == 0) return (c[k] - mean[k]) / sd[k];
    ADD_FAILURE() << "no lag 0";
    return 0;
  }
  double omori_p0 = 0;  // chi-square p of the smallest class's Omori rate vs the members
};

// Durations are kept short (t0 = 10 us against rest times >= 10 ms): the null model permutes
// sizes apart from durations, so with long, size-dependent durations even independent
// events' Omori delays (which include the mainshock's duration) differ from the shuffles'.
TEST_F(StatsCli, ShuffleTestSeesNothingInIndependentEvents) {
  const double z = c0_z("--model independent --events 4000 --t0 1e-5 --rest pareto --rest-exponent 0.5 --rest-min 0.01");
  EXPECT_LT(std::abs(z), 4.0);
  EXPECT_GT(omori_p0, 1e-4);
  // Every statistic has its table, and the summary lists the fitted numbers.
  for (const char* t : {"sizes", "duration", "interevent_tau", "ratio", "correlation", "size_rest", "productivity_actual",
                        "omori_actual", "bath_actual", "productivity_shuffled", "summary"}) {
    EXPECT_TRUE(std::filesystem::exists(path(std::string("tables/") + t + ".txt"))) << t;
  }
  std::ifstream summary(path("tables/summary.txt"));
  std::string text((std::istreambuf_iterator<char>(summary)), {});
  EXPECT_NE(text.find("\nbeta "), std::string::npos);
  EXPECT_NE(text.find("\nalpha "), std::string::npos);
}

// gs-exponents gathers what gs-stats fitted: beta of a synthetic catalog drawn with the
// paper's beta = 1.5 is the one gs-stats stored, beside the paper's value, for every study.
TEST_F(StatsCli, ExponentsGatherTheFittedValuesBesideThePapers) {
  ASSERT_EQ(run_tool("gs-synth", "-q --seed 5 --beta 1.5 --events 3000 -o " + path("c.h5"), path("")).exit_code, 0);
  ASSERT_EQ(run_tool("gs-shuffle", "-q -k 5 --seed 6 -i " + path("c.h5") + " -o " + path("s.h5"), path("")).exit_code, 0);
  ASSERT_EQ(run_tool("gs-stats", "-q --bootstrap 10 -i " + path("c.h5") + " --shuffles " + path("s.h5") + " -o " +
                                     path("st.h5"), path("")).exit_code, 0);
  const auto r = run_tool("gs-exponents", "-q -i " + path("st.h5") + " " + path("st.h5") + " --study a b --spectrum - - -o " +
                                              path("e.h5") + " --table " + path("e.txt"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto st = gs::io::File::open(path("st.h5"), gs::io::Mode::read);
  const double beta = st.attr_double("/sizes", "beta");
  EXPECT_NEAR(beta, 1.5, 0.1);  // the generator's exponent, recovered
  const auto e = gs::io::File::open(path("e.h5"), gs::io::Mode::read);
  EXPECT_EQ(e.read_string("/studies"), "a\nb\n");
  EXPECT_EQ(e.read_doubles("/exponents/beta/value"), (std::vector<double>{beta, beta}));
  EXPECT_EQ(e.attr_double("/exponents/beta", "paper"), 1.5);
  EXPECT_EQ(e.read_doubles("/events"), (std::vector<double>{3000, 3000}));
  std::ifstream table(path("e.txt"));
  std::string text((std::istreambuf_iterator<char>(table)), {});
  EXPECT_NE(text.find("# a: fitted exponents"), std::string::npos) << text;
  EXPECT_NE(text.find("# b: fitted exponents"), std::string::npos) << text;
  // Inputs and names must pair up; a stats file without /summary is refused, naming it.
  const auto bad = run_tool("gs-exponents", "-q -i " + path("st.h5") + " --study a b -o " + path("x.h5"), path(""));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--study"), std::string::npos) << bad.err;
  const auto wrong = run_tool("gs-exponents", "-q -i " + path("c.h5") + " -o " + path("x.h5"), path(""));
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_NE(wrong.err.find("expected granseis.stats"), std::string::npos) << wrong.err;
}

TEST_F(StatsCli, ShuffleTestFindsEtasTriggering) {
  // Branching ratio K·(beta−1)/(beta−1−alpha) = 0.8: big events are followed within c..seconds by their
  // aftershocks, so log S_i and log tau_w,i+1 anticorrelate far beyond the null spread.
  const double z = c0_z("--model etas --t-end 3000 --mu 0.5 --alpha 0.5 --beta 2 --K 0.4 --c 0.01 --p 1.3");
  EXPECT_LT(z, -5.0);
  // Aftershocks arrive early after their mainshock: the Omori rate is far from the null's.
  EXPECT_LT(omori_p0, 1e-10);
  // ... so the binned next rest time (fig. crltnFunction a) falls with the size: the geometric
  // mean after the largest well-filled S bin is well below that after the smallest.
  const auto f = gs::io::File::open(path("st.h5"), gs::io::Mode::read);
  const auto count = f.read_doubles("/size_rest/count"), mean = f.read_doubles("/size_rest/y_mean"),
             sem = f.read_doubles("/size_rest/y_sem");
  std::size_t first = count.size(), last = 0;
  for (std::size_t k = 0; k < count.size(); ++k)
    if (count[k] >= 20) {
      first = std::min(first, k);
      last = k;
    }
  ASSERT_LT(first, last);
  EXPECT_LT(mean[last] + 3 * sem[last], mean[first] - 3 * sem[first]) << "log10 tau_w: " << mean[first] << " -> " << mean[last];
}

// gs-stats streams the shuffles file member by member: a member that cannot be read or is
// invalid is a bad input (exit 2, one line naming the file and the member), never a
// statistic quietly skipped; a file for another catalog is refused before any statistic.
TEST_F(StatsCli, BadShuffleMemberIsABadInput) {
  ASSERT_EQ(run_tool("gs-synth", "-q --events 300 --seed 2 -o " + path("c.h5"), path("")).exit_code, 0);
  ASSERT_EQ(run_tool("gs-shuffle", "-q -k 6 -i " + path("c.h5") + " -o " + path("s.h5"), path("")).exit_code, 0);
  {  // NaN at member 4, event 7
    const hid_t file = H5Fopen(path("s.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const hid_t d = H5Dopen2(file, "/shuffles/size", H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    const hsize_t start[2] = {4, 7}, one[2] = {1, 1};
    H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, one, nullptr);
    const hid_t mem = H5Screate_simple(2, one, nullptr);
    const double nan = std::nan("");
    EXPECT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, &nan), 0);
    H5Sclose(mem);
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(file);
  }
  const auto r = run_tool("gs-stats", "-q --min-tail 10 -i " + path("c.h5") + " --shuffles " + path("s.h5") + " -o " +
                                          path("out.h5"), path(""));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(is_one_line_error(r, "gs-stats")) << r.err;
  EXPECT_NE(r.err.find(path("s.h5") + ": /shuffles member 4: catalog: non-finite value at event 7"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("out.h5")));

  ASSERT_EQ(run_tool("gs-synth", "-q --events 301 --seed 2 -o " + path("c301.h5"), path("")).exit_code, 0);
  const auto other = run_tool("gs-stats", "-q -i " + path("c301.h5") + " --shuffles " + path("s.h5") + " -o " +
                                              path("out.h5"), path(""));
  EXPECT_EQ(other.exit_code, 2) << other.err;
  EXPECT_NE(other.err.find("shuffles have 300 events, the catalog " + path("c301.h5") + " has 301"), std::string::npos)
      << other.err;
}

TEST_F(StatsCli, EmptyOrTinyCatalogIsAClearError) {
  ASSERT_EQ(run_tool("gs-synth", "-q --events 1 -o " + path("one.h5"), path("")).exit_code, 0);
  const auto r = run_tool("gs-stats", "-i " + path("one.h5") + " -o " + path("out.h5"), path(""));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(is_one_line_error(r, "gs-stats")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("out.h5")));
}

// Issue 14, point 3: without --shuffles the tables are still written (the ratio table's
// shuffled columns NaN, not missing), exit 0; the summary goes to stdout (results), not
// stderr, and -q drops it.
TEST_F(StatsCli, TablesWithoutShufflesAndSummaryOnStdout) {
  ASSERT_EQ(run_tool("gs-synth", "-q --events 3000 --seed 3 -o " + path("c.h5"), path("")).exit_code, 0);
  const auto r = run_tool("gs-stats", "--bootstrap 5 -i " + path("c.h5") + " -o " + path("st.h5") + " --tables " +
                                          path("tables"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nbeta "), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("\nbeta "), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(path("st.h5")));
  std::ifstream ratio(path("tables/ratio.txt"));
  std::string line;
  int rows = 0;
  while (std::getline(ratio, line)) {
    if (line.empty() || line[0] == '#') continue;
    ++rows;
    std::istringstream cols(line);
    std::vector<std::string> v{std::istream_iterator<std::string>(cols), {}};
    ASSERT_EQ(v.size(), 5u) << line;
    EXPECT_EQ(v[3], "nan");
  }
  EXPECT_GT(rows, 10);
  for (const auto& e : std::filesystem::recursive_directory_iterator(path("")))
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
  const auto q = run_tool("gs-stats", "-q --bootstrap 5 -i " + path("c.h5") + " -o " + path("st2.h5"), path(""));
  EXPECT_EQ(q.exit_code, 0);
  EXPECT_EQ(q.out, "");
}

// All or nothing: when the tables cannot be written (their directory is a file), gs-stats
// fails with exit 4 and leaves no stats.h5, and no partial files, behind.
TEST_F(StatsCli, NoFinishedLookingStatsBesideMissingTables) {
  ASSERT_EQ(run_tool("gs-synth", "-q --events 2000 --seed 3 -o " + path("c.h5"), path("")).exit_code, 0);
  std::ofstream(path("tables")) << "not a directory\n";
  const auto r = run_tool("gs-stats", "-q --bootstrap 5 -i " + path("c.h5") + " -o " + path("st.h5") + " --tables " +
                                          path("tables"), path(""));
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_TRUE(is_one_line_error(r, "gs-stats")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("st.h5")));
  for (const auto& e : std::filesystem::directory_iterator(path("")))
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
}

// gs-shuffle --block: the file records the block and its members are the library's block
// shuffles of the same seeds (a drifting gs-synth catalog, so that blocks matter).
TEST_F(StatsCli, BlockShufflesAreRecordedAndStayInTheirBlocks) {
  ASSERT_EQ(run_tool("gs-synth", "-q --events 800 --t0 0.02 --gamma 1.2 --rest-mean 1 --drift-block 100 --drift-sigma 1 "
                                 "--seed 4 -o " + path("c.h5"), path("")).exit_code, 0);
  const auto made = gs::io::File::open(path("c.h5"), gs::io::Mode::read);
  EXPECT_EQ(made.attr_double("/events", "synthetic_drift_block"), 100.0);
  EXPECT_EQ(made.attr_double("/events", "synthetic_drift_sigma"), 1.0);
  ASSERT_EQ(run_tool("gs-shuffle", "-q -k 3 --seed 3 --model whole-event --block 50 -i " + path("c.h5") + " -o " +
                     path("b.h5"), path("")).exit_code, 0);
  EXPECT_EQ(gs::io::File::open(path("b.h5"), gs::io::Mode::read).attr_double("/shuffles", "block"), 50.0);
  const auto catalog = gs::seismic::load_catalog(path("c.h5"));
  const gs::seismic::ShufflesFile file(path("b.h5"));
  for (std::size_t k = 0; k < 3; ++k) {
    const auto want = gs::seismic::shuffle_catalog(catalog, gs::seismic::derive_seed(3, k),
                                                   gs::seismic::NullModel::whole_event, 50.0);
    const auto got = file.member(k);
    EXPECT_EQ(got.onset, want.onset) << k;
    EXPECT_EQ(got.size, want.size) << k;
  }
  EXPECT_EQ(file.block(), 50.0);
  ASSERT_EQ(run_tool("gs-shuffle", "-q -k 1 --seed 3 --model whole-event -i " + path("c.h5") + " -o " + path("w.h5"),
                     path("")).exit_code, 0);
  EXPECT_EQ(gs::io::File::open(path("w.h5"), gs::io::Mode::read).attr_double("/shuffles", "block"), 0.0);
  // The paper's shuffles in blocks: gs-stats makes its whole-event members within the same blocks.
  ASSERT_EQ(run_tool("gs-shuffle", "-q -k 5 --seed 3 --block 50 -i " + path("c.h5") + " -o " + path("p.h5"), path("")).exit_code, 0);
  const auto r = run_tool("gs-stats", "-q --bootstrap 5 --s-c 1e-6 -i " + path("c.h5") + " --shuffles " + path("p.h5") +
                                          " -o " + path("st.h5"), path(""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto st = gs::io::File::open(path("st.h5"), gs::io::Mode::read);
  EXPECT_EQ(st.attr_int("/significance_whole_event", "generated"), 1);
  EXPECT_EQ(st.attr_double("/significance_whole_event", "block"), 50.0);
}

// Issue 14, point 1, as a user runs it: an iid catalog whose durations grow with size. The
// paper's shuffle flags every tested Omori class; the whole-event tests, generated beside it
// or from gs-shuffle --model whole-event, do not, and the files say which model is which.
TEST_F(StatsCli, WholeEventNullModelBesideThePapers) {
  ASSERT_EQ(run_tool("gs-synth", "-q --model independent --events 6000 --beta 1.5 --t0 0.02 --gamma 1.2 --rest "
                                 "exponential --rest-mean 1 --seed 7 -o " + path("c.h5"), path("")).exit_code, 0);
  ASSERT_EQ(run_tool("gs-shuffle", "-q -k 30 --seed 3 -i " + path("c.h5") + " -o " + path("paper.h5"), path("")).exit_code, 0);
  ASSERT_EQ(run_tool("gs-shuffle", "-q -k 30 --seed 3 --model whole-event -i " + path("c.h5") + " -o " + path("whole.h5"),
                     path("")).exit_code, 0);
  EXPECT_EQ(gs::io::File::open(path("paper.h5"), gs::io::Mode::read).attr_string("/shuffles", "model"), "paper");
  EXPECT_EQ(gs::io::File::open(path("whole.h5"), gs::io::Mode::read).attr_string("/shuffles", "model"), "whole_event");
  for (const char* shuffles : {"paper", "whole"}) {
    SCOPED_TRACE(shuffles);
    const std::string st = path(std::string("st_") + shuffles + ".h5");
    const auto r = run_tool("gs-stats", "-q --bootstrap 5 --s-c 1e-6 -i " + path("c.h5") + " --shuffles " +
                                            path(std::string(shuffles) + ".h5") + " -o " + st, path(""));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto f = gs::io::File::open(st, gs::io::Mode::read);
    const bool paper = std::string(shuffles) == "paper";
    EXPECT_EQ(f.attr_string("/catalog", "null_model"), paper ? "paper" : "whole_event");
    EXPECT_EQ(f.attr_int("/significance_whole_event", "generated"), paper ? 1 : 0);
    EXPECT_EQ(f.attr_int("/significance_whole_event", "members"), 30);
    double smallest_paper = 1, smallest_whole = 1;
    int tested = 0;
    for (int k = 0; f.exists("/significance/omori/class_" + std::to_string(k)); ++k) {
      const std::string c = "/omori/class_" + std::to_string(k);
      if (f.attr_int("/significance" + c, "too_few")) {
        EXPECT_TRUE(std::isnan(f.attr_double("/significance" + c, "p")));
        continue;
      }
      ++tested;
      smallest_paper = std::min(smallest_paper, f.attr_double("/significance" + c, "p"));
      smallest_whole = std::min(smallest_whole, f.attr_double("/significance_whole_event" + c, "p"));
    }
    EXPECT_GE(tested, 3);
    if (paper) {
      EXPECT_LT(smallest_paper, 1e-10);
    }
    EXPECT_GT(smallest_whole, 1e-4);  // several classes: a Bonferroni-safe bound
  }
}

}  // namespace
