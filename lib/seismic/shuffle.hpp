// The paper's null model ("Aftershocks Analysis"): a catalog whose event order is randomised
// while the one-point distributions, and the inter-occurrence times, are kept exactly.
//
// Within each replica of m events (replicas are never mixed; their order is kept):
//   1. sizes are randomly permuted; the peak power travels with its size (it is a property
//      of the same event);
//   2. the m−1 pairs (T_{i−1}, tau_w,i), i = 1..m−1, are randomly permuted as units, "in
//      phase", so each tau_i = T_{i−1} + tau_w,i survives: the multisets of T_0..T_{m−2}, of
//      tau_w and of tau are preserved. The last duration T_{m−1} has no following rest time
//      and stays with the last event;
//   3. onsets are rebuilt: t'_0 = t_0, t'_i = t'_{i−1} + tau'_i, with tau'_i the permuted
//      original t_{p+1} − t_p, so the replica keeps its start and (up to rounding in the sum)
//      its end.
// Randomness: one gs::seismic::Rng(seed) per shuffle, consumed replica by replica in catalog
// order, sizes' Fisher–Yates first, then the pairs'. Same catalog and seed, same bits.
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

Catalog shuffle_catalog(const Catalog& catalog, std::uint64_t seed);

// Calls visit(k, shuffled) for k = 0..K−1, one shuffled catalog in memory at a time.
void shuffle_ensemble(const Catalog& catalog, std::uint64_t master_seed, std::size_t K,
                      const std::function<void(std::size_t, const Catalog&)>& visit);
std::vector<Catalog> shuffle_ensemble(const Catalog& catalog, std::uint64_t master_seed,
                                      std::size_t K);

// The same K members as an Ensemble, regenerated in each pass (never more than one held).
class ShuffledEnsemble : public Ensemble {
 public:
  ShuffledEnsemble(const Catalog& catalog, std::uint64_t master_seed, std::size_t K)
      : catalog_(catalog), seed_(master_seed), k_(K) {}
  std::size_t size() const override { return k_; }
  void for_each(const Visitor& visit) const override { shuffle_ensemble(catalog_, seed_, k_, visit); }

 private:
  const Catalog& catalog_;
  std::uint64_t seed_;
  std::size_t k_;
};

}  // namespace gs::seismic
