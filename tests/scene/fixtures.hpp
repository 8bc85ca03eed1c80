// Relaxed scenes shared by the scene tests: built once per test process (pack + relax take
// seconds), written to a temporary state file that each test loads afresh. Built as the tools
// build them: gs-pack's bed renumbered in spatial order, relaxed, renumbered again (gs-relax).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <map>
#include <tuple>
#include <string>
#include <utility>
#include <vector>

#include "io/hdf5.hpp"
#include "io/provenance.hpp"
#include "io/schemas.hpp"
#include "scene/bed.hpp"
#include "scene/relax.hpp"
#include "scene/renumber.hpp"
#include "scene/state_file.hpp"

namespace gs::scene::testing {

struct FixtureSpec {
  std::size_t grains;
  double length;         // box [m]
  double slider_length;  // [m]
};

// 60 grains in a 6 cm box, a 3 cm slider with 3 grooves: the fast fixture.
inline constexpr FixtureSpec kSmall{60, 0.06, 0.03};
// 240 grains in a 12 cm box, a 6 cm slider with 6 grooves: thick enough to shear fast.
inline constexpr FixtureSpec kMedium{240, 0.12, 0.06};

inline Scene make_relaxed(const FixtureSpec& f, std::uint64_t seed = 1,
                          SliderKind kind = SliderKind::walls) {
  BedSpec spec;
  spec.n = f.grains;
  spec.length = f.length;
  spec.fill_fraction = 1.0;
  spec.seed = seed;
  spec.threads = 1;
  Scene s = make_bed(spec);
  renumber_spatially(s);
  RelaxOptions o;
  o.slider.length = f.slider_length;
  o.slider.kind = kind;
  relax(s, o);
  renumber_spatially(s);
  return s;
}

inline std::string fixture_dir() {
  static const std::string dir = [] {
    const auto d = std::filesystem::temp_directory_path() /
                   ("granseis-scene-fixtures-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  return dir;
}

// Path of the relaxed state file of fixture f packed with `seed`, with a slider of `kind`
// (built on first use).
inline const std::string& relaxed_state(const FixtureSpec& f, std::uint64_t seed = 1,
                                        SliderKind kind = SliderKind::walls) {
  static std::map<std::tuple<std::size_t, std::uint64_t, SliderKind>, std::string> paths;
  std::string& path = paths[{f.grains, seed, kind}];
  if (path.empty()) {
    const std::string p = fixture_dir() + "/relaxed-" + std::to_string(f.grains) + "-seed" +
                          std::to_string(seed) + "-" + to_string(kind) + ".h5";
    save_state(p, make_relaxed(f, seed, kind), io::Provenance::begin("test", 0, nullptr));
    path = p;
  }
  return path;
}

// Every column of a granseis.series, in io::kSeriesColumns order.
inline std::vector<std::vector<double>> read_series(const std::string& path) {
  const auto f = io::File::open(path, io::Mode::read);
  io::require_schema(f, io::kSeriesSchema);
  std::vector<std::vector<double>> cols;
  for (const auto& c : io::kSeriesColumns) cols.push_back(f.read_doubles(std::string("/series/") + c.name));
  return cols;
}

}  // namespace gs::scene::testing
