// Writes the hand-made seed files for fuzz_hdf5 into DIR (tests/fuzz/make-corpus.sh adds the
// outputs of the real tools): a small granseis.series (chunked, deflated; what gs-shear
// writes) that gs-events turns into a catalog, and a foreign HDF5 file without a schema.
//
//   make_seeds DIR
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds DIR\n");
    return 1;
  }
  const std::string dir = argv[1];
  try {
    auto prov = gs::io::Provenance::begin("make_seeds", argc, argv);
    // Power pulses of 2 W every 25 samples, 120 samples; 32-row chunks so the file has several.
    gs::io::write_output(dir + "/series.h5", gs::io::kSeriesSchema, prov, [](gs::io::File& f) {
      std::vector<gs::io::AppendableTable::Column> cols;
      for (const auto& c : gs::io::kSeriesColumns) cols.push_back({c.name, c.unit});
      gs::io::AppendableTable table(f, "/series", cols, 32);
      for (int k = 0; k < 120; ++k) {
        std::vector<double> row(cols.size(), 0.0);
        row[0] = 0.01 * k;
        row[1] = 0.3 + 0.1 * std::sin(0.3 * k);
        const int phase = k % 25;
        row[8] = phase > 5 && phase < 10 ? 2.0 - 0.5 * std::abs(phase - 7.5) : 0.0;
        table.append(row.data());
      }
      table.flush();
    });
    auto f = gs::io::File::open(dir + "/foreign.h5", gs::io::Mode::write);
    f.write("/data/x", std::vector<double>{1, 2, 3}, "m");
    f.close();
  } catch (const gs::Error& e) {
    std::fprintf(stderr, "make_seeds: error: %s\n", e.what());
    return static_cast<int>(e.code());
  }
  return 0;
}
