// A LAMMPS run of an exported scene (lammps_deck.hpp) back as a granseis.series, so that every
// analysis tool (gs-events, gs-spectrum, ...) runs on it as on a gs-shear series.
//
// Reads series.txt (the deck's `fix print`: a title line "# t force x ..." naming exactly the
// granseis.series columns, then one row of 11 numbers per sample) and scene.meta (the
// deck's constants: speed, spring_k, dt, sample_every, ...). Refuses, naming the file and
// line, a title that is not the series columns, a short or non-numeric row, a non-finite
// value, or a time that does not increase. The angle (printed in (-pi, pi]) is unwrapped into
// a continuous one. The series carries /series@engine = "lammps".
#pragma once

#include <string>

#include "io/provenance.hpp"

namespace gs::scene {

struct LammpsSeriesReport {
  std::size_t rows = 0;
  double t_first = 0, t_last = 0;  // [s]
};

LammpsSeriesReport import_lammps_series(const std::string& print_file, const std::string& meta_file,
                                        const std::string& out, const io::Provenance& prov);

}  // namespace gs::scene
