// Power spectral density of a uniformly sampled force series (paper, "Stick-slip dynamics
// vs. stable sliding": |f(omega)|² ∝ omega^−delta, delta ≈ 2.2 at slow driving; a peak near
// 5 Hz at fast driving). Frequencies here are ordinary frequencies f [Hz] (omega = 2πf; the
// exponent is the same).
//
// Normalisation: one-sided PSD in [x²/Hz] (N²/Hz for a force), at f_k = k fs/L, k = 0..L/2,
//   P_k = c_k |X_k|² / (fs U),   X_k = Σ_n w_n x_n e^(−2πikn/L),   U = Σ_n w_n²,
//   c_k = 1 for k = 0 and k = L/2 (L even), 2 otherwise,
// so that Σ_k P_k Δf (Δf = fs/L) = Σ w²x² / Σ w², the window-weighted mean square of the
// detrended segment: for the full series with a rectangular window and mean removal this is
// exactly the variance (population, 1/N); for a stationary series under Welch averaging it
// estimates the variance.
//
// Welch (welch_psd, WelchAccumulator): segments of L samples (L even, ≥ 4), hop L/2 (50 %
// overlap), each detrended (default: its own mean removed), windowed (default: periodic Hann
// w_n = ½(1 − cos(2πn/L))), transformed, and the P_k averaged over segments. A trailing part
// shorter than a hop is not used. The accumulator is streaming: memory O(L), independent of
// the series length, output identical however the series is chunked.
// Full series (periodogram): one segment of all N samples (any N ≥ 2), default rectangular
// window; the whole series must be in memory.
//
// Binning and fitting: bin_psd averages P_k over logarithmic frequency bins (binning.hpp;
// k = 0 excluded). fit_psd_exponent fits log10 P̄ = a − delta log10 f̄ by least squares
// (fit.hpp, fit_power_law) over the bins whose mean frequency f̄ lies in [f_lo, f_hi], with
// the residual-based standard error of delta. peak_frequency is the bin k ≥ 1 of largest P_k
// in [f_lo, f_hi], plus a refined estimate from the parabola through ln P at k−1, k, k+1.
//
// FFTW: r2c plans with FFTW_ESTIMATE (deterministic; no timing-based planning). Plans are
// created and destroyed only in spectrum.cpp under one mutex (the FFTW planner is not
// thread-safe); executing them is.
//
// Errors: NaN/inf samples throw gs::InputError naming the sample index; bad parameters
// (L odd or < 4, fs ≤ 0, a series shorter than one segment) throw gs::InputError too.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "seismic/binning.hpp"
#include "seismic/fit.hpp"

namespace gs::seismic {

enum class Window { hann, rectangular };
enum class Detrend { none, mean, linear };

struct Psd {
  std::vector<double> frequency;  // f_k = k fs/L [Hz], k = 0..L/2
  std::vector<double> density;    // P_k [x²/Hz]
  double sample_rate = 0;         // fs [Hz]
  std::size_t segment_length = 0; // L
  std::size_t segments = 0;       // segments averaged
  double df() const { return sample_rate / static_cast<double>(segment_length); }
  double integral() const;        // Σ_k P_k Δf
};

class WelchAccumulator {
 public:
  WelchAccumulator(std::size_t segment_length, double sample_rate, Window window = Window::hann,
                   Detrend detrend = Detrend::mean);
  ~WelchAccumulator();
  WelchAccumulator(WelchAccumulator&&) noexcept;
  WelchAccumulator& operator=(WelchAccumulator&&) noexcept;

  void feed(const double* x, std::size_t n);
  void feed(const std::vector<double>& x) { feed(x.data(), x.size()); }
  std::size_t segments() const;
  // Averaged PSD so far; throws gs::InputError if no complete segment was fed.
  Psd result() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

Psd welch_psd(const std::vector<double>& x, double sample_rate, std::size_t segment_length,
              Window window = Window::hann, Detrend detrend = Detrend::mean);
Psd periodogram(const std::vector<double>& x, double sample_rate,
                Window window = Window::rectangular, Detrend detrend = Detrend::mean);

BinnedMeans bin_psd(const Psd& psd, std::size_t bins_per_decade = 10);

struct SpectralExponent {
  double delta = 0;     // P ∝ f^−delta
  double delta_se = 0;  // one standard error
  double f_lo = 0, f_hi = 0;  // band requested [Hz]
  std::size_t bins = 0;       // binned points fitted
  LineFit line;               // the log10-log10 fit itself (slope = −delta)
};

SpectralExponent fit_psd_exponent(const Psd& psd, double f_lo, double f_hi,
                                  std::size_t bins_per_decade = 10);

struct SpectralPeak {
  double frequency = 0;  // f_k of the largest P_k [Hz]
  double refined = 0;    // parabolic interpolation in ln P (= frequency at a band edge)
  double density = 0;    // P_k
};

SpectralPeak peak_frequency(const Psd& psd, double f_lo = 0,
                            double f_hi = std::numeric_limits<double>::infinity());

}  // namespace gs::seismic
