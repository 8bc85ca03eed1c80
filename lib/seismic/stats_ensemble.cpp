// Actual-vs-shuffled comparisons; see stats_ensemble.hpp.
#include "seismic/stats_ensemble.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "seismic/stats_significance.hpp"

namespace gs::seismic {
namespace {

Estimate mean_sd(const std::vector<double>& v) {
  double s = 0, n = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      s += x;
      n += 1;
    }
  Estimate e;
  if (n < 1) return e;
  e.value = s / n;
  if (n < 2) return e;
  double ss = 0;
  for (double x : v)
    if (std::isfinite(x)) ss += (x - e.value) * (x - e.value);
  e.error = std::sqrt(ss / (n - 1));
  return e;
}

void need_members(const std::vector<Catalog>& shuffled, const char* who) {
  if (shuffled.size() < 2)
    throw InputError(std::string(who) + ": need at least 2 shuffled catalogs, got " +
                     std::to_string(shuffled.size()));
}

}  // namespace

namespace {

// Σ (x_k − mean_k)² / (sd_k² (1 + 1/n_k)) over the bins where x_k is finite and n_k ≥ 2 of
// the other curves (all of `others` but index `skip`) have a finite value with sd_k > 0.
struct Chi2Sum {
  double chi2 = 0;
  std::size_t dof = 0;
};

Chi2Sum chi2_against(const std::vector<double>& x, const std::vector<const std::vector<double>*>& others,
                     std::size_t skip) {
  Chi2Sum out;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!std::isfinite(x[k])) continue;
    double s = 0, n = 0;
    for (std::size_t j = 0; j < others.size(); ++j)
      if (j != skip && std::isfinite((*others[j])[k])) {
        s += (*others[j])[k];
        n += 1;
      }
    if (n < 2) continue;
    const double mean = s / n;
    double ss = 0;
    for (std::size_t j = 0; j < others.size(); ++j)
      if (j != skip && std::isfinite((*others[j])[k])) ss += ((*others[j])[k] - mean) * ((*others[j])[k] - mean);
    const double sd = std::sqrt(ss / (n - 1));
    if (!(sd > 0)) continue;
    const double var = sd * sd * (1.0 + 1.0 / n);
    out.chi2 += (x[k] - mean) * (x[k] - mean) / var;
    ++out.dof;
  }
  return out;
}

}  // namespace

EnsembleComparison compare_with_ensemble(const std::vector<double>& actual,
                                         const std::vector<std::vector<double>>& members) {
  const std::size_t nb = actual.size();
  for (const auto& m : members)
    if (m.size() != nb) throw InputError("compare_with_ensemble: a member has different bins");
  EnsembleComparison c;
  c.mean.assign(nb, kNaN);
  c.sd.assign(nb, kNaN);
  c.members.assign(nb, 0);
  for (std::size_t k = 0; k < nb; ++k) {
    std::vector<double> v;
    for (const auto& m : members)
      if (std::isfinite(m[k])) v.push_back(m[k]);
    c.members[k] = v.size();
    const Estimate e = mean_sd(v);
    c.mean[k] = e.value;
    c.sd[k] = e.error;
  }
  // curves[0] is the actual one, curves[1..K] the members: the same statistic of each
  // against the other K makes K+1 exchangeable values under the null hypothesis.
  std::vector<const std::vector<double>*> curves{&actual};
  for (const auto& m : members) curves.push_back(&m);
  std::vector<const std::vector<double>*> member_curves(curves.begin() + 1, curves.end());
  const Chi2Sum a = chi2_against(actual, member_curves, member_curves.size());
  c.dof = a.dof;
  if (c.dof > 0) {
    c.chi2 = a.chi2;
    c.p = chi2_survival(a.chi2, static_cast<double>(c.dof));
    std::size_t at_least = 1;  // the actual curve itself
    c.member_chi2.assign(members.size(), kNaN);
    for (std::size_t j = 1; j < curves.size(); ++j) {
      const Chi2Sum m = chi2_against(*curves[j], curves, j);
      if (m.dof > 0) c.member_chi2[j - 1] = m.chi2;
      if (m.dof > 0 && m.chi2 >= a.chi2) ++at_least;
    }
    c.p_rank = static_cast<double>(at_least) / static_cast<double>(curves.size());
  }
  return c;
}

void combine_classes(OmoriComparison& r) {
  double actual = 0;
  std::vector<double> member;
  for (const EnsembleComparison& c : r.shuffled) {
    if (c.too_few || c.dof == 0) continue;
    ++r.classes_tested;
    actual += c.chi2;
    member.resize(c.member_chi2.size(), 0.0);
    for (std::size_t j = 0; j < c.member_chi2.size(); ++j)
      if (std::isfinite(c.member_chi2[j])) member[j] += c.member_chi2[j];
  }
  if (r.classes_tested == 0) return;
  std::size_t at_least = 1;
  for (double m : member)
    if (m >= actual) ++at_least;
  r.p_rank_all = static_cast<double>(at_least) / static_cast<double>(member.size() + 1);
}

void mark_too_few(EnsembleComparison& c, std::size_t mainshocks, std::size_t min_mainshocks) {
  c.mainshocks = mainshocks;
  c.min_mainshocks = min_mainshocks;
  if (mainshocks >= min_mainshocks) return;
  c.too_few = true;
  c.chi2 = c.p = c.p_rank = kNaN;
  c.dof = 0;
}

ProductivityComparison productivity_vs_shuffled(const Catalog& catalog, double s_c,
                                                const std::vector<Catalog>& shuffled,
                                                const ProductivityOptions& o) {
  need_members(shuffled, "productivity_vs_shuffled");
  ProductivityComparison r;
  r.actual = productivity(find_aftershocks(catalog, s_c), o);
  std::vector<std::vector<double>> members;
  std::vector<double> alphas;
  for (const Catalog& sc : shuffled) {
    const AftershockSequences seq = find_aftershocks(sc, s_c);
    try {
      const Productivity p = productivity(seq, o);
      members.push_back(p.bins.y_mean);
      alphas.push_back(p.alpha.value);
    } catch (const InputError&) {
      // A member whose fit range holds too few bins: keep its bin means, not its alpha.
      ProductivityOptions no_fit = o;
      no_fit.fit_lo = 0;
      no_fit.fit_hi = kInf;
      members.push_back(productivity(seq, no_fit).bins.y_mean);
    }
  }
  r.shuffled = compare_with_ensemble(r.actual.bins.y_mean, members);
  mark_too_few(r.shuffled, r.actual.mainshocks, o.min_mainshocks);
  r.member_alpha = mean_sd(alphas);
  return r;
}

OmoriComparison omori_vs_shuffled(const Catalog& catalog, double s_c,
                                  const std::vector<Catalog>& shuffled, const OmoriOptions& o) {
  need_members(shuffled, "omori_vs_shuffled");
  OmoriComparison r;
  r.actual = omori_rates(find_aftershocks(catalog, s_c), o);
  OmoriOptions same = o;
  same.delay_lo = r.actual.delay_edges.front();
  same.delay_hi = r.actual.delay_edges.back();
  if (same.class_edges.empty()) {
    for (const OmoriClass& c : r.actual.classes) same.class_edges.push_back(c.s_lo);
    same.class_edges.push_back(r.actual.classes.back().s_hi);
  }
  const std::size_t n_cls = r.actual.classes.size();
  std::vector<std::vector<std::vector<double>>> members(n_cls);
  std::vector<std::vector<double>> ps(n_cls);
  for (const Catalog& sc : shuffled) {
    const OmoriRates m = omori_rates(find_aftershocks(sc, s_c), same);
    for (std::size_t c = 0; c < n_cls; ++c) {
      members[c].push_back(m.classes[c].rate);
      ps[c].push_back(m.classes[c].p.value);
    }
  }
  for (std::size_t c = 0; c < n_cls; ++c) {
    r.shuffled.push_back(compare_with_ensemble(r.actual.classes[c].rate, members[c]));
    mark_too_few(r.shuffled.back(), r.actual.classes[c].mainshocks, o.min_mainshocks);
    r.member_p.push_back(mean_sd(ps[c]));
  }
  combine_classes(r);
  return r;
}

namespace {
void need_members(std::size_t k, const char* who) {
  if (k < 2)
    throw InputError(std::string(who) + ": need at least 2 shuffled catalogs, got " + std::to_string(k));
}
std::string too_few_events(const AftershockSequences& seq) {
  return "find_aftershocks: " + std::to_string(seq.count()) +
         " event(s) with S > S_c, need at least 2";
}
}  // namespace

ProductivitySignificanceStream::ProductivitySignificanceStream(const Catalog& catalog, double s_c,
                                                               std::size_t members,
                                                               const ProductivityOptions& o)
    : o_(o) {
  try {
    need_members(members, "productivity_vs_shuffled");
    r_.actual = productivity(find_aftershocks(catalog, s_c), o);
  } catch (const InputError& e) {
    error_ = e.what();
  }
}

void ProductivitySignificanceStream::member_error(const std::string& what) {
  if (error_.empty()) error_ = what;
}

void ProductivitySignificanceStream::add(const AftershockSequences& seq) {
  if (!error_.empty()) return;
  add_curve(curve(seq));
}

ProductivityMemberCurve ProductivitySignificanceStream::curve(const AftershockSequences& seq) const {
  ProductivityMemberCurve c;
  if (seq.count() < 2) {
    c.error = too_few_events(seq);
    return c;
  }
  try {
    try {
      const Productivity p = productivity_bins(seq, o_);
      c.y_mean = p.bins.y_mean;
      c.alpha = p.alpha.value;
      c.has_alpha = true;
    } catch (const InputError&) {
      ProductivityOptions no_fit = o_;
      no_fit.fit_lo = 0;
      no_fit.fit_hi = kInf;
      c.y_mean = productivity_bins(seq, no_fit).bins.y_mean;
    }
  } catch (const InputError& e) {
    c.error = e.what();
  }
  return c;
}

void ProductivitySignificanceStream::add_curve(const ProductivityMemberCurve& c) {
  if (!error_.empty()) return;
  if (!c.error.empty()) {
    error_ = c.error;
    return;
  }
  members_.push_back(c.y_mean);
  if (c.has_alpha) alphas_.push_back(c.alpha);
}

ProductivityComparison ProductivitySignificanceStream::finish() const {
  if (!error_.empty()) throw InputError(error_);
  ProductivityComparison r = r_;
  r.shuffled = compare_with_ensemble(r.actual.bins.y_mean, members_);
  mark_too_few(r.shuffled, r.actual.mainshocks, o_.min_mainshocks);
  r.member_alpha = mean_sd(alphas_);
  return r;
}

OmoriSignificanceStream::OmoriSignificanceStream(const Catalog& catalog, double s_c,
                                                 std::size_t members, const OmoriOptions& o) {
  try {
    need_members(members, "omori_vs_shuffled");
    r_.actual = omori_rates(find_aftershocks(catalog, s_c), o);
  } catch (const InputError& e) {
    error_ = e.what();
    return;
  }
  same_ = o;
  same_.delay_lo = r_.actual.delay_edges.front();
  same_.delay_hi = r_.actual.delay_edges.back();
  if (same_.class_edges.empty()) {
    for (const OmoriClass& c : r_.actual.classes) same_.class_edges.push_back(c.s_lo);
    same_.class_edges.push_back(r_.actual.classes.back().s_hi);
  }
  members_.resize(r_.actual.classes.size());
  ps_.resize(r_.actual.classes.size());
}

void OmoriSignificanceStream::member_error(const std::string& what) {
  if (error_.empty()) error_ = what;
}

void OmoriSignificanceStream::add(const AftershockSequences& seq) {
  if (!error_.empty()) return;
  add_curve(curve(seq));
}

OmoriMemberCurve OmoriSignificanceStream::curve(const AftershockSequences& seq) const {
  OmoriMemberCurve c;
  if (!error_.empty()) return c;  // same_ was never set up; add_curve ignores it anyway
  if (seq.count() < 2) {
    c.error = too_few_events(seq);
    return c;
  }
  try {
    c.rates = omori_rates(seq, same_);
  } catch (const InputError& e) {
    c.error = e.what();
  }
  return c;
}

void OmoriSignificanceStream::add_curve(const OmoriMemberCurve& m) {
  if (!error_.empty()) return;
  if (!m.error.empty()) {
    error_ = m.error;
    return;
  }
  for (std::size_t c = 0; c < members_.size(); ++c) {
    members_[c].push_back(m.rates.classes[c].rate);
    ps_[c].push_back(m.rates.classes[c].p.value);
  }
}

OmoriComparison OmoriSignificanceStream::finish() const {
  if (!error_.empty()) throw InputError(error_);
  OmoriComparison r = r_;
  for (std::size_t c = 0; c < members_.size(); ++c) {
    r.shuffled.push_back(compare_with_ensemble(r.actual.classes[c].rate, members_[c]));
    mark_too_few(r.shuffled.back(), r.actual.classes[c].mainshocks, same_.min_mainshocks);
    r.member_p.push_back(mean_sd(ps_[c]));
  }
  combine_classes(r);
  return r;
}

}  // namespace gs::seismic
