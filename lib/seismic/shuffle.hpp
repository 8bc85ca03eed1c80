// Null models: a catalog whose event order is randomised while one-point distributions are
// kept exactly. Two constructions (NullModel, ensemble.hpp):
//
// NullModel::paper — the paper's ("Aftershocks Analysis"); it keeps the inter-occurrence
// times but separates each size from its own duration. Within each replica of m events (replicas are never mixed; their order is kept):
//   1. sizes are randomly permuted; the peak power travels with its size (it is a property
//      of the same event);
//   2. the m−1 pairs (T_{i−1}, tau_w,i), i = 1..m−1, are randomly permuted as units, "in
//      phase", so each tau_i = T_{i−1} + tau_w,i survives: the multisets of T_0..T_{m−2}, of
//      tau_w and of tau are preserved. The last duration T_{m−1} has no following rest time
//      and stays with the last event;
//   3. onsets are rebuilt: t'_0 = t_0, t'_i = t'_{i−1} + tau'_i, with tau'_i the permuted
//      original t_{p+1} − t_p, so the replica keeps its start and (up to rounding in the sum)
//      its end.
// Because T grows with S in every stick-slip catalog, this moves a big event's long duration
// (inside which no later event can start) onto a small event: the shuffled catalogs then
// have more short delays after big events than any catalog of independent whole events, and
// the Omori comparison flags triggering in an iid catalog (issue 14).
//
// NullModel::whole_event — events are permuted whole, the rest times as their own sequence:
//   1. the m events (S, T, peak together) are randomly permuted;
//   2. the m−1 rest times tau_w,i, i = 1..m−1, are randomly permuted;
//   3. t'_0 = t_0, t'_i = t'_{i−1} + T'_{i−1} + tau_w'_i: the replica keeps its start and
//      (up to rounding) the end of its last event; the multisets of (S, T, peak) and of tau_w
//      are kept, those of tau are not. It is the null hypothesis "events are independent,
//      each with its own size and duration, separated by independent rest times"; a catalog
//      of such events is exchangeable with its shuffles, so tests against it have the false-
//      positive rate they claim (tests/seismic/null_calibration_test.cpp).
//   It needs non-overlapping events: a rest time below −1e−9 (|t| + T) throws gs::InputError
//   naming the event; smaller negative ones (rounding of abutting events) count as 0.
//
// Blocks (block > 0 [s], both models): the permutations stay within each block of a replica,
// the events whose onsets fall in [k·block, (k+1)·block) (k = floor(onset/block), on the
// catalog's own clock): each block is shuffled as the models above shuffle a replica, so it
// keeps its first onset, its events and (up to rounding) its end, and the rest time that leads
// into it stays. The shuffles then keep the event rate on every scale above the block: the null
// hypothesis "independent events at a rate that may drift slowly". A rate that drifts is no
// triggering, but against whole replicas it looks like it — the actual catalog's events crowd
// where the rate is high and its shuffles spread them evenly (tests/seismic/null_calibration_test.cpp).
// block = 0: whole replicas, the same bits as before blocks existed.
//
// Randomness: one gs::seismic::Rng(seed) per shuffle, consumed replica by replica in catalog
// order, the first permutation's Fisher–Yates first (sizes, resp. events), then the second's
// (pairs, resp. rest times). Same catalog, seed and model, same bits.
// Ensemble member k uses seed derive_seed(master_seed, k), k = 0..K−1.
//
// The input is validated (Catalog::validate); bad catalogs throw gs::InputError.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "seismic/catalog.hpp"
#include "seismic/ensemble.hpp"

namespace gs::seismic {

// block: see Blocks above (0: whole replicas; UsageError if negative or not finite).
Catalog shuffle_catalog(const Catalog& catalog, std::uint64_t seed, NullModel model = NullModel::paper,
                        double block = 0);

// The [begin, end) ranges that are shuffled: the replicas, each cut into its blocks.
std::vector<std::pair<std::size_t, std::size_t>> shuffle_ranges(const Catalog& catalog, double block);

// Calls visit(k, shuffled) for k = 0..K−1, one shuffled catalog in memory at a time.
void shuffle_ensemble(const Catalog& catalog, std::uint64_t master_seed, std::size_t K,
                      const std::function<void(std::size_t, const Catalog&)>& visit,
                      NullModel model = NullModel::paper, double block = 0);
std::vector<Catalog> shuffle_ensemble(const Catalog& catalog, std::uint64_t master_seed,
                                      std::size_t K, NullModel model = NullModel::paper, double block = 0);

// The same K members as an Ensemble, regenerated in each pass (never more than one held).
class ShuffledEnsemble : public Ensemble {
 public:
  ShuffledEnsemble(const Catalog& catalog, std::uint64_t master_seed, std::size_t K,
                   NullModel model = NullModel::paper, double block = 0)
      : catalog_(catalog), seed_(master_seed), k_(K), model_(model), block_(block) {}
  std::size_t size() const override { return k_; }
  void for_each(const Visitor& visit) const override { shuffle_ensemble(catalog_, seed_, k_, visit, model_, block_); }
  void for_each_owned(const OwningVisitor& visit) const override;
  NullModel model() const override { return model_; }
  double block() const override { return block_; }

 private:
  const Catalog& catalog_;
  std::uint64_t seed_;
  std::size_t k_;
  NullModel model_;
  double block_;
};

}  // namespace gs::seismic
