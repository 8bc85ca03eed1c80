// PSD normalisation (Parseval), the f^−2 law of a random walk, a sine's peak.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "seismic/random.hpp"
#include "seismic/spectrum.hpp"

namespace gs::seismic {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

double variance(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m += v;
  m /= static_cast<double>(x.size());
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return s / static_cast<double>(x.size());
}

std::vector<double> white(std::size_t n, std::uint64_t seed, double sd = 1.0) {
  Rng rng(seed);
  std::vector<double> x(n);
  for (double& v : x) v = 3.0 + sd * rng.normal();
  return x;
}

std::vector<double> random_walk(std::size_t n, std::uint64_t seed) {
  std::vector<double> x = white(n, seed);
  double s = 0;
  for (double& v : x) v = (s += v - 3.0);
  return x;
}

TEST(Spectrum, ParsevalFullSeriesIsExact) {
  for (std::size_t n : {1000u, 1001u}) {  // even and odd lengths
    const auto x = white(n, 1, 2.0);
    const Psd p = periodogram(x, 50.0);
    ASSERT_EQ(p.frequency.size(), n / 2 + 1);
    EXPECT_NEAR(p.integral(), variance(x), 1e-12 * variance(x));
    EXPECT_NEAR(p.df(), 50.0 / n, 1e-15);
  }
}

TEST(Spectrum, ParsevalWelchWithinOnePercent) {
  const auto x = white(1 << 18, 2, 0.5);
  const Psd p = welch_psd(x, 1000.0, 1024);
  EXPECT_EQ(p.segments, 2 * (std::size_t{1} << 18) / 1024 - 1);
  EXPECT_NEAR(p.integral() / variance(x), 1.0, 0.01);
  // White noise: flat at 2 sd²/fs.
  const BinnedMeans b = bin_psd(p, 5);
  for (std::size_t k : b.nonempty(20)) EXPECT_NEAR(b.y_mean[k] / (2 * 0.25 / 1000.0), 1.0, 0.1);
}

TEST(Spectrum, RandomWalkFallsAsFrequencyToMinusTwo) {
  const auto x = random_walk(1 << 18, 3);
  const Psd p = welch_psd(x, 1.0, 8192);
  const SpectralExponent e = fit_psd_exponent(p, 2e-3, 5e-2);
  EXPECT_NEAR(e.delta, 2.0, 0.15);
  EXPECT_GE(e.bins, 10u);
  EXPECT_LT(e.delta_se, 0.1);
  // Full-series mode agrees.
  const SpectralExponent f = fit_psd_exponent(periodogram(x, 1.0), 1e-4, 5e-2);
  EXPECT_NEAR(f.delta, 2.0, 0.15);
}

TEST(Spectrum, SinePeaksAtItsFrequency) {
  const double fs = 1000.0, f0 = 5.3;
  std::vector<double> x = white(1 << 16, 4, 0.1);
  for (std::size_t n = 0; n < x.size(); ++n) x[n] += 2.0 * std::sin(kTwoPi * f0 * n / fs);
  const Psd p = welch_psd(x, fs, 4096);
  const SpectralPeak pk = peak_frequency(p);
  EXPECT_LE(std::abs(pk.frequency - f0), 0.5 * p.df());
  EXPECT_LE(std::abs(pk.refined - f0), 0.1 * p.df());
  // Power of the sine (A²/2 = 2) plus the noise (0.01).
  EXPECT_NEAR(p.integral() / 2.01, 1.0, 0.01);
  EXPECT_THROW(peak_frequency(p, 100.01, 100.05), InputError);  // between two bins (df ≈ 0.244)
}

TEST(Spectrum, StreamingWelchIsChunkInvariant) {
  const auto x = random_walk(20000, 5);
  const Psd whole = welch_psd(x, 10.0, 512);
  WelchAccumulator acc(512, 10.0);
  Rng rng(6);
  for (std::size_t k = 0; k < x.size();) {
    const std::size_t len = std::min<std::size_t>(x.size() - k, rng.below(700));
    acc.feed(x.data() + k, len);
    k += len;
  }
  const Psd chunked = acc.result();
  EXPECT_EQ(chunked.segments, whole.segments);
  EXPECT_EQ(chunked.density, whole.density);
}

TEST(Spectrum, BadInput) {
  EXPECT_THROW(WelchAccumulator(511, 1.0), InputError);
  EXPECT_THROW(WelchAccumulator(512, 0.0), InputError);
  EXPECT_THROW(welch_psd(std::vector<double>(100, 1.0), 1.0, 512), InputError);
  std::vector<double> x(1000, 1.0);
  x[77] = NAN;
  try {
    welch_psd(x, 1.0, 64);
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 77"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gs::seismic
