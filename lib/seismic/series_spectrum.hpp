// The spectrum of a granseis.series column, from file to result: what gs-spectrum computes.
#pragma once

#include <string>
#include <vector>

#include "io/hdf5.hpp"
#include "io/table.hpp"
#include "seismic/spectrum.hpp"

namespace gs::seismic {

struct SeriesSpectrumOptions {
  std::string column = "force";
  bool full_series = false;          // periodogram of the whole series instead of Welch
  std::size_t segment_length = 1 << 16;  // Welch segment [samples]; shortened to the series
  double band_lo = 1e-2, band_hi = 1e2;  // fitted band [Hz]
  std::size_t bins_per_decade = 10;
  double uniform_rtol = 1e-6;        // max relative deviation of a step from the first
};

struct SeriesSpectrum {
  Psd psd;
  BinnedMeans binned;
  SpectralExponent exponent;
  SpectralPeak peak;
  std::string column, unit;  // unit of the column, the PSD is in unit^2/Hz
  bool full_series = false;
};

// Streams the series in chunks (Welch) or loads the column (full). Throws InputError for a
// non-uniform or too-short series, naming the file.
SeriesSpectrum series_spectrum(const std::string& path, const SeriesSpectrumOptions& options);

// /psd/{frequency,density}, /binned/{frequency,density,error,count}, /fit attrs.
void write_spectrum(io::File& file, const SeriesSpectrum& s);
std::vector<io::TableBlock> spectrum_tables(const SeriesSpectrum& s);

}  // namespace gs::seismic
