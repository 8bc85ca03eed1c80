// Ratio test R = tau_{i+1}/(tau_{i+1}+tau_i); see ratio.hpp.
#include "seismic/ratio.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "seismic/stats_select.hpp"

namespace gs::seismic {
namespace {

std::vector<std::size_t> histogram01(const std::vector<double>& r, std::size_t bins) {
  std::vector<std::size_t> c(bins, 0);
  for (double v : r) {
    auto k = static_cast<std::size_t>(v * static_cast<double>(bins));
    c[std::min(k, bins - 1)] += 1;
  }
  return c;
}

// The rank statistic's grid (ratio.hpp): counts of r on kRankGrid equal bins of [0, 1].
void add_to_grid(const std::vector<double>& r, std::vector<std::size_t>& grid) {
  for (double v : r) {
    auto k = static_cast<std::size_t>(v * static_cast<double>(kRankGrid));
    grid[std::min(k, kRankGrid - 1)] += 1;
  }
}

// sup_k |F_r(k) − pool_cdf[k]| over the grid's upper bin edges.
double grid_distance(const std::vector<double>& r, const std::vector<double>& pool_cdf) {
  std::vector<std::size_t> c(kRankGrid, 0);
  add_to_grid(r, c);
  const double n = static_cast<double>(r.size());
  std::size_t below = 0;
  double d = 0;
  for (std::size_t k = 0; k < kRankGrid; ++k) {
    below += c[k];
    d = std::max(d, std::abs(static_cast<double>(below) / n - pool_cdf[k]));
  }
  return d;
}

std::vector<double> open_interval(const std::vector<double>& r) {
  std::vector<double> o;
  o.reserve(r.size());
  for (double v : r)
    if (v > 0 && v < 1) o.push_back(v);
  return o;
}

void densities(const std::vector<std::size_t>& c, double n, std::size_t bins,
               std::vector<double>& density, std::vector<double>& error) {
  const double norm = n / static_cast<double>(bins);  // n · width
  density.resize(bins);
  error.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    density[k] = n > 0 ? static_cast<double>(c[k]) / norm : kNaN;
    error[k] = n > 0 ? std::sqrt(static_cast<double>(c[k])) / norm : kNaN;
  }
}

// The actual catalog's distribution of its ratios r (RatioStream adds the members).
RatioDistribution analyse(const std::vector<double>& r, std::size_t n_skipped, double s_c,
                          const RatioOptions& o, const char* name) {
  const std::size_t bins = o.bins;
  if (r.size() < std::max<std::size_t>(1, o.min_ratios))
    throw InputError(std::string("ratio_test: ") + std::to_string(r.size()) + " ratios " + name +
                     " for S_c = " + format_number(s_c) + ", need at least " +
                     std::to_string(o.min_ratios));
  RatioDistribution d;
  d.n_skipped = n_skipped;
  d.n = r.size();
  for (std::size_t k = 0; k <= bins; ++k)
    d.edges.push_back(static_cast<double>(k) / static_cast<double>(bins));
  for (std::size_t k = 0; k < bins; ++k) d.center.push_back((d.edges[k] + d.edges[k + 1]) / 2);
  d.count = histogram01(r, bins);
  densities(d.count, static_cast<double>(d.n), bins, d.density, d.error);
  const std::vector<double> r_open = open_interval(r);
  if (!r_open.empty()) d.ks_uniform = ks_uniform(r_open);
  return d;
}

}  // namespace

std::vector<double> successive_ratios(const std::vector<double>& lag, std::size_t* n_skipped) {
  std::vector<double> r;
  std::size_t skipped = 0;
  for (std::size_t i = 1; i < lag.size(); ++i) {
    const double a = lag[i - 1], b = lag[i];
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    if (a < 0 || b < 0 || a + b == 0) {
      ++skipped;
      continue;
    }
    r.push_back(b / (a + b));
  }
  if (n_skipped) *n_skipped = skipped;
  return r;
}

// The members in memory, streamed: one implementation of the pooled arithmetic.
RatioTest ratio_test(const Catalog& catalog, double s_c, const std::vector<Catalog>& shuffled,
                     const RatioOptions& o) {
  RatioStream stream(catalog, s_c, o);
  std::vector<Selection> members;
  members.reserve(shuffled.size());
  for (const Catalog& c : shuffled) {
    try {
      members.push_back(select_events(c, s_c));
    } catch (const InputError& e) {
      stream.member_error(e.what());
    }
  }
  for (const Selection& m : members) stream.add(m);
  stream.start2();
  for (const Selection& m : members) stream.add2(m);
  return stream.finish();
}

// ---------------------------------------------------------------------------------------
// Streamed: the pooled sample is never held.

struct RatioStream::Lag {
  bool rest = false;  // tau_w rather than tau
  std::string error;  // the actual catalog's (analyse() throws it first)
  RatioDistribution d;
  std::vector<double> r;
  std::vector<double> sum, sum2;
  std::vector<std::size_t> pooled_count;
  std::size_t pooled_n = 0;
  std::unique_ptr<KsTwoSampleAccumulator> ks2;
  KsUniformAccumulator ksu;
  std::vector<std::size_t> grid;  // all K+1 curves' ratios on the rank grid, pass 1
  std::vector<double> pool_cdf;   // its CDF at the upper bin edges, from start2()
  std::size_t grid_n = 0, rank_members = 0, rank_at_least = 0;
  double rank_d = kNaN;           // the actual's distance to the pool

  const std::vector<double>& lag(const Selection& s) const { return rest ? s.tau_w : s.tau; }

  void start(const Selection& actual, const RatioOptions& o, const char* name) {
    std::size_t skipped = 0;
    r = successive_ratios(lag(actual), &skipped);
    try {
      d = analyse(r, skipped, actual.s_c, o, name);
    } catch (const InputError& e) {
      error = e.what();
      return;
    }
    sum.assign(o.bins, 0.0);
    sum2.assign(o.bins, 0.0);
    pooled_count.assign(o.bins, 0);
    ks2 = std::make_unique<KsTwoSampleAccumulator>(r);
    grid.assign(kRankGrid, 0);
    add_to_grid(r, grid);
    grid_n = r.size();
  }
  void add(const Selection& s, std::size_t bins) {
    if (!error.empty()) return;
    std::size_t skipped = 0;
    const std::vector<double> rs = successive_ratios(lag(s), &skipped);
    if (rs.empty()) return;
    ++d.members;
    const std::vector<std::size_t> c = histogram01(rs, bins);
    std::vector<double> dens, err;
    densities(c, static_cast<double>(rs.size()), bins, dens, err);
    for (std::size_t k = 0; k < bins; ++k) {
      sum[k] += dens[k];
      sum2[k] += dens[k] * dens[k];
      pooled_count[k] += c[k];
    }
    pooled_n += rs.size();
    ks2->add(rs);
    ksu.count(open_interval(rs));
    add_to_grid(rs, grid);
    grid_n += rs.size();
  }
  void start2() {
    if (!error.empty() || d.members == 0) return;
    ksu.start_collecting();
    pool_cdf.resize(kRankGrid);
    std::size_t below = 0;
    for (std::size_t k = 0; k < kRankGrid; ++k) {
      below += grid[k];
      pool_cdf[k] = static_cast<double>(below) / static_cast<double>(grid_n);
    }
    rank_d = grid_distance(r, pool_cdf);
  }
  void add2(const Selection& s) {
    if (!error.empty() || d.members == 0) return;
    const std::vector<double> rs = successive_ratios(lag(s), nullptr);
    if (rs.empty()) return;  // as in add(): not a member of the test
    ksu.collect(open_interval(rs));
    ++rank_members;
    if (grid_distance(rs, pool_cdf) >= rank_d) ++rank_at_least;
  }
  RatioDistribution finish(std::size_t bins) const {
    if (!error.empty()) throw InputError(error);
    RatioDistribution out = d;
    if (out.members == 0) return out;
    const double m = static_cast<double>(out.members);
    out.shuffled_mean.resize(bins);
    out.shuffled_sd.resize(bins);
    for (std::size_t k = 0; k < bins; ++k) {
      out.shuffled_mean[k] = sum[k] / m;
      out.shuffled_sd[k] =
          out.members > 1 ? std::sqrt(std::max(0.0, (sum2[k] - sum[k] * sum[k] / m) / (m - 1))) : kNaN;
    }
    out.pooled_count = pooled_count;
    densities(out.pooled_count, static_cast<double>(pooled_n), bins, out.pooled_density,
              out.pooled_error);
    if (ksu.size() > 0) out.ks_uniform_shuffled = ksu.finish();
    out.ks_shuffled = ks2->finish();
    out.chi2_shuffled = chi2_two_sample(out.count, out.pooled_count);
    if (rank_members > 0) {
      out.ks_rank_d = rank_d;
      out.ks_rank_p = static_cast<double>(1 + rank_at_least) / static_cast<double>(1 + rank_members);
    }
    return out;
  }
};

RatioStream::RatioStream(const Catalog& catalog, double s_c, const RatioOptions& o)
    : s_c_(s_c), o_(o), tau_(std::make_unique<Lag>()), tau_w_(std::make_unique<Lag>()) {
  tau_w_->rest = true;
  try {
    if (o.bins == 0) throw InputError("ratio_test: bins must be >= 1");
    const Selection actual = select_events(catalog, s_c);
    tau_->start(actual, o, "of inter-occurrence times");
    tau_w_->start(actual, o, "of rest times");
  } catch (const InputError& e) {
    error_ = e.what();
  }
}

RatioStream::~RatioStream() = default;

void RatioStream::member_error(const std::string& what) {
  if (error_.empty()) error_ = what;
}

void RatioStream::add(const Selection& m) {
  if (!error_.empty()) return;
  tau_->add(m, o_.bins);
  tau_w_->add(m, o_.bins);
}

void RatioStream::start2() {
  if (!error_.empty()) return;
  tau_->start2();
  tau_w_->start2();
}

void RatioStream::add2(const Selection& m) {
  if (!error_.empty()) return;
  tau_->add2(m);
  tau_w_->add2(m);
}

RatioTest RatioStream::finish() const {
  if (!error_.empty()) throw InputError(error_);
  RatioTest t;
  t.s_c = s_c_;
  t.r = tau_->finish(o_.bins);
  t.r_w = tau_w_->finish(o_.bins);
  return t;
}

}  // namespace gs::seismic
