// The streamed gs-stats computation (compute_stats over an Ensemble: a few passes, one
// member in memory at a time) against the in-memory one it replaces (compute_stats_pooled:
// all K members held and pooled into one catalog): the same report, bit for bit — every
// dataset and attribute write_stats writes — on synthetic catalogs; the exact streamed order
// statistics against their direct counterparts; and memory that does not grow with K,
// measured by counting the heap bytes in use (this test binary replaces operator new).
#include <gtest/gtest.h>
#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "io/hdf5.hpp"
#include "io/schema.hpp"
#include "io/schemas.hpp"
#include "seismic/aftershock.hpp"
#include "seismic/catalog_file.hpp"
#include "seismic/random.hpp"
#include "seismic/shuffle.hpp"
#include "seismic/stats_ensemble.hpp"
#include "seismic/stats_report.hpp"
#include "seismic/stats_significance.hpp"
#include "seismic/synth.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

// --- heap accounting ----------------------------------------------------------------------
namespace {
std::atomic<long long> g_in_use{0}, g_peak{0};
void account(long long delta) {
  const long long now = g_in_use.fetch_add(delta, std::memory_order_relaxed) + delta;
  long long peak = g_peak.load(std::memory_order_relaxed);
  while (now > peak && !g_peak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
  }
}
void* counted_alloc(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  account(static_cast<long long>(malloc_usable_size(p)));
  return p;
}
void counted_free(void* p) noexcept {
  if (!p) return;
  account(-static_cast<long long>(malloc_usable_size(p)));
  std::free(p);
}
}  // namespace

void* operator new(std::size_t n) { return counted_alloc(n); }
void* operator new[](std::size_t n) { return counted_alloc(n); }
void operator delete(void* p) noexcept { counted_free(p); }
void operator delete[](void* p) noexcept { counted_free(p); }
void operator delete(void* p, std::size_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_free(p); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  void* p = std::malloc(n ? n : 1);
  if (p) account(static_cast<long long>(malloc_usable_size(p)));
  return p;
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p, const std::nothrow_t&) noexcept { counted_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { counted_free(p); }

namespace gs::seismic {
namespace {

// Every dataset and attribute of the report as write_stats writes it, values as their bits
// (NaN as "nan"), one line each: equal strings, equal files.
std::string bits(double v) {
  if (std::isnan(v)) return "nan";
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  std::ostringstream s;
  s << std::hex << u;
  return s.str();
}

void walk(const io::File& f, const std::string& path, std::ostringstream& out) {
  for (const std::string& a : f.attrs(path)) {
    out << path << "@" << a << " = ";
    try {
      out << f.attr_string(path, a);
    } catch (const InputError&) {
      out << bits(f.attr_double(path, a));
    }
    out << "\n";
  }
  if (f.is_dataset(path)) {
    out << path << " =";
    for (double v : f.read_doubles(path)) out << " " << bits(v);
    out << "\n";
    return;
  }
  for (const std::string& m : f.list(path)) walk(f, path == "/" ? "/" + m : path + "/" + m, out);
}

std::string fingerprint(const StatsReport& r, const std::string& name) {
  const std::string path = ::testing::TempDir() + "stats_stream_" + name + ".h5";
  {
    auto f = io::File::open(path, io::Mode::write);
    write_stats(f, r);
    f.close();
  }
  std::ostringstream out;
  walk(io::File::open(path, io::Mode::read), "/", out);
  std::remove(path.c_str());
  for (const auto& [stat, why] : r.skipped) out << "skipped " << stat << ": " << why << "\n";
  return out.str();
}

StatsOptions options(std::vector<double> s_c) {
  StatsOptions o;
  o.s_c = std::move(s_c);
  o.powerlaw.bootstrap = 10;
  o.powerlaw.min_tail = 20;
  return o;
}

Catalog independent(std::size_t n, int replicas, std::uint64_t seed) {
  IndependentParams p;
  p.n_events = n;
  p.size = {1.5, 1e-6, 1e-1};
  p.duration.t0 = 0.01;
  p.duration.sigma = 0.3;
  p.rest.kind = Renewal::pareto;
  p.rest.exponent = 0.8;
  Catalog c;
  for (int r = 0; r < replicas; ++r) {
    const Catalog part = synth_independent(p, seed + static_cast<std::uint64_t>(r), r);
    for (std::size_t i = 0; i < part.count(); ++i)
      c.push_back(part.onset[i], part.duration[i], part.size[i], part.peak[i], part.replica[i]);
  }
  return c;
}

Catalog etas() {
  EtasParams p;
  p.mu = 1.0;
  p.t_end = 3000;
  p.alpha = 0.4;
  p.K = 0.12;
  p.c = 1e-3;
  p.p = 1.3;
  p.duration.t0 = 1e-3;
  return synth_etas(p, 62).catalog;
}

void expect_streamed_equals_pooled(const Catalog& c, std::size_t K, const StatsOptions& o,
                                   const std::string& name, NullModel model = NullModel::paper) {
  const std::vector<Catalog> members = shuffle_ensemble(c, 99, K, model);
  const StatsReport pooled = compute_stats_pooled(c, members, o, model);
  const StatsReport streamed = compute_stats(c, ShuffledEnsemble(c, 99, K, model), o);
  const std::string a = fingerprint(pooled, name + "_pooled"), b = fingerprint(streamed, name + "_streamed");
  EXPECT_EQ(a, b);
  EXPECT_GT(a.size(), 1000u);
  // The view of members in memory streams the same way.
  EXPECT_EQ(fingerprint(compute_stats(c, EnsembleView(members, model), o), name + "_view"), b);
}

TEST(StreamedStats, EqualPooledOnIndependentReplicas) {
  const Catalog c = independent(4000, 3, 11);
  const StatsOptions o = options({1e-6, 3e-6, 2e-5});
  expect_streamed_equals_pooled(c, 12, o, "independent");
  const StatsReport r = compute_stats(c, ShuffledEnsemble(c, 99, 12), o);
  EXPECT_TRUE(r.skipped.empty()) << r.skipped.front().first << ": " << r.skipped.front().second;
  ASSERT_TRUE(r.aftershocks_shuffled && r.ratio && r.correlation && r.productivity_significance);
  EXPECT_EQ(r.interevent_shuffled.size(), 3u);
  EXPECT_EQ(r.ratio->r.members, 12u);
}

// compute_stats works on batches of members in parallel (one member per thread) and feeds
// every pooled accumulator the members in order: the same report, bit for bit, with 1, 2 or
// 3 threads (K = 5 fills no batch of 2 or 3 exactly), for either null model of the shuffles
// and the whole-event members generated beside the paper's; and, with 3 threads, still the
// in-memory computation's. Members of 6000 events take the radix sort (sort_ascending).
TEST(StreamedStats, SameBitsWithAnyNumberOfThreads) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#else
  const Catalog c = independent(6000, 2, 17);
  const StatsOptions o = options({1e-6, 1e-5});
  const int threads = omp_get_max_threads();
  for (NullModel model : {NullModel::paper, NullModel::whole_event}) {
    const std::string name = null_model_name(model);
    std::vector<std::string> prints;
    for (int t : {1, 2, 3}) {
      omp_set_num_threads(t);
      prints.push_back(fingerprint(compute_stats(c, ShuffledEnsemble(c, 7, 5, model), o), name + std::to_string(t)));
    }
    expect_streamed_equals_pooled(c, 5, o, "threads3_" + name, model);
    omp_set_num_threads(threads);
    EXPECT_GT(prints[0].size(), 1000u);
    EXPECT_EQ(prints[0], prints[1]) << name;
    EXPECT_EQ(prints[0], prints[2]) << name;
  }
#endif
}

// Paper shuffles get whole-event tests generated beside them; whole-event shuffles are their
// own whole-event tests. Both ways, streamed equals pooled.
TEST(StreamedStats, EqualPooledWithBothNullModels) {
  const Catalog c = independent(3000, 2, 13);
  const StatsOptions o = options({1e-6});
  expect_streamed_equals_pooled(c, 8, o, "whole_event", NullModel::whole_event);
  const StatsReport w = compute_stats(c, ShuffledEnsemble(c, 99, 8, NullModel::whole_event), o);
  ASSERT_TRUE(w.omori_whole_event && w.omori_significance);
  EXPECT_FALSE(w.whole_event_generated);
  EXPECT_EQ(w.omori_whole_event->shuffled[0].p_rank, w.omori_significance->shuffled[0].p_rank);
  StatsOptions o5 = o;
  o5.whole_event_members = 5;
  o5.whole_event_seed = 4;
  const StatsReport p = compute_stats(c, ShuffledEnsemble(c, 99, 8), o5);
  ASSERT_TRUE(p.omori_whole_event && p.productivity_whole_event);
  EXPECT_TRUE(p.whole_event_generated);
  EXPECT_EQ(p.whole_event_members, 5u);
  // The generated members are those gs-shuffle --model whole-event --seed 4 -k 5 writes.
  const auto direct = omori_vs_shuffled(c, 1e-6, shuffle_ensemble(c, 4, 5, NullModel::whole_event), o5.omori);
  EXPECT_EQ(p.omori_whole_event->shuffled[0].chi2, direct.shuffled[0].chi2);
  EXPECT_EQ(p.omori_whole_event->shuffled[0].p_rank, direct.shuffled[0].p_rank);
}

TEST(StreamedStats, EqualPooledOnEtas) {
  const Catalog c = etas();
  ASSERT_GT(c.count(), 2000u);
  expect_streamed_equals_pooled(c, 10, options({1e-6, 1e-5}), "etas");
}

TEST(StreamedStats, EqualPooledWhereStatisticsAreSkipped) {
  // 40 events: several statistics fail; the same ones, with the same reasons, both ways.
  const Catalog c = independent(40, 1, 5);
  StatsOptions o = options({1e-6, 1e-3});
  o.powerlaw.min_tail = 5;
  const StatsReport r = compute_stats(c, ShuffledEnsemble(c, 99, 6), o);
  EXPECT_FALSE(r.skipped.empty());
  expect_streamed_equals_pooled(c, 6, o, "skipped");
  expect_streamed_equals_pooled(c, 1, o, "one_member");
}

TEST(StreamedStats, FromTheShufflesFileAsFromMemory) {
  const Catalog c = independent(3000, 2, 21);
  const std::vector<Catalog> members = shuffle_ensemble(c, 7, 5);
  const std::string path = ::testing::TempDir() + "stats_stream_shuffles.h5";
  {
    auto f = io::File::open(path, io::Mode::write);
    io::write_schema(f, io::kShufflesSchema);
    write_shuffles(f, members);
    f.close();
  }
  const ShufflesFile file(path);
  EXPECT_EQ(file.size(), 5u);
  EXPECT_EQ(file.events(), c.count());
  std::size_t visits = 0;
  file.for_each([&](std::size_t k, const Catalog& m) {
    ++visits;
    EXPECT_EQ(m.size, members[k].size);
    EXPECT_EQ(m.onset, members[k].onset);
    EXPECT_EQ(m.replica, members[k].replica);
  });
  EXPECT_EQ(visits, 5u);
  const StatsOptions o = options({1e-6});
  EXPECT_EQ(fingerprint(compute_stats(c, file, o), "file"),
            fingerprint(compute_stats_pooled(c, members, o), "file_pooled"));
  std::remove(path.c_str());
}

// granseis.shuffles v1 (no /shuffles@model) is the paper's shuffle; v2 records the model.
TEST(StreamedStats, ShufflesFilesSayWhichNullModel) {
  const Catalog c = independent(500, 1, 22);
  const std::string v1 = ::testing::TempDir() + "shuffles_v1.h5", v2 = ::testing::TempDir() + "shuffles_v2.h5";
  {
    auto f = io::File::open(v1, io::Mode::write);
    io::write_schema(f, {"granseis.shuffles", 1});
    const auto m = shuffle_ensemble(c, 7, 2);
    for (const char* col : {"onset", "duration", "size", "peak"}) {
      std::vector<double> rows;
      for (const auto& s : m) {
        const auto& v = std::string(col) == "onset" ? s.onset : std::string(col) == "duration" ? s.duration
                        : std::string(col) == "size"  ? s.size : s.peak;
        rows.insert(rows.end(), v.begin(), v.end());
      }
      f.write_matrix(std::string("/shuffles/") + col, rows, 2, c.count(),
                     std::string(col) == "size" ? "J" : std::string(col) == "peak" ? "W" : "s");
    }
    f.write("/shuffles/replica", c.replica, "1");
    f.close();
    auto g = io::File::open(v2, io::Mode::write);
    io::write_schema(g, io::kShufflesSchema);
    const std::vector<Catalog> w = shuffle_ensemble(c, 7, 2, NullModel::whole_event);
    write_shuffles(g, EnsembleView(w, NullModel::whole_event));
    g.close();
  }
  EXPECT_EQ(ShufflesFile(v1).model(), NullModel::paper);
  EXPECT_EQ(ShufflesFile(v1).member(1).size, shuffle_catalog(c, derive_seed(7, 1)).size);
  EXPECT_EQ(ShufflesFile(v2).model(), NullModel::whole_event);
  std::remove(v1.c_str());
  std::remove(v2.c_str());
}

// --- exact streamed order statistics --------------------------------------------------------

std::vector<double> draws(std::uint64_t seed, std::size_t n, int levels) {
  Rng rng(seed);
  std::vector<double> v(n);
  // A coarse grid gives ties; the square piles values up near 0 (not uniform).
  for (double& x : v) x = (std::floor(rng.uniform_pos() * levels) + 0.5) / levels;
  for (double& x : v) x = x * x;
  return v;
}

TEST(StreamedKs, TwoSampleInBatchesEqualsTheDirectTest) {
  for (int levels : {7, 1000, 1 << 30}) {
    const std::vector<double> a = draws(1, 300, levels);
    std::vector<double> b_all;
    KsTwoSampleAccumulator acc(a);
    for (std::uint64_t k = 0; k < 5; ++k) {
      const std::vector<double> b = draws(10 + k, 200 + 50 * k, levels / 2 + 1);
      acc.add(b);
      b_all.insert(b_all.end(), b.begin(), b.end());
    }
    const KsTest direct = ks_two_sample(a, b_all), streamed = acc.finish();
    EXPECT_EQ(bits(streamed.d), bits(direct.d)) << levels;
    EXPECT_EQ(bits(streamed.p), bits(direct.p)) << levels;
    EXPECT_EQ(streamed.n2, b_all.size());
  }
  EXPECT_THROW(KsTwoSampleAccumulator({0.5}).finish(), InputError);
}

TEST(StreamedKs, UniformInTwoPassesEqualsTheDirectTest) {
  for (int levels : {3, 1000, 1 << 30}) {
    std::vector<std::vector<double>> batches;
    std::vector<double> all;
    for (std::uint64_t k = 0; k < 4; ++k) {
      batches.push_back(draws(30 + k, 5000, levels));
      all.insert(all.end(), batches.back().begin(), batches.back().end());
    }
    KsUniformAccumulator acc;
    for (const auto& b : batches) acc.count(b);
    acc.start_collecting();
    for (const auto& b : batches) acc.collect(b);
    const KsTest direct = ks_uniform(all), streamed = acc.finish();
    EXPECT_EQ(bits(streamed.d), bits(direct.d)) << levels;
    EXPECT_EQ(bits(streamed.p), bits(direct.p)) << levels;
    EXPECT_GT(streamed.d, 0.1);  // x² of a uniform x is far from uniform
  }
  // A nearly uniform sample: D is small and many bins are candidates; still exact.
  Rng rng(5);
  std::vector<double> u(100000);
  for (double& x : u) x = rng.uniform_pos();
  KsUniformAccumulator acc;
  acc.count(u);
  acc.start_collecting();
  acc.collect(u);
  EXPECT_EQ(bits(acc.finish().d), bits(ks_uniform(u).d));
  EXPECT_THROW(KsUniformAccumulator().finish(), InputError);
}

TEST(StreamedRanks, SelectorFindsExactOrderStatistics) {
  Rng rng(8);
  std::vector<double> v(20001);
  for (double& x : v) x = 1.0 + std::floor(std::pow(rng.uniform_pos(), -2.0) * 8) / 8;  // ties
  RankSelector sel(1.0, *std::max_element(v.begin(), v.end()), 64);
  for (double x : v) sel.count(x);
  for (std::size_t rank : {std::size_t{0}, std::size_t{9999}, std::size_t{10000}, v.size() - 1}) sel.want(rank);
  for (double x : v) sel.collect(x);
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t rank : {std::size_t{0}, std::size_t{9999}, std::size_t{10000}, v.size() - 1})
    EXPECT_EQ(sel.at(rank), sorted[rank]) << rank;
  RankSelector unasked(1.0, 2.0);
  unasked.count(1.5);
  unasked.collect(1.5);
  EXPECT_THROW(unasked.at(0), InputError);
}

// --- memory does not grow with K ------------------------------------------------------------

long long peak_bytes(const std::function<void()>& f) {
  const long long base = g_in_use.load();
  g_peak.store(base);
  f();
  return g_peak.load() - base;
}

TEST(StreamedStats, PeakHeapDoesNotGrowWithTheNumberOfShuffles) {
  const Catalog c = independent(20000, 1, 3);
  const long long catalog_bytes = static_cast<long long>(c.count() * (4 * sizeof(double) + sizeof(std::int32_t)));
  const StatsOptions o = options({1e-6});
  auto streamed = [&](std::size_t K) {
    return peak_bytes([&] { compute_stats(c, ShuffledEnsemble(c, 5, K), o); });
  };
  auto in_memory = [&](std::size_t K) {
    return peak_bytes([&] { compute_stats_pooled(c, shuffle_ensemble(c, 5, K), o); });
  };
  // With T threads up to T members are prepared at once, and whether their largest
  // temporaries coincide depends on the scheduling (seen: up to one catalog more at K = 40
  // than at K = 4 on 2 threads): one thread gives the exact bound, several a bound per thread.
#ifdef _OPENMP
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const long long one4 = streamed(4), one40 = streamed(40);
  omp_set_num_threads(threads);
  EXPECT_LT(one40 - one4, catalog_bytes) << "streamed, 1 thread: " << one4 << " -> " << one40 << " bytes";
#else
  const int threads = 1;
#endif
  const long long s4 = streamed(4), s40 = streamed(40);
  const long long m4 = in_memory(4), m40 = in_memory(40);
  RecordProperty("catalog_bytes", std::to_string(catalog_bytes));
  RecordProperty("streamed_peak_bytes_K4_K40", std::to_string(s4) + " " + std::to_string(s40));
  RecordProperty("in_memory_peak_bytes_K4_K40", std::to_string(m4) + " " + std::to_string(m40));
  // In memory, 36 more members (and their pooled copy) cost at least 36 catalogs; the
  // streamed computation keeps only per-member curves and a few candidate values.
  EXPECT_GT(m40 - m4, 36 * catalog_bytes) << "the instrument sees K catalogs";
  EXPECT_LT(s40 - s4, 2 * threads * catalog_bytes) << "streamed, " << threads << " threads: " << s4 << " -> " << s40 << " bytes";
  EXPECT_LT(s40, m40 / 4);
}

TEST(StreamedShuffles, WritingTheFileHoldsOneMember) {
  const Catalog c = independent(20000, 1, 4);
  const long long catalog_bytes = static_cast<long long>(c.count() * (4 * sizeof(double) + sizeof(std::int32_t)));
  const std::string path = ::testing::TempDir() + "stats_stream_write.h5";
  auto write = [&](std::size_t K) {
    return peak_bytes([&] {
      auto f = io::File::open(path, io::Mode::write);
      io::write_schema(f, io::kShufflesSchema);
      write_shuffles(f, ShuffledEnsemble(c, 3, K));
      f.close();
    });
  };
  const long long w4 = write(4), w40 = write(40);
  EXPECT_LT(w40 - w4, catalog_bytes / 4) << w4 << " -> " << w40 << " bytes";
  const std::vector<Catalog> back = load_shuffles(path);
  ASSERT_EQ(back.size(), 40u);
  const std::vector<Catalog> direct = shuffle_ensemble(c, 3, 40);
  for (std::size_t k : {std::size_t{0}, std::size_t{17}, std::size_t{39}}) {
    EXPECT_EQ(back[k].onset, direct[k].onset) << k;
    EXPECT_EQ(back[k].size, direct[k].size) << k;
    EXPECT_EQ(back[k].duration, direct[k].duration) << k;
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace gs::seismic
