#include "seismic/series_spectrum.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "io/schemas.hpp"

namespace gs::seismic {

SeriesSpectrum series_spectrum(const std::string& path, const SeriesSpectrumOptions& o) {
  const auto file = io::File::open(path, io::Mode::read);
  io::require_schema(file, io::kSeriesSchema);
  const std::string dset = "/series/" + o.column;
  const io::ColumnReader t(file, "/series/t"), x(file, dset);
  if (t.size() != x.size()) throw InputError(path + ": " + dset + ": length differs from /series/t");
  if (t.size() < 16) throw InputError(path + ": /series/t: fewer than 16 samples, no spectrum");
  std::vector<double> tb;
  t.read(0, 2, tb);
  const double dt = tb[1] - tb[0];
  if (!(dt > 0 && std::isfinite(dt))) throw InputError(path + ": /series/t: not finite and increasing");

  SeriesSpectrum r;
  r.column = o.column;
  r.unit = file.unit(dset);
  r.full_series = o.full_series;
  const std::size_t chunk = 1 << 20;
  std::vector<double> xb, all;
  double t_last = tb[0] - dt;
  const std::size_t L = std::min<std::size_t>(o.segment_length, x.size() - x.size() % 2);
  WelchAccumulator welch(L, 1.0 / dt);
  for (std::size_t off = 0; off < x.size(); off += chunk) {
    tick("spectrum", off, x.size());
    t.read(off, chunk, tb);
    for (std::size_t k = 0; k < tb.size(); ++k) {
      // Written as !(... <= ...) so that a NaN time fails it too.
      if (k > 0 && !(std::abs((tb[k] - tb[k - 1]) - dt) <= o.uniform_rtol * dt)) {
        throw InputError(path + ": /series/t: sample " + std::to_string(off + k) +
                         " breaks the uniform sampling a spectrum needs");
      }
    }
    if (!(std::abs((tb[0] - t_last) - dt) <= o.uniform_rtol * dt)) {
      throw InputError(path + ": /series/t: sample " + std::to_string(off) +
                       " breaks the uniform sampling a spectrum needs");
    }
    t_last = tb.back();
    x.read(off, chunk, xb);
    for (std::size_t k = 0; k < xb.size(); ++k) {
      if (!std::isfinite(xb[k])) throw InputError(path + ": " + dset + ": sample " + std::to_string(off + k) + " is not finite");
    }
    if (o.full_series) all.insert(all.end(), xb.begin(), xb.end());
    else welch.feed(xb);
  }
  r.psd = o.full_series ? periodogram(all, 1.0 / dt) : welch.result();
  r.binned = bin_psd(r.psd, o.bins_per_decade);
  r.exponent = fit_psd_exponent(r.psd, o.band_lo, o.band_hi, o.bins_per_decade);
  r.peak = peak_frequency(r.psd);
  return r;
}

static std::vector<double> as_double(const std::vector<std::size_t>& v) {
  return {v.begin(), v.end()};
}

void write_spectrum(io::File& f, const SeriesSpectrum& s) {
  const std::string pu = "(" + s.unit + ")^2/Hz";
  f.write("/psd/frequency", s.psd.frequency, "Hz");
  f.write("/psd/density", s.psd.density, pu);
  f.set_attr("/psd", "sample_rate", s.psd.sample_rate, "Hz");
  f.set_attr("/psd", "segment_length", static_cast<std::int64_t>(s.psd.segment_length), "1");
  f.set_attr("/psd", "segments", static_cast<std::int64_t>(s.psd.segments), "1");
  f.set_attr("/psd", "column", s.column);
  f.set_attr("/psd", "method", s.full_series ? std::string("periodogram") : std::string("welch-hann-50%"));
  f.write("/binned/frequency", s.binned.center, "Hz");
  f.write("/binned/density", s.binned.y_mean, pu);
  f.write("/binned/error", s.binned.y_sem, pu);
  f.write("/binned/count", as_double(s.binned.count), "1");
  f.create_group("/fit");
  f.set_attr("/fit", "delta", s.exponent.delta, "1");
  f.set_attr("/fit", "delta_se", s.exponent.delta_se, "1");
  f.set_attr("/fit", "band_lo", s.exponent.f_lo, "Hz");
  f.set_attr("/fit", "band_hi", s.exponent.f_hi, "Hz");
  f.set_attr("/fit", "bins", static_cast<std::int64_t>(s.exponent.bins), "1");
  f.set_attr("/fit", "intercept_log10", s.exponent.line.intercept, "1");
  f.set_attr("/fit", "peak_frequency", s.peak.refined, "Hz");
  f.set_attr("/fit", "peak_density", s.peak.density, pu);
}

std::vector<io::TableBlock> spectrum_tables(const SeriesSpectrum& s) {
  const std::string pu = "(" + s.unit + ")^2/Hz";
  io::TableBlock raw{"PSD of " + s.column, {{"frequency", "Hz", s.psd.frequency}, {"density", pu, s.psd.density}}};
  io::TableBlock binned{"log-binned PSD; fit delta = " + std::to_string(s.exponent.delta) + " +- " +
                            std::to_string(s.exponent.delta_se) + " over [" + std::to_string(s.exponent.f_lo) +
                            ", " + std::to_string(s.exponent.f_hi) + "] Hz, intercept_log10 = " +
                            std::to_string(s.exponent.line.intercept),
                        {{"frequency", "Hz", s.binned.center},
                         {"density", pu, s.binned.y_mean},
                         {"error", pu, s.binned.y_sem},
                         {"count", "1", as_double(s.binned.count)}}};
  return {raw, binned};
}

}  // namespace gs::seismic
