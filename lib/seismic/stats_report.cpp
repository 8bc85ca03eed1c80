#include "seismic/stats_report.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>

#include "core/error.hpp"
#include "seismic/random.hpp"
#include "seismic/shuffle.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace gs::seismic {
namespace {

// s_min of Båth's prediction is S_c: the aftershocks are the selected events, S > S_c, so
// their law is truncated there — not at the KS x_min of the beta fit, which lies above S_c
// (with x_min = 3.5 S_c the prediction fell from 2.32 to 1.46 at beta = 1.6).
AftershockReport aftershock_report(const Catalog& catalog, const StatsOptions& o, const Estimate& beta,
                                   double s_min) {
  AftershockReport r;
  const auto seq = find_aftershocks(catalog, o.s_c.front());
  ProductivityOptions po = o.productivity;
  po.beta = beta;
  r.productivity = productivity(seq, po);
  r.omori = omori_rates(seq, o.omori);
  BathOptions bo;
  bo.bins_per_decade = o.bath_bins_per_decade;
  bo.beta = beta;
  bo.s_min = s_min;
  r.bath = bath_relation(seq, bo);
  r.mainshocks = seq.count();
  r.censored = seq.n_censored;
  return r;
}

std::vector<double> as_double(const std::vector<std::size_t>& v) { return {v.begin(), v.end()}; }
std::vector<double> as_double(const std::vector<int>& v) { return {v.begin(), v.end()}; }

double z_score(const Estimate& a, const Estimate& s) {
  return (a.value - s.value) / std::sqrt(a.error * a.error + s.error * s.error);
}

}  // namespace

Catalog pool_shuffles(const std::vector<Catalog>& shuffles) {
  Catalog pooled;
  std::int32_t next = 0;
  for (const auto& s : shuffles) {
    std::int32_t offset = next;
    for (std::size_t i = 0; i < s.count(); ++i) {
      const std::int32_t rep = offset + s.replica[i] - s.replica.front();
      pooled.push_back(s.onset[i], s.duration[i], s.size[i], s.peak[i], rep);
      next = std::max(next, rep + 1);
    }
  }
  return pooled;
}

namespace {

void check_catalog(const Catalog& catalog, StatsReport& r) {
  for (double tau : catalog.inter_occurrence()) {
    if (std::isnan(tau)) continue;
    ++r.inter_event;
    if (tau == 0) ++r.zero_inter_event;
  }
  if (r.zero_inter_event > 0)
    r.warnings.push_back(std::to_string(r.zero_inter_event) + " of " + std::to_string(r.inter_event) +
                         " inter-event times are 0 (equal onsets: times beyond float64 resolution, or "
                         "duplicated events?); P(tau), the ratio test and the Omori delays cannot resolve them");
}

// The shuffles are whole events already: their tests are the whole-event ones.
void copy_whole_event(StatsReport& r, std::vector<std::pair<std::string, std::string>>& skipped) {
  r.whole_event_members = r.shuffles;
  r.productivity_whole_event = r.productivity_significance;
  r.omori_whole_event = r.omori_significance;
  const auto failed = skipped;
  for (const auto& [name, why] : failed) {
    if (name == "productivity_significance") skipped.emplace_back("productivity_whole_event", why);
    if (name == "omori_significance") skipped.emplace_back("omori_whole_event", why);
  }
}

void start_whole_event(StatsReport& r, const StatsOptions& o, std::size_t K) {
  r.whole_event_generated = true;
  r.whole_event_members = o.whole_event_members ? o.whole_event_members : K;
  r.whole_event_seed = o.whole_event_seed;
}

}  // namespace

StatsReport compute_stats_pooled(const Catalog& catalog, const std::vector<Catalog>& shuffles,
                                 const StatsOptions& o, NullModel model) {
  if (catalog.count() == 0) throw InputError("the catalog is empty: no statistics");
  if (o.s_c.empty()) throw UsageError("at least one size threshold S_c is needed");
  catalog.validate();
  StatsReport r;
  check_catalog(catalog, r);
  r.events = catalog.count();
  r.replicas = catalog.replica_ranges().size();
  r.shuffles = shuffles.size();
  r.s_c = o.s_c.front();
  r.sizes = size_statistics(catalog, r.s_c, o.powerlaw, o.bins_per_decade, o.c0, o.c1);
  auto attempt = [&r](const char* name, auto&& compute) {
    try {
      compute();
    } catch (const InputError& e) {
      r.skipped.emplace_back(name, e.what());
    }
  };
  attempt("duration", [&] { r.duration = duration_vs_size(catalog, r.s_c, o.duration); });
  attempt("interevent", [&] { r.interevent = interevent_statistics(catalog, o.s_c, o.interevent); });
  attempt("ratio", [&] { r.ratio = ratio_test(catalog, r.s_c, shuffles, o.ratio); });
  attempt("correlation", [&] { r.correlation = cross_correlation(catalog, r.s_c, o.max_lag, shuffles); });
  attempt("size_rest", [&] { r.size_rest = rest_after_size(catalog, r.s_c, o.bins_per_decade); });
  const Estimate beta = r.sizes.fit.beta;
  attempt("aftershocks", [&] { r.aftershocks = aftershock_report(catalog, o, beta, r.s_c); });
  if (!shuffles.empty()) {
    const Catalog pooled = pool_shuffles(shuffles);
    attempt("interevent_shuffled", [&] { r.interevent_shuffled = interevent_statistics(pooled, o.s_c, o.interevent); });
    attempt("aftershocks_shuffled",
            [&] { r.aftershocks_shuffled = aftershock_report(pooled, o, beta, r.s_c); });
  }
  if (shuffles.size() >= 2) {
    attempt("productivity_significance", [&] {
      r.productivity_significance = productivity_vs_shuffled(catalog, r.s_c, shuffles, o.productivity);
    });
    attempt("omori_significance",
            [&] { r.omori_significance = omori_vs_shuffled(catalog, r.s_c, shuffles, o.omori); });
  }
  r.null_model = model;
  if (shuffles.size() >= 2) {
    if (model == NullModel::whole_event) {
      copy_whole_event(r, r.skipped);
    } else {
      start_whole_event(r, o, shuffles.size());
      std::vector<Catalog> members;
      attempt("whole_event_shuffles",
              [&] { members = shuffle_ensemble(catalog, r.whole_event_seed, r.whole_event_members, NullModel::whole_event); });
      if (!members.empty()) {
        attempt("productivity_whole_event", [&] {
          r.productivity_whole_event = productivity_vs_shuffled(catalog, r.s_c, members, o.productivity);
        });
        attempt("omori_whole_event",
                [&] { r.omori_whole_event = omori_vs_shuffled(catalog, r.s_c, members, o.omori); });
      }
    }
  }
  return r;
}

namespace {

// Each table gs-stats writes and the statistic (as named in StatsReport::skipped) it shows.
const std::pair<const char*, const char*> kTableStatistic[] = {
    {"sizes", "sizes"},
    {"magnitudes", "sizes"},
    {"duration", "duration"},
    {"interevent_tau", "interevent"},
    {"interevent_tau_w", "interevent"},
    {"ratio", "ratio"},
    {"correlation", "correlation"},
    {"size_rest", "size_rest"},
    {"productivity_actual", "aftershocks"},
    {"productivity_shuffled", "aftershocks_shuffled"},
    {"omori_actual", "aftershocks"},
    {"omori_shuffled", "aftershocks_shuffled"},
    {"bath_actual", "aftershocks"},
    {"bath_shuffled", "aftershocks_shuffled"}};

// The order in which compute_stats_pooled meets (and lists) the statistics it skips.
const char* const kStatOrder[] = {"duration",    "interevent",          "ratio",
                                  "correlation", "size_rest",           "aftershocks",
                                  "interevent_shuffled",
                                  "aftershocks_shuffled", "productivity_significance",
                                  "omori_significance", "whole_event_shuffles",
                                  "productivity_whole_event", "omori_whole_event"};

// A member's events with S > S_c. `none`: no event exceeds S_c — such a member adds nothing
// to a pooled statistic (the pool may still hold events), while the member-by-member ones
// fail with select_events' message, as they do in memory.
struct MemberSelection {
  Selection sel;
  bool ok = false, none = false;
  std::string error;
};

MemberSelection select_member(const Catalog& c, double s_c) {
  MemberSelection m;
  try {
    m.sel = select_events(c, s_c);
    m.ok = true;
  } catch (const InputError& e) {
    m.error = e.what();
    m.none = std::none_of(c.size.begin(), c.size.end(), [s_c](double s) { return s > s_c; });
  }
  return m;
}

// select_member at each threshold, validating the member once: the selections and errors
// select_member gives (validation comes first in select_events, so its error is every
// threshold's).
std::vector<MemberSelection> select_member(const Catalog& c, const std::vector<double>& s_c) {
  std::vector<MemberSelection> out(s_c.size());
  std::string invalid;
  try {
    c.validate();
  } catch (const InputError& e) {
    invalid = e.what();
  }
  for (std::size_t i = 0; i < s_c.size(); ++i) {
    MemberSelection& m = out[i];
    try {
      if (!invalid.empty()) throw InputError(invalid);
      m.sel = select_validated_events(c, s_c[i]);
      m.ok = true;
    } catch (const InputError& e) {
      m.error = e.what();
      m.none = std::none_of(c.size.begin(), c.size.end(), [t = s_c[i]](double s) { return s > t; });
    }
  }
  return out;
}

// interevent_statistics over the pooled ensemble: per threshold, two RescaledAccumulators.
class PooledInterevent {
 public:
  PooledInterevent(const std::vector<double>& s_c, const RescaledOptions& o) : s_c_(s_c) {
    try {
      for (std::size_t i = 0; i < s_c.size(); ++i) acc_.push_back({RescaledAccumulator(o), RescaledAccumulator(o)});
    } catch (const InputError& e) {
      stop_ = {0, 1, e.what()};  // as rescaled_distribution would throw at the first threshold
    }
    events_.assign(s_c.size(), 0);
    selected_.assign(s_c.size(), 0);
    sel_error_.assign(s_c.size(), "");
  }
  std::size_t thresholds() const { return s_c_.size(); }
  // sel: the member's selection at threshold i (m.sel, or where it was moved to) when m.ok.
  void add(std::size_t i, std::size_t member_events, const MemberSelection& m, const Selection& sel) {
    events_[i] += member_events;
    if (!m.ok) {
      if (!m.none && sel_error_[i].empty()) sel_error_[i] = m.error;
      return;
    }
    selected_[i] += sel.count();
    if (stop_.stage >= 0) return;
    acc_[i].first.add(sel.tau);
    acc_[i].second.add(sel.tau_w);
  }
  void start2() {
    if (stop_.stage >= 0) return;
    for (std::size_t i = 0; i < s_c_.size(); ++i) {
      if (!sel_error_[i].empty()) return stop(i, 0, sel_error_[i]);
      if (selected_[i] == 0)
        return stop(i, 0, "select_events: no event has S > S_c = " + format_number(s_c_[i]) + " (among " +
                              std::to_string(events_[i]) + " events)");
      if (selected_[i] < 3)
        return stop(i, 0, "interevent_statistics: " + std::to_string(selected_[i]) +
                              " events with S > S_c = " + format_number(s_c_[i]) + ", need at least 3");
      try {
        acc_[i].first.start_binning();
      } catch (const InputError& e) {
        return stop(i, 1, e.what());
      }
      try {
        acc_[i].second.start_binning();
      } catch (const InputError& e) {
        return stop(i, 2, e.what());
      }
    }
  }
  bool binning(std::size_t i, int which) const {
    return stop_.stage < 0 || i < stop_.i || (i == stop_.i && which < stop_.stage - 1);
  }
  void add2(std::size_t i, const MemberSelection& m, const Selection& sel) {
    if (!m.ok) return;
    if (binning(i, 0)) acc_[i].first.bin(sel.tau);
    if (binning(i, 1)) acc_[i].second.bin(sel.tau_w);
  }
  std::vector<IntereventStatistics> finish() const {
    std::vector<IntereventStatistics> out;
    for (std::size_t i = 0; i < s_c_.size(); ++i) {
      if (stop_.stage >= 0 && stop_.i == i && stop_.stage <= 1) throw InputError(stop_.what);
      IntereventStatistics st;
      st.s_c = s_c_[i];
      st.events = selected_[i];
      st.tau = acc_[i].first.finish();
      if (stop_.stage >= 0 && stop_.i == i) throw InputError(stop_.what);
      st.tau_w = acc_[i].second.finish();
      out.push_back(std::move(st));
    }
    return out;
  }

 private:
  struct Stop {
    std::size_t i = 0;
    int stage = -1;  // 0: before tau, 1: tau's binning, 2: tau_w's binning; −1: none
    std::string what;
  };
  void stop(std::size_t i, int stage, const std::string& what) { stop_ = {i, stage, what}; }
  std::vector<double> s_c_;
  std::vector<std::pair<RescaledAccumulator, RescaledAccumulator>> acc_;
  std::vector<std::size_t> events_, selected_;
  std::vector<std::string> sel_error_;
  Stop stop_;
};

// aftershock_report over the pooled ensemble: find_aftershocks, productivity, omori_rates,
// bath_relation in that order, the first error winning as it does in memory.
class PooledAftershocks {
 public:
  PooledAftershocks(const StatsOptions& o, const Estimate& beta, double s_min)
      : s_c_(o.s_c.front()), prod_(productivity_options(o, beta)), bath_(bath_options(o, beta, s_min)) {
    try {
      omori_.emplace(o.omori);
    } catch (const InputError& e) {
      omori_error_ = e.what();
    }
  }
  // Pass 1 in three parts that touch disjoint state (so they may run at once, each in member
  // order): the counts and Båth's ranges; productivity's sizes; Omori's ranges.
  // seq: find_sequences(m.sel) when m.ok, sorted: sorted_sizes(seq).
  void add(std::size_t member_events, const MemberSelection& m, const AftershockSequences& seq) {
    events_ += member_events;
    if (!m.ok) {
      if (!m.none && sel_error_.empty()) sel_error_ = m.error;
      return;
    }
    selected_ += seq.count();
    censored_ += seq.n_censored;
    bath_.add(seq);
  }
  void add_productivity(const MemberSelection& m, const AftershockSequences& seq, const std::vector<double>& sorted) {
    if (m.ok) prod_.add(seq, sorted);
  }
  void add_omori(const MemberSelection& m, const AftershockSequences& seq) {
    if (m.ok && omori_) omori_->add(seq);
  }
  void start2() {
    stop_at_ = 3;
    if (!sel_error_.empty()) return stop(0, sel_error_);
    if (selected_ == 0)
      return stop(0, "select_events: no event has S > S_c = " + format_number(s_c_) + " (among " +
                         std::to_string(events_) + " events)");
    if (selected_ < 2)
      return stop(0, "find_aftershocks: " + std::to_string(selected_) + " event(s) with S > S_c, need at least 2");
    try {
      prod_.start();
    } catch (const InputError& e) {
      return stop(0, e.what());
    }
    if (!omori_) return stop(1, omori_error_);
    try {
      omori_->start();
    } catch (const InputError& e) {
      return stop(1, e.what());
    }
    try {
      bath_.start();
    } catch (const InputError& e) {
      return stop(2, e.what());
    }
  }
  bool needs_pass3() const { return stop_at_ > 2; }
  // Pass 2 likewise in parts with disjoint state: productivity, Omori, Båth.
  // seq: find_sequences(m.sel) when m.ok.
  void add2_productivity(const MemberSelection& m, const AftershockSequences& seq) {
    if (m.ok && stop_at_ > 0) prod_.add2(seq);
  }
  void add2_omori(const MemberSelection& m, const AftershockSequences& seq) {
    if (m.ok && stop_at_ > 1) omori_->add2(seq);
  }
  void add2_bath(const MemberSelection& m, const AftershockSequences& seq) {
    if (m.ok && stop_at_ > 2) bath_.add2(seq);
  }
  void start3() {
    if (stop_at_ > 2) bath_.start3();
  }
  void add3(const MemberSelection& m, const AftershockSequences& seq) {
    if (m.ok && stop_at_ > 2) bath_.add3(seq);
  }
  AftershockReport finish() const {
    if (stop_at_ == 0) throw InputError(stop_);
    AftershockReport r;
    r.productivity = prod_.finish();
    if (stop_at_ == 1) throw InputError(stop_);
    r.omori = omori_->finish();
    if (stop_at_ == 2) throw InputError(stop_);
    r.bath = bath_.finish();
    r.mainshocks = selected_;
    r.censored = censored_;
    return r;
  }

 private:
  static ProductivityOptions productivity_options(const StatsOptions& o, const Estimate& beta) {
    ProductivityOptions po = o.productivity;
    po.beta = beta;
    return po;
  }
  static BathOptions bath_options(const StatsOptions& o, const Estimate& beta, double s_min) {
    BathOptions bo;
    bo.bins_per_decade = o.bath_bins_per_decade;
    bo.beta = beta;
    bo.s_min = s_min;
    return bo;
  }
  void stop(int at, const std::string& what) {
    stop_at_ = at;
    stop_ = what;
  }
  double s_c_;
  ProductivityAccumulator prod_;
  std::optional<OmoriAccumulator> omori_;
  std::string omori_error_;
  BathAccumulator bath_;
  std::size_t events_ = 0, selected_ = 0, censored_ = 0;
  std::string sel_error_, stop_;
  int stop_at_ = 3;  // stage that failed: 0 selection/productivity, 1 Omori, 2 Båth; 3 none
};

// The threads of the parallel member work (and members per batch).
std::size_t member_threads() {
#ifdef _OPENMP
  return static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
#else
  return 1;
#endif
}

// What a parallel loop over (member, stage) met: the exception a sequential loop over them
// would have thrown first.
class FirstError {
 public:
  void record(std::size_t member, std::size_t stage, std::exception_ptr e) {
#pragma omp critical(gs_stats_first_error)
    if (!e_ || std::pair(member, stage) < at_) {
      e_ = std::move(e);
      at_ = {member, stage};
    }
  }
  void rethrow() const {
    if (e_) std::rethrow_exception(e_);
  }

 private:
  std::exception_ptr e_;
  std::pair<std::size_t, std::size_t> at_;
};

}  // namespace

StatsReport compute_stats(const Catalog& catalog, const Ensemble& shuffles, const StatsOptions& o) {
  if (catalog.count() == 0) throw InputError("the catalog is empty: no statistics");
  if (o.s_c.empty()) throw UsageError("at least one size threshold S_c is needed");
  catalog.validate();
  const std::size_t K = shuffles.size();
  StatsReport r;
  check_catalog(catalog, r);
  r.events = catalog.count();
  r.replicas = catalog.replica_ranges().size();
  r.shuffles = K;
  r.whole_event_block = shuffles.block();
  r.s_c = o.s_c.front();
  r.sizes = size_statistics(catalog, r.s_c, o.powerlaw, o.bins_per_decade, o.c0, o.c1);
  std::map<std::string, std::string> failed;
  auto attempt = [&failed](const char* name, auto&& compute) {
    try {
      compute();
    } catch (const InputError& e) {
      failed[name] = e.what();
    }
  };
  attempt("duration", [&] { r.duration = duration_vs_size(catalog, r.s_c, o.duration); });
  attempt("interevent", [&] { r.interevent = interevent_statistics(catalog, o.s_c, o.interevent); });
  const Estimate beta = r.sizes.fit.beta;
  attempt("size_rest", [&] { r.size_rest = rest_after_size(catalog, r.s_c, o.bins_per_decade); });
  attempt("aftershocks", [&] { r.aftershocks = aftershock_report(catalog, o, beta, r.s_c); });
  if (K == 0) {
    attempt("ratio", [&] { r.ratio = ratio_test(catalog, r.s_c, {}, o.ratio); });
    attempt("correlation", [&] { r.correlation = cross_correlation(catalog, r.s_c, o.max_lag); });
  } else {
    // Pass 1: everything a member can give on its own, and the ranges and totals the pooled
    // curves need; pass 2: the pooled histograms and bin means, the ratio test's exact KS;
    // pass 3 (when Båth's relation is computed): its spread and exact medians.
    RatioStream ratio(catalog, r.s_c, o.ratio);
    CorrelationStream corr(catalog, r.s_c, o.max_lag);
    PooledInterevent interevent(o.s_c, o.interevent);
    PooledAftershocks aftershocks(o, beta, r.s_c);
    std::optional<ProductivitySignificanceStream> prod_sig;
    std::optional<OmoriSignificanceStream> omori_sig;
    if (K >= 2) {
      prod_sig.emplace(catalog, r.s_c, K, o.productivity);
      omori_sig.emplace(catalog, r.s_c, K, o.omori);
    }
    // Each pass works on batches of members (one per thread): first every member's own work
    // in parallel (selections, sequences, sorted sizes, its significance curves: functions of
    // the member alone), then the pooled accumulators, each fed the batch in member order —
    // accumulators with disjoint state at once, one per thread. Every sum therefore runs
    // over the same values in the same order as one member at a time: the same bits for any
    // number of threads (tests/seismic/stats_stream_test.cpp).
    const std::size_t n_thr = o.s_c.size();
    struct Member {
      std::size_t events = 0;
      std::vector<MemberSelection> sel;  // per threshold; sel[0].sel moved into seq when ok
      AftershockSequences seq;           // find_sequences of the primary selection
      std::vector<double> sorted;        // sorted_sizes(seq), pass 1
      ProductivityMemberCurve prod;      // the member's own curves, pass 1 (K >= 2)
      OmoriMemberCurve omori;
      const MemberSelection& primary() const { return sel.front(); }
      const Selection& selection(std::size_t i) const { return i == 0 ? seq.events : sel[i].sel; }
    };
    // pass 1 and 2 select at every threshold, pass 3 at the primary one only.
    auto prepare = [&](const Catalog& c, Member& m, int pass) {
      m.events = c.count();
      m.sel = select_member(c, pass == 3 ? std::vector<double>{o.s_c.front()} : o.s_c);
      if (!m.sel[0].ok) return;
      m.seq = find_sequences(std::move(m.sel[0].sel));
      if (pass != 1) return;
      m.sorted = sorted_sizes(m.seq);
      if (prod_sig) {
        m.prod = prod_sig->curve(m.seq);
        m.omori = omori_sig->curve(m.seq);
      }
    };
    const std::size_t batch = member_threads();
    // run(pass, stages): prepare each member of a batch, then stage s (0..stages−1) feeds the
    // batch to its accumulators in member order; what a sequential pass would have thrown
    // first (the earliest member, then the earliest stage) is rethrown.
    auto run = [&](int pass, std::size_t stages, const std::function<void(std::size_t, const Member&)>& stage) {
      std::vector<Catalog> read;
      read.reserve(batch);
      auto flush = [&] {
        const auto nb = static_cast<long>(read.size());
        if (nb == 0) return;
        std::vector<Member> ms(read.size());
        FirstError first;
#pragma omp parallel for schedule(dynamic, 1)
        for (long u = 0; u < nb; ++u) {
          try {
            prepare(read[static_cast<std::size_t>(u)], ms[static_cast<std::size_t>(u)], pass);
          } catch (...) {
            first.record(static_cast<std::size_t>(u), 0, std::current_exception());
          }
          read[static_cast<std::size_t>(u)] = Catalog{};  // the member itself is no longer needed
        }
        read.clear();
        first.rethrow();
        const auto ns = static_cast<long>(stages);
#pragma omp parallel for schedule(dynamic, 1)
        for (long s = 0; s < ns; ++s) {
          for (std::size_t u = 0; u < ms.size(); ++u) {
            try {
              stage(static_cast<std::size_t>(s), ms[u]);
            } catch (...) {
              first.record(u, static_cast<std::size_t>(s) + 1, std::current_exception());
              break;
            }
          }
        }
        first.rethrow();
      };
      try {
        shuffles.for_each_owned([&](std::size_t, Catalog&& member) {
          read.push_back(std::move(member));
          if (read.size() == batch) flush();
        });
      } catch (...) {
        // A member that cannot be read: the members before it first, as one at a time would.
        const std::exception_ptr e = std::current_exception();
        flush();
        std::rethrow_exception(e);
      }
      flush();
    };
    run(1, 7, [&](std::size_t s, const Member& m) {
      const MemberSelection& p = m.primary();
      switch (s) {
        case 0:
          for (std::size_t i = 0; i < n_thr; ++i) interevent.add(i, m.events, m.sel[i], m.selection(i));
          break;
        case 1:
          if (p.ok) ratio.add(m.seq.events); else ratio.member_error(p.error);
          break;
        case 2:
          if (p.ok) corr.add(m.seq.events); else corr.member_error(p.error);
          break;
        case 3:
          aftershocks.add(m.events, p, m.seq);
          break;
        case 4:
          aftershocks.add_productivity(p, m.seq, m.sorted);
          break;
        case 5:
          aftershocks.add_omori(p, m.seq);
          break;
        case 6:
          if (!prod_sig) break;
          if (!p.ok) {
            prod_sig->member_error(p.error);
            omori_sig->member_error(p.error);
          } else {
            prod_sig->add_curve(m.prod);
            omori_sig->add_curve(m.omori);
          }
          break;
      }
    });
    interevent.start2();
    aftershocks.start2();
    ratio.start2();
    run(2, 5, [&](std::size_t s, const Member& m) {
      const MemberSelection& p = m.primary();
      switch (s) {
        case 0:
          for (std::size_t i = 0; i < n_thr; ++i) interevent.add2(i, m.sel[i], m.selection(i));
          break;
        case 1:
          aftershocks.add2_productivity(p, m.seq);
          break;
        case 2:
          aftershocks.add2_omori(p, m.seq);
          break;
        case 3:
          aftershocks.add2_bath(p, m.seq);
          break;
        case 4:
          if (p.ok) ratio.add2(m.seq.events);
          break;
      }
    });
    aftershocks.start3();
    if (aftershocks.needs_pass3()) {
      run(3, 1, [&](std::size_t, const Member& m) { aftershocks.add3(m.primary(), m.seq); });
    }
    attempt("ratio", [&] { r.ratio = ratio.finish(); });
    attempt("correlation", [&] { r.correlation = corr.finish(); });
    attempt("interevent_shuffled", [&] { r.interevent_shuffled = interevent.finish(); });
    attempt("aftershocks_shuffled", [&] { r.aftershocks_shuffled = aftershocks.finish(); });
    if (prod_sig) {
      attempt("productivity_significance", [&] { r.productivity_significance = prod_sig->finish(); });
      attempt("omori_significance", [&] { r.omori_significance = omori_sig->finish(); });
    }
  }
  r.null_model = shuffles.model();
  if (K >= 2 && r.null_model == NullModel::paper) {
    start_whole_event(r, o, K);
    // The members gs-shuffle --model whole-event --seed S writes (seed derive_seed(S, k)),
    // made and reduced to their curves a few at a time in parallel (one per thread, so
    // memory is one catalog per thread), then added in member order: the same result as
    // streaming them one by one through add().
    const std::size_t Kw = r.whole_event_members;
    ProductivitySignificanceStream prod(catalog, r.s_c, Kw, o.productivity);
    OmoriSignificanceStream omori(catalog, r.s_c, Kw, o.omori);
    bool made = false;
    attempt("whole_event_shuffles", [&] {
      const std::size_t batch = member_threads();
      for (std::size_t k0 = 0; k0 < Kw; k0 += batch) {
        const std::size_t nb = std::min(batch, Kw - k0);
        std::vector<ProductivityMemberCurve> pc(nb);
        std::vector<OmoriMemberCurve> oc(nb);
        std::vector<std::string> unselected(nb);
        std::vector<std::exception_ptr> failed_member(nb);
#pragma omp parallel for schedule(static, 1)
        for (long i = 0; i < static_cast<long>(nb); ++i) {
          const auto u = static_cast<std::size_t>(i);
          try {
            const Catalog member = shuffle_catalog(catalog, derive_seed(r.whole_event_seed, k0 + u),
                                                   NullModel::whole_event, r.whole_event_block);
            const MemberSelection m = select_member(member, r.s_c);
            if (!m.ok) {
              unselected[u] = m.error;
              continue;
            }
            const AftershockSequences seq = find_sequences(m.sel);
            pc[u] = prod.curve(seq);
            oc[u] = omori.curve(seq);
          } catch (...) {
            failed_member[u] = std::current_exception();
          }
        }
        for (std::size_t u = 0; u < nb; ++u) {
          if (failed_member[u]) std::rethrow_exception(failed_member[u]);
          if (!unselected[u].empty()) {
            prod.member_error(unselected[u]);
            omori.member_error(unselected[u]);
            continue;
          }
          prod.add_curve(pc[u]);
          omori.add_curve(oc[u]);
        }
      }
      made = true;
    });
    if (made) {
      attempt("productivity_whole_event", [&] { r.productivity_whole_event = prod.finish(); });
      attempt("omori_whole_event", [&] { r.omori_whole_event = omori.finish(); });
    }
  }
  for (const char* name : kStatOrder) {
    const auto it = failed.find(name);
    if (it != failed.end()) r.skipped.emplace_back(it->first, it->second);
  }
  if (K >= 2 && r.null_model == NullModel::whole_event) copy_whole_event(r, r.skipped);
  return r;
}

// ---------------------------------------------------------------------------------------
// HDF5

namespace {

void write_estimate(io::File& f, const std::string& g, const std::string& name, const Estimate& e,
                    const std::string& unit) {
  f.set_attr(g, name, e.value, unit);
  f.set_attr(g, name + "_error", e.error, unit);
}

void write_fit(io::File& f, const std::string& g, const ExponentFit& fit, const std::string& x_unit) {
  f.create_group(g);
  f.set_attr(g, "slope", fit.slope, "1");
  f.set_attr(g, "slope_error", fit.slope_error, "1");
  f.set_attr(g, "log10_prefactor", fit.log10_prefactor, "1");
  f.set_attr(g, "range_lo", fit.lo, x_unit);
  f.set_attr(g, "range_hi", fit.hi, x_unit);
  f.set_attr(g, "used_lo", fit.used_lo, x_unit);
  f.set_attr(g, "used_hi", fit.used_hi, x_unit);
  f.set_attr(g, "points", static_cast<std::int64_t>(fit.points), "1");
  f.set_attr(g, "chi2_per_dof", fit.chi2_per_dof, "1");
}

void write_histogram(io::File& f, const std::string& g, const Histogram& h, const std::string& x_unit,
                     const std::string& density_unit) {
  f.write(g + "/center", h.center, x_unit);
  f.write(g + "/count", as_double(h.count), "1");
  f.write(g + "/density", h.density, density_unit);
  f.write(g + "/error", h.error, density_unit);
}

void write_binned(io::File& f, const std::string& g, const BinnedMeans& b, const std::string& x_unit,
                  const std::string& y_unit) {
  f.write(g + "/center", b.center, x_unit);
  f.write(g + "/count", as_double(b.count), "1");
  f.write(g + "/x_mean", b.x_mean, x_unit);
  f.write(g + "/y_mean", b.y_mean, y_unit);
  f.write(g + "/y_sem", b.y_sem, y_unit);
}

void write_rescaled(io::File& f, const std::string& g, const RescaledDistribution& d, const std::string& unit) {
  f.create_group(g);
  f.set_attr(g, "mean", d.mean, unit);
  f.set_attr(g, "n", static_cast<std::int64_t>(d.n), "1");
  write_histogram(f, g, d.histogram, "1", "1");
  write_fit(f, g + "/fit", d.fit, "1");
}

void write_ratio(io::File& f, const std::string& g, const RatioDistribution& d) {
  f.write(g + "/center", d.center, "1");
  f.write(g + "/count", as_double(d.count), "1");
  f.write(g + "/density", d.density, "1");
  f.write(g + "/error", d.error, "1");
  f.write(g + "/shuffled_mean", d.shuffled_mean, "1");
  f.write(g + "/shuffled_sd", d.shuffled_sd, "1");
  f.write(g + "/pooled_density", d.pooled_density, "1");
  f.write(g + "/pooled_error", d.pooled_error, "1");
  f.set_attr(g, "n", static_cast<std::int64_t>(d.n), "1");
  f.set_attr(g, "ks_uniform_d", d.ks_uniform.d, "1");
  f.set_attr(g, "ks_uniform_p", d.ks_uniform.p, "1");
  f.set_attr(g, "ks_uniform_shuffled_p", d.ks_uniform_shuffled.p, "1");
  f.set_attr(g, "ks_shuffled_d", d.ks_shuffled.d, "1");
  f.set_attr(g, "ks_shuffled_p", d.ks_shuffled.p, "1");
  f.set_attr(g, "chi2_shuffled", d.chi2_shuffled.chi2, "1");
  f.set_attr(g, "chi2_shuffled_p", d.chi2_shuffled.p, "1");
  f.set_attr(g, "ks_rank_d", d.ks_rank_d, "1");
  f.set_attr(g, "ks_rank_p", d.ks_rank_p, "1");
}

void write_aftershocks(io::File& f, const std::string& g, const AftershockReport& a) {
  f.create_group(g);
  f.set_attr(g, "mainshocks", static_cast<std::int64_t>(a.mainshocks), "1");
  f.set_attr(g, "censored", static_cast<std::int64_t>(a.censored), "1");
  write_binned(f, g + "/productivity", a.productivity.bins, "J", "1");
  f.write(g + "/productivity/predicted", a.productivity.predicted, "1");
  write_fit(f, g + "/productivity/fit", a.productivity.fit, "J");
  write_estimate(f, g + "/productivity", "alpha", a.productivity.alpha, "1");
  write_estimate(f, g + "/productivity", "alpha_independent", a.productivity.alpha_independent, "1");
  f.write(g + "/omori/delay_edges", a.omori.delay_edges, "s");
  for (std::size_t k = 0; k < a.omori.classes.size(); ++k) {
    const auto& c = a.omori.classes[k];
    const std::string cg = g + "/omori/class_" + std::to_string(k);
    f.write(cg + "/center", c.center, "s");
    f.write(cg + "/count", as_double(c.count), "1");
    f.write(cg + "/rate", c.rate, "1/s");
    f.write(cg + "/rate_error", c.rate_error, "1/s");
    f.write(cg + "/normalised", c.normalised, "1/s");
    f.write(cg + "/normalised_error", c.normalised_error, "1/s");
    f.set_attr(cg, "s_lo", c.s_lo, "J");
    f.set_attr(cg, "s_hi", c.s_hi, "J");
    f.set_attr(cg, "mainshocks", static_cast<std::int64_t>(c.mainshocks), "1");
    f.set_attr(cg, "mean_n_as", c.mean_n_as, "1");
    write_estimate(f, cg, "p", c.p, "1");
    write_fit(f, cg + "/fit", c.fit, "s");
  }
  const auto& b = a.bath;
  const std::string bg = g + "/bath";
  f.write(bg + "/center", b.center, "J");
  f.write(bg + "/count", as_double(b.count), "1");
  f.write(bg + "/geometric_ratio", b.geometric_ratio, "1");
  f.write(bg + "/geometric_ratio_error", b.geometric_ratio_error, "1");
  f.write(bg + "/median_ratio", b.median_ratio, "1");
  f.write(bg + "/ratio_of_means", b.ratio_of_means, "1");
  f.write(bg + "/predicted_geometric", b.predicted_geometric, "1");
  write_estimate(f, bg, "predicted_asymptotic", b.predicted_asymptotic, "1");
  f.set_attr(bg, "predicted_median", b.predicted_median, "1");
}

void write_comparison(io::File& f, const std::string& g, const EnsembleComparison& e, const std::string& unit) {
  f.write(g + "/member_mean", e.mean, unit);
  f.write(g + "/member_sd", e.sd, unit);
  f.set_attr(g, "chi2", e.chi2, "1");
  f.set_attr(g, "dof", static_cast<std::int64_t>(e.dof), "1");
  f.set_attr(g, "p", e.p, "1");
  f.set_attr(g, "p_rank", e.p_rank, "1");
  f.set_attr(g, "mainshocks", static_cast<std::int64_t>(e.mainshocks), "1");
  f.set_attr(g, "too_few", static_cast<std::int64_t>(e.too_few), "1");
  f.set_attr(g, "min_mainshocks", static_cast<std::int64_t>(e.min_mainshocks), "1");
}

void write_significance(io::File& f, const std::string& root, const std::optional<ProductivityComparison>& prod,
                        const std::optional<OmoriComparison>& omori) {
  if (prod) {
    const std::string g = root + "/productivity";
    write_comparison(f, g, prod->shuffled, "1");
    write_estimate(f, g, "member_alpha", prod->member_alpha, "1");
  }
  if (omori) {
    f.set_attr(root + "/omori", "p_rank_all", omori->p_rank_all, "1");
    f.set_attr(root + "/omori", "classes_tested", static_cast<std::int64_t>(omori->classes_tested), "1");
    for (std::size_t k = 0; k < omori->shuffled.size(); ++k) {
      const std::string g = root + "/omori/class_" + std::to_string(k);
      write_comparison(f, g, omori->shuffled[k], "1/s");
      write_estimate(f, g, "member_p", omori->member_p[k], "1");
    }
  }
}

}  // namespace

void write_stats(io::File& f, const StatsReport& r) {
  for (const auto& row : summary_rows(r)) {
    const std::string g = "/summary/" + row.name;
    f.create_group(g);
    f.set_attr(g, "value", row.value, "1");
    f.set_attr(g, "error", row.error, "1");
    f.set_attr(g, "range_lo", row.range_lo, row.range_unit.empty() ? "1" : row.range_unit);
    f.set_attr(g, "range_hi", row.range_hi, row.range_unit.empty() ? "1" : row.range_unit);
  }
  f.create_group("/catalog");
  f.set_attr("/catalog", "events", static_cast<std::int64_t>(r.events), "1");
  f.set_attr("/catalog", "replicas", static_cast<std::int64_t>(r.replicas), "1");
  f.set_attr("/catalog", "shuffles", static_cast<std::int64_t>(r.shuffles), "1");
  f.set_attr("/catalog", "s_c", r.s_c, "J");
  f.set_attr("/catalog", "null_model", null_model_name(r.null_model));
  f.set_attr("/catalog", "zero_inter_event_times", static_cast<std::int64_t>(r.zero_inter_event), "1");

  const auto& s = r.sizes;
  write_histogram(f, "/sizes/distribution", s.distribution.histogram, "J", "1/J");
  write_estimate(f, "/sizes", "beta", s.fit.beta, "1");
  f.set_attr("/sizes", "beta_error_asymptotic", s.fit.beta_error_asymptotic, "1");
  f.set_attr("/sizes", "x_min", s.fit.x_min, "J");
  f.set_attr("/sizes", "ks_distance", s.fit.ks_distance, "1");
  f.set_attr("/sizes", "n_tail", static_cast<std::int64_t>(s.fit.n_tail), "1");
  f.set_attr("/sizes", "bootstrap", static_cast<std::int64_t>(s.fit.bootstrap_beta.size()), "1");
  write_estimate(f, "/sizes/gutenberg_richter", "b", s.gutenberg_richter.b, "1");
  f.set_attr("/sizes/gutenberg_richter", "c0", s.gutenberg_richter.c0, "1");
  f.write("/sizes/gutenberg_richter/magnitude", s.gutenberg_richter.magnitude, "1");
  f.write("/sizes/gutenberg_richter/n_greater", as_double(s.gutenberg_richter.n_greater), "1");
  f.write("/sizes/gutenberg_richter/predicted", s.gutenberg_richter.predicted, "1");

  for (const auto& [name, why] : r.skipped) f.set_attr("/skipped", name, why);
  if (r.duration) {
    write_binned(f, "/duration", r.duration->bins, "J", "s");
    write_fit(f, "/duration/fit", r.duration->fit, "J");
    write_estimate(f, "/duration", "gamma", r.duration->gamma, "1");
  }

  for (std::size_t k = 0; k < r.interevent.size(); ++k) {
    const auto& ie = r.interevent[k];
    const std::string g = "/interevent/sc_" + std::to_string(k);
    f.create_group(g);
    f.set_attr(g, "s_c", ie.s_c, "J");
    f.set_attr(g, "events", static_cast<std::int64_t>(ie.events), "1");
    write_rescaled(f, g + "/tau", ie.tau, "s");
    write_rescaled(f, g + "/tau_w", ie.tau_w, "s");
    if (k < r.interevent_shuffled.size()) {
      write_rescaled(f, g + "/shuffled/tau", r.interevent_shuffled[k].tau, "s");
      write_rescaled(f, g + "/shuffled/tau_w", r.interevent_shuffled[k].tau_w, "s");
    }
  }
  if (r.ratio) {
    write_ratio(f, "/ratio/r", r.ratio->r);
    write_ratio(f, "/ratio/r_w", r.ratio->r_w);
  }
  if (r.correlation) {
    const auto& c = *r.correlation;
    f.write("/correlation/lag", as_double(c.lag), "1");
    f.write("/correlation/c", c.c, "1");
    f.write("/correlation/error", c.error, "1");
    f.write("/correlation/pairs", as_double(c.pairs), "1");
    f.write("/correlation/shuffled_mean", c.shuffled_mean, "1");
    f.write("/correlation/shuffled_sd", c.shuffled_sd, "1");
  }
  if (r.size_rest) {
    write_binned(f, "/size_rest", r.size_rest->bins, "J", "1");
    f.set_attr("/size_rest", "pairs", static_cast<std::int64_t>(r.size_rest->pairs), "1");
    f.set_attr("/size_rest", "s_c", r.size_rest->s_c, "J");
  }
  if (r.aftershocks) write_aftershocks(f, "/aftershocks/actual", *r.aftershocks);
  if (r.aftershocks_shuffled) write_aftershocks(f, "/aftershocks/shuffled", *r.aftershocks_shuffled);
  write_significance(f, "/significance", r.productivity_significance, r.omori_significance);
  if (r.whole_event_members > 0) {
    const std::string g = "/significance_whole_event";
    f.set_attr(g, "members", static_cast<std::int64_t>(r.whole_event_members), "1");
    f.set_attr(g, "generated", static_cast<std::int64_t>(r.whole_event_generated), "1");
    f.set_attr(g, "seed", static_cast<std::int64_t>(r.whole_event_seed), "1");
    f.set_attr(g, "block", r.whole_event_block, "s");
    write_significance(f, g, r.productivity_whole_event, r.omori_whole_event);
  }
}

// ---------------------------------------------------------------------------------------
// Text tables

namespace {

io::TableBlock histogram_block(const std::string& title, const Histogram& h, const std::string& x,
                               const std::string& xu, const std::string& du) {
  return {title, {{x, xu, h.center}, {"density", du, h.density}, {"error", du, h.error}, {"count", "1", as_double(h.count)}}};
}

io::TableBlock binned_block(const std::string& title, const BinnedMeans& b, const std::string& x,
                            const std::string& xu, const std::string& y, const std::string& yu) {
  return {title,
          {{x, xu, b.center}, {y + "_mean", yu, b.y_mean}, {y + "_sem", yu, b.y_sem}, {"count", "1", as_double(b.count)}}};
}

std::string fit_text(const std::string& what, const ExponentFit& f) {
  std::ostringstream s;
  s << what << " slope " << format_number(f.slope) << " +- " << format_number(f.slope_error)
    << " log10_prefactor " << format_number(f.log10_prefactor) << " over [" << format_number(f.used_lo)
    << ", " << format_number(f.used_hi) << "]";
  return s.str();
}

void add_aftershock_tables(std::vector<std::pair<std::string, std::vector<io::TableBlock>>>& out,
                           const AftershockReport& a, const std::string& tag) {
  auto prod = binned_block("productivity (" + tag + "): " + fit_text("N_as ~ S_ms^alpha:", a.productivity.fit),
                           a.productivity.bins, "S_ms", "J", "N_as", "1");
  prod.columns.push_back({"predicted_F_over_1mF", "1", a.productivity.predicted});
  out.push_back({"productivity_" + tag, {prod}});
  std::vector<io::TableBlock> omori;
  for (const auto& c : a.omori.classes) {
    omori.push_back({"omori (" + tag + ") class S_ms in [" + format_number(c.s_lo) + ", " + format_number(c.s_hi) +
                         "), mainshocks " + std::to_string(c.mainshocks) + ", mean N_as " + format_number(c.mean_n_as) +
                         "; " + fit_text("lambda ~ t^-p:", c.fit),
                     {{"t", "s", c.center},
                      {"rate", "1/s", c.rate},
                      {"rate_error", "1/s", c.rate_error},
                      {"normalised", "1/s", c.normalised},
                      {"normalised_error", "1/s", c.normalised_error}}});
  }
  if (!omori.empty()) out.push_back({"omori_" + tag, omori});
  const auto& b = a.bath;
  out.push_back({"bath_" + tag,
                 {{"bath (" + tag + "): S_ms/S_as^max per S_ms bin; asymptotic prediction e^(1/(beta-1)) = " +
                       format_number(b.predicted_asymptotic.value),
                   {{"S_ms", "J", b.center},
                    {"geometric_ratio", "1", b.geometric_ratio},
                    {"geometric_ratio_error", "1", b.geometric_ratio_error},
                    {"median_ratio", "1", b.median_ratio},
                    {"ratio_of_means", "1", b.ratio_of_means},
                    {"predicted_geometric", "1", b.predicted_geometric},
                    {"count", "1", as_double(b.count)}}}}});
}

}  // namespace

std::vector<std::pair<std::string, std::vector<io::TableBlock>>> stats_tables(const StatsReport& r) {
  std::vector<std::pair<std::string, std::vector<io::TableBlock>>> out;
  const auto& s = r.sizes;
  out.push_back({"sizes", {histogram_block("P(S), beta = " + format_number(s.fit.beta.value) + " +- " +
                                               format_number(s.fit.beta.error) + " above x_min = " +
                                               format_number(s.fit.x_min),
                                           s.distribution.histogram, "S", "J", "1/J")}});
  out.push_back({"magnitudes",
                 {{"Gutenberg-Richter: N(>m), b = " + format_number(s.gutenberg_richter.b.value),
                   {{"m", "1", s.gutenberg_richter.magnitude},
                    {"n_greater", "1", as_double(s.gutenberg_richter.n_greater)},
                    {"predicted", "1", s.gutenberg_richter.predicted}}}}});
  if (r.duration) {
    out.push_back({"duration", {binned_block("T vs S: " + fit_text("T ~ S^(1/gamma):", r.duration->fit),
                                             r.duration->bins, "S", "J", "T", "s")}});
  }
  std::vector<io::TableBlock> tau, tau_w;
  auto add_ie = [&](const std::vector<IntereventStatistics>& v, const std::string& tag) {
    for (const auto& ie : v) {
      tau.push_back(histogram_block("tau (" + tag + ") S_c = " + format_number(ie.s_c) + ", mean " +
                                        format_number(ie.tau.mean) + " s; " + fit_text("P ~ u^slope:", ie.tau.fit),
                                    ie.tau.histogram, "tau_over_mean", "1", "1"));
      tau_w.push_back(histogram_block("tau_w (" + tag + ") S_c = " + format_number(ie.s_c) + ", mean " +
                                          format_number(ie.tau_w.mean) + " s; " + fit_text("P ~ u^slope:", ie.tau_w.fit),
                                      ie.tau_w.histogram, "tau_w_over_mean", "1", "1"));
    }
  };
  add_ie(r.interevent, "actual");
  add_ie(r.interevent_shuffled, "shuffled");
  if (!tau.empty()) out.push_back({"interevent_tau", tau});
  if (!tau_w.empty()) out.push_back({"interevent_tau_w", tau_w});
  auto ratio_block = [](const std::string& title, const RatioDistribution& d) {
    // Without an ensemble the shuffled columns are there, NaN (never shorter than the rest).
    auto or_nan = [&d](const std::vector<double>& v) {
      return v.empty() ? std::vector<double>(d.center.size(), kNaN) : v;
    };
    return io::TableBlock{title + ": KS vs uniform p = " + format_number(d.ks_uniform.p) +
                              ", KS vs shuffled p = " + format_number(d.ks_shuffled.p) +
                              ", rank p = " + format_number(d.ks_rank_p),
                          {{"R", "1", d.center},
                           {"density", "1", d.density},
                           {"error", "1", d.error},
                           {"shuffled_mean", "1", or_nan(d.shuffled_mean)},
                           {"shuffled_sd", "1", or_nan(d.shuffled_sd)}}};
  };
  if (r.ratio) out.push_back({"ratio", {ratio_block("P(R)", r.ratio->r), ratio_block("P(R_w)", r.ratio->r_w)}});
  if (r.correlation) {
    const auto& c = *r.correlation;
    const bool null = !c.shuffled_mean.empty();
    const std::vector<double> none(c.lag.size(), kNaN);
    out.push_back({"correlation",
                   {{"c(n) = <x_i y_(i+1+n)>, x = log10 S, y = log10 tau_w",
                     {{"n", "1", as_double(c.lag)},
                      {"c", "1", c.c},
                      {"error", "1", c.error},
                      {"shuffled_mean", "1", null ? c.shuffled_mean : none},
                      {"shuffled_sd", "1", null ? c.shuffled_sd : none}}}}});
  }
  if (r.size_rest) {
    const BinnedMeans& b = r.size_rest->bins;
    std::vector<double> g(b.center.size()), lo(g.size()), hi(g.size());
    for (std::size_t k = 0; k < g.size(); ++k) {
      g[k] = std::pow(10.0, b.y_mean[k]);
      lo[k] = std::pow(10.0, b.y_mean[k] - b.y_sem[k]);
      hi[k] = std::pow(10.0, b.y_mean[k] + b.y_sem[k]);
    }
    out.push_back({"size_rest",
                   {{"tau_w,i+1 vs S_i, binned on log scales: geometric mean of the next rest time per S bin "
                     "(lo, hi: one standard error of log10), " + std::to_string(r.size_rest->pairs) + " pairs",
                     {{"S", "J", b.center},
                      {"S_mean", "J", b.x_mean},
                      {"tau_w_geometric_mean", "s", g},
                      {"tau_w_lo", "s", lo},
                      {"tau_w_hi", "s", hi},
                      {"log10_tau_w_mean", "1", b.y_mean},
                      {"log10_tau_w_sem", "1", b.y_sem},
                      {"count", "1", as_double(b.count)}}}}});
  }
  if (r.aftershocks) add_aftershock_tables(out, *r.aftershocks, "actual");
  if (r.aftershocks_shuffled) add_aftershock_tables(out, *r.aftershocks_shuffled, "shuffled");
  // A table the data could not support is still written, empty, with its statistic's reason:
  // every output a pipeline declares exists, and a figure reading it can say why it is empty.
  for (const auto& [table, statistic] : kTableStatistic) {
    const bool made = std::any_of(out.begin(), out.end(), [&](const auto& t) { return t.first == table; });
    if (made) continue;
    std::string why = "not computed (no shuffled ensemble?)";
    for (const auto& [name, reason] : r.skipped)
      if (name == statistic) why = reason;
    out.push_back({table, {{std::string("skipped (no data for this table): ") + statistic + ": " + why, {}}}});
  }
  return out;
}

const std::vector<const char*>& stats_table_names() {
  static const std::vector<const char*> names = [] {
    std::vector<const char*> v;
    for (const auto& ts : kTableStatistic) v.push_back(ts.first);
    return v;
  }();
  return names;
}

std::vector<SummaryRow> summary_rows(const StatsReport& r) {
  std::vector<SummaryRow> rows;
  const double nan = kNaN;
  // range_unit: what the fitted points' x is (S in J, t in s, tau/mean dimensionless).
  auto line = [&](const std::string& name, double v, double e, double lo, double hi, const char* range_unit = "") {
    rows.push_back({name, v, e, lo, hi, range_unit});
  };
  line("events", static_cast<double>(r.events), nan, nan, nan);
  line("beta", r.sizes.fit.beta.value, r.sizes.fit.beta.error, r.sizes.fit.x_min, r.sizes.fit.x_max, "J");
  line("b_value", r.sizes.gutenberg_richter.b.value, r.sizes.gutenberg_richter.b.error, nan, nan);
  if (r.duration) {
    line("gamma", r.duration->gamma.value, r.duration->gamma.error, r.duration->fit.used_lo, r.duration->fit.used_hi, "J");
  }
  for (std::size_t k = 0; k < r.interevent.size(); ++k) {
    const auto& ie = r.interevent[k];
    const std::string sc = "_sc" + format_number(ie.s_c);
    line("tau_exponent" + sc, ie.tau.exponent.value, ie.tau.exponent.error, ie.tau.fit.used_lo, ie.tau.fit.used_hi, "1");
    line("tau_w_exponent" + sc, ie.tau_w.exponent.value, ie.tau_w.exponent.error, ie.tau_w.fit.used_lo,
         ie.tau_w.fit.used_hi, "1");
  }
  if (r.ratio) {
    line("ratio_R_ks_uniform_p", r.ratio->r.ks_uniform.p, nan, nan, nan);
    line("ratio_R_ks_shuffled_p", r.ratio->r.ks_shuffled.p, nan, nan, nan);
    line("ratio_R_ks_rank_p", r.ratio->r.ks_rank_p, nan, nan, nan);
    line("ratio_Rw_ks_uniform_p", r.ratio->r_w.ks_uniform.p, nan, nan, nan);
    line("ratio_Rw_ks_shuffled_p", r.ratio->r_w.ks_shuffled.p, nan, nan, nan);
    line("ratio_Rw_ks_rank_p", r.ratio->r_w.ks_rank_p, nan, nan, nan);
  }
  if (r.correlation) {
    const auto& c = *r.correlation;
    for (std::size_t k = 0; k < c.lag.size(); ++k) {
      if (c.lag[k] != 0) continue;
      line("c0", c.c[k], c.error[k], nan, nan);
      if (!c.shuffled_mean.empty()) line("c0_shuffled", c.shuffled_mean[k], c.shuffled_sd[k], nan, nan);
    }
  }
  // "vs_shuffled": against the shuffles given (their model: /catalog@null_model);
  // "vs_whole_event": against whole events. chi2_p is indicative, rank_p the calibrated one.
  auto tests = [&](const std::string& tag, const std::optional<ProductivityComparison>& prod,
                   const std::optional<OmoriComparison>& omori) {
    if (prod) {
      line("productivity_vs_" + tag + "_chi2_p", prod->shuffled.p, nan, nan, nan);
      line("productivity_vs_" + tag + "_rank_p", prod->shuffled.p_rank, nan, nan, nan);
    }
    if (omori) {
      line("omori_vs_" + tag + "_rank_p_all_classes", omori->p_rank_all, nan, nan, nan);
      for (std::size_t k = 0; k < omori->shuffled.size(); ++k) {
        line("omori_vs_" + tag + "_chi2_p_class" + std::to_string(k), omori->shuffled[k].p, nan, nan, nan);
        line("omori_vs_" + tag + "_rank_p_class" + std::to_string(k), omori->shuffled[k].p_rank, nan, nan, nan);
      }
    }
  };
  tests("shuffled", r.productivity_significance, r.omori_significance);
  if (r.productivity_significance) {
    const auto& ps = *r.productivity_significance;
    line("alpha_shuffled_members", ps.member_alpha.value, ps.member_alpha.error, nan, nan);
  }
  tests("whole_event", r.productivity_whole_event, r.omori_whole_event);
  if (!r.aftershocks) return rows;
  const auto& a = *r.aftershocks;
  line("alpha", a.productivity.alpha.value, a.productivity.alpha.error, a.productivity.fit.used_lo,
       a.productivity.fit.used_hi, "J");
  line("alpha_independent_beta_minus_1", a.productivity.alpha_independent.value, a.productivity.alpha_independent.error,
       nan, nan);
  for (std::size_t k = 0; k < a.omori.classes.size(); ++k) {
    const auto& c = a.omori.classes[k];
    line("omori_p_class" + std::to_string(k), c.p.value, c.p.error, c.fit.used_lo, c.fit.used_hi, "s");
  }
  line("bath_predicted_e_pow_1_over_beta_minus_1", a.bath.predicted_asymptotic.value, a.bath.predicted_asymptotic.error,
       nan, nan);
  if (r.aftershocks_shuffled) {
    const auto& sh = *r.aftershocks_shuffled;
    line("alpha_shuffled", sh.productivity.alpha.value, sh.productivity.alpha.error, sh.productivity.fit.used_lo,
         sh.productivity.fit.used_hi, "J");
    line("alpha_z_actual_vs_shuffled", z_score(a.productivity.alpha, sh.productivity.alpha), nan, nan, nan);
    for (std::size_t k = 0; k < sh.omori.classes.size() && k < a.omori.classes.size(); ++k) {
      const auto& c = sh.omori.classes[k];
      line("omori_p_shuffled_class" + std::to_string(k), c.p.value, c.p.error, c.fit.used_lo, c.fit.used_hi, "s");
      line("omori_p_z_class" + std::to_string(k), z_score(a.omori.classes[k].p, c.p), nan, nan, nan);
    }
  }
  return rows;
}

std::string stats_summary(const StatsReport& r) {
  std::ostringstream s;
  s << "# name value error range_lo range_hi   (ranges: the x-span of the points fitted; nan: none)\n";
  for (const auto& row : summary_rows(r)) {
    s << row.name << " " << format_number(row.value) << " " << format_number(row.error) << " "
      << format_number(row.range_lo) << " " << format_number(row.range_hi) << "\n";
  }
  for (const std::string& w : r.warnings) s << "# warning: " << w << "\n";
  s << "# null model of the shuffles: " << null_model_name(r.null_model);
  if (r.whole_event_generated)
    s << "; whole-event tests against " << r.whole_event_members << " whole-event shuffles generated from seed "
      << r.whole_event_seed;
  s << "\n";
  auto too_few = [&s](const std::string& what, const EnsembleComparison& e) {
    if (e.too_few)
      s << "# too few mainshocks: " << what << ": " << e.mainshocks << " < " << e.min_mainshocks << ", no p-value\n";
  };
  for (const auto& [tag, prod, omori] :
       {std::tuple{"shuffled", &r.productivity_significance, &r.omori_significance},
        std::tuple{"whole_event", &r.productivity_whole_event, &r.omori_whole_event}}) {
    if (*prod) too_few(std::string("productivity_vs_") + tag, (*prod)->shuffled);
    if (*omori)
      for (std::size_t k = 0; k < (*omori)->shuffled.size(); ++k)
        too_few(std::string("omori_vs_") + tag + " class " + std::to_string(k), (*omori)->shuffled[k]);
  }
  for (const auto& [name, why] : r.skipped) s << "# skipped " << name << ": " << why << "\n";
  return s.str();
}

}  // namespace gs::seismic
