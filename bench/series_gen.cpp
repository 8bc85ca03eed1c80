// series_gen: a synthetic granseis.series of N samples for the gs-events benchmark
// (bench/README.md). Written like gs-shear writes its series: every column of
// io::kSeriesColumns through io::AppendableTable (4096-row chunks, deflate 4), schema and
// provenance through io::write_output.
//
//   series_gen --out F [--samples N] [--seed S]
//
// The signal is a stick-slip caricature with the paper's scales: samples every 5e-4 s
// (10 steps of 5e-5 s); quiet stretches (exponential, mean 2000 samples) where the power
// Udot = F·V is noise around 1e-9 W, then slips whose length is Pareto (10 to ~1e4
// samples) with a half-sine power pulse peaking at 1e-5..1e-2 W, so gs-events (threshold
// 1e-6 W) finds one event per slip with interpolated crossings. The force is a saw-tooth
// (load, drop) and x, drive_x, vx follow from it; the rest are plausible constants. Only t and
// power matter to gs-events; the other columns make the file as large as a real one.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "core/random.hpp"
#include "io/hdf5.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"

int main(int argc, char** argv) {
  std::string out;
  unsigned long long samples = 1000000, seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--out") out = argv[i + 1];
    else if (k == "--samples") samples = std::strtoull(argv[i + 1], nullptr, 10);
    else if (k == "--seed") seed = std::strtoull(argv[i + 1], nullptr, 10);
    else { std::fprintf(stderr, "series_gen: error: unknown option %s\n", k.c_str()); return 1; }
  }
  if (out.empty() || samples < 2) {
    std::fprintf(stderr, "series_gen: error: usage: series_gen --out F [--samples N] [--seed S]\n");
    return 1;
  }
  try {
    auto prov = gs::io::Provenance::begin("series_gen", argc, argv);
    prov.set_seed(seed);
    unsigned long long events = 0;
    gs::io::write_output(out, gs::io::kSeriesSchema, prov, [&](gs::io::File& f) {
      std::vector<gs::io::AppendableTable::Column> cols;
      for (const auto& c : gs::io::kSeriesColumns) cols.push_back({c.name, c.unit});
      gs::io::AppendableTable table(f, "/series", cols, 4096);
      gs::Rng rng(seed);
      const double ts = 5e-4, c = 1e-4, k_spring = 70;
      double force = 0.1, x = 0.75, drive = 0.75 + force / k_spring;
      unsigned long long left = 0, len = 0;  // slip samples left, and its length
      double peak = 0;
      bool slipping = false;
      unsigned long long quiet = 1 + static_cast<unsigned long long>(-2000.0 * std::log(rng.uniform_pos()));
      double row[gs::io::kSeriesColumns.size()];
      for (unsigned long long s = 0; s < samples; ++s) {
        double power;
        if (!slipping && quiet == 0) {
          slipping = true;
          len = left = 10 + static_cast<unsigned long long>(10.0 * (std::pow(rng.uniform_pos(), -1.0 / 0.8) - 1.0));
          if (len > 20000) len = left = 20000;
          peak = std::pow(10.0, -5.0 + 3.0 * rng.uniform());
          ++events;
        }
        if (slipping) {
          power = peak * std::sin(M_PI * (static_cast<double>(len - left) + 0.5) / static_cast<double>(len));
          if (--left == 0) {
            slipping = false;
            quiet = 1 + static_cast<unsigned long long>(-2000.0 * std::log(rng.uniform_pos()));
          }
        } else {
          power = 1e-9 * rng.uniform();
          --quiet;
        }
        const double vx = power / std::max(force, 1e-3);
        x += vx * ts;
        drive += c * ts;
        force = k_spring * (drive - x);
        row[0] = static_cast<double>(s) * ts;
        row[1] = force;
        row[2] = x;
        row[3] = 0.11;
        row[4] = vx;
        row[5] = 0;
        row[6] = 0;
        row[7] = 0;
        row[8] = power;
        row[9] = 1e-7 + 1e-3 * power;
        row[10] = drive;
        table.append(row);
      }
      table.flush();
    });
    std::fprintf(stderr, "series_gen: %llu samples, %llu slips -> %s\n", samples, events, out.c_str());
    return 0;
  } catch (const gs::Error& e) {
    std::fprintf(stderr, "series_gen: error: %s\n", e.what());
    return static_cast<int>(e.code());
  }
}
