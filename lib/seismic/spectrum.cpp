// PSD by Welch averaging or a full-series periodogram with FFTW; normalisation and
// conventions in spectrum.hpp.
#include "seismic/spectrum.hpp"

#include <fftw3.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <string>

#include "core/error.hpp"

namespace gs::seismic {
namespace {

// The one place FFTW's planner is touched (it is not thread-safe).
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

fftw_plan make_r2c_plan(int n, double* in, fftw_complex* out) {
  std::lock_guard<std::mutex> lock(planner_mutex());
  fftw_plan p = fftw_plan_dft_r2c_1d(n, in, out, FFTW_ESTIMATE);
  if (!p) throw NumericalError("spectrum: FFTW could not plan a transform of length " + std::to_string(n));
  return p;
}

void destroy_plan(fftw_plan p) {
  std::lock_guard<std::mutex> lock(planner_mutex());
  fftw_destroy_plan(p);
}

// One segment length's window, FFT plan and running sum of c_k |X_k|² over segments taken
// every `hop` samples (hop = L/2 for Welch; hop = L and a single segment for a periodogram).
struct Engine {
  std::size_t L, hop;
  double fs;
  Detrend detrend;
  std::vector<double> w;
  double U = 0;
  std::vector<double> buf;
  std::size_t filled = 0;
  std::uint64_t seen = 0;  // samples fed, for error messages
  std::vector<double> sum; // Σ over segments of c_k |X_k|²
  std::size_t segments = 0;
  double* in = nullptr;
  fftw_complex* out = nullptr;
  fftw_plan plan = nullptr;

  Engine(std::size_t len, std::size_t hop_, double rate, Window window, Detrend d)
      : L(len), hop(hop_), fs(rate), detrend(d), w(len), buf(len), sum(len / 2 + 1, 0.0) {
    if (L > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw InputError("spectrum: segment of " + std::to_string(L) + " samples is too long for FFTW");
    constexpr double two_pi = 6.283185307179586476925286766559;
    for (std::size_t n = 0; n < L; ++n) {
      w[n] = window == Window::hann
                 ? 0.5 * (1.0 - std::cos(two_pi * static_cast<double>(n) / static_cast<double>(L)))
                 : 1.0;
      U += w[n] * w[n];
    }
    in = static_cast<double*>(fftw_malloc(sizeof(double) * L));
    out = static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (L / 2 + 1)));
    if (!in || !out) {
      fftw_free(in);
      fftw_free(out);
      throw NumericalError("spectrum: cannot allocate FFT buffers of length " + std::to_string(L));
    }
    try {
      plan = make_r2c_plan(static_cast<int>(L), in, out);
    } catch (...) {
      fftw_free(in);
      fftw_free(out);
      throw;
    }
  }
  ~Engine() {
    destroy_plan(plan);
    fftw_free(in);
    fftw_free(out);
  }
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  void process(const double* x) {
    double a = 0, b = 0;
    const double centre = 0.5 * static_cast<double>(L - 1);
    if (detrend != Detrend::none) {
      for (std::size_t n = 0; n < L; ++n) a += x[n];
      a /= static_cast<double>(L);
    }
    if (detrend == Detrend::linear) {
      double sxy = 0, sxx = 0;
      for (std::size_t n = 0; n < L; ++n) {
        const double u = static_cast<double>(n) - centre;
        sxy += u * (x[n] - a);
        sxx += u * u;
      }
      b = sxy / sxx;
    }
    for (std::size_t n = 0; n < L; ++n)
      in[n] = w[n] * (x[n] - a - b * (static_cast<double>(n) - centre));
    fftw_execute(plan);
    for (std::size_t k = 0; k < sum.size(); ++k) {
      const double c = (k == 0 || 2 * k == L) ? 1.0 : 2.0;
      sum[k] += c * (out[k][0] * out[k][0] + out[k][1] * out[k][1]);
    }
    ++segments;
  }

  void feed(const double* x, std::size_t n) {
    for (std::size_t j = 0; j < n; ++j) {
      if (!std::isfinite(x[j]))
        throw InputError("spectrum: sample " + std::to_string(seen) + " is not finite");
      ++seen;
      buf[filled++] = x[j];
      if (filled == L) {
        process(buf.data());
        std::memmove(buf.data(), buf.data() + hop, sizeof(double) * (L - hop));
        filled = L - hop;
      }
    }
  }

  Psd result() const {
    if (segments == 0)
      throw InputError("spectrum: the series (" + std::to_string(seen) +
                       " samples) is shorter than one segment of " + std::to_string(L));
    Psd p;
    p.sample_rate = fs;
    p.segment_length = L;
    p.segments = segments;
    p.frequency.resize(sum.size());
    p.density.resize(sum.size());
    const double norm = 1.0 / (fs * U * static_cast<double>(segments));
    for (std::size_t k = 0; k < sum.size(); ++k) {
      p.frequency[k] = static_cast<double>(k) * fs / static_cast<double>(L);
      p.density[k] = sum[k] * norm;
    }
    return p;
  }
};

}  // namespace

struct WelchAccumulator::Impl : Engine {
  using Engine::Engine;
};

double Psd::integral() const {
  double s = 0;
  for (double v : density) s += v;
  return s * df();
}

WelchAccumulator::WelchAccumulator(std::size_t segment_length, double sample_rate, Window window,
                                   Detrend detrend) {
  if (segment_length < 4 || segment_length % 2 != 0)
    throw InputError("spectrum: Welch segment length must be even and >= 4, got " +
                     std::to_string(segment_length));
  if (!(sample_rate > 0) || !std::isfinite(sample_rate))
    throw InputError("spectrum: sample rate must be > 0");
  impl_ = std::make_unique<Impl>(segment_length, segment_length / 2, sample_rate, window, detrend);
}
WelchAccumulator::~WelchAccumulator() = default;
WelchAccumulator::WelchAccumulator(WelchAccumulator&&) noexcept = default;
WelchAccumulator& WelchAccumulator::operator=(WelchAccumulator&&) noexcept = default;

void WelchAccumulator::feed(const double* x, std::size_t n) { impl_->feed(x, n); }
std::size_t WelchAccumulator::segments() const { return impl_->segments; }
Psd WelchAccumulator::result() const { return impl_->result(); }

Psd welch_psd(const std::vector<double>& x, double sample_rate, std::size_t segment_length,
              Window window, Detrend detrend) {
  WelchAccumulator acc(segment_length, sample_rate, window, detrend);
  acc.feed(x);
  return acc.result();
}

Psd periodogram(const std::vector<double>& x, double sample_rate, Window window, Detrend detrend) {
  if (x.size() < 2) throw InputError("spectrum: need at least 2 samples, got " + std::to_string(x.size()));
  if (!(sample_rate > 0) || !std::isfinite(sample_rate))
    throw InputError("spectrum: sample rate must be > 0");
  Engine impl(x.size(), x.size(), sample_rate, window, detrend);
  impl.feed(x.data(), x.size());
  return impl.result();
}

BinnedMeans bin_psd(const Psd& psd, std::size_t bins_per_decade) {
  if (psd.frequency.size() < 2) throw InputError("spectrum: PSD has no positive frequency");
  std::vector<double> f(psd.frequency.begin() + 1, psd.frequency.end());
  std::vector<double> p(psd.density.begin() + 1, psd.density.end());
  if (f.size() == 1) return bin_means(LogBins(f[0], f[0] * 10.0, 1), f, p);
  return bin_means(LogBins::per_decade(f.front(), f.back(), bins_per_decade), f, p);
}

SpectralExponent fit_psd_exponent(const Psd& psd, double f_lo, double f_hi,
                                  std::size_t bins_per_decade) {
  if (!(f_lo > 0) || !(f_hi > f_lo))
    throw InputError("spectrum: fit band needs 0 < f_lo < f_hi");
  const BinnedMeans b = bin_psd(psd, bins_per_decade);
  std::vector<double> x, y;
  for (std::size_t k : b.nonempty()) {
    if (b.x_mean[k] < f_lo || b.x_mean[k] > f_hi || !(b.y_mean[k] > 0)) continue;
    x.push_back(b.x_mean[k]);
    y.push_back(b.y_mean[k]);
  }
  if (x.size() < 3)
    throw InputError("spectrum: only " + std::to_string(x.size()) + " frequency bins in [" +
                     std::to_string(f_lo) + ", " + std::to_string(f_hi) +
                     "] Hz, need at least 3 for a fit with an error");
  SpectralExponent e;
  e.line = fit_power_law(x, y, f_lo, f_hi);
  e.delta = -e.line.slope;
  e.delta_se = e.line.slope_se;
  e.f_lo = f_lo;
  e.f_hi = f_hi;
  e.bins = x.size();
  return e;
}

SpectralPeak peak_frequency(const Psd& psd, double f_lo, double f_hi) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < psd.density.size(); ++k) {
    if (psd.frequency[k] < f_lo || psd.frequency[k] > f_hi) continue;
    if (best == 0 || psd.density[k] > psd.density[best]) best = k;
  }
  if (best == 0) throw InputError("spectrum: no frequency bin in the peak search band");
  SpectralPeak pk;
  pk.frequency = psd.frequency[best];
  pk.density = psd.density[best];
  pk.refined = pk.frequency;
  if (best + 1 < psd.density.size() && best > 1 && psd.density[best - 1] > 0 &&
      psd.density[best + 1] > 0 && psd.density[best] > 0) {
    const double ym = std::log(psd.density[best - 1]), y0 = std::log(psd.density[best]),
                 yp = std::log(psd.density[best + 1]);
    const double denom = ym - 2 * y0 + yp;
    if (denom < 0) pk.refined = pk.frequency + 0.5 * (ym - yp) / denom * psd.df();
  }
  return pk;
}

}  // namespace gs::seismic
