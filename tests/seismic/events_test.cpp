// Avalanche detection on hand-built series with known answers, and chunking invariance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "seismic/events.hpp"
#include "seismic/random.hpp"

namespace gs::seismic {
namespace {

std::vector<double> times(std::size_t n, double h) {
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<double>(k) * h;
  return t;
}

std::vector<Event> detect(const std::vector<double>& u, double c, double h = 1.0) {
  EventOptions o;
  o.threshold = c;
  return detect_events(times(u.size(), h), u, o);
}

TEST(Events, TriangularPulseExactSizeWithInterpolatedCrossings) {
  // Triangle from t = 1 to 3, apex H = 5 at t = 2, sampled every h = 1/8 (kinks on samples,
  // so the interpolant is the triangle itself). Threshold c = 1.3 crosses at t = 1 + c/5 =
  // 1.26 and 2.74, between samples. Above c lies a similar triangle:
  // S = ½ · W (H−c)/H · (H−c) = ½ · 2 · 3.7² / 5.
  const double h = 0.125, H = 5.0, c = 1.3;
  const auto t = times(33, h);
  std::vector<double> u(t.size());
  for (std::size_t k = 0; k < t.size(); ++k)
    u[k] = t[k] <= 1 || t[k] >= 3 ? 0.0 : H * (1.0 - std::abs(t[k] - 2.0));
  const auto ev = detect(u, c, h);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_NEAR(ev[0].onset, 1.26, 1e-14);
  EXPECT_NEAR(ev[0].duration, 1.48, 1e-14);
  EXPECT_NEAR(ev[0].size, 0.5 * 2.0 * 3.7 * 3.7 / 5.0, 1e-13);
  EXPECT_EQ(ev[0].peak, 5.0);
  EXPECT_EQ(ev[0].first_sample, 11u);  // t = 1.375
  EXPECT_EQ(ev[0].last_sample, 21u);   // t = 2.625
  EXPECT_FALSE(ev[0].censored());
}

// Hand-built series on the unit grid t = 0, 1, 2, ... with their exact events.
struct Expected {
  double onset, duration, size;
  bool left, right;
};
struct Case {
  const char* name;
  std::vector<double> u;
  double threshold;
  std::vector<Expected> events;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class HandBuilt : public ::testing::TestWithParam<Case> {};

TEST_P(HandBuilt, GivesTheExactEvents) {
  const Case& c = GetParam();
  const auto ev = detect(c.u, c.threshold);
  ASSERT_EQ(ev.size(), c.events.size());
  for (std::size_t i = 0; i < ev.size(); ++i) {
    EXPECT_NEAR(ev[i].onset, c.events[i].onset, 1e-15) << "event " << i;
    EXPECT_NEAR(ev[i].duration, c.events[i].duration, 1e-15) << "event " << i;
    EXPECT_NEAR(ev[i].size, c.events[i].size, 1e-15) << "event " << i;
    EXPECT_EQ(ev[i].left_censored, c.events[i].left) << "event " << i;
    EXPECT_EQ(ev[i].right_censored, c.events[i].right) << "event " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Events, HandBuilt,
    ::testing::Values(
        // One sample above c = 1: crossings at 0.5 and 1.5, a triangle of height 1.
        Case{"one_sample", {0, 2, 0}, 1.0, {{0.5, 1.0, 0.5, false, false}}},
        // Samples exactly at the threshold are outside the event but bound it.
        Case{"at_threshold", {1, 2, 1, 1, 1}, 1.0, {{0.0, 2.0, 1.0, false, false}}},
        // Starts inside: onset t_0, left-censored; ends at 1 + 2/3.
        Case{"starts_inside", {3, 3, 0, 0, 2, 0}, 1.0,
             {{0.0, 5.0 / 3.0, 2.0 + 2.0 / 3.0, true, false}, {3.5, 1.0, 0.5, false, false}}},
        // Ends inside: onset 4/3, ends at the last sample, right-censored.
        Case{"ends_inside", {0, 0, 3, 3}, 1.0, {{4.0 / 3.0, 5.0 / 3.0, 2.0 + 2.0 / 3.0, false, true}}},
        // A single sample, above: one event, censored on both sides, of zero length.
        Case{"single_sample_above", {5}, 1.0, {{0.0, 0.0, 0.0, true, true}}},
        // Two events touching at one sample exactly at the threshold (e = −1, 2, 0, 2, −1).
        Case{"two_events", {0, 3, 1, 3, 0}, 1.0,
             {{1.0 / 3.0, 5.0 / 3.0, 5.0 / 3.0, false, false},
              {2.0, 5.0 / 3.0, 5.0 / 3.0, false, false}}},
        Case{"never_crossed", {0.5, 1.0, 0.9}, 1.0, {}},
        Case{"empty", {}, 1.0, {}}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

TEST(Events, CensoredEventsAreDroppedFromTheCatalogByDefault) {
  const auto ev = detect({3, 3, 0, 0, 2, 0, 0, 3}, 1.0);
  ASSERT_EQ(ev.size(), 3u);
  const Catalog cat = to_catalog(ev);
  ASSERT_EQ(cat.count(), 1u);
  EXPECT_DOUBLE_EQ(cat.onset[0], 3.5);
  EXPECT_EQ(to_catalog(ev, 0, true).count(), 3u);
}

TEST(Events, ThresholdNeverCrossed) {
  std::vector<Event> got;
  EventDetector d({2.0, 0.0}, [&got](const Event& e) { got.push_back(e); });
  d.feed({0, 1, 2, 3}, {0.5, 1.5, 2.0, 1.0});  // 2.0 equals the threshold: not above it
  d.finish();
  EXPECT_TRUE(got.empty());
  EXPECT_EQ(d.samples(), 4u);
  EXPECT_EQ(d.events(), 0u);
  EXPECT_EQ(d.max_power(), 2.0);  // so a tool can say "threshold above every sample"
}

TEST(Events, NonUniformGridIsExact) {
  // Pulse 0 → 4 → 0 with the kinks on samples, unequal steps; c = 2 crosses at t = 1.5 and 3.
  const std::vector<double> t{0, 1, 2, 2.5, 3.5}, u{0, 0, 4, 2, 0};
  const auto ev = detect_events(t, u, {2.0, 0.0});
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_DOUBLE_EQ(ev[0].onset, 1.5);
  EXPECT_DOUBLE_EQ(ev[0].duration, 1.0);  // ends at t = 2.5 where u = 2 exactly
  EXPECT_DOUBLE_EQ(ev[0].size, 0.5 * 0.5 * 2.0 + 0.5 * 0.5 * 2.0);
  EXPECT_THROW(detect_events(t, u, {2.0, 1e-9}), InputError);  // uniform required
}

void expect_input_error_naming(const std::vector<double>& t, const std::vector<double>& u,
                               const std::string& needle) {
  try {
    detect_events(t, u);
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Events, BadInputNamesTheSample) {
  expect_input_error_naming({0, 1, 2, 3}, {0, 0, NAN, 0}, "sample 2");
  expect_input_error_naming({0, 1, 1, 3}, {0, 0, 0, 0}, "sample 2");
  expect_input_error_naming({0, 1, 0.5, 3}, {0, 0, 0, 0}, "sample 2");
  expect_input_error_naming({0, INFINITY}, {0, 0}, "sample 1");
  // ... and counts across chunk seams.
  EventDetector d({}, nullptr);
  d.feed({0, 1}, {0, 0});
  try {
    d.feed({1.5, 2.5}, {0, NAN});
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 3"), std::string::npos) << e.what();
  }
  EventDetector d2({}, nullptr);
  d2.feed({0, 1}, {0, 0});
  EXPECT_THROW(d2.feed({1, 2}, {0, 0}), InputError);  // seam repeats t = 1
}

// Noisy series with many events, of all shapes, incl. one-sample ones and a censored end.
void noisy_series(std::size_t n, std::vector<double>& t, std::vector<double>& u) {
  Rng rng(7);
  t.resize(n);
  u.resize(n);
  double x = 0;
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = 1e-3 * static_cast<double>(k) + 1e-4 * rng.uniform();  // jittered grid
    x = 0.95 * x + rng.normal();
    u[k] = x * x * 1e-6;
  }
}

TEST(Events, ChunkingDoesNotChangeAnyBit) {
  std::vector<double> t, u;
  noisy_series(100000, t, u);
  const EventOptions opt{4e-6, 0.0};
  const auto whole = detect_events(t, u, opt);
  ASSERT_GT(whole.size(), 1000u);
  Rng rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Event> got;
    EventDetector d(opt, [&got](const Event& e) { got.push_back(e); });
    for (std::size_t k = 0; k < t.size();) {
      const std::size_t len = std::min<std::size_t>(t.size() - k, rng.below(trial == 0 ? 3 : 5000));
      d.feed(t.data() + k, u.data() + k, len);
      k += len;
    }
    d.finish();
    ASSERT_EQ(got.size(), whole.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      ASSERT_EQ(std::memcmp(&got[i].onset, &whole[i].onset, sizeof(double)), 0);
      ASSERT_EQ(std::memcmp(&got[i].duration, &whole[i].duration, sizeof(double)), 0);
      ASSERT_EQ(std::memcmp(&got[i].size, &whole[i].size, sizeof(double)), 0);
      ASSERT_EQ(got[i].peak, whole[i].peak);
      ASSERT_EQ(got[i].first_sample, whole[i].first_sample);
      ASSERT_EQ(got[i].right_censored, whole[i].right_censored);
      ASSERT_EQ(got[i].rest_min_power, whole[i].rest_min_power);
    }
  }
}

TEST(Events, SizesAreConsistentWithTotalExcessEnergy) {
  // Σ S_i = ∫ max(Udot − c, 0) dt over the whole series, which is computable independently
  // segment by segment.
  std::vector<double> t, u;
  noisy_series(20000, t, u);
  const double c = 4e-6;
  double total = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double a = u[k - 1] - c, b = u[k] - c, dt = t[k] - t[k - 1];
    if (a > 0 && b > 0) total += 0.5 * (a + b) * dt;
    else if (a > 0) total += 0.5 * a * a / (a - b) * dt;
    else if (b > 0) total += 0.5 * b * b / (b - a) * dt;
  }
  double sum = 0;
  for (const Event& e : detect_events(t, u, {c, 0.0})) sum += e.size;
  EXPECT_NEAR(sum, total, 1e-12 * total);
}

}  // namespace
}  // namespace gs::seismic
