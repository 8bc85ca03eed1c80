#include "dem/pair_batch.hpp"

#if defined(__AVX512F__) && defined(__AVX512DQ__)
// GCC 12's AVX-512 headers start gathers and abs from _mm512_undefined_pd(), which its own
// -Wuninitialized then reports (a known false positive).
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

#include <cstddef>

namespace gs::dem {

namespace {

// GCC vector-extension operators on __m512d are the lane-wise IEEE operations; comparisons
// give lane masks (-1 / 0) that `m ? a : b` selects with.
using V = __m512d;
using I = __m512i;

inline V splat(double v) { return _mm512_set1_pd(v); }
inline V vsqrt(V a) { return _mm512_sqrt_pd(a); }
inline V vabs(V a) { return _mm512_abs_pd(a); }
inline V vload(const double* p) { return _mm512_load_pd(p); }
inline I iload(const std::int64_t* p) { return _mm512_load_si512(p); }
inline V gather(const double* base, I idx) { return _mm512_i64gather_pd(idx, base, 8); }
inline V gather_bytes(const void* base, I byte_offset) {
  return _mm512_i64gather_pd(byte_offset, base, 1);
}
// std::min / detail::apply_cap semantics: a < b ? a : b.
inline V vmin(V a, V b) { return a < b ? a : b; }

// detail::project_history + the integration + the spring force and its Coulomb cap
// (detail::history_spring), lane-wise, same operations in the same order.
inline void spring(V& hx, V& hy, V vx, V vy, double k, V eta, V crit, V nx, V ny,
                   const ContactStep& s, V& fx, V& fy) {
  if (s.update_history) {
    const V hn = hx * nx + hy * ny;
    const auto rotate = vabs(hn) * k > detail::kFrameEpsilon * crit;
    const V mag2 = hx * hx + hy * hy;
    const V px = hx - hn * nx;
    const V py = hy - hn * ny;
    const V prj2 = px * px + py * py;
    const V scale = prj2 > splat(0.0) ? vsqrt(mag2 / prj2) : splat(0.0);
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
  if (_mm512_test_epi64_mask(reinterpret_cast<I>(capped), reinterpret_cast<I>(capped)) == 0) return;
  const auto has_history = hx * hx + hy * hy != splat(0.0);
  const V scale = crit / vsqrt(f2);
  const V fxs = fx * scale, fys = fy * scale;
  const double inv_k = 1.0 / k;
  const V hxc = -((fxs + eta * vx) * inv_k);
  const V hyc = -((fys + eta * vy) * inv_k);
  const auto reset = capped & has_history;
  hx = reset ? hxc : hx;
  hy = reset ? hyc : hy;
  fx = capped ? (has_history ? fxs : splat(0.0)) : fx;
  fy = capped ? (has_history ? fys : splat(0.0)) : fy;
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
  const V wrapped = d < splat(-half) ? d + in.box_length : (d > splat(half) ? d - in.box_length : d);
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
  const ContactStep& cs = in.step;
  const I vk = iload(q.k), vi = iload(q.i), vj = iload(q.j);
  const I k_coef = vk * 48;  // byte offsets (sizeof PairConstants)
  static_assert(sizeof(PairConstants) == 48, "layout");

  // Geometry (System::compute_forces' pair branch).
  const V delx = vload(q.delx), dely = vload(q.dely), rsq = vload(q.rsq), radsum = vload(q.radsum);
  const V r = vsqrt(rsq);
  const V rinv = 1.0 / r;
  const V nx = delx * rinv, ny = dely * rinv;
  const V delta = radsum - r;
  const V ri = gather(in.radius, vi), rj = gather(in.radius, vj);
  const V r_eff = gather_bytes(in.constants, k_coef);
  const V m_eff = gather_bytes(reinterpret_cast<const char*>(in.constants) + 8, k_coef);
  // Kinematics.
  const V vx = gather(in.vx, vi) - gather(in.vx, vj);
  const V vy = gather(in.vy, vi) - gather(in.vy, vj);
  const V wi = gather(in.omega, vi), wj = gather(in.omega, vj);
  const V wsum = ri * wi + rj * wj;
  const V wrel = wi - wj;
  // Damping (contact_damping with the per-pair constants).
  const V a = vsqrt(delta * r_eff);
  const V eta_n_exact = mat.eta_n0 * (a * m_eff);
  V eta_n = eta_n_exact, eta_t = mat.x_gammat * eta_n_exact;
  if (cs.damping_mode == DampingMode::stable) {
    const char* cb = reinterpret_cast<const char*>(in.constants);
    const V inv_mass_n = gather_bytes(cb + 16, k_coef);
    const V cap_n = gather_bytes(cb + 24, k_coef);
    eta_n = vmin(eta_n_exact, cap_n);
    const V inv_mass_t = inv_mass_n + (ri - 0.5 * delta) * gather(in.radius_over_inertia, vi) +
                         (rj - 0.5 * delta) * gather(in.radius_over_inertia, vj);
    const V cap_t = 1.0 / (cs.stable_safety * cs.dt * inv_mass_t);
    eta_t = inv_mass_t <= splat(0.0) ? eta_t : vmin(eta_t, cap_t);
  }
  const V gamma_r = gather_bytes(reinterpret_cast<const char*>(in.constants) + 32, k_coef);

  // The law (evaluate_contact).
  V xt, yt, xr, yr;
  load_history(in.history, q.k, xt, yt, xr, yr);
  const V vnn = vx * nx + vy * ny;
  const V fne = mat.k_n * delta * a;
  const V fntot = fne + (-eta_n * vnn);
  const V fncrit = vabs(fntot);
  const V vtx = vx - nx * vnn;
  const V vty = vy - ny * vnn;
  const V vtrx = vtx + ny * wsum;
  const V vtry = vty - nx * wsum;
  V fsx, fsy;
  spring(xt, yt, vtrx, vtry, mat.k_t, eta_t, mat.mu_t * fncrit, nx, ny, cs, fsx, fsy);
  V frx = splat(0.0), fry = splat(0.0);
  if (mat.has_rolling()) {
    const V vrlx = -r_eff * (wrel * ny);
    const V vrly = r_eff * (wrel * nx);
    spring(xr, yr, vrlx, vrly, mat.k_r, gamma_r, mat.mu_r * fncrit, nx, ny, cs, frx, fry);
  }
  const V fx = nx * fntot + fsx;
  const V fy = ny * fntot + fsy;
  const V nxft = nx * fsy - ny * fsx;
  const V tsi = -((ri - 0.5 * delta) * nxft);
  const V tsj = -((rj - 0.5 * delta) * nxft);
  const V troll = r_eff * (nx * fry - ny * frx);

  const int lanes = q.count < kPairBatch ? q.count : kPairBatch;
  const __mmask8 live = static_cast<__mmask8>((1u << lanes) - 1u);
  store_history(in.history, q.k, lanes, xt, yt, xr, yr);
  _mm512_store_pd(out.fx, fx);
  _mm512_store_pd(out.fy, fy);
  _mm512_store_pd(out.ti, tsi + troll);
  _mm512_store_pd(out.tj, tsj - troll);
  const V ori = gather(in.overlap_radius, vi), orj = gather(in.overlap_radius, vj);
  const V ratio = delta / vmin(orj, ori);  // std::min(a, b) = b < a ? b : a
  out.max_ratio = _mm512_mask_reduce_max_pd(live, ratio);
}

}  // namespace gs::dem

#elif defined(__AVX2__)
// AVX2 (e.g. AMD Zen 3, no AVX-512): the block above, four lanes at a time. The batch is still
// eight pairs (the queue and the pair loop do not change); each half is evaluated with the
// AVX-512 block's operations in its order, so the bits are again the scalar law's
// (tests/dem/pair_batch_test.cpp). AVX2 has no gathers worth using, no compress-stores and no
// scatters, so lanes are loaded from the queue's indices and written back one by one.
#include <immintrin.h>

#include <cstddef>

namespace gs::dem {

namespace {

// GCC vector-extension operators on __m256d are the lane-wise IEEE operations; comparisons
// give lane masks (-1 / 0) that `m ? a : b` selects with.
using V = __m256d;
constexpr int kLanes = 4;

inline V splat(double v) { return _mm256_set1_pd(v); }
inline V vsqrt(V a) { return _mm256_sqrt_pd(a); }
inline V vabs(V a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }  // fabs: sign bit cleared
// std::min / detail::apply_cap semantics: a < b ? a : b.
inline V vmin(V a, V b) { return a < b ? a : b; }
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

// As the AVX-512 block's spring(): detail::project_history + the integration + the spring
// force and its Coulomb cap, lane-wise, same operations in the same order.
inline void spring(V& hx, V& hy, V vx, V vy, double k, V eta, V crit, V nx, V ny,
                   const ContactStep& s, V& fx, V& fy) {
  if (s.update_history) {
    const V hn = hx * nx + hy * ny;
    const auto rotate = vabs(hn) * k > detail::kFrameEpsilon * crit;
    const V mag2 = hx * hx + hy * hy;
    const V px = hx - hn * nx;
    const V py = hy - hn * ny;
    const V prj2 = px * px + py * py;
    const V scale = prj2 > splat(0.0) ? vsqrt(mag2 / prj2) : splat(0.0);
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
  if (_mm256_testz_si256(reinterpret_cast<__m256i>(capped), reinterpret_cast<__m256i>(capped))) return;
  const auto has_history = hx * hx + hy * hy != splat(0.0);
  const V scale = crit / vsqrt(f2);
  const V fxs = fx * scale, fys = fy * scale;
  const double inv_k = 1.0 / k;
  const V hxc = -((fxs + eta * vx) * inv_k);
  const V hyc = -((fys + eta * vy) * inv_k);
  const auto reset = capped & has_history;
  hx = reset ? hxc : hx;
  hy = reset ? hyc : hy;
  fx = capped ? (has_history ? fxs : splat(0.0)) : fx;
  fy = capped ? (has_history ? fys : splat(0.0)) : fy;
}

// Queue lanes h .. h+3, of which the first `live` are real: results into out's lanes h .. h+3,
// the live lanes' history written back; returns their largest delta / min(overlap R).
double evaluate_half(const PairBatchInput& in, const PairMaterial& mat, const PairQueue& q,
                     int h, int live, PairBatchResult& out) {
  const ContactStep& cs = in.step;
  const std::int64_t* vk = q.k + h;
  const std::int64_t* vi = q.i + h;
  const std::int64_t* vj = q.j + h;

  // Geometry (System::compute_forces' pair branch).
  const V delx = _mm256_load_pd(q.delx + h), dely = _mm256_load_pd(q.dely + h);
  const V rsq = _mm256_load_pd(q.rsq + h), radsum = _mm256_load_pd(q.radsum + h);
  const V r = vsqrt(rsq);
  const V rinv = 1.0 / r;
  const V nx = delx * rinv, ny = dely * rinv;
  const V delta = radsum - r;
  const V ri = gather(in.radius, vi), rj = gather(in.radius, vj);
  const V r_eff = gather(in.constants, vk, &PairConstants::r_eff);
  const V m_eff = gather(in.constants, vk, &PairConstants::m_eff);
  // Kinematics.
  const V vx = gather(in.vx, vi) - gather(in.vx, vj);
  const V vy = gather(in.vy, vi) - gather(in.vy, vj);
  const V wi = gather(in.omega, vi), wj = gather(in.omega, vj);
  const V wsum = ri * wi + rj * wj;
  const V wrel = wi - wj;
  // Damping (contact_damping with the per-pair constants).
  const V a = vsqrt(delta * r_eff);
  const V eta_n_exact = mat.eta_n0 * (a * m_eff);
  V eta_n = eta_n_exact, eta_t = mat.x_gammat * eta_n_exact;
  if (cs.damping_mode == DampingMode::stable) {
    const V inv_mass_n = gather(in.constants, vk, &PairConstants::inv_mass_n);
    const V cap_n = gather(in.constants, vk, &PairConstants::cap_n);
    eta_n = vmin(eta_n_exact, cap_n);
    const V inv_mass_t = inv_mass_n + (ri - 0.5 * delta) * gather(in.radius_over_inertia, vi) +
                         (rj - 0.5 * delta) * gather(in.radius_over_inertia, vj);
    const V cap_t = 1.0 / (cs.stable_safety * cs.dt * inv_mass_t);
    eta_t = inv_mass_t <= splat(0.0) ? eta_t : vmin(eta_t, cap_t);
  }
  const V gamma_r = gather(in.constants, vk, &PairConstants::gamma_r);

  // The law (evaluate_contact).
  V xt, yt, xr, yr;
  load_history(in.history, vk, xt, yt, xr, yr);
  const V vnn = vx * nx + vy * ny;
  const V fne = mat.k_n * delta * a;
  const V fntot = fne + (-eta_n * vnn);
  const V fncrit = vabs(fntot);
  const V vtx = vx - nx * vnn;
  const V vty = vy - ny * vnn;
  const V vtrx = vtx + ny * wsum;
  const V vtry = vty - nx * wsum;
  V fsx, fsy;
  spring(xt, yt, vtrx, vtry, mat.k_t, eta_t, mat.mu_t * fncrit, nx, ny, cs, fsx, fsy);
  V frx = splat(0.0), fry = splat(0.0);
  if (mat.has_rolling()) {
    const V vrlx = -r_eff * (wrel * ny);
    const V vrly = r_eff * (wrel * nx);
    spring(xr, yr, vrlx, vrly, mat.k_r, gamma_r, mat.mu_r * fncrit, nx, ny, cs, frx, fry);
  }
  const V fx = nx * fntot + fsx;
  const V fy = ny * fntot + fsy;
  const V nxft = nx * fsy - ny * fsx;
  const V tsi = -((ri - 0.5 * delta) * nxft);
  const V tsj = -((rj - 0.5 * delta) * nxft);
  const V troll = r_eff * (nx * fry - ny * frx);

  _mm256_store_pd(out.fx + h, fx);
  _mm256_store_pd(out.fy + h, fy);
  _mm256_store_pd(out.ti + h, tsi + troll);
  _mm256_store_pd(out.tj + h, tsj - troll);
  V row[kLanes];
  transpose(xt, yt, xr, yr, row[0], row[1], row[2], row[3]);
  for (int l = 0; l < live; ++l) _mm256_storeu_pd(&in.history[vk[l]].xt, row[l]);
  const V ori = gather(in.overlap_radius, vi), orj = gather(in.overlap_radius, vj);
  alignas(32) double ratio[kLanes];
  _mm256_store_pd(ratio, delta / vmin(orj, ori));  // std::min(a, b) = b < a ? b : a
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
    const V wrapped = d < splat(-half) ? d + in.box_length : (d > splat(half) ? d - in.box_length : d);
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
