// The paper's fitted exponents beside those of one or more studies (make's exponents.txt and
// the paper-wide exponents table): each study's numbers come from its granseis.stats
// /summary/<name> groups (gs-stats) and, for delta, from its granseis.spectrum /fit
// (gs-spectrum). Nothing is computed here; this only gathers and lays out.
//
// The paper's values (Sultan, Karimi & Davidsen): beta 1.5, b ≈ 0.75 (with c0 = 2/3), gamma
// 1.2, the P(tau) and P(tau_w) exponent 1.1, c(0) ≈ −0.3, alpha 0.7, Omori p 0.65, Båth's
// e^(1/(beta−1)) = e² ≈ 7.39 for beta = 1.5, delta 2.2; beta − 1 = 0.5 is the paper's
// independence prediction for alpha.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "io/hdf5.hpp"

namespace gs::seismic {

struct PaperExponent {
  std::string key;         // /summary name, or a prefix ending in '*' (a row per match)
  std::string label;       // "{}" is replaced by the matched suffix (an S_c, an Omori class)
  double paper;            // the paper's value
  std::string paper_text;  // as the paper states it
};
const std::vector<PaperExponent>& paper_exponents();

struct ExponentEstimate {
  double value, error, range_lo, range_hi;  // NaN where absent
  std::string range_unit;                   // of range_lo/hi (J, s, 1, Hz); empty: none
};

// One study's numbers, by quantity name (the /summary names, plus "delta").
struct StudyExponents {
  std::string study;
  double events;  // NaN if the stats file has no /summary/events
  std::map<std::string, ExponentEstimate> values;
};

// Reads a granseis.stats file (and a granseis.spectrum file unless spectrum_path is empty).
// InputError naming the file for a wrong schema or a stats file without /summary (written
// by a gs-stats older than the /summary group: rerun gs-stats).
StudyExponents read_study_exponents(const std::string& study, const std::string& stats_path,
                                    const std::string& spectrum_path);

struct ExponentTable {
  struct Row {
    std::string quantity, label, paper_text;
    double paper;
    std::vector<ExponentEstimate> per_study;  // NaN estimates where a study lacks it
  };
  std::vector<std::string> studies;
  std::vector<double> events;
  std::vector<Row> rows;  // the paper's order; prefix matches in numeric order of suffix
};
ExponentTable exponent_table(const std::vector<StudyExponents>& studies);

// One block per study: quantity, the paper's value, "value ± error" and the fit range.
std::string format_exponent_table(const ExponentTable& table);
// granseis.exponents v1 contents (docs/schemas-analysis.md).
void write_exponent_table(io::File& file, const ExponentTable& table);

}  // namespace gs::seismic
