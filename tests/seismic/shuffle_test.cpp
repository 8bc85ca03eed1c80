// The null-model shuffle keeps the multisets it must keep, and is reproducible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <tuple>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "seismic/random.hpp"
#include "seismic/shuffle.hpp"

namespace gs::seismic {
namespace {

Catalog sample_catalog() {
  Catalog c;
  Rng rng(3);
  for (int r = 0; r < 3; ++r) {
    double t = 100.0 * r;
    for (int i = 0; i < 50 + 20 * r; ++i) {
      const double T = 0.1 * rng.uniform_pos();
      c.push_back(t, T, std::pow(rng.uniform_pos(), -2.0), rng.uniform(), r);
      t += T + rng.uniform();
    }
  }
  return c;
}

std::vector<double> sorted(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// (T_{i−1}, tau_w,i) pairs and tau within each replica.
void pairs_of(const Catalog& c, std::int32_t rep, std::vector<std::pair<double, double>>& pairs,
              std::vector<double>& tau) {
  const auto tw = c.rest_time(), ta = c.inter_occurrence();
  pairs.clear();
  tau.clear();
  for (std::size_t i = 1; i < c.count(); ++i)
    if (c.replica[i] == rep && c.replica[i - 1] == rep) {
      pairs.emplace_back(c.duration[i - 1], tw[i]);
      tau.push_back(ta[i]);
    }
  std::sort(pairs.begin(), pairs.end());
  std::sort(tau.begin(), tau.end());
}

TEST(Shuffle, KeepsMultisetsWithinEachReplica) {
  const Catalog c = sample_catalog();
  const Catalog s = shuffle_catalog(c, 42);
  ASSERT_EQ(s.count(), c.count());
  EXPECT_EQ(s.replica, c.replica);
  EXPECT_NE(s.size, c.size);  // it did shuffle
  for (const auto& [b, e] : c.replica_ranges()) {
    auto sub = [](const std::vector<double>& v, std::size_t lo, std::size_t hi) {
      return sorted(std::vector<double>(v.begin() + lo, v.begin() + hi));
    };
    EXPECT_EQ(sub(s.size, b, e), sub(c.size, b, e));  // sizes: exactly
    EXPECT_EQ(sub(s.duration, b, e), sub(c.duration, b, e));
    EXPECT_EQ(s.onset[b], c.onset[b]);
    EXPECT_NEAR(s.onset[e - 1], c.onset[e - 1], 1e-12 * c.onset[e - 1] + 1e-12);
    // peak travels with its size
    for (std::size_t i = b; i < e; ++i) {
      const auto it = std::find(c.size.begin() + b, c.size.begin() + e, s.size[i]);
      EXPECT_EQ(c.peak[it - c.size.begin()], s.peak[i]);
    }
    std::vector<std::pair<double, double>> p0, p1;
    std::vector<double> t0, t1;
    pairs_of(c, c.replica[b], p0, t0);
    pairs_of(s, c.replica[b], p1, t1);
    ASSERT_EQ(p0.size(), p1.size());
    for (std::size_t j = 0; j < p0.size(); ++j) {  // onsets are re-summed: rounding only
      EXPECT_EQ(p0[j].first, p1[j].first);
      EXPECT_NEAR(p0[j].second, p1[j].second, 1e-12);
      EXPECT_NEAR(t0[j], t1[j], 1e-12);
    }
  }
  EXPECT_NO_THROW(s.validate());
}

TEST(Shuffle, SameSeedSameBitsOtherSeedOtherOrder) {
  const Catalog c = sample_catalog();
  const Catalog a = shuffle_catalog(c, 9), b = shuffle_catalog(c, 9), d = shuffle_catalog(c, 10);
  ASSERT_EQ(std::memcmp(a.onset.data(), b.onset.data(), a.count() * sizeof(double)), 0);
  EXPECT_EQ(a.size, b.size);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_NE(a.size, d.size);
}

TEST(Shuffle, EnsembleUsesDerivedSeeds) {
  const Catalog c = sample_catalog();
  const auto ens = shuffle_ensemble(c, 5, 4);
  ASSERT_EQ(ens.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(ens[k].size, shuffle_catalog(c, derive_seed(5, k)).size);
  EXPECT_NE(ens[0].size, ens[1].size);
}

TEST(Shuffle, TinyAndEmptyCatalogs) {
  Catalog c;
  EXPECT_EQ(shuffle_catalog(c, 1).count(), 0u);
  c.push_back(1.0, 0.5, 2.0, 3.0, 0);
  const Catalog s = shuffle_catalog(c, 1);
  EXPECT_EQ(s.onset, c.onset);
  EXPECT_EQ(s.size, c.size);
}

// The whole-event model keeps each event's (S, T, peak) together and the rest times as a
// multiset; onsets follow from them, so each replica keeps its start and its last event's end.
TEST(ShuffleWholeEvent, KeepsEventsWholeAndRestTimes) {
  const Catalog c = sample_catalog();
  const Catalog s = shuffle_catalog(c, 42, NullModel::whole_event);
  ASSERT_EQ(s.count(), c.count());
  EXPECT_EQ(s.replica, c.replica);
  EXPECT_NE(s.size, c.size);
  const auto tw0 = c.rest_time(), tw1 = s.rest_time();
  for (const auto& [b, e] : c.replica_ranges()) {
    std::vector<std::tuple<double, double, double>> ev0, ev1;
    std::vector<double> r0, r1;
    for (std::size_t i = b; i < e; ++i) {
      ev0.emplace_back(c.size[i], c.duration[i], c.peak[i]);
      ev1.emplace_back(s.size[i], s.duration[i], s.peak[i]);
      if (i > b) {
        r0.push_back(tw0[i]);
        r1.push_back(tw1[i]);
      }
    }
    std::sort(ev0.begin(), ev0.end());
    std::sort(ev1.begin(), ev1.end());
    EXPECT_EQ(ev0, ev1);  // exactly: events travel whole
    r0 = sorted(r0);
    r1 = sorted(r1);
    ASSERT_EQ(r0.size(), r1.size());
    for (std::size_t j = 0; j < r0.size(); ++j) EXPECT_NEAR(r0[j], r1[j], 1e-12);
    EXPECT_EQ(s.onset[b], c.onset[b]);
    const double end0 = c.onset[e - 1] + c.duration[e - 1], end1 = s.onset[e - 1] + s.duration[e - 1];
    EXPECT_NEAR(end1, end0, 1e-12 * end0);
  }
  EXPECT_NO_THROW(s.validate());
  // Reproducible, and another model than the paper's from the same seed.
  const Catalog again = shuffle_catalog(c, 42, NullModel::whole_event);
  EXPECT_EQ(std::memcmp(again.onset.data(), s.onset.data(), s.count() * sizeof(double)), 0);
  EXPECT_NE(shuffle_catalog(c, 42).duration, s.duration);
}

TEST(ShuffleWholeEvent, RefusesOverlappingEvents) {
  Catalog c;
  c.push_back(0.0, 2.0, 1.0, 1.0, 0);
  c.push_back(1.0, 0.5, 2.0, 1.0, 0);  // starts inside the first
  c.push_back(3.0, 0.5, 3.0, 1.0, 0);
  EXPECT_THROW(shuffle_catalog(c, 1, NullModel::whole_event), InputError);
  EXPECT_NO_THROW(shuffle_catalog(c, 1, NullModel::paper));
}

TEST(ShuffleWholeEvent, ModelNames) {
  EXPECT_EQ(parse_null_model("whole-event"), NullModel::whole_event);
  EXPECT_EQ(parse_null_model(null_model_name(NullModel::whole_event)), NullModel::whole_event);
  EXPECT_EQ(parse_null_model(null_model_name(NullModel::paper)), NullModel::paper);
  EXPECT_THROW(parse_null_model("sizes"), UsageError);
}

// Blocks: each 10 s block of each replica is a replica of its own to the shuffle — its events
// (whole events, or sizes and pairs) stay in it, its first onset stays exactly, every onset of
// it stays before the next block's first — and block 0 is the whole replica, bit for bit.
TEST(ShuffleBlocks, EachBlockKeepsItsEventsItsStartAndItsPlace) {
  const Catalog c = sample_catalog();
  const auto ranges = shuffle_ranges(c, 10.0);
  ASSERT_GT(ranges.size(), 3u * 3);  // 3 replicas of 27-50 s: several blocks each
  for (const auto& [b, e] : ranges) {
    EXPECT_EQ(c.replica[b], c.replica[e - 1]);
    EXPECT_EQ(std::floor(c.onset[b] / 10.0), std::floor(c.onset[e - 1] / 10.0));
    if (e < c.count() && c.replica[e] == c.replica[b]) {
      EXPECT_NE(std::floor(c.onset[e] / 10.0), std::floor(c.onset[b] / 10.0));
    }
  }
  for (NullModel model : {NullModel::whole_event, NullModel::paper}) {
    SCOPED_TRACE(null_model_name(model));
    const Catalog s = shuffle_catalog(c, 11, model, 10.0);
    bool moved = false;
    for (std::size_t k = 0; k < ranges.size(); ++k) {
      const auto [b, e] = ranges[k];
      auto slice = [&](const std::vector<double>& v) { return sorted({v.begin() + b, v.begin() + e}); };
      EXPECT_EQ(slice(s.size), slice(c.size)) << "block " << k;
      EXPECT_EQ(slice(s.duration), slice(c.duration)) << "block " << k;
      EXPECT_EQ(s.onset[b], c.onset[b]) << "block " << k;
      const bool last = k + 1 == ranges.size() || c.replica[ranges[k + 1].first] != c.replica[b];
      for (std::size_t i = b; i < e; ++i) {
        if (!last) {
          EXPECT_LT(s.onset[i], c.onset[e]) << "block " << k << " event " << i;
        }
        moved = moved || s.size[i] != c.size[i];
      }
    }
    EXPECT_TRUE(moved);
    const Catalog whole = shuffle_catalog(c, 11, model), zero = shuffle_catalog(c, 11, model, 0.0);
    EXPECT_EQ(zero.onset, whole.onset);
    EXPECT_EQ(zero.size, whole.size);
    EXPECT_EQ(zero.duration, whole.duration);
  }
  EXPECT_THROW(shuffle_catalog(c, 1, NullModel::whole_event, -1.0), UsageError);
  EXPECT_THROW(shuffle_catalog(c, 1, NullModel::whole_event, std::nan("")), UsageError);
}

TEST(Rng, KnownStreamsAndUnbiasedBelow) {
  std::uint64_t sm = 0;  // SplitMix64 reference value for state 0
  EXPECT_EQ(splitmix64(sm), 0xE220A8397B1DCDAFULL);
  Rng r(123);
  std::vector<int> hist(3, 0);
  for (int i = 0; i < 30000; ++i) ++hist[r.below(3)];
  for (int h : hist) EXPECT_NEAR(h, 10000, 400);
  for (int i = 0; i < 1000; ++i) {
    const double u = r.uniform();
    EXPECT_TRUE(u >= 0 && u < 1);
  }
}

}  // namespace
}  // namespace gs::seismic
