// The pair half of a force evaluation, on one thread's share of the particles.
//
// Thread t owns the particles [pa, pb) of its share and the pairs whose i is in [pa, pb)
// (contiguous: the list is sorted by (i, j)). Forces are summed straight into the particles
// in pair order, which is, for every particle, ascending partner index (its pairs with
// smaller partners come earlier in the list, then its own pairs in ascending j): the same sums
// in the same order for any thread count. Only a pair whose j belongs to a later thread (a
// "cross" pair) goes through the per-pair array: every thread evaluates its cross pairs first
// (evaluate_cross_pairs), and after a barrier j's owner starts j's sum with them (their
// partners i < pa are j's smallest).
//
// Pairs in touch are queued and evaluated eight at a time where the build targets AVX-512 or
// AVX2 (pair_batch.hpp; same bits), the queue summed in order before anything after it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "dem/contact_law.hpp"
#include "dem/material.hpp"
#include "dem/neighbor.hpp"
#include "dem/pair_batch.hpp"

namespace gs::dem {

struct PairLoopData {
  const double *x, *y, *vx, *vy, *omega, *radius;
  const double* radius_over_inertia;  // R/I per disk, 0 when frozen or a body member
  // The radius an overlap is measured against: R, or +inf for a body member (so a member pair's
  // ratio is delta / R_grain, as a wall contact's is).
  const double* overlap_radius;
  std::size_t particles = 0;
  PairList* pairs;                    // list, history, touch flags, cross-pair results
  const PairConstants* constants;     // per pair
  const PairMaterial* materials;
  const NeighborList* neighbors;      // minimum image
  ContactStep step;
  bool batched = false;               // eight-wide path (only where kPairBatchAvailable)
};

class PairLoop {
 public:
  PairLoop(const PairLoopData& d, std::size_t pa, std::size_t pb);
  // Cross pairs of the share into the per-pair array (before the barrier).
  void evaluate_cross_pairs();
  // fx, fy, tq of the share's particles := the sum of their pair forces (after the barrier).
  void sum_into(double* fx, double* fy, double* tq);
  // Largest delta / min(R_i, R_j) of the pairs this loop evaluated.
  double max_overlap_ratio() const { return max_ratio_; }
  // Calls of the eight-wide law and the pairs (live lanes) they evaluated: what a test reads
  // to know that the wide path ran full batches, not the scalar fallback.
  std::uint64_t wide_batches() const { return wide_batches_; }
  std::uint64_t wide_pairs() const { return wide_pairs_; }

 private:
  bool contact_test(std::size_t k, std::size_t i, std::size_t j, double& delx, double& dely,
                    double& rsq, double& radsum);
  PairForce evaluate(std::size_t k, std::size_t i, std::size_t j, double delx, double dely,
                     double rsq, double radsum);
  void queue_pair(std::size_t k, std::size_t i, std::size_t j, double delx, double dely,
                  double rsq, double radsum);
  void one_pair(std::size_t k, double* fx, double* fy, double* tq);
  void flush_batch(double* fx, double* fy, double* tq);
  void flush(double* fx, double* fy, double* tq);

  const PairLoopData& d_;
  std::size_t pa_, pb_, ka_, kb_;
  PairBatchInput batch_;
  ContactTestInput test_;
  PairQueue queue_;
  PairBatchResult result_;
  double max_ratio_ = 0;
  std::uint64_t wide_batches_ = 0, wide_pairs_ = 0;
};

}  // namespace gs::dem
