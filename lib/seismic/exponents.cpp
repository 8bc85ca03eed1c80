#include "seismic/exponents.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "io/schemas.hpp"

namespace gs::seismic {

namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

bool is_prefix(const std::string& key) { return !key.empty() && key.back() == '*'; }
std::string stem(const std::string& key) { return key.substr(0, key.size() - 1); }

std::string fill(const std::string& label, const std::string& suffix) {
  const auto at = label.find("{}");
  return at == std::string::npos ? label : label.substr(0, at) + suffix + label.substr(at + 2);
}

// Suffixes sort as numbers where they are (S_c values, Omori classes), else as text.
bool suffix_less(const std::string& a, const std::string& b) {
  auto number = [](const std::string& s, double& v) {
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return !s.empty() && end != nullptr && *end == '\0';
  };
  double x, y;
  if (number(a, x) && number(b, y) && x != y) return x < y;
  return a < b;
}

std::string format_g(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

ExponentEstimate none() { return {kNone, kNone, kNone, kNone, ""}; }

}  // namespace

const std::vector<PaperExponent>& paper_exponents() {
  static const std::vector<PaperExponent> list = {
      {"beta", "beta      P(S) ~ S^-beta", 1.5, "1.5"},
      {"b_value", "b-value   (c0 = 2/3)", 0.75, "0.75"},
      {"gamma", "gamma     T ~ S^(1/gamma)", 1.2, "1.2"},
      {"tau_exponent_sc*", "tau exp.  P(tau), S_c={}", 1.1, "1.1"},
      {"tau_w_exponent_sc*", "tau_w exp. P(tau_w), S_c={}", 1.1, "1.1"},
      {"c0", "c(0)      corr(S_i, tau_w)", -0.3, "≈ -0.3"},
      {"alpha", "alpha     N_as ~ S^alpha", 0.7, "0.7"},
      {"alpha_shuffled", "alpha shuffled", 0.7, "0.7"},
      {"alpha_independent_beta_minus_1", "beta - 1  (independence)", 0.5, "0.5"},
      {"omori_p_class*", "p         Omori, class{}", 0.65, "0.65"},
      {"bath_predicted_e_pow_1_over_beta_minus_1", "Bath e^(1/(beta-1)) (theory)", std::exp(2.0), "7.39"},
      {"delta", "delta     PSD ~ f^-delta", 2.2, "2.2"},
  };
  return list;
}

StudyExponents read_study_exponents(const std::string& study, const std::string& stats_path,
                                    const std::string& spectrum_path) {
  StudyExponents out{study, kNone, {}};
  {
    const auto f = io::File::open(stats_path, io::Mode::read);
    io::require_schema(f, io::kStatsSchema);
    if (!f.exists("/summary"))
      throw InputError(stats_path + ": /summary is missing (written by an older gs-stats: run gs-stats again)");
    for (const auto& name : f.list("/summary")) {
      const std::string g = "/summary/" + name;
      ExponentEstimate e{f.attr_double(g, "value"), f.attr_double(g, "error"), f.attr_double(g, "range_lo"),
                         f.attr_double(g, "range_hi"), f.attr_unit(g, "range_lo")};
      if (std::isnan(e.range_lo) && std::isnan(e.range_hi)) e.range_unit.clear();
      if (name == "events") out.events = e.value;
      out.values[name] = e;
    }
  }
  if (!spectrum_path.empty()) {
    const auto f = io::File::open(spectrum_path, io::Mode::read);
    io::require_schema(f, io::kSpectrumSchema);
    out.values["delta"] = {f.attr_double("/fit", "delta"), f.attr_double("/fit", "delta_se"),
                           f.attr_double("/fit", "band_lo"), f.attr_double("/fit", "band_hi"), "Hz"};
  }
  return out;
}

ExponentTable exponent_table(const std::vector<StudyExponents>& studies) {
  ExponentTable t;
  for (const auto& s : studies) {
    t.studies.push_back(s.study);
    t.events.push_back(s.events);
  }
  auto add_row = [&](const PaperExponent& p, const std::string& quantity, const std::string& label) {
    ExponentTable::Row row{quantity, label, p.paper_text, p.paper, {}};
    for (const auto& s : studies) {
      const auto it = s.values.find(quantity);
      row.per_study.push_back(it == s.values.end() ? none() : it->second);
    }
    t.rows.push_back(std::move(row));
  };
  for (const auto& p : paper_exponents()) {
    if (!is_prefix(p.key)) {
      add_row(p, p.key, p.label);
      continue;
    }
    const std::string st = stem(p.key);
    std::vector<std::string> suffixes;
    for (const auto& s : studies)
      for (const auto& [name, e] : s.values)
        if (name.rfind(st, 0) == 0 && name.size() > st.size()) suffixes.push_back(name.substr(st.size()));
    std::sort(suffixes.begin(), suffixes.end(), suffix_less);
    suffixes.erase(std::unique(suffixes.begin(), suffixes.end()), suffixes.end());
    for (const auto& sfx : suffixes) add_row(p, st + sfx, fill(p.label, sfx));
  }
  return t;
}

std::string format_exponent_table(const ExponentTable& t) {
  std::ostringstream s;
  for (std::size_t k = 0; k < t.studies.size(); ++k) {
    if (k > 0) s << "\n";
    s << "# " << t.studies[k] << ": fitted exponents beside the paper (Sultan, Karimi & Davidsen)\n";
    char line[256];
    std::snprintf(line, sizeof line, "# %-32s %-10s %-24s %s\n", "quantity", "paper", "this run", "fit range");
    s << line;
    std::snprintf(line, sizeof line, "  %-32s %-10s %s\n", "events", "-",
                  std::isnan(t.events[k]) ? "-" : format_g("%.0f", t.events[k]).c_str());
    s << line;
    for (const auto& row : t.rows) {
      const auto& e = row.per_study[k];
      std::string value = "-";
      if (!std::isnan(e.value)) value = std::isnan(e.error) ? format_g("%.3g", e.value)
                                                          : format_g("%.3g", e.value) + " ± " + format_g("%.2g", e.error);
      std::string range;
      if (!std::isnan(e.range_lo) || !std::isnan(e.range_hi)) {
        range = "[" + format_g("%.3g", e.range_lo) + ", " + format_g("%.3g", e.range_hi) + "]";
        if (!e.range_unit.empty() && e.range_unit != "1") range += " " + e.range_unit;
      }
      // %-Ns pads by bytes: "±" and "≈" are two bytes in UTF-8 and show as one column.
      auto pad = [](const std::string& x, std::size_t w) {
        std::size_t shown = 0;
        for (unsigned char c : x) shown += (c & 0xC0) != 0x80;
        return x + std::string(shown < w ? w - shown : 1, ' ');
      };
      std::string text = "  " + pad(row.label, 33) + pad(row.paper_text, 11) + pad(value, 25) + range;
      s << text.erase(text.find_last_not_of(' ') + 1) << "\n";
    }
  }
  return s.str();
}

void write_exponent_table(io::File& f, const ExponentTable& t) {
  std::string names;
  for (const auto& s : t.studies) names += s + "\n";
  f.write_string("/studies", names);
  f.write("/events", t.events, "1");
  for (const auto& row : t.rows) {
    const std::string g = "/exponents/" + row.quantity;
    f.create_group(g);
    f.set_attr(g, "label", row.label);
    f.set_attr(g, "paper", row.paper, "1");
    f.set_attr(g, "paper_text", row.paper_text);
    std::vector<double> v, e, lo, hi;
    std::string unit;
    for (const auto& x : row.per_study) {
      v.push_back(x.value);
      e.push_back(x.error);
      lo.push_back(x.range_lo);
      hi.push_back(x.range_hi);
      if (unit.empty()) unit = x.range_unit;
    }
    if (unit.empty()) unit = "1";
    f.write(g + "/value", v, "1");
    f.write(g + "/error", e, "1");
    f.write(g + "/range_lo", lo, unit);
    f.write(g + "/range_hi", hi, unit);
  }
}

}  // namespace gs::seismic
