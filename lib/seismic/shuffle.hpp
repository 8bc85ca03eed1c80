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

Catalog shuffle_catalog(const Catalog& catalog, std::uint64_t seed, NullModel model = NullModel::paper);

// Calls visit(k, shuffled) for k = 0..K−1, one shuffled catalog in memory at a time.
void shuffle_ensemble(const Catalog& catalog, std::uint64_t master_seed, std::size_t K,
                      const std::function<void(std::size_t, const Catalog&)>& visit,
                      NullModel model = NullModel::paper);
std::vector<Catalog> shuffle_ensemble(const Catalog& catalog, std::uint64_t master_seed,
                                      std::size_t K, NullModel model = NullModel::paper);

// The same K members as an Ensemble, regenerated in each pass (never more than one held).
class ShuffledEnsemble : public Ensemble {
 public:
  ShuffledEnsemble(const Catalog& catalog, std::uint64_t master_seed, std::size_t K,
                   NullModel model = NullModel::paper)
      : catalog_(catalog), seed_(master_seed), k_(K), model_(model) {}
  std::size_t size() const override { return k_; }
  void for_each(const Visitor& visit) const override { shuffle_ensemble(catalog_, seed_, k_, visit, model_); }
  void for_each_owned(const OwningVisitor& visit) const override;
  NullModel model() const override { return model_; }

 private:
  const Catalog& catalog_;
  std::uint64_t seed_;
  std::size_t k_;
  NullModel model_;
};

}  // namespace gs::seismic
