// Eight disk pairs of the contact law at once (AVX-512, or AVX2 in two halves of four),
// bit-identical to the scalar law.
//
// The System's pair loop tests contact pair by pair and queues the pairs in touch; every eight
// (or at the end, or before a pair that must be summed in between) it evaluates the queue
// here and sums the results into the particles in queue order, which is pair order, so the
// forces are the same sums in the same order as one pair at a time. Every lane performs the
// scalar code's IEEE-754 operations in the scalar code's order (+, -, *, /, sqrt are exactly
// rounded; no FMA: -ffp-contract=off and no fma intrinsics), and its branches become selects
// of the values the branchy code would have computed, so a pair gets the same bits on either
// path (tests/dem/pair_batch_test.cpp runs both).
//
// Compiled where the compiler targets AVX-512 F+DQ or else AVX2 (`make ARCH=native` on such
// a CPU, the default); elsewhere kPairBatchAvailable is false and the System uses the scalar
// loop.
#pragma once

#include <cstddef>
#include <cstdint>

#include "dem/contact_law.hpp"
#include "dem/material.hpp"

namespace gs::dem {

#if (defined(__AVX512F__) && defined(__AVX512DQ__)) || defined(__AVX2__)
inline constexpr bool kPairBatchAvailable = true;
#else
inline constexpr bool kPairBatchAvailable = false;
#endif

inline constexpr int kPairBatch = 8;

// Per-pair constants, as the System keeps them between neighbour builds (layout shared).
struct PairConstants {
  double r_eff = 0;       // R_i R_j / (R_i + R_j)
  double m_eff = 0;       // m_i m_j / (m_i + m_j); the mobile mass against a frozen disk
  double inv_mass_n = 0;  // 1/m_i + 1/m_j (0 for a frozen side)
  double cap_n = 0;       // stable cap of eta_n, 1/(safety dt inv_mass_n)
  double gamma_r = 0;     // gamma_r after its stable cap (0 without rolling)
  std::int32_t material = 0;
};

// What the batch reads: particle arrays, per-pair constants and history (written back).
struct PairBatchInput {
  const double *vx, *vy, *omega, *radius, *radius_over_inertia, *overlap_radius;
  const PairConstants* constants;
  ContactHistory* history;
  ContactStep step;
};

// The queue: pair index k, disks i and j, and the geometry the contact test computed
// (minimum-image dx, dy, |dx|^2, R_i + R_j). All queued pairs are in touch and share one
// material. Lanes count..7 are ignored.
// Room for two batches: the eight-wide contact test may append up to eight at once.
inline constexpr int kQueueCapacity = 2 * kPairBatch;
struct PairQueue {
  // Zeroed once, so that pop_batch may copy whole batches, lanes past count included.
  alignas(64) std::int64_t k[kQueueCapacity] = {}, i[kQueueCapacity] = {}, j[kQueueCapacity] = {};
  alignas(64) double delx[kQueueCapacity] = {}, dely[kQueueCapacity] = {},
                     rsq[kQueueCapacity] = {}, radsum[kQueueCapacity] = {};
  int count = 0;
  // Drops the first kPairBatch lanes (after they were evaluated), keeping the rest in order.
  void pop_batch();
};

// Results per lane: force on i (j gets minus it) and the torques on i and j.
struct PairBatchResult {
  alignas(64) double fx[kPairBatch], fy[kPairBatch], ti[kPairBatch], tj[kPairBatch];
  double max_ratio = 0;  // max delta / min(overlap R_i, R_j) over the lanes (pair_loop.hpp)
};

// The contact test of eight consecutive pairs k0 .. k0+7 of the list (the scalar test's
// operations: minimum image dx, dy, |d|^2 < (R_i + R_j)^2): appends those in touch to the
// queue in pair order (count must be <= kPairBatch on entry), sets their touch flags, clears
// the others', and returns a bit mask of the pairs that were in touch and are now apart
// (whose history and force the caller zeroes).
struct ContactTestInput {
  const double *x, *y, *radius;
  const std::int32_t *pi, *pj;
  std::uint8_t* touch;
  double box_length = 1;
  bool periodic = true;
};
unsigned contact_test_batch(const ContactTestInput& in, std::size_t k0, PairQueue& q);

// Evaluates the first min(count, 8) queued pairs with material `mat`, writes their history,
// fills `out`. Only callable where kPairBatchAvailable.
void evaluate_pair_batch(const PairBatchInput& in, const PairMaterial& mat, const PairQueue& q,
                         PairBatchResult& out);

}  // namespace gs::dem
