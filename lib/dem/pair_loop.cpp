#include "dem/pair_loop.hpp"

#include <algorithm>
#include <cmath>

namespace gs::dem {

PairLoop::PairLoop(const PairLoopData& d, std::size_t pa, std::size_t pb)
    : d_(d),
      pa_(pa),
      pb_(pb),
      ka_(static_cast<std::size_t>(d.pairs->first_of[pa])),
      kb_(static_cast<std::size_t>(d.pairs->first_of[pb])) {
  batch_.vx = d.vx;
  batch_.vy = d.vy;
  batch_.omega = d.omega;
  batch_.radius = d.radius;
  batch_.radius_over_inertia = d.radius_over_inertia;
  batch_.overlap_radius = d.overlap_radius;
  batch_.constants = d.constants;
  batch_.history = d.pairs->history.data();
  batch_.step = d.step;
  test_.x = d.x;
  test_.y = d.y;
  test_.radius = d.radius;
  test_.pi = d.pairs->i.data();
  test_.pj = d.pairs->j.data();
  test_.touch = d.pairs->touch.data();
  test_.box_length = d.neighbors->box_length();
  test_.periodic = d.neighbors->periodic();
}

// The minimum-image separation of pair k; false (and the history and force of a pair that
// was touching zeroed) if the disks are apart.
inline bool PairLoop::contact_test(std::size_t k, std::size_t i, std::size_t j, double& delx,
                                   double& dely, double& rsq, double& radsum) {
  const double* x = d_.x;
  const double* y = d_.y;
  const double* rad = d_.radius;
  PairList& P = *d_.pairs;
  delx = d_.neighbors->dx(x[i], x[j]);
  dely = y[i] - y[j];
  rsq = delx * delx + dely * dely;
  radsum = rad[i] + rad[j];
  if (!(rsq < radsum * radsum)) {
    if (P.touch[k]) {
      P.touch[k] = 0;
      P.history[k] = ContactHistory{};
      P.force[k] = PairForce{};
    }
    return false;
  }
  P.touch[k] = 1;
  return true;
}

// The law for pair k in touch, one pair at a time (contact_damping() with the per-pair
// constants: the same expressions; the tangential inverse mass with R/I per disk).
inline PairForce PairLoop::evaluate(std::size_t k, std::size_t i, std::size_t j, double delx,
                                    double dely, double rsq, double radsum) {
  const double* rad = d_.radius;
  const double* arm_ii = d_.radius_over_inertia;
  const ContactStep& cs = d_.step;
  const PairConstants& c = d_.constants[k];
  const double r = std::sqrt(rsq);
  const double rinv = 1.0 / r;
  ContactGeometry g;
  g.nx = delx * rinv;
  g.ny = dely * rinv;
  g.delta = radsum - r;
  g.r_i = rad[i];
  g.r_j = rad[j];
  g.r_eff = c.r_eff;
  ContactKinematics kin;
  kin.vx = d_.vx[i] - d_.vx[j];
  kin.vy = d_.vy[i] - d_.vy[j];
  kin.wsum = rad[i] * d_.omega[i] + rad[j] * d_.omega[j];
  kin.wrel = d_.omega[i] - d_.omega[j];
  const PairMaterial& mat = d_.materials[c.material];
  ContactDamping dmp;
  dmp.a = std::sqrt(g.delta * g.r_eff);
  const double eta_n_exact = mat.eta_n0 * (dmp.a * c.m_eff);
  if (cs.damping_mode == DampingMode::stable) {
    dmp.eta_n = detail::apply_cap(eta_n_exact, c.cap_n);
    const double inv_mass_t = c.inv_mass_n + (rad[i] - 0.5 * g.delta) * arm_ii[i] +
                              (rad[j] - 0.5 * g.delta) * arm_ii[j];
    dmp.eta_t = detail::stable_eta(mat.x_gammat * eta_n_exact, inv_mass_t, cs);
  } else {
    dmp.eta_n = eta_n_exact;
    dmp.eta_t = mat.x_gammat * eta_n_exact;
  }
  dmp.gamma_r = c.gamma_r;
  ContactHistory& h = d_.pairs->history[k];
  const ContactForce f = evaluate_contact(g, kin, mat, dmp, h, cs);
  h = f.history;
  // max delta/min(R) without a division per contact: the ratio is only formed where it can
  // exceed the running maximum (the filter is conservative by far more than the rounding).
  const double rmin = std::min(d_.overlap_radius[i], d_.overlap_radius[j]);
  if (g.delta > max_ratio_ * rmin * (1 - 1e-12)) {
    const double ratio = g.delta / rmin;
    if (ratio > max_ratio_) max_ratio_ = ratio;
  }
  return PairForce{f.fx, f.fy, f.torque_i(), f.torque_j()};
}

void PairLoop::evaluate_cross_pairs() {
  if (pb_ >= d_.particles) return;  // the last (or only) share: no later thread
  PairList& P = *d_.pairs;
  for (std::size_t k = ka_; k < kb_; ++k) {
    const std::size_t i = static_cast<std::size_t>(P.i[k]);
    const std::size_t j = static_cast<std::size_t>(P.j[k]);
    if (j < pb_) continue;
    double delx, dely, rsq, radsum;
    if (contact_test(k, i, j, delx, dely, rsq, radsum))
      P.force[k] = evaluate(k, i, j, delx, dely, rsq, radsum);
  }
}

inline void PairLoop::queue_pair(std::size_t k, std::size_t i, std::size_t j, double delx,
                                 double dely, double rsq, double radsum) {
  const int l = queue_.count++;
  queue_.k[l] = static_cast<std::int64_t>(k);
  queue_.i[l] = static_cast<std::int64_t>(i);
  queue_.j[l] = static_cast<std::int64_t>(j);
  queue_.delx[l] = delx;
  queue_.dely[l] = dely;
  queue_.rsq[l] = rsq;
  queue_.radsum[l] = radsum;
}

// Evaluates and sums the first (up to eight) queued pairs.
void PairLoop::flush_batch(double* fx, double* fy, double* tq) {
  PairQueue& q = queue_;
  PairBatchResult& res = result_;
  const int nq = q.count < kPairBatch ? q.count : kPairBatch;
  if (nq == 0) return;
  const std::int32_t mat0 = d_.constants[static_cast<std::size_t>(q.k[0])].material;
  bool one_material = true;
  for (int l = 1; l < nq; ++l)
    one_material &= d_.constants[static_cast<std::size_t>(q.k[l])].material == mat0;
  if (one_material) {
    for (int l = nq; l < kPairBatch; ++l) {  // idle lanes repeat lane 0 (not written back)
      q.k[l] = q.k[0];
      q.i[l] = q.i[0];
      q.j[l] = q.j[0];
      q.delx[l] = q.delx[0];
      q.dely[l] = q.dely[0];
      q.rsq[l] = q.rsq[0];
      q.radsum[l] = q.radsum[0];
    }
    evaluate_pair_batch(batch_, d_.materials[mat0], q, res);
    ++wide_batches_;
    wide_pairs_ += static_cast<std::uint64_t>(nq);
    if (res.max_ratio > max_ratio_) max_ratio_ = res.max_ratio;
  } else {
    for (int l = 0; l < nq; ++l) {
      const PairForce f = evaluate(static_cast<std::size_t>(q.k[l]), static_cast<std::size_t>(q.i[l]),
                                   static_cast<std::size_t>(q.j[l]), q.delx[l], q.dely[l],
                                   q.rsq[l], q.radsum[l]);
      res.fx[l] = f.fx;
      res.fy[l] = f.fy;
      res.ti[l] = f.ti;
      res.tj[l] = f.tj;
    }
  }
  for (int l = 0; l < nq; ++l) {
    const std::size_t i = static_cast<std::size_t>(q.i[l]);
    const std::size_t j = static_cast<std::size_t>(q.j[l]);
    fx[i] += res.fx[l];
    fy[i] += res.fy[l];
    tq[i] += res.ti[l];
    fx[j] -= res.fx[l];
    fy[j] -= res.fy[l];
    tq[j] += res.tj[l];
  }
  q.pop_batch();
}

void PairLoop::flush(double* fx, double* fy, double* tq) {
  while (queue_.count > 0) flush_batch(fx, fy, tq);
}

// Pair k on its own: a cross pair's force on i (evaluated before the barrier), or the contact
// test and then the queue (eight-wide path) or the law and the sums.
inline void PairLoop::one_pair(std::size_t k, double* fx, double* fy, double* tq) {
  const PairList& P = *d_.pairs;
  const std::size_t i = static_cast<std::size_t>(P.i[k]);
  const std::size_t j = static_cast<std::size_t>(P.j[k]);
  if (j >= pb_) {  // cross pair: j belongs to a later thread
    if (!P.touch[k]) return;
    flush(fx, fy, tq);
    fx[i] += P.force[k].fx;
    fy[i] += P.force[k].fy;
    tq[i] += P.force[k].ti;
    return;
  }
  double delx, dely, rsq, radsum;
  if (!contact_test(k, i, j, delx, dely, rsq, radsum)) return;
  if (d_.batched) {
    queue_pair(k, i, j, delx, dely, rsq, radsum);
    if (queue_.count == kPairBatch) flush(fx, fy, tq);
    return;
  }
  const PairForce f = evaluate(k, i, j, delx, dely, rsq, radsum);
  fx[i] += f.fx;
  fy[i] += f.fy;
  tq[i] += f.ti;
  fx[j] -= f.fx;
  fy[j] -= f.fy;
  tq[j] += f.tj;
}

void PairLoop::sum_into(double* fx, double* fy, double* tq) {
  const PairList& P = *d_.pairs;
  const std::int32_t* pi = P.i.data();
  const std::int32_t* pj = P.j.data();
  const std::uint8_t* touch = P.touch.data();
  const PairForce* pforce = P.force.data();
  // Each particle's sum starts with the cross pairs of earlier threads: its smallest partners.
  for (std::size_t q = pa_; q < pb_; ++q) {
    double sfx = 0, sfy = 0, st = 0;
    for (std::int32_t c = P.inc_offset[q]; pa_ > 0 && c < P.inc_offset[q + 1]; ++c) {
      const std::int32_t code = P.inc_code[static_cast<std::size_t>(c)];
      const std::size_t k = static_cast<std::size_t>(code >> 1);
      if ((code & 1) != 0 || static_cast<std::size_t>(pi[k]) >= pa_) break;  // sorted by partner
      if (!touch[k]) continue;
      sfx -= pforce[k].fx;
      sfy -= pforce[k].fy;
      st += pforce[k].tj;
    }
    fx[q] = sfx;
    fy[q] = sfy;
    tq[q] = st;
  }
  std::size_t k = ka_;
  if (d_.batched) {
    // Eight pairs at a time through the contact test too; a group holding a cross pair (only
    // next to another thread's particles) goes pair by pair.
    for (; k + kPairBatch <= kb_; k += kPairBatch) {
      bool cross = false;
      if (pb_ < d_.particles)
        for (int l = 0; l < kPairBatch; ++l) cross |= static_cast<std::size_t>(pj[k + l]) >= pb_;
      if (cross) {
        for (int l = 0; l < kPairBatch; ++l) one_pair(k + static_cast<std::size_t>(l), fx, fy, tq);
        continue;
      }
      unsigned apart = contact_test_batch(test_, k, queue_);
      for (; apart != 0; apart &= apart - 1) {
        const std::size_t ks = k + static_cast<std::size_t>(__builtin_ctz(apart));
        d_.pairs->history[ks] = ContactHistory{};
        d_.pairs->force[ks] = PairForce{};
      }
      if (queue_.count >= kPairBatch) flush_batch(fx, fy, tq);
    }
  }
  for (; k < kb_; ++k) one_pair(k, fx, fy, tq);
  flush(fx, fy, tq);
}

}  // namespace gs::dem
