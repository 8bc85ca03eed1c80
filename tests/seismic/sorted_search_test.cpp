// SortedSearch gives exactly std::lower_bound's position, for values in and between and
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

}  // namespace
}  // namespace gs::seismic
