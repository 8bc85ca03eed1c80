// The exponents table: the paper's values, prefix rows expanded over every study in numeric
// order, gaps where a study lacks a number, and the HDF5 file holding exactly what was read.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../io/test_dir.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "seismic/exponents.hpp"
#include "seismic/stats_report.hpp"

namespace gs::seismic {
namespace {

ExponentEstimate est(double v, double e, const std::string& unit = "") { return {v, e, 1.0, 2.0, unit}; }

std::vector<StudyExponents> two_studies() {
  StudyExponents a{"a", 100, {}}, b{"b", 50, {}};
  a.values["beta"] = est(1.4, 0.1, "J");
  a.values["tau_exponent_sc1e-05"] = est(1.0, 0.2, "1");
  a.values["tau_exponent_sc1e-06"] = est(1.2, 0.2, "1");
  a.values["omori_p_class10"] = est(0.5, 0.1, "s");
  b.values["omori_p_class2"] = est(0.7, 0.1, "s");
  b.values["delta"] = est(2.1, 0.3, "Hz");
  return {a, b};
}

const ExponentTable::Row& row(const ExponentTable& t, const std::string& q) {
  for (const auto& r : t.rows)
    if (r.quantity == q) return r;
  throw std::runtime_error("no row " + q);
}

TEST(Exponents, ThePapersValues) {
  const auto& p = paper_exponents();
  auto paper = [&](const std::string& key) {
    for (const auto& x : p)
      if (x.key == key) return x.paper;
    return std::nan("");
  };
  EXPECT_EQ(paper("beta"), 1.5);
  EXPECT_EQ(paper("gamma"), 1.2);
  EXPECT_EQ(paper("alpha"), 0.7);
  EXPECT_EQ(paper("omori_p_class*"), 0.65);
  EXPECT_EQ(paper("delta"), 2.2);
  EXPECT_NEAR(paper("bath_predicted_e_pow_1_over_beta_minus_1"), std::exp(1 / (1.5 - 1)), 1e-15);
}

TEST(Exponents, PrefixRowsCoverEveryStudyInNumericOrder) {
  const auto t = exponent_table(two_studies());
  std::vector<std::string> tau, omori;
  for (const auto& r : t.rows) {
    if (r.quantity.rfind("tau_exponent_sc", 0) == 0) tau.push_back(r.quantity);
    if (r.quantity.rfind("omori_p_class", 0) == 0) omori.push_back(r.quantity);
  }
  EXPECT_EQ(tau, (std::vector<std::string>{"tau_exponent_sc1e-06", "tau_exponent_sc1e-05"}));
  EXPECT_EQ(omori, (std::vector<std::string>{"omori_p_class2", "omori_p_class10"}));
  EXPECT_EQ(row(t, "omori_p_class2").label, "p         Omori, class2");
  // Gaps: study b has no beta, study a no class 2 and no delta.
  EXPECT_EQ(row(t, "beta").per_study[0].value, 1.4);
  EXPECT_TRUE(std::isnan(row(t, "beta").per_study[1].value));
  EXPECT_TRUE(std::isnan(row(t, "omori_p_class2").per_study[0].value));
  EXPECT_EQ(row(t, "delta").per_study[1].value, 2.1);
  // Exact keys are rows even where no study has them (gamma: "-" for both).
  EXPECT_TRUE(std::isnan(row(t, "gamma").per_study[0].value));
}

TEST(Exponents, TextShowsValueErrorAndRangeBesideThePaper) {
  const auto text = format_exponent_table(exponent_table(two_studies()));
  EXPECT_NE(text.find("# a: fitted exponents"), std::string::npos);
  EXPECT_NE(text.find("beta      P(S) ~ S^-beta         1.5        1.4 ± 0.1                [1, 2] J\n"), std::string::npos) << text;
  EXPECT_NE(text.find("gamma     T ~ S^(1/gamma)        1.2        -\n"), std::string::npos) << text;
  EXPECT_NE(text.find("events                           -          50\n"), std::string::npos) << text;
}

class ExponentsFile : public ScratchDir {};

TEST_F(ExponentsFile, HoldsEveryStudyAndRowWithUnits) {
  const auto t = exponent_table(two_studies());
  io::Provenance prov = io::Provenance::begin("test", 0, nullptr);
  io::write_output(path("e.h5"), io::kExponentsSchema, prov, [&](io::File& f) { write_exponent_table(f, t); });
  const auto f = io::File::open(path("e.h5"), io::Mode::read);
  EXPECT_EQ(f.read_string("/studies"), "a\nb\n");
  EXPECT_EQ(f.read_doubles("/events"), (std::vector<double>{100, 50}));
  const auto v = f.read_doubles("/exponents/delta/value");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_TRUE(std::isnan(v[0]));
  EXPECT_EQ(v[1], 2.1);
  EXPECT_EQ(f.unit("/exponents/delta/range_lo"), "Hz");
  EXPECT_EQ(f.unit("/exponents/omori_p_class2/range_hi"), "s");
  EXPECT_EQ(f.attr_double("/exponents/delta", "paper"), 2.2);
  EXPECT_EQ(f.attr_string("/exponents/c0", "paper_text"), "≈ -0.3");
}

}  // namespace
}  // namespace gs::seismic

namespace gs::seismic {
namespace {

// A statistic the data cannot support still gets its table file (empty, saying why), so every
// output the pipeline declares exists after gs-stats.
TEST(StatsTables, EveryTableIsWrittenAndASkippedOneSaysWhy) {
  StatsReport r;  // nothing computed: every optional statistic absent
  r.skipped.push_back({"duration", "only 0 usable point(s)"});
  const auto tables = stats_tables(r);
  for (const char* name : stats_table_names()) {
    const auto it = std::find_if(tables.begin(), tables.end(), [&](const auto& t) { return t.first == name; });
    ASSERT_NE(it, tables.end()) << name;
  }
  auto title = [&](const char* name) {
    const auto t = std::find_if(tables.begin(), tables.end(), [&](const auto& x) { return x.first == name; });
    EXPECT_EQ(t->second.size(), 1u) << name;
    EXPECT_TRUE(t->second[0].columns.empty()) << name;
    return t->second[0].title;
  };
  // Each empty table names its own statistic's reason, not the others'.
  EXPECT_NE(title("duration").find("duration: only 0 usable point(s)"), std::string::npos) << title("duration");
  EXPECT_EQ(title("ratio").find("only 0 usable"), std::string::npos) << title("ratio");
  EXPECT_NE(title("omori_shuffled").find("aftershocks_shuffled: not computed"), std::string::npos)
      << title("omori_shuffled");
}

}  // namespace
}  // namespace gs::seismic
