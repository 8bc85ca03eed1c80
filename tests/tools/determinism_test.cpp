// Same inputs and seed, same bits: the analysis tools' data (every dataset and attribute
// outside /provenance, byte for byte) do not change from run to run or with the OpenMP
// thread count. Provenance differs by design (timestamps, command line).
#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <map>

#include "core/error.hpp"
#include "io/hdf5.hpp"
#include "run_tool.hpp"

namespace {

// Every dataset's raw bytes (in its native type) and every attribute's text, by path.
std::map<std::string, std::string> data_of(const std::string& path) {
  const auto f = gs::io::File::open(path, gs::io::Mode::read);
  std::map<std::string, std::string> out;
  std::function<void(const std::string&)> walk = [&](const std::string& group) {
    for (const auto& a : f.attrs(group)) {
      std::string v;
      try {
        v = f.attr_string(group, a);
      } catch (const gs::Error&) {
        const double d = f.attr_double(group, a);
        v.assign(reinterpret_cast<const char*>(&d), sizeof d);
      }
      out[group + "@" + a] = v;
    }
    for (const auto& name : f.list(group)) {
      const std::string p = (group == "/" ? "" : group) + "/" + name;
      if (p == "/provenance") continue;
      if (!f.is_dataset(p)) {
        walk(p);
        continue;
      }
      gs::io::Handle d(H5Dopen2(f.id(), p.c_str(), H5P_DEFAULT));
      gs::io::Handle ftype(H5Dget_type(d.get()));
      gs::io::Handle type(H5Tget_native_type(ftype.get(), H5T_DIR_ASCEND));
      gs::io::Handle space(H5Dget_space(d.get()));
      const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
      std::string bytes(n * H5Tget_size(type.get()), '\0');
      if (!bytes.empty()) {
        EXPECT_GE(H5Dread(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()), 0) << p;
      }
      out[p] = bytes;
      for (const auto& a : f.attrs(p)) out[p + "@" + a] = f.attr_string(p, a);
    }
  };
  walk("/");
  return out;
}

class Determinism : public ScratchDir {
 protected:
  void TearDown() override {
    ::unsetenv("OMP_NUM_THREADS");
    ScratchDir::TearDown();
  }
  void run(const std::string& tool, const std::string& args) {
    const auto r = run_tool(tool, "-q " + args, path(""));
    ASSERT_EQ(r.exit_code, 0) << tool << " " << args << ": " << r.err;
  }
};

TEST_F(Determinism, SynthIsBitIdenticalRunToRunAndSeedSensitive) {
  for (const char* model : {"independent", "etas"}) {
    const std::string common = std::string("--model ") + model + " --events 500 --t-end 300 --replicas 3 ";
    run("gs-synth", common + "--seed 11 -o " + path("a.h5"));
    run("gs-synth", common + "--seed 11 -o " + path("b.h5"));
    run("gs-synth", common + "--seed 12 -o " + path("c.h5"));
    const auto a = data_of(path("a.h5"));
    EXPECT_GT(a.at("/events/size").size(), 100u) << model;
    EXPECT_EQ(a, data_of(path("b.h5"))) << model;
    EXPECT_NE(a.at("/events/size"), data_of(path("c.h5")).at("/events/size")) << model;
  }
}

TEST_F(Determinism, ShuffleIsBitIdenticalRunToRunAndForEveryThreadCount) {
  run("gs-synth", "--model etas --t-end 400 --replicas 2 --seed 5 -o " + path("cat.h5"));
  std::map<std::string, std::string> first;
  for (const char* threads : {"1", "2", "4", "1"}) {
    ::setenv("OMP_NUM_THREADS", threads, 1);
    run("gs-shuffle", "-k 20 --seed 9 -i " + path("cat.h5") + " -o " + path("s.h5"));
    const auto d = data_of(path("s.h5"));
    if (first.empty()) {
      first = d;
      EXPECT_GT(first.at("/shuffles/size").size(), 1000u);
    } else {
      EXPECT_EQ(d, first) << "OMP_NUM_THREADS=" << threads;
    }
  }
  run("gs-shuffle", "-k 20 --seed 10 -i " + path("cat.h5") + " -o " + path("other.h5"));
  EXPECT_NE(data_of(path("other.h5")).at("/shuffles/size"), first.at("/shuffles/size"));
}

// The provenance is where the runs differ; the data comparison above must not depend on it.
// gs-stats runs its bootstrap, the generated whole-event members and each member's own
// curves on several threads; the file is the same bits for every thread count.
TEST_F(Determinism, StatsIsBitIdenticalForEveryThreadCount) {
  run("gs-synth", "--model independent --events 3000 --t0 0.02 --gamma 1.2 --seed 5 -o " + path("cat.h5"));
  run("gs-shuffle", "-k 8 --seed 9 -i " + path("cat.h5") + " -o " + path("s.h5"));
  std::map<std::string, std::string> first;
  for (const char* threads : {"1", "2", "3"}) {
    ::setenv("OMP_NUM_THREADS", threads, 1);
    run("gs-stats", "--bootstrap 8 --s-c 1e-6 --s-c 1e-5 -i " + path("cat.h5") + " --shuffles " + path("s.h5") + " -o " +
                        path("st.h5"));
    const auto d = data_of(path("st.h5"));
    if (first.empty()) {
      first = d;
      EXPECT_EQ(d.count("/significance_whole_event/omori/class_0/member_mean"), 1u);
    } else {
      EXPECT_EQ(d, first) << "OMP_NUM_THREADS=" << threads;
    }
  }
}

TEST_F(Determinism, ProvenanceRecordsTheSeed) {
  run("gs-synth", "--seed 77 -o " + path("a.h5"));
  const auto f = gs::io::File::open(path("a.h5"), gs::io::Mode::read);
  EXPECT_EQ(f.attr_int("/provenance", "seed"), 77);
  EXPECT_EQ(data_of(path("a.h5")).count("/provenance"), 0u);
}

}  // namespace
