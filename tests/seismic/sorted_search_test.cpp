// SortedSearch (and ranks_below) give exactly std::lower_bound's position, for values in and between and
// outside the sorted ones, NaN, ties, zeros, and vectors it cannot index (negative values).
#include "seismic/sorted_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "seismic/random.hpp"

namespace gs::seismic {
namespace {

void expect_same(const std::vector<double>& a, const std::vector<double>& queries) {
  const SortedSearch s(a);
  for (double v : queries)
    EXPECT_EQ(s.lower_bound(a, v), static_cast<std::size_t>(std::lower_bound(a.begin(), a.end(), v) - a.begin()))
        << "v = " << v << " among " << a.size();
  // In bulk, with and without the non-plain queries (NaN, -1, -0.0 force the one-by-one path).
  for (std::size_t from : {std::size_t{0}, std::min<std::size_t>(4, queries.size())}) {
    const std::vector<double> q(queries.begin() + static_cast<long>(from), queries.end());
    const std::vector<std::size_t> got = s.lower_bounds(a, q);
    std::vector<std::size_t> of(a.size());  // a table per position; a.size() has no entry
    for (std::size_t j = 0; j < of.size(); ++j) of[j] = 3 * j + 1;
    const std::vector<std::size_t> mapped = s.lower_bounds(a, q, of);
    ASSERT_EQ(got.size(), q.size());
    ASSERT_EQ(mapped.size(), q.size());
    for (std::size_t i = 0; i < q.size(); ++i) {
      const auto j = static_cast<std::size_t>(std::lower_bound(a.begin(), a.end(), q[i]) - a.begin());
      ASSERT_EQ(got[i], j) << "bulk, v = " << q[i] << " among " << a.size();
      ASSERT_EQ(mapped[i], j < a.size() ? 3 * j + 1 : SortedSearch::npos) << "mapped, v = " << q[i];
    }
  }
}

TEST(SortedSearch, EqualsLowerBound) {
  Rng rng(4);
  for (double lo : {0.0, 1e-300, 1e-6, 3.0}) {
    std::vector<double> a, q = {std::numeric_limits<double>::quiet_NaN(), -1.0, 0.0, -0.0,
                                std::numeric_limits<double>::infinity()};
    for (int i = 0; i < 20000; ++i) {
      // a power law with ties (rounded to a grid) spread over decades
      const double x = lo + std::floor(1e3 * std::pow(rng.uniform_pos(), -2.0)) * 1e-3 * (lo > 0 ? lo : 1);
      a.push_back(x);
      q.push_back(x);
      q.push_back(std::nextafter(x, 0.0));
      q.push_back(std::nextafter(x, 1e300));
      q.push_back(lo + rng.uniform() * 10 * (lo > 0 ? lo : 1));
    }
    std::sort(a.begin(), a.end());
    expect_same(a, q);
  }
  expect_same({}, {1.0});
  expect_same({-2.0, -1.0, 0.5, 1.0, 1.0, 3.0, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}, {-3, -1, 0, 1, 2, 16});
  expect_same(std::vector<double>(100, 2.0), {1.0, 2.0, 3.0});
}

// sort_ascending is std::sort, bit for bit: the radix path (values >= +0: ties, zeros,
// denormals, infinity, several decades) and the fallback (negative values, -0.0, NaN).
TEST(SortAscending, EqualsStdSort) {
  Rng rng(6);
  auto expect_sorted_like_std = [](std::vector<double> v) {
    std::vector<double> want = v;
    std::sort(want.begin(), want.end());
    sort_ascending(v);
    ASSERT_EQ(v.size(), want.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!(std::isnan(v[i]) && std::isnan(want[i]))) {
        ASSERT_EQ(std::signbit(v[i]), std::signbit(want[i])) << i;
      }
    }
    EXPECT_TRUE(std::equal(v.begin(), v.end(), want.begin(), [](double a, double b) {
      return a == b || (std::isnan(a) && std::isnan(b));
    }));
  };
  std::vector<double> v;
  for (int i = 0; i < 50000; ++i) v.push_back(std::floor(1e3 * std::pow(rng.uniform_pos(), -2.0)) * 1e-9);
  v.insert(v.end(), {0.0, 0.0, 5e-324, std::numeric_limits<double>::infinity(), 1e300});
  expect_sorted_like_std(v);
  std::vector<double> u(20000);
  for (auto& x : u) x = rng.uniform();
  expect_sorted_like_std(u);
  expect_sorted_like_std(std::vector<double>(10000, 2.5));  // one value: every pass skipped
  v.push_back(-1.0);
  expect_sorted_like_std(v);
  v.back() = -0.0;
  expect_sorted_like_std(v);
  expect_sorted_like_std({3.0, 1.0, 2.0});
  expect_sorted_like_std({});
}

// ranks_below(v)[i] is std::lower_bound's position of v[i] in sorted v, and its sorted copy is
// std::sort's, on both paths: radix (ties, zeros, several decades, in random order) and the
// fallback (short vectors, a negative value).
TEST(RanksBelow, EqualsLowerBoundInSortedCopy) {
  Rng rng(8);
  auto expect_ranks = [](const std::vector<double>& v) {
    std::vector<double> want = v;
    std::sort(want.begin(), want.end());
    std::vector<double> sorted;
    const std::vector<std::size_t> below = ranks_below(v, sorted);
    ASSERT_EQ(below.size(), v.size());
    ASSERT_EQ(sorted, want);
    for (std::size_t i = 0; i < v.size(); ++i)
      ASSERT_EQ(below[i], static_cast<std::size_t>(std::lower_bound(want.begin(), want.end(), v[i]) - want.begin()))
          << "v = " << v[i];
  };
  std::vector<double> v;
  for (int i = 0; i < 30000; ++i) v.push_back(std::floor(1e2 * std::pow(rng.uniform_pos(), -1.5)) * 1e-6);
  v.insert(v.begin() + 7, {0.0, 0.0, std::numeric_limits<double>::infinity()});
  expect_ranks(v);
  expect_ranks(std::vector<double>(5000, 2.5));
  v.push_back(-1.0);
  expect_ranks(v);
  expect_ranks({3.0, 1.0, 3.0, 2.0});
  expect_ranks({});
}

}  // namespace
}  // namespace gs::seismic
