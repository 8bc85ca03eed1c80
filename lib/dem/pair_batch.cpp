#include "dem/pair_batch.hpp"

#if (defined(__AVX512F__) && defined(__AVX512DQ__)) || defined(__AVX2__)
// GCC 12's AVX-512 headers start gathers and abs from _mm512_undefined_pd(), which its own
// -Wuninitialized then reports (a known false positive).
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

#include <cstddef>

namespace gs::dem {

namespace {

// The law is written once, over lanes of type Isa::V (eight doubles for AVX-512, four for
// AVX2); an ISA's block below says how lanes are loaded and stored and supplies four
// operations: splat, sqrt, abs and any (is any lane of a mask set). GCC vector-extension
// operators on these types are the lane-wise IEEE operations; comparisons give lane masks
// (-1 / 0) that `m ? a : b` selects with.

// LaneLaw<Isa>::evaluate is the law for one batch of lanes.
template <class Isa>
struct LaneLaw {
  using V = typename Isa::V;

  // The inputs, lane l for queued pair l; the history is read and written back.
  struct Lanes {
    V delx, dely, rsq, radsum;          // the contact test's geometry
    V ri, rj, vx, vy, wi, wj;           // radii, velocity of i relative to j, spins
    V r_eff, m_eff, gamma_r;            // the pair's constants
    V inv_mass_n, cap_n, roi_i, roi_j;  // stable damping only (radius over inertia of i, j)
    V ori, orj;                         // overlap radii
    V xt, yt, xr, yr;                   // history
  };
  struct Forces {
    V fx, fy, ti, tj;  // force on i, torques on i and j
    V ratio;           // delta / min(overlap R_i, R_j)
  };

  // std::min / detail::apply_cap semantics: a < b ? a : b.
  static V min(V a, V b) { return a < b ? a : b; }

  // detail::project_history + the integration + the spring force and its Coulomb cap
  // (detail::history_spring), lane-wise, same operations in the same order.
  static void spring(V& hx, V& hy, V vx, V vy, double k, V eta, V crit, V nx, V ny,
                     const ContactStep& s, V& fx, V& fy) {
    if (s.update_history) {
      const V hn = hx * nx + hy * ny;
      const auto rotate = Isa::abs(hn) * k > detail::kFrameEpsilon * crit;
      const V mag2 = hx * hx + hy * hy;
      const V px = hx - hn * nx;
      const V py = hy - hn * ny;
      const V prj2 = px * px + py * py;
      const V scale = prj2 > Isa::splat(0.0) ? Isa::sqrt(mag2 / prj2) : Isa::splat(0.0);
      hx = rotate ? px * scale : hx;
      hy = rotate ? py * scale : hy;
      hx = hx + vx * s.dt;
      hy = hy + vy * s.dt;
    }
    fx = -k * hx - eta * vx;
    fy = -k * hy - eta * vy;
    const V f2 = fx * fx + fy * fy;
    const auto capped = f2 > crit * crit;
    // No lane at its cap (most batches in a resting bed): F and xi stand, and the rescale's
    // square root and division, which every lane would compute only to discard, are skipped.
    if (!Isa::any(capped)) return;
    const auto has_history = hx * hx + hy * hy != Isa::splat(0.0);
    const V scale = crit / Isa::sqrt(f2);
    const V fxs = fx * scale, fys = fy * scale;
    const double inv_k = 1.0 / k;
    const V hxc = -((fxs + eta * vx) * inv_k);
    const V hyc = -((fys + eta * vy) * inv_k);
    const auto reset = capped & has_history;
    hx = reset ? hxc : hx;
    hy = reset ? hyc : hy;
    fx = capped ? (has_history ? fxs : Isa::splat(0.0)) : fx;
    fy = capped ? (has_history ? fys : Isa::splat(0.0)) : fy;
  }

  // System::compute_forces' pair branch: geometry, damping (contact_damping with the per-pair
  // constants) and the law (evaluate_contact), lane-wise; p's history is updated.
  static Forces evaluate(Lanes& p, const PairMaterial& mat, const ContactStep& cs) {
    const V r = Isa::sqrt(p.rsq);
    const V rinv = 1.0 / r;
    const V nx = p.delx * rinv, ny = p.dely * rinv;
    const V delta = p.radsum - r;
    const V wsum = p.ri * p.wi + p.rj * p.wj;
    const V wrel = p.wi - p.wj;
    const V a = Isa::sqrt(delta * p.r_eff);
    const V eta_n_exact = mat.eta_n0 * (a * p.m_eff);
    V eta_n = eta_n_exact, eta_t = mat.x_gammat * eta_n_exact;
    if (cs.damping_mode == DampingMode::stable) {
      eta_n = min(eta_n_exact, p.cap_n);
      const V inv_mass_t = p.inv_mass_n + (p.ri - 0.5 * delta) * p.roi_i + (p.rj - 0.5 * delta) * p.roi_j;
      const V cap_t = 1.0 / (cs.stable_safety * cs.dt * inv_mass_t);
      eta_t = inv_mass_t <= Isa::splat(0.0) ? eta_t : min(eta_t, cap_t);
    }
    const V vnn = p.vx * nx + p.vy * ny;
    const V fne = mat.k_n * delta * a;
    const V fntot = fne + (-eta_n * vnn);
    const V fncrit = Isa::abs(fntot);
    const V vtx = p.vx - nx * vnn;
    const V vty = p.vy - ny * vnn;
    const V vtrx = vtx + ny * wsum;
    const V vtry = vty - nx * wsum;
    V fsx, fsy;
    spring(p.xt, p.yt, vtrx, vtry, mat.k_t, eta_t, mat.mu_t * fncrit, nx, ny, cs, fsx, fsy);
    V frx = Isa::splat(0.0), fry = Isa::splat(0.0);
    if (mat.has_rolling()) {
      const V vrlx = -p.r_eff * (wrel * ny);
      const V vrly = p.r_eff * (wrel * nx);
      spring(p.xr, p.yr, vrlx, vrly, mat.k_r, p.gamma_r, mat.mu_r * fncrit, nx, ny, cs, frx, fry);
    }
    const V nxft = nx * fsy - ny * fsx;
    const V troll = p.r_eff * (nx * fry - ny * frx);
    Forces f;
    f.fx = nx * fntot + fsx;
    f.fy = ny * fntot + fsy;
    f.ti = -((p.ri - 0.5 * delta) * nxft) + troll;
    f.tj = -((p.rj - 0.5 * delta) * nxft) - troll;
    f.ratio = delta / min(p.orj, p.ori);  // std::min(a, b) = b < a ? b : a
    return f;
  }
};

}  // namespace

}  // namespace gs::dem

#endif

#if defined(__AVX512F__) && defined(__AVX512DQ__)

namespace gs::dem {

namespace {

using V = __m512d;
using I = __m512i;

struct Avx512 {
  using V = __m512d;
  static V splat(double v) { return _mm512_set1_pd(v); }
  static V sqrt(V a) { return _mm512_sqrt_pd(a); }
  static V abs(V a) { return _mm512_abs_pd(a); }
  template <class M>
  static bool any(M m) {
    return _mm512_test_epi64_mask(reinterpret_cast<I>(m), reinterpret_cast<I>(m)) != 0;
  }
};

inline V vload(const double* p) { return _mm512_load_pd(p); }
inline I iload(const std::int64_t* p) { return _mm512_load_si512(p); }
inline V gather(const double* base, I idx) { return _mm512_i64gather_pd(idx, base, 8); }
// One field of the pairs' PairConstants; k_bytes = pair index * sizeof(PairConstants).
inline V gather_constant(const PairConstants* c, I k_bytes, std::size_t field_offset) {
  return _mm512_i64gather_pd(k_bytes, reinterpret_cast<const char*>(c) + field_offset, 1);
}

// A ContactHistory is four doubles {xt, yt, xr, yr}: the eight pairs' histories are loaded as
// eight rows and transposed into four columns of eight lanes (and back for the store), where
// four gathers and four scatters of one double per lane cost more (scatters most).
static_assert(sizeof(ContactHistory) == 4 * sizeof(double), "ContactHistory is {xt, yt, xr, yr}");
inline void load_history(const ContactHistory* h, const std::int64_t* k, V& xt, V& yt, V& xr, V& yr) {
  auto rows = [&](int a, int b) {  // row a in the low half, row b in the high half
    return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(&h[k[a]].xt)), _mm256_loadu_pd(&h[k[b]].xt), 1);
  };
  const V z0 = rows(0, 4), z1 = rows(1, 5), z2 = rows(2, 6), z3 = rows(3, 7);
  const V t0 = _mm512_unpacklo_pd(z0, z1), t1 = _mm512_unpackhi_pd(z0, z1);  // {xt0 xt1 xr0 xr1 | xt4 xt5 xr4 xr5}, ..
  const V t2 = _mm512_unpacklo_pd(z2, z3), t3 = _mm512_unpackhi_pd(z2, z3);
  const I even = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), odd = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  xt = _mm512_permutex2var_pd(t0, even, t2);
  yt = _mm512_permutex2var_pd(t1, even, t3);
  xr = _mm512_permutex2var_pd(t0, odd, t2);
  yr = _mm512_permutex2var_pd(t1, odd, t3);
}
// The inverse: lane l of the four columns back into row k[l], for the first `live` lanes.
inline void store_history(ContactHistory* h, const std::int64_t* k, int live, V xt, V yt, V xr, V yr) {
  const V u0 = _mm512_unpacklo_pd(xt, yt), u1 = _mm512_unpackhi_pd(xt, yt);  // {x0 y0 x2 y2 x4 y4 x6 y6}, ..
  const V u2 = _mm512_unpacklo_pd(xr, yr), u3 = _mm512_unpackhi_pd(xr, yr);
  const I low = _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11), high = _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15);
  const V w[4] = {_mm512_permutex2var_pd(u0, low, u2), _mm512_permutex2var_pd(u1, low, u3),    // rows 0|2, 1|3
                  _mm512_permutex2var_pd(u0, high, u2), _mm512_permutex2var_pd(u1, high, u3)};  // rows 4|6, 5|7
  for (int l = 0; l < live; ++l) {
    const V& pair = w[(l & 1) + 2 * (l >> 2)];
    const __m256d row = (l & 2) ? _mm512_extractf64x4_pd(pair, 1) : _mm512_castpd512_pd256(pair);
    _mm256_storeu_pd(&h[k[l]].xt, row);
  }
}

}  // namespace

unsigned contact_test_batch(const ContactTestInput& in, std::size_t k0, PairQueue& q) {
  const __m256i i32 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(in.pi + k0));
  const __m256i j32 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(in.pj + k0));
  const I vi = _mm512_cvtepi32_epi64(i32), vj = _mm512_cvtepi32_epi64(j32);
  const V d = gather(in.x, vi) - gather(in.x, vj);
  const double half = 0.5 * in.box_length;  // NeighborList::dx, as selects
  const V wrapped = d < Avx512::splat(-half) ? d + in.box_length : (d > Avx512::splat(half) ? d - in.box_length : d);
  const V delx = in.periodic ? wrapped : d;
  const V dely = gather(in.y, vi) - gather(in.y, vj);
  const V rsq = delx * delx + dely * dely;
  const V radsum = gather(in.radius, vi) + gather(in.radius, vj);
  const __mmask8 touching = _mm512_cmp_pd_mask(rsq, radsum * radsum, _CMP_LT_OQ);
  const int c = q.count;
  const I vk = _mm512_add_epi64(_mm512_set1_epi64(static_cast<long long>(k0)),
                                _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0));
  _mm512_mask_compressstoreu_epi64(q.k + c, touching, vk);
  _mm512_mask_compressstoreu_epi64(q.i + c, touching, vi);
  _mm512_mask_compressstoreu_epi64(q.j + c, touching, vj);
  _mm512_mask_compressstoreu_pd(q.delx + c, touching, delx);
  _mm512_mask_compressstoreu_pd(q.dely + c, touching, dely);
  _mm512_mask_compressstoreu_pd(q.rsq + c, touching, rsq);
  _mm512_mask_compressstoreu_pd(q.radsum + c, touching, radsum);
  q.count = c + __builtin_popcount(touching);
  unsigned was = 0;
  for (int l = 0; l < kPairBatch; ++l) was |= (in.touch[k0 + static_cast<std::size_t>(l)] != 0 ? 1u : 0u) << l;
  for (int l = 0; l < kPairBatch; ++l)
    in.touch[k0 + static_cast<std::size_t>(l)] = static_cast<std::uint8_t>((touching >> l) & 1u);
  return was & ~static_cast<unsigned>(touching) & 0xffu;
}

void evaluate_pair_batch(const PairBatchInput& in, const PairMaterial& mat, const PairQueue& q,
                         PairBatchResult& out) {
  const I vk = iload(q.k), vi = iload(q.i), vj = iload(q.j);
  const I k_bytes = vk * static_cast<std::int64_t>(sizeof(PairConstants));
  const PairConstants* pc = in.constants;
  LaneLaw<Avx512>::Lanes p{};
  p.delx = vload(q.delx), p.dely = vload(q.dely), p.rsq = vload(q.rsq), p.radsum = vload(q.radsum);
  p.ri = gather(in.radius, vi), p.rj = gather(in.radius, vj);
  p.vx = gather(in.vx, vi) - gather(in.vx, vj);
  p.vy = gather(in.vy, vi) - gather(in.vy, vj);
  p.wi = gather(in.omega, vi), p.wj = gather(in.omega, vj);
  p.r_eff = gather_constant(pc, k_bytes, offsetof(PairConstants, r_eff));
  p.m_eff = gather_constant(pc, k_bytes, offsetof(PairConstants, m_eff));
  p.gamma_r = gather_constant(pc, k_bytes, offsetof(PairConstants, gamma_r));
  if (in.step.damping_mode == DampingMode::stable) {
    p.inv_mass_n = gather_constant(pc, k_bytes, offsetof(PairConstants, inv_mass_n));
    p.cap_n = gather_constant(pc, k_bytes, offsetof(PairConstants, cap_n));
    p.roi_i = gather(in.radius_over_inertia, vi), p.roi_j = gather(in.radius_over_inertia, vj);
  }
  p.ori = gather(in.overlap_radius, vi), p.orj = gather(in.overlap_radius, vj);
  load_history(in.history, q.k, p.xt, p.yt, p.xr, p.yr);

  const LaneLaw<Avx512>::Forces f = LaneLaw<Avx512>::evaluate(p, mat, in.step);

  const int lanes = q.count < kPairBatch ? q.count : kPairBatch;
  store_history(in.history, q.k, lanes, p.xt, p.yt, p.xr, p.yr);
  _mm512_store_pd(out.fx, f.fx);
  _mm512_store_pd(out.fy, f.fy);
  _mm512_store_pd(out.ti, f.ti);
  _mm512_store_pd(out.tj, f.tj);
  out.max_ratio = _mm512_mask_reduce_max_pd(static_cast<__mmask8>((1u << lanes) - 1u), f.ratio);
}

}  // namespace gs::dem

#elif defined(__AVX2__)
// AVX2 (e.g. AMD Zen 3, no AVX-512): the same law four lanes at a time. The batch is still
// eight pairs (the queue and the pair loop do not change), evaluated as two halves; AVX2 has
// no gathers worth using, no compress-stores and no scatters, so lanes are loaded from the
// queue's indices and written back one by one.

namespace gs::dem {

namespace {

using V = __m256d;
constexpr int kLanes = 4;

struct Avx2 {
  using V = __m256d;
  static V splat(double v) { return _mm256_set1_pd(v); }
  static V sqrt(V a) { return _mm256_sqrt_pd(a); }
  static V abs(V a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }  // fabs: sign bit cleared
  template <class M>
  static bool any(M m) {
    return !_mm256_testz_si256(reinterpret_cast<__m256i>(m), reinterpret_cast<__m256i>(m));
  }
};

// Lane l: base[idx[l]].
template <class Index>
inline V gather(const double* base, const Index* idx) {
  return _mm256_setr_pd(base[idx[0]], base[idx[1]], base[idx[2]], base[idx[3]]);
}
// Lane l: field f of the per-pair constants of queued pair k[l].
inline V gather(const PairConstants* c, const std::int64_t* k, double PairConstants::*f) {
  return _mm256_setr_pd(c[k[0]].*f, c[k[1]].*f, c[k[2]].*f, c[k[3]].*f);
}
// Rows r0..r3 of four doubles <-> columns c0..c3 (c_m lane l = r_l[m]); its own inverse.
inline void transpose(V r0, V r1, V r2, V r3, V& c0, V& c1, V& c2, V& c3) {
  const V t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
  const V t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
  c0 = _mm256_permute2f128_pd(t0, t2, 0x20);
  c1 = _mm256_permute2f128_pd(t1, t3, 0x20);
  c2 = _mm256_permute2f128_pd(t0, t2, 0x31);
  c3 = _mm256_permute2f128_pd(t1, t3, 0x31);
}
// A ContactHistory is four doubles, one vector: four loads and a transpose instead of sixteen
// scalar loads.
static_assert(sizeof(ContactHistory) == 4 * sizeof(double), "ContactHistory is {xt, yt, xr, yr}");
inline void load_history(const ContactHistory* h, const std::int64_t* k, V& xt, V& yt, V& xr, V& yr) {
  auto row = [&](int l) { return _mm256_loadu_pd(&h[k[l]].xt); };
  transpose(row(0), row(1), row(2), row(3), xt, yt, xr, yr);
}

// Queue lanes h .. h+3, of which the first `live` are real: results into out's lanes h .. h+3,
// the live lanes' history written back; returns their largest delta / min(overlap R).
double evaluate_half(const PairBatchInput& in, const PairMaterial& mat, const PairQueue& q,
                     int h, int live, PairBatchResult& out) {
  const std::int64_t* vk = q.k + h;
  const std::int64_t* vi = q.i + h;
  const std::int64_t* vj = q.j + h;
  LaneLaw<Avx2>::Lanes p{};
  p.delx = _mm256_load_pd(q.delx + h), p.dely = _mm256_load_pd(q.dely + h);
  p.rsq = _mm256_load_pd(q.rsq + h), p.radsum = _mm256_load_pd(q.radsum + h);
  p.ri = gather(in.radius, vi), p.rj = gather(in.radius, vj);
  p.vx = gather(in.vx, vi) - gather(in.vx, vj);
  p.vy = gather(in.vy, vi) - gather(in.vy, vj);
  p.wi = gather(in.omega, vi), p.wj = gather(in.omega, vj);
  p.r_eff = gather(in.constants, vk, &PairConstants::r_eff);
  p.m_eff = gather(in.constants, vk, &PairConstants::m_eff);
  p.gamma_r = gather(in.constants, vk, &PairConstants::gamma_r);
  if (in.step.damping_mode == DampingMode::stable) {
    p.inv_mass_n = gather(in.constants, vk, &PairConstants::inv_mass_n);
    p.cap_n = gather(in.constants, vk, &PairConstants::cap_n);
    p.roi_i = gather(in.radius_over_inertia, vi), p.roi_j = gather(in.radius_over_inertia, vj);
  }
  p.ori = gather(in.overlap_radius, vi), p.orj = gather(in.overlap_radius, vj);
  load_history(in.history, vk, p.xt, p.yt, p.xr, p.yr);

  const LaneLaw<Avx2>::Forces f = LaneLaw<Avx2>::evaluate(p, mat, in.step);

  _mm256_store_pd(out.fx + h, f.fx);
  _mm256_store_pd(out.fy + h, f.fy);
  _mm256_store_pd(out.ti + h, f.ti);
  _mm256_store_pd(out.tj + h, f.tj);
  V row[kLanes];
  transpose(p.xt, p.yt, p.xr, p.yr, row[0], row[1], row[2], row[3]);
  for (int l = 0; l < live; ++l) _mm256_storeu_pd(&in.history[vk[l]].xt, row[l]);
  alignas(32) double ratio[kLanes];
  _mm256_store_pd(ratio, f.ratio);
  double max_ratio = 0;
  for (int l = 0; l < live; ++l)
    if (ratio[l] > max_ratio) max_ratio = ratio[l];
  return max_ratio;
}

}  // namespace

unsigned contact_test_batch(const ContactTestInput& in, std::size_t k0, PairQueue& q) {
  const std::int32_t* pi = in.pi + k0;
  const std::int32_t* pj = in.pj + k0;
  alignas(32) double dx[kPairBatch], dy[kPairBatch], rs[kPairBatch], sum[kPairBatch];
  unsigned touching = 0;
  const double half = 0.5 * in.box_length;  // NeighborList::dx, as selects
  for (int h = 0; h < kPairBatch; h += kLanes) {
    const V d = gather(in.x, pi + h) - gather(in.x, pj + h);
    const V wrapped = d < Avx2::splat(-half) ? d + in.box_length : (d > Avx2::splat(half) ? d - in.box_length : d);
    const V delx = in.periodic ? wrapped : d;
    const V dely = gather(in.y, pi + h) - gather(in.y, pj + h);
    const V rsq = delx * delx + dely * dely;
    const V radsum = gather(in.radius, pi + h) + gather(in.radius, pj + h);
    touching |= static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(rsq, radsum * radsum, _CMP_LT_OQ))) << h;
    _mm256_store_pd(dx + h, delx);
    _mm256_store_pd(dy + h, dely);
    _mm256_store_pd(rs + h, rsq);
    _mm256_store_pd(sum + h, radsum);
  }
  // Compress in pair order without a branch per lane: every lane is written at the next free
  // slot, which only a touching lane advances (count <= 8 on entry, so slot 15 is the last
  // one written).
  int c = q.count;
  for (int l = 0; l < kPairBatch; ++l) {
    q.k[c] = static_cast<std::int64_t>(k0) + l;
    q.i[c] = pi[l];
    q.j[c] = pj[l];
    q.delx[c] = dx[l];
    q.dely[c] = dy[l];
    q.rsq[c] = rs[l];
    q.radsum[c] = sum[l];
    c += static_cast<int>((touching >> l) & 1u);
  }
  q.count = c;
  unsigned was = 0;
  for (int l = 0; l < kPairBatch; ++l) was |= (in.touch[k0 + static_cast<std::size_t>(l)] != 0 ? 1u : 0u) << l;
  for (int l = 0; l < kPairBatch; ++l)
    in.touch[k0 + static_cast<std::size_t>(l)] = static_cast<std::uint8_t>((touching >> l) & 1u);
  return was & ~touching & 0xffu;
}

void evaluate_pair_batch(const PairBatchInput& in, const PairMaterial& mat, const PairQueue& q,
                         PairBatchResult& out) {
  const int lanes = q.count < kPairBatch ? q.count : kPairBatch;
  out.max_ratio = evaluate_half(in, mat, q, 0, lanes < kLanes ? lanes : kLanes, out);
  if (lanes > kLanes) {  // a short batch skips the idle half (its results are never read)
    const double m = evaluate_half(in, mat, q, kLanes, lanes - kLanes, out);
    if (m > out.max_ratio) out.max_ratio = m;
  }
}

}  // namespace gs::dem

#else

#include <cstdlib>

namespace gs::dem {
// Builds without AVX-512 or AVX2 (e.g. ARCH=x86-64-v2; make asan uses ARCH=native, so it runs
// the wide path where the CPU has it): the System never calls these
// (kPairBatchAvailable is false); defined so that the call sites link.
unsigned contact_test_batch(const ContactTestInput&, std::size_t, PairQueue&) { std::abort(); }
void evaluate_pair_batch(const PairBatchInput&, const PairMaterial&, const PairQueue&,
                         PairBatchResult&) {
  std::abort();
}
}  // namespace gs::dem

#endif

namespace gs::dem {

void PairQueue::pop_batch() {
  const int rest = count > kPairBatch ? count - kPairBatch : 0;
  // All eight lanes of the second batch, whatever rest is: a fixed-size copy is a few vector
  // moves, where a copy of `rest` lanes became seven memmove calls per batch (3 % of a step).
  for (int l = 0; l < kPairBatch; ++l) {
    k[l] = k[l + kPairBatch];
    i[l] = i[l + kPairBatch];
    j[l] = j[l + kPairBatch];
    delx[l] = delx[l + kPairBatch];
    dely[l] = dely[l + kPairBatch];
    rsq[l] = rsq[l + kPairBatch];
    radsum[l] = radsum[l + kPairBatch];
  }
  count = rest;
}

}  // namespace gs::dem
