// Bridged events (events.hpp "Bridging"): hand-built pulses with known
// answers, and on a long noisy series the bookkeeping that any bridging must keep: the same
// total size, every bridged event spanning whole detected events, one event fewer for each
// rest whose samples (counted here from the raw series) all stay above the bridge power.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "seismic/events.hpp"
#include "seismic/random.hpp"

namespace gs::seismic {
namespace {

std::vector<Event> detect(const std::vector<double>& u, double threshold, double bridge) {
  std::vector<double> t(u.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = static_cast<double>(k);
  EventOptions o;
  o.threshold = threshold;
  o.bridge_power = bridge;
  return detect_events(t, u, o);
}

// Threshold 3, samples 1 s apart. A: samples 1-2 (5, 5), a rest that dips to 2 only, B:
// samples 5-6 (7, 4), a rest down to 0, C: sample 10 (6).
const std::vector<double> kPulses = {0, 5, 5, 2.5, 2, 7, 4, 1, 0, 0.5, 6, 0};

TEST(Bridging, EachEventRecordsTheLowestPowerOfTheRestBeforeIt) {
  const auto ev = detect(kPulses, 3, 0);
  ASSERT_EQ(ev.size(), 3u);
  EXPECT_EQ(ev[0].rest_min_power, 0.0);  // the series' start before A
  EXPECT_EQ(ev[1].rest_min_power, 2.0);  // samples 3-4
  EXPECT_EQ(ev[2].rest_min_power, 0.0);  // samples 7-9
}

TEST(Bridging, JoinsAcrossARestThatStaysAboveTheBridge) {
  const auto plain = detect(kPulses, 3, 0);
  const auto ev = detect(kPulses, 3, 1.5);
  ASSERT_EQ(ev.size(), 2u);
  // A's up-crossing (0 -> 5 crosses 3 at 0.6) to B's down-crossing (4 -> 1 at 6 + 1/3).
  EXPECT_DOUBLE_EQ(ev[0].onset, 0.6);
  EXPECT_DOUBLE_EQ(ev[0].onset + ev[0].duration, 6.0 + 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(ev[0].size, plain[0].size + plain[1].size);
  EXPECT_EQ(ev[0].peak, 7.0);
  EXPECT_EQ(ev[0].first_sample, 1u);
  EXPECT_EQ(ev[0].last_sample, 6u);
  EXPECT_EQ(ev[1].onset, plain[2].onset);
  EXPECT_EQ(ev[1].size, plain[2].size);
  // The rest's minimum must lie strictly above the bridge: at 2 W exactly it is a rest.
  EXPECT_EQ(detect(kPulses, 3, 2.0).size(), 3u);
  EXPECT_EQ(detect(kPulses, 3, 1.999).size(), 2u);
}

TEST(Bridging, AnEventJoinedToOneTheSeriesCutIsCensoredToo) {
  // B runs into the series' end: the bridged A+B is right-censored.
  const std::vector<double> u = {0, 5, 2, 6, 6};
  auto ev = detect(u, 3, 1);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_TRUE(ev[0].right_censored);
  EXPECT_TRUE(to_catalog(ev).count() == 0);
  // A series that starts inside A: left-censored, and so is what A becomes.
  ev = detect({5, 5, 2, 6, 0}, 3, 1);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_TRUE(ev[0].left_censored);
  EXPECT_EQ(ev[0].rest_min_power, std::numeric_limits<double>::infinity());
}

TEST(Bridging, RefusesANegativeOrNonFiniteBridge) {
  EventOptions o;
  for (double bad : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    o.bridge_power = bad;
    EXPECT_THROW(EventDetector(o, nullptr), UsageError) << bad;
  }
}

TEST(Bridging, KeepsTotalSizeAndRemovesOneEventPerHighRest) {
  Rng rng(3);
  const std::size_t n = 200000;
  std::vector<double> t(n), u(n);
  double x = 0;
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = 1e-3 * static_cast<double>(k);
    x = 0.97 * x + rng.normal();
    u[k] = 1e-6 * (1 + x * x);  // a floor of 1e-6 W that the excursions leave and return to
  }
  EventOptions o;
  o.threshold = 2e-5;
  const auto plain = detect_events(t, u, o);
  ASSERT_GT(plain.size(), 500u);
  for (double bridge : {2e-6, 5e-6, 1e-5}) {
    o.bridge_power = bridge;
    const auto bridged = detect_events(t, u, o);
    // Rests (between consecutive detected events) whose every sample exceeds the bridge.
    std::size_t high = 0;
    for (std::size_t i = 1; i < plain.size(); ++i) {
      double lowest = std::numeric_limits<double>::infinity();
      for (auto k = plain[i - 1].last_sample + 1; k < plain[i].first_sample; ++k) lowest = std::min(lowest, u[k]);
      high += lowest > bridge;
    }
    ASSERT_GT(high, 0u) << bridge;
    EXPECT_EQ(bridged.size(), plain.size() - high) << bridge;
    double sum_plain = 0, sum_bridged = 0;
    for (const auto& e : plain) sum_plain += e.size;
    for (const auto& e : bridged) sum_bridged += e.size;
    EXPECT_NEAR(sum_bridged, sum_plain, 1e-12 * sum_plain) << bridge;
    // Each bridged event starts where a detected one starts and ends where one (later or the
    // same) ends, and they tile the detected events in order.
    std::size_t j = 0;
    for (const auto& b : bridged) {
      ASSERT_LT(j, plain.size());
      EXPECT_EQ(b.onset, plain[j].onset);
      while (j < plain.size() && plain[j].last_sample < b.last_sample) ++j;
      ASSERT_LT(j, plain.size());
      EXPECT_DOUBLE_EQ(b.onset + b.duration, plain[j].onset + plain[j].duration);
      ++j;
    }
    EXPECT_EQ(j, plain.size());
    // Streamed in chunks, a held event crossing a chunk seam: the same bridged events.
    std::vector<Event> got;
    EventDetector d(o, [&got](const Event& e) { got.push_back(e); });
    for (std::size_t at = 0; at < n; at += 997) {
      const std::size_t m = std::min<std::size_t>(997, n - at);
      d.feed(t.data() + at, u.data() + at, m);
    }
    d.finish();
    ASSERT_EQ(got.size(), bridged.size()) << bridge;
    EXPECT_EQ(d.events(), bridged.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].onset, bridged[i].onset);
      EXPECT_EQ(got[i].duration, bridged[i].duration);
      EXPECT_EQ(got[i].size, bridged[i].size);
    }
  }
}

}  // namespace
}  // namespace gs::seismic
