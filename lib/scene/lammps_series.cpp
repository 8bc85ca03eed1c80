#include "scene/lammps_series.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_output.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"

namespace gs::scene {

namespace {

std::map<std::string, std::string> read_meta(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open (the scene.meta that gs-to-lammps wrote)");
  std::map<std::string, std::string> m;
  for (std::string line; std::getline(in, line);) {
    std::istringstream is(line);
    std::string k, v;
    if (is >> k >> v) m[k] = v;
  }
  if (m["format"] != "granseis-lammps-meta") throw InputError(path + ": not a granseis-lammps-meta file");
  return m;
}

double meta_number(const std::map<std::string, std::string>& m, const std::string& path, const char* key) {
  const auto it = m.find(key);
  if (it == m.end()) throw InputError(path + ": missing key '" + key + "'");
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    throw InputError(path + ": key '" + key + "' is not a number: " + it->second);
  }
}

}  // namespace

LammpsSeriesReport import_lammps_series(const std::string& print_file, const std::string& meta_file,
                                        const std::string& out, const io::Provenance& prov) {
  const auto meta = read_meta(meta_file);
  std::ifstream in(print_file);
  if (!in) throw InputError(print_file + ": cannot open");
  std::string expected = "#";
  for (const auto& c : io::kSeriesColumns) expected += std::string(" ") + c.name;
  std::string line;
  if (!std::getline(in, line) || line != expected)
    throw InputError(print_file + ": line 1 is not the series title '" + expected + "'");
  const std::size_t nc = io::kSeriesColumns.size();
  std::vector<double> rows;
  std::size_t lineno = 1;
  double last_t = -INFINITY;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    const std::string where = print_file + ":" + std::to_string(lineno);
    for (std::size_t c = 0; c < nc; ++c) {
      std::string w;
      if (!(is >> w)) throw InputError(where + ": " + std::to_string(c) + " values, expected " + std::to_string(nc));
      double v = 0;
      try {
        std::size_t used = 0;
        v = std::stod(w, &used);
        if (used != w.size()) throw std::invalid_argument(w);
      } catch (const std::exception&) {
        throw InputError(where + ": '" + w + "' is not a number (column " + io::kSeriesColumns[c].name + ")");
      }
      if (!std::isfinite(v)) throw InputError(where + ": non-finite " + io::kSeriesColumns[c].name);
      if (c == 0) {
        if (!(v > last_t)) throw InputError(where + ": time " + w + " does not increase");
        last_t = v;
      }
      rows.push_back(v);
    }
    std::string extra;
    if (is >> extra) throw InputError(where + ": more than " + std::to_string(nc) + " values");
  }
  const std::size_t n = rows.size() / nc;
  if (n < 2) throw InputError(print_file + ": fewer than two rows (did the LAMMPS run start?)");
  // The deck prints the angle in (-pi, pi]: unwrapped here (a sample is 10 steps, far less
  // than half a turn), so a slider that tumbles shows its turns as gs-shear's angle does.
  std::size_t ac = 0;
  while (std::string(io::kSeriesColumns[ac].name) != "angle") ++ac;
  for (std::size_t k = 1; k < n; ++k) {
    double& a = rows[k * nc + ac];
    const double prev = rows[(k - 1) * nc + ac];  // already unwrapped
    a += 2 * M_PI * std::round((prev - a) / (2 * M_PI));
  }

  io::AtomicOutput o(out);
  io::File& f = o.file();
  io::write_schema(f, io::kSeriesSchema);
  std::vector<io::AppendableTable::Column> cols;
  for (const auto& c : io::kSeriesColumns) cols.push_back({c.name, c.unit});
  {
    io::AppendableTable table(f, "/series", cols, 4096);
    for (std::size_t k = 0; k < n; ++k) table.append(rows.data() + k * nc);
    table.flush();
  }
  const double dt = meta_number(meta, meta_file, "dt");
  const double every = meta_number(meta, meta_file, "sample_every");
  f.set_attr("/series", "engine", std::string("lammps"));
  f.set_attr("/series", "speed", meta_number(meta, meta_file, "speed"), "m/s");
  f.set_attr("/series", "spring_k", meta_number(meta, meta_file, "spring_k"), "N/m");
  f.set_attr("/series", "dt", dt, "s");
  f.set_attr("/series", "sample_every", static_cast<std::int64_t>(every), "1");
  f.set_attr("/series", "sample_interval", dt * every, "s");
  f.set_attr("/series", "start_step", static_cast<std::int64_t>(meta_number(meta, meta_file, "start_step")), "1");
  f.set_attr("/series", "start_time", meta_number(meta, meta_file, "start_time"), "s");
  f.set_attr("/series", "slider_mass", meta_number(meta, meta_file, "slider_mass"), "kg");
  f.set_attr("/series", "grains", static_cast<std::int64_t>(meta_number(meta, meta_file, "grains")), "1");
  f.set_attr("/series", "frozen_grains", static_cast<std::int64_t>(meta_number(meta, meta_file, "frozen_grains")), "1");
  io::write_provenance(f, prov);
  o.commit();
  return {n, rows[0], rows[(n - 1) * nc]};
}

}  // namespace gs::scene
