// Aftershock sequences (monotonic stack), productivity, Omori–Utsu rates, Båth's relation;
// definitions and derivations in aftershock.hpp.
#include "seismic/aftershock.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "seismic/float_bits.hpp"

namespace gs::seismic {

AftershockSequences find_aftershocks(const Catalog& catalog, double s_c) {
  return find_aftershocks(select_events(catalog, s_c));
}

AftershockSequences find_aftershocks(Selection events) {
  const std::size_t n = events.count();
  if (n < 2)
    throw InputError("find_aftershocks: " + std::to_string(n) +
                     " event(s) with S > S_c, need at least 2");
  return find_sequences(std::move(events));
}

AftershockSequences find_sequences(Selection events) {
  const std::size_t n = events.count();
  AftershockSequences s;
  s.closer.assign(n, AftershockSequences::npos);
  s.n_aftershocks.assign(n, 0);
  s.max_aftershock.assign(n, kNaN);
  const std::vector<double>& size = events.size;
  std::vector<std::size_t> open;  // open sequences; sizes non-increasing bottom to top
  auto censor_open = [&](std::size_t end) {
    for (std::size_t k : open) s.n_aftershocks[k] = end - k - 1;
    s.n_censored += open.size();
    open.clear();
  };
  for (std::size_t j = 0; j < n; ++j) {
    if (j > 0 && events.replica[j] != events.replica[j - 1]) censor_open(j);
    std::size_t above = AftershockSequences::npos;  // the entry just above the one popped
    while (!open.empty() && size[open.back()] < size[j]) {
      const std::size_t k = open.back();
      open.pop_back();
      s.closer[k] = j;
      s.n_aftershocks[k] = j - k - 1;
      if (above != AftershockSequences::npos) s.max_aftershock[k] = size[above];
      above = k;
    }
    open.push_back(j);
  }
  censor_open(n);
  s.events = std::move(events);
  return s;
}

std::vector<double> aftershock_delays(const AftershockSequences& seq, std::size_t k) {
  std::vector<double> d;
  if (k >= seq.count() || seq.censored(k)) return d;
  const std::vector<double>& t = seq.events.onset;
  for (std::size_t j = k + 1; j < seq.closer[k]; ++j) d.push_back(t[j] - t[k]);
  return d;
}

std::vector<double> empirical_cdf_below(const std::vector<double>& sizes) {
  std::vector<double> sorted = sizes;
  sort_ascending(sorted);
  std::vector<double> f(sizes.size());
  const double n = static_cast<double>(sizes.size());
  for (std::size_t i = 0; i < sizes.size(); ++i)
    f[i] = static_cast<double>(std::lower_bound(sorted.begin(), sorted.end(), sizes[i]) -
                               sorted.begin()) /
           n;
  return f;
}

// --- productivity ------------------------------------------------------------------------

ProductivityAccumulator::ProductivityAccumulator(const ProductivityOptions& o) : o_(o) {}

std::vector<double> sorted_sizes(const AftershockSequences& m) {
  std::vector<double> v = m.events.size;
  sort_ascending(v);
  return v;
}

void ProductivityAccumulator::add(const AftershockSequences& m) { add(m, sorted_sizes(m)); }

void ProductivityAccumulator::add(const AftershockSequences& m, const std::vector<double>& v) {
  // Merge the member's sorted sizes into the distinct sizes with their multiplicities.
  std::vector<double> sizes;
  std::vector<std::size_t> mult;
  sizes.reserve(sizes_.size() + v.size());
  mult.reserve(sizes_.size() + v.size());
  std::size_t i = 0, j = 0;
  auto push = [&](double x, std::size_t c) {
    if (!sizes.empty() && sizes.back() == x)
      mult.back() += c;
    else {
      sizes.push_back(x);
      mult.push_back(c);
    }
  };
  while (i < sizes_.size() || j < v.size()) {
    if (j == v.size() || (i < sizes_.size() && sizes_[i] <= v[j])) {
      push(sizes_[i], multiplicity_[i]);
      ++i;
    } else {
      push(v[j], 1);
      ++j;
    }
  }
  sizes_ = std::move(sizes);
  multiplicity_ = std::move(mult);
  n_ += v.size();
  for (std::size_t k = 0; k < m.count(); ++k)
    if (!m.censored(k)) ++closed_;
  censored_ += m.n_censored;
}

void ProductivityAccumulator::add_range(const AftershockSequences& m) {
  range_only_ = true;
  for (double s : m.events.size) {
    s_lo_ = std::min(s_lo_, s);
    s_hi_ = std::max(s_hi_, s);
  }
  n_ += m.count();
  for (std::size_t k = 0; k < m.count(); ++k)
    if (!m.censored(k)) ++closed_;
  censored_ += m.n_censored;
}

void ProductivityAccumulator::start() {
  if (closed_ < 2)
    throw InputError("productivity: " + std::to_string(closed_) +
                     " closed (non-censored) sequences, need at least 2");
  if (o_.bins_per_decade == 0) throw InputError("productivity: bins per decade must be >= 1");
  if (range_only_) {
    bins_ = covering_bins(s_lo_, s_hi_, o_.bins_per_decade);
    y_.emplace(*bins_);
    return;
  }
  bins_ = covering_bins(sizes_.front(), sizes_.back(), o_.bins_per_decade);
  below_.resize(sizes_.size());
  std::size_t c = 0;
  for (std::size_t i = 0; i < sizes_.size(); ++i) {
    below_[i] = c;
    c += multiplicity_[i];
  }
  multiplicity_.clear();
  multiplicity_.shrink_to_fit();
  y_.emplace(*bins_);
  pred_.emplace(*bins_);
}

void ProductivityAccumulator::add2(const AftershockSequences& m) {
  if (range_only_) return accumulate(m, nullptr);
  if (!search_) search_.emplace(sizes_);
  // Every member size is in sizes_, so its lower bound there is its rank in the pooled sizes.
  const std::vector<std::size_t> below = search_->lower_bounds(sizes_, m.events.size, below_);
  accumulate(m, &below);
}

void ProductivityAccumulator::add2(const AftershockSequences& m, const std::vector<std::size_t>& below) {
  // After add_range there are no pooled sizes, so no predicted curve to add ranks to.
  if (range_only_) throw std::logic_error("ProductivityAccumulator::add2 with ranks after add_range");
  accumulate(m, &below);
}

void ProductivityAccumulator::accumulate(const AftershockSequences& m, const std::vector<std::size_t>* below) {
  const std::vector<double>& size = m.events.size;
  const double n = static_cast<double>(n_);
  for (std::size_t k = 0; k < m.count(); ++k) {
    if (m.censored(k)) continue;
    const std::size_t b = bins_->index(size[k]);  // the same bins for both
    if (b == LogBins::npos) continue;
    y_->add_in(b, size[k], static_cast<double>(m.n_aftershocks[k]));
    if (!below) continue;
    // F = #{pooled sizes < S} / n, as empirical_cdf_below over the pooled sizes.
    const double F = static_cast<double>((*below)[k]) / n;
    pred_->add_in(b, size[k], F / (1.0 - F));
  }
}

Productivity ProductivityAccumulator::finish() const {
  Productivity p;
  p.mainshocks = closed_;
  p.censored = censored_;
  p.bins = y_->finish();
  if (pred_) p.predicted = pred_->finish().y_mean;
  std::vector<double> fx, fy, fe;
  for (std::size_t k : p.bins.nonempty(std::max<std::size_t>(2, o_.min_count))) {
    fx.push_back(p.bins.center[k]);
    fy.push_back(p.bins.y_mean[k]);
    fe.push_back(p.bins.y_sem[k]);
  }
  p.fit = fit_exponent(fx, fy, fe, o_.fit_lo, o_.fit_hi, "productivity (N_as ~ S_ms^alpha)");
  p.alpha = {p.fit.slope, p.fit.slope_error};
  if (std::isfinite(o_.beta.value)) p.alpha_independent = {o_.beta.value - 1.0, o_.beta.error};
  return p;
}

Productivity productivity(const AftershockSequences& seq, const ProductivityOptions& o) {
  // Alone, a member's own ranks are its CDF: one argsort, no search.
  std::vector<double> sorted;
  const std::vector<std::size_t> below = ranks_below(seq.events.size, sorted);
  ProductivityAccumulator acc(o);
  acc.add(seq, sorted);
  acc.start();
  acc.add2(seq, below);
  return acc.finish();
}

Productivity productivity_bins(const AftershockSequences& seq, const ProductivityOptions& o) {
  ProductivityAccumulator acc(o);
  acc.add_range(seq);
  acc.start();
  acc.add2(seq);
  return acc.finish();
}

// --- Omori-Utsu rates ---------------------------------------------------------------------

namespace {

// The first j in [lo, hi) where pred(j) holds (hi: none), for pred false and then true along
// j: a gallop from lo, then bisection (most answers lie near lo).
template <class Pred>
std::size_t first_where(std::size_t lo, std::size_t hi, Pred pred) {
  if (lo >= hi || pred(lo)) return lo;
  std::size_t bad = lo, good = hi;  // pred(bad) false; pred(good) true or good == hi
  for (std::size_t step = 1;; step *= 2) {
    const std::size_t probe = bad + step;
    if (probe >= hi) break;
    if (pred(probe)) {
      good = probe;
      break;
    }
    bad = probe;
  }
  while (good - bad > 1) {
    const std::size_t mid = bad + (good - bad) / 2;
    (pred(mid) ? good : bad) = mid;
  }
  return good;
}

// Sequences at least this long have their delays binned by searching for each bin's end
// instead of visiting every aftershock (~50 bins, a few steps each).
constexpr std::size_t kSearchFrom = 64;

}  // namespace

OmoriAccumulator::OmoriAccumulator(const OmoriOptions& o) : o_(o) {
  if (o.class_edges.empty()) {
    if (o.classes_per_decade == 0) throw InputError("omori_rates: bins per decade must be >= 1");
  } else {
    edges_ = o.class_edges;
    if (edges_.size() < 2 || !std::is_sorted(edges_.begin(), edges_.end()) ||
        std::adjacent_find(edges_.begin(), edges_.end()) != edges_.end())
      throw InputError("omori_rates: class_edges must be at least 2 strictly increasing values");
  }
  if (o.delay_bins_per_decade == 0)
    throw InputError("omori_rates: delay_bins_per_decade must be >= 1");
}

std::size_t OmoriAccumulator::class_of(double s) const {
  const std::size_t n_cls = edges_.size() - 1;
  if (!(s >= edges_.front()) || s > edges_.back()) return AftershockSequences::npos;
  if (s == edges_.back()) return n_cls - 1;
  return static_cast<std::size_t>(std::upper_bound(edges_.begin(), edges_.end(), s) -
                                  edges_.begin()) -
         1;
}

void OmoriAccumulator::add(const AftershockSequences& m) {
  const std::vector<double>& size = m.events.size;
  const std::vector<double>& t = m.events.onset;
  n_ += m.count();
  for (double s : size) {
    s_lo_ = std::min(s_lo_, s);
    s_hi_ = std::max(s_hi_, s);
  }
  // The delay range from the data is only needed when the options do not fix it (they do for
  // every member of an actual-vs-shuffled comparison: one pass over all pairs saved).
  if (o_.delay_lo > 0 || o_.delay_hi > 0) return;
  // Default classes cover every selected size (covering_bins of their range).
  const bool every = o_.class_edges.empty();
  for (std::size_t k = 0; k < m.count(); ++k) {
    if (m.censored(k) || (!every && class_of(size[k]) == AftershockSequences::npos)) continue;
    // The delays t_j − t_k do not decrease with j (nor do onsets within a replica), so the
    // smallest positive one is the first positive one and the largest is the last.
    const std::size_t lo = k + 1, hi = m.closer[k];
    const std::size_t first = first_where(lo, hi, [&](std::size_t j) { return t[j] - t[k] > 0; });
    if (first == hi) continue;
    d_lo_ = std::min(d_lo_, t[first] - t[k]);
    d_hi_ = std::max(d_hi_, t[hi - 1] - t[k]);
  }
}

void OmoriAccumulator::start() {
  if (edges_.empty()) {
    if (n_ == 0) throw InputError("omori_rates: no selected event");
    edges_ = covering_bins(s_lo_, s_hi_, o_.classes_per_decade).edges();
  }
  double d_lo = d_lo_, d_hi = d_hi_;
  if (o_.delay_lo > 0 || o_.delay_hi > 0) {
    if (!(o_.delay_lo > 0) || !(o_.delay_hi > o_.delay_lo))
      throw InputError("omori_rates: need 0 < delay_lo < delay_hi when fixing the delay range");
    d_lo = o_.delay_lo;
    d_hi = o_.delay_hi;
  } else if (!(d_hi > 0)) {
    throw InputError("omori_rates: no aftershock with a positive delay in any class");
  }
  dbins_ = covering_bins(d_lo, d_hi, o_.delay_bins_per_decade);
  out_.delay_edges = dbins_->edges();
  const std::size_t n_cls = edges_.size() - 1;
  out_.classes.assign(n_cls, OmoriClass{});
  for (std::size_t c = 0; c < n_cls; ++c) {
    out_.classes[c].s_lo = edges_[c];
    out_.classes[c].s_hi = edges_[c + 1];
    out_.classes[c].count.assign(dbins_->size(), 0);
  }
}

void OmoriAccumulator::add2(const AftershockSequences& m) {
  const std::vector<double>& size = m.events.size;
  const std::vector<double>& t = m.events.onset;
  for (std::size_t k = 0; k < m.count(); ++k) {
    const std::size_t c = class_of(size[k]);
    if (c == AftershockSequences::npos || m.censored(k)) continue;
    OmoriClass& cl = out_.classes[c];
    ++cl.mainshocks;
    cl.aftershocks += m.n_aftershocks[k];
    // Onsets do not decrease within a replica, so neither do the delays t_j − t_k: bin b
    // (index()) holds the j from the first with delay ≥ e_b to the first with delay ≥ e_{b+1},
    // the last bin also the delays equal to its upper edge.
    const std::size_t lo = k + 1, hi = m.closer[k];
    auto delay = [&t, k](std::size_t j) { return t[j] - t[k]; };
    if (hi - lo < kSearchFrom) {
      std::size_t cursor = 0;
      for (std::size_t j = lo; j < hi; ++j) {
        const double d = delay(j);
        if (!(d > 0)) ++cl.zero_delays;
        const std::size_t b = dbins_->index_upward(d, cursor);
        if (b != LogBins::npos) ++cl.count[b];
      }
      continue;
    }
    const std::vector<double>& e = dbins_->edges();
    const std::size_t nb = dbins_->size();
    cl.zero_delays += first_where(lo, hi, [&](std::size_t j) { return delay(j) > 0; }) - lo;
    std::size_t p = first_where(lo, hi, [&](std::size_t j) { return e[0] <= delay(j); });
    // From the bin of the first delay in range (the bins below it are empty) up to the bin
    // of the last aftershock.
    std::size_t b = p < hi ? std::min(dbins_->index(std::min(delay(p), e[nb])), nb - 1) : nb;
    for (; b < nb && p < hi; ++b) {
      const std::size_t q = first_where(p, hi, [&](std::size_t j) { return e[b + 1] <= delay(j); });
      cl.count[b] += q - p;
      p = q;
    }
    if (p < hi) cl.count[nb - 1] += first_where(p, hi, [&](std::size_t j) { return delay(j) > e[nb]; }) - p;
  }
}

OmoriRates OmoriAccumulator::finish() const {
  OmoriRates out = out_;
  const LogBins& dbins = *dbins_;
  const std::size_t nb = dbins.size();
  for (OmoriClass& cl : out.classes) {
    cl.center.resize(nb);
    cl.rate.assign(nb, kNaN);
    cl.rate_error.assign(nb, kNaN);
    cl.normalised.assign(nb, kNaN);
    cl.normalised_error.assign(nb, kNaN);
    for (std::size_t b = 0; b < nb; ++b) cl.center[b] = dbins.center(b);
    if (cl.mainshocks == 0) continue;
    const double m = static_cast<double>(cl.mainshocks);
    cl.mean_n_as = static_cast<double>(cl.aftershocks) / m;
    std::vector<double> fx, fy, fe;
    for (std::size_t b = 0; b < nb; ++b) {
      const double norm = m * dbins.width(b);
      cl.rate[b] = static_cast<double>(cl.count[b]) / norm;
      cl.rate_error[b] = std::sqrt(static_cast<double>(cl.count[b])) / norm;
      if (cl.mean_n_as > 0) {
        cl.normalised[b] = cl.rate[b] / cl.mean_n_as;
        cl.normalised_error[b] = cl.rate_error[b] / cl.mean_n_as;
      }
      if (cl.count[b] >= std::max<std::size_t>(1, o_.min_count) && cl.center[b] >= o_.fit_lo &&
          cl.center[b] <= o_.fit_hi) {
        fx.push_back(cl.center[b]);
        fy.push_back(cl.rate[b]);
        fe.push_back(cl.rate_error[b]);
      }
    }
    cl.fit.lo = o_.fit_lo;
    cl.fit.hi = o_.fit_hi;
    if (fx.size() < 2) continue;
    cl.fit = fit_exponent(fx, fy, fe, o_.fit_lo, o_.fit_hi, "omori_rates (lambda ~ t^-p)");
    cl.p = {-cl.fit.slope, cl.fit.slope_error};
  }
  return out;
}

OmoriRates omori_rates(const AftershockSequences& seq, const OmoriOptions& o) {
  OmoriAccumulator acc(o);
  acc.add(seq);
  acc.start();
  acc.add2(seq);
  return acc.finish();
}

// --- exact order statistics ----------------------------------------------------------------


RankSelector::RankSelector(double lo, double hi, std::size_t buckets) {
  // For non-negative doubles the IEEE bit pattern is ordered like the value.
  base_ = float_bits(std::max(lo, 0.0));
  const std::uint64_t top = float_bits(std::max(hi, lo));
  const std::uint64_t range = top > base_ ? top - base_ : 0;
  while ((range >> shift_) >= buckets) ++shift_;
  count_.assign(static_cast<std::size_t>(range >> shift_) + 1, 0);
}

std::size_t RankSelector::key(double v) const {
  const std::uint64_t b = v > 0 ? float_bits(v) : 0;  // clamping keeps the key monotone
  if (b <= base_) return 0;
  return std::min<std::size_t>(count_.size() - 1, static_cast<std::size_t>((b - base_) >> shift_));
}

void RankSelector::count(double v) {
  ++count_[key(v)];
  ++n_;
}

void RankSelector::want(std::size_t rank) {
  std::size_t before = 0, k = 0;
  while (before + count_[k] <= rank) before += count_[k++];
  if (std::find(kept_bucket_.begin(), kept_bucket_.end(), k) != kept_bucket_.end()) return;
  kept_bucket_.push_back(k);
  kept_before_.push_back(before);
  kept_.emplace_back();
}

void RankSelector::collect(double v) {
  const std::size_t k = key(v);
  for (std::size_t i = 0; i < kept_bucket_.size(); ++i)
    if (kept_bucket_[i] == k) kept_[i].push_back(v);
}

double RankSelector::at(std::size_t rank) const {
  for (std::size_t i = 0; i < kept_bucket_.size(); ++i) {
    if (rank < kept_before_[i] || rank >= kept_before_[i] + kept_[i].size()) continue;
    std::vector<double> v = kept_[i];
    const auto nth = v.begin() + static_cast<long>(rank - kept_before_[i]);
    std::nth_element(v.begin(), nth, v.end());
    return *nth;
  }
  throw InputError("RankSelector: rank " + std::to_string(rank) + " was not asked for");
}

// --- Bath ---------------------------------------------------------------------------------

BathAccumulator::BathAccumulator(const BathOptions& o) : o_(o) {}

template <class F>
void BathAccumulator::each_pair(const AftershockSequences& m, F&& f) const {
  for (std::size_t k = 0; k < m.count(); ++k) {
    if (m.censored(k) || m.n_aftershocks[k] == 0) continue;
    f(m.events.size[k], m.max_aftershock[k]);
  }
}

void BathAccumulator::add(const AftershockSequences& m) {
  each_pair(m, [this](double s_ms, double s_as) {
    lo_ = std::min(lo_, s_ms);
    hi_ = std::max(hi_, s_ms);
    as_lo_ = std::min(as_lo_, s_as);
    ++pairs_;
  });
}

void BathAccumulator::start() {
  if (pairs_ == 0)
    throw InputError("bath_relation: no closed sequence with at least one aftershock");
  if (o_.bins_per_decade == 0) throw InputError("bath_relation: bins per decade must be >= 1");
  bins_ = covering_bins(lo_, hi_, o_.bins_per_decade);
  sums_.assign(bins_->size(), BinSums{});
  // S_as^max <= S_ms, so every ratio lies in [1, max S_ms / min S_as] (division is monotone).
  ratios_.assign(bins_->size(), RankSelector(1.0, hi_ / as_lo_));
}

void BathAccumulator::add2(const AftershockSequences& m) {
  const double beta = o_.beta.value;
  const bool finite_size = std::isfinite(beta) && beta > 1 && std::isfinite(o_.s_min) && o_.s_min > 0;
  const double lambda = beta - 1.0;
  each_pair(m, [&](double s_ms, double s_as) {
    const std::size_t k = bins_->index(s_ms);  // covering_bins: never npos
    if (k == LogBins::npos) return;
    BinSums& b = sums_[k];
    const double r = s_ms / s_as, d = std::log(r);
    ++b.count;
    ratios_[k].count(r);
    b.sum_d += d;
    b.sum_d2 += d * d;
    b.sum_r += r;
    b.sum_r2 += r * r;
    b.sum_ms += s_ms;
    b.sum_as += s_as;
    if (finite_size) {
      const double L = std::max(0.0, std::log(s_ms / o_.s_min));
      // D | S_ms ~ Exp(lambda) truncated to [0, L] (see aftershock.hpp).
      const double mean_d = L > 0 ? 1.0 / lambda - L / std::expm1(lambda * L) : 0.0;
      const double mean_e =
          L > 0 ? lambda / (lambda + 1) * std::expm1(-(lambda + 1) * L) / std::expm1(-lambda * L)
                : 1.0;
      b.sum_ed += mean_d;
      b.sum_ms_escaled += s_ms * mean_e;
    }
  });
}

void BathAccumulator::start3() {
  for (std::size_t k = 0; k < sums_.size(); ++k) {
    BinSums& b = sums_[k];
    if (b.count == 0) continue;
    b.rom = b.sum_ms / b.sum_as;
    const std::size_t h = b.count / 2;
    ratios_[k].want(h);
    if (b.count % 2 == 0) ratios_[k].want(h - 1);
  }
}

void BathAccumulator::add3(const AftershockSequences& m) {
  each_pair(m, [&](double s_ms, double s_as) {
    const std::size_t k = bins_->index(s_ms);
    if (k == LogBins::npos) return;
    BinSums& b = sums_[k];
    b.rom_var += std::pow(s_ms - b.rom * s_as, 2);
    ratios_[k].collect(s_ms / s_as);
  });
}

Bath BathAccumulator::finish() const {
  const double beta = o_.beta.value;
  const bool predict = std::isfinite(beta) && beta > 1;
  const bool finite_size = predict && std::isfinite(o_.s_min) && o_.s_min > 0;
  const double lambda = beta - 1.0;
  const LogBins& bins = *bins_;
  Bath b;
  b.edges = bins.edges();
  if (predict) {
    const double e = std::exp(1.0 / lambda);
    b.predicted_asymptotic = {e, e / (lambda * lambda) * o_.beta.error};
    b.predicted_median = std::pow(2.0, 1.0 / lambda);
    b.predicted_ratio_of_means_asymptotic = beta / lambda;
  }
  for (std::size_t k = 0; k < bins.size(); ++k) {
    const BinSums& s = sums_[k];
    const double c = static_cast<double>(s.count);
    b.center.push_back(bins.center(k));
    b.count.push_back(s.count);
    const bool any = s.count > 0, two = s.count >= 2;
    const double mean_d = any ? s.sum_d / c : kNaN;
    const double sem_d =
        two ? std::sqrt(std::max(0.0, (s.sum_d2 - s.sum_d * mean_d) / (c - 1)) / c) : kNaN;
    const double mean_r = any ? s.sum_r / c : kNaN;
    b.mean_log_ratio.push_back(mean_d);
    b.mean_log_ratio_error.push_back(sem_d);
    b.geometric_ratio.push_back(std::exp(mean_d));
    b.geometric_ratio_error.push_back(std::exp(mean_d) * sem_d);
    // median_of: the middle value, or the mean of the two middle values.
    double median = kNaN;
    if (any) {
      const std::size_t h = s.count / 2;
      const double upper = ratios_[k].at(h);
      median = s.count % 2 ? upper : (ratios_[k].at(h - 1) + upper) / 2;
    }
    b.median_ratio.push_back(median);
    b.mean_ratio.push_back(mean_r);
    b.mean_ratio_error.push_back(
        two ? std::sqrt(std::max(0.0, (s.sum_r2 - s.sum_r * mean_r) / (c - 1)) / c) : kNaN);
    const double rom = any ? s.sum_ms / s.sum_as : kNaN;
    b.ratio_of_means.push_back(rom);
    b.ratio_of_means_error.push_back(two ? std::sqrt(s.rom_var / (c - 1) / c) / (s.sum_as / c) : kNaN);
    b.predicted_geometric.push_back(finite_size && any ? std::exp(s.sum_ed / c) : kNaN);
    b.predicted_ratio_of_means.push_back(finite_size && any ? s.sum_ms / s.sum_ms_escaled : kNaN);
  }
  return b;
}

Bath bath_relation(const AftershockSequences& seq, const BathOptions& o) {
  BathAccumulator acc(o);
  acc.add(seq);
  acc.start();
  acc.add2(seq);
  acc.start3();
  acc.add3(seq);
  return acc.finish();
}

}  // namespace gs::seismic
