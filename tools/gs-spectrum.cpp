// gs-spectrum: power spectral density of a series column (the spring force by default).
#include "cli/tool.hpp"
#include "core/error.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "io/table.hpp"
#include "seismic/series_spectrum.hpp"

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-spectrum",
                     "One-sided PSD of a granseis.series column, normalised so that the integral "
                     "over f equals the variance: Welch averaging (Hann windows, 50% overlap, "
                     "mean removed per segment; streamed) or the full-series periodogram. "
                     "Log-binned, with the exponent delta of P ~ f^-delta fitted over a band "
                     "and the peak frequency.");
  std::string in, out, table;
  gs::seismic::SeriesSpectrumOptions o;
  std::string mode = "welch";
  tool.add_input(in, "granseis.series file");
  tool.add_output(out, "granseis.spectrum file to write");
  tool.app().add_option("--table", table, "also write a plain-text table (frequency, PSD, binned)");
  tool.declare("--table", gs::cli::PathRole::output, table);
  tool.app().add_option("--column", o.column, "series column")->capture_default_str();
  tool.app().add_option("--mode", mode, "welch | full")->check(CLI::IsMember({"welch", "full"}))->capture_default_str();
  tool.app().add_option("--segment", o.segment_length, "Welch segment length [samples]")
      ->check(CLI::Range(16ul, 1ul << 30))->capture_default_str();
  tool.app().add_option("--band-lo", o.band_lo, "lower edge of the fitted band [Hz]")->check(gs::cli::positive())->capture_default_str();
  tool.app().add_option("--band-hi", o.band_hi, "upper edge of the fitted band [Hz]")->check(gs::cli::positive())->capture_default_str();
  tool.app().add_option("--bins-per-decade", o.bins_per_decade, "log bins per decade")->check(CLI::Range(1ul, 1000ul))->capture_default_str();
  return tool.run(argc, argv, [&] {
    o.full_series = mode == "full";
    if (o.band_hi <= o.band_lo) throw gs::UsageError("--band-hi must exceed --band-lo");
    auto& prov = tool.provenance();
    prov.add_input(in);
    const auto r = gs::seismic::series_spectrum(in, o);
    gs::io::write_output(out, gs::io::kSpectrumSchema, prov, [&](gs::io::File& f) { gs::seismic::write_spectrum(f, r); });
    if (!table.empty()) gs::io::write_tables(table, gs::seismic::spectrum_tables(r));
    tool.note("delta = " + std::to_string(r.exponent.delta) + " ± " + std::to_string(r.exponent.delta_se) +
              " over [" + std::to_string(r.exponent.f_lo) + ", " + std::to_string(r.exponent.f_hi) +
              "] Hz; peak at " + std::to_string(r.peak.refined) + " Hz -> " + out);
  });
}
