// Interface bonds: the step (update) over all bonds, the closed-form path of
// intact bonds and the resting path of yielded ones (interface_bonds.hpp,
// "Fast path", "Resting bonds"); the yielded points are in interface_yielding.cpp.
#include "libdem/bonds/interface_bonds.hpp"
#include "libdem/bonds/detail/interface_kernels.hpp"
#include "libdem/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

using namespace interface_kernels;

DEM_ALWAYS_INLINE bool InterfaceBondModel::closed_form_step(std::size_t b, BondForce& out, double& elastic) {
  const BondHot& g = hot_[b];
  const EdgeInput<double> in =
      edge_input(g, frame_[static_cast<std::size_t>(g.master)], frame_[static_cast<std::size_t>(g.slave)]);
  const EdgeState<double> e = edge_state(in);
  if (!(end_point_yield(in, e, tan_gamma_, tan_phi_) <= 0.0)) return false;
  const Resultant<double> r = closed_form_resultant(in, e, xi2_mean_);
  out.force_on_slave = {r.fx, r.fy};
  out.moment_on_master = r.mm;
  out.moment_on_slave = r.ms;
  virgin_[b] = VirginState{e.un, e.ut, e.dn, e.dt};
  elastic += virgin_energy(g.h, g.K_n, g.K_t, e.un, e.dn, e.ut, e.dt, xi2_mean_);
  return true;
}

DEM_ALWAYS_INLINE unsigned InterfaceBondModel::closed_form_pair(std::size_t b, std::span<BondForce> out, double energy[2]) {
  // Bonds b and b + 1 in the two lanes; lane k's results are written only if
  // that bond stayed elastic (bit k of the returned mask).
  const EdgeInput<Lanes> in = pair_input(hot_, frame_, b);
  const EdgeState<Lanes> e = edge_state(in);
  const Lanes f = end_point_yield(in, e, tan_gamma_, tan_phi_);
  const unsigned ok = (f[0] <= 0.0 ? 1u : 0u) | (f[1] <= 0.0 ? 2u : 0u);
  if (ok == 0) return 0;
  const Resultant<Lanes> r = closed_form_resultant(in, e, xi2_mean_);
  const Lanes w = virgin_energy(in.h, in.K_n, in.K_t, e.un, e.dn, e.ut, e.dt, xi2_mean_);
  store_pair(ok, r, e, w, out.subspan(b, 2), &virgin_[b], energy);
  return ok;
}

void InterfaceBondModel::fill_point_history(std::size_t b) {
  // σ = K u at every point (never yielded), u from the last ū and Δ.
  const BondHot& L = hot_[b];
  const VirginState& v = virgin_[b];
  double* sn = history(b);
  double* st = sn + n_ip_;
  double* ka = st + n_ip_;
  for (std::size_t k = 0; k < n_ip_; ++k) {
    sn[k] = L.K_n * (v.un + xi_half_[k] * v.dn);
    st[k] = L.K_t * (v.ut + xi_half_[k] * v.dt);
    ka[k] = 0.0;
  }
  shares_[b] = KappaShares{};
}

// ---------------------------------------------------------------- resting bonds

// The one expression for the step and the energy after a restart.
InterfaceBondModel::RestingSums InterfaceBondModel::resting_sums(std::size_t b, double Dn, double Dt, double En,
                                                                 double Et) const {
  const BondHot& g = hot_[b];
  const RestingSumsOf<double> q =
      resting_sums_of(resting_ref(resting_[b]), g.K_n, g.K_t, Dn, Dt, En, Et, static_cast<double>(n_ip_), sum_xi_half_, sum_xi_half2_);
  return RestingSums{q.sn, q.st, q.xsn, q.sn2, q.st2};
}

// Called after a step in which no point of yielded bond b violated f1 or f2:
// the history is σ at the last ū, Δ, which become the reference.
void InterfaceBondModel::enter_resting(std::size_t b) {
  const BondHot& g = hot_[b];
  const VirginState& v = virgin_[b];
  Resting& r = resting_[b];
  r = Resting{v.un, v.ut, v.dn, v.dt};
  const double* sn = history(b);
  const double* st = sn + n_ip_;
  const double* ka = st + n_ip_;
  double m1 = std::numeric_limits<double>::infinity(), m2 = m1;
  for (std::size_t k = 0; k < n_ip_; ++k) {
    const double x = xi_half_[k], tau = std::abs(st[k]), soft = 1.0 - ka[k];
    r.S_n += sn[k];
    r.S_t += st[k];
    r.X_n += x * sn[k];
    r.X_t += x * st[k];
    r.Q_n += sn[k] * sn[k];
    r.Q_t += st[k] * st[k];
    m1 = std::min(m1, -(sn[k] + tau * tan_gamma_ - soft * g.sigma_n_max)); // −f1, Eq. (12)
    m2 = std::min(m2, -(sn[k] * tan_phi_ + tau - soft * g.sigma_t_max));   // −f2
  }
  r.m1 = m1;
  r.m2 = m2;
  state_[b] = kResting;
}

// Elastic bound: since the reference every point's σ_n changed by
// K_n (D_n + x_k E_n) ≤ a = K_n (D_n + x_max |E_n|) and |σ_t| by at most
// b = K_t (|D_t| + x_max |E_t|), so f1 rose by at most a + b tan γ and f2 by
// at most a tan φ + b (tan γ, tan φ ≥ 0). Below the margins every point is
// still elastic and the sums give the exact resultant. A NaN fails the test
// (the point path then reports it). Written once for one bond (T = double)
// and for two in SSE2 lanes, with the same bits.
template <class T>
DEM_ALWAYS_INLINE static void resting_lanes(const EdgeInput<T>& in, const EdgeState<T>& e, const RestingRef<T>& r, double n,
                                      double sx, double sxx, double x_max, double tan_gamma, double tan_phi,
                                      Resultant<T>& res, T& energy, T& rise1, T& rise2) {
  const T Dn = e.un - r.un, Dt = e.ut - r.ut, En = e.dn - r.dn, Et = e.dt - r.dt;
  resting_bound(in.K_n, in.K_t, Dn, Dt, En, Et, x_max, tan_gamma, tan_phi, rise1, rise2);
  const RestingSumsOf<T> q = resting_sums_of(r, in.K_n, in.K_t, Dn, Dt, En, Et, n, sx, sxx);
  const T w = in.h / n; // tributary length, Eq. (19)
  energy = 0.5 * w * (q.sn2 / in.K_n + q.st2 / in.K_t); // yielded_energy's expression
  res = resultant_of(e, w * q.st, -w * q.sn, conjugate_couple(e, -in.h * w * q.xsn, -in.h * w * q.xst));
}

DEM_ALWAYS_INLINE bool InterfaceBondModel::resting_step(std::size_t b, BondForce& out, double& elastic) {
  const BondHot& g = hot_[b];
  const EdgeInput<double> in =
      edge_input(g, frame_[static_cast<std::size_t>(g.master)], frame_[static_cast<std::size_t>(g.slave)]);
  const EdgeState<double> e = edge_state(in);
  const RestingRef<double> r = resting_ref(resting_[b]);
  Resultant<double> res;
  double energy = 0.0, rise1 = 0.0, rise2 = 0.0;
  resting_lanes(in, e, r, static_cast<double>(n_ip_), sum_xi_half_, sum_xi_half2_, xi_half_max_, tan_gamma_, tan_phi_,
                res, energy, rise1, rise2);
  if (!(rise1 < r.m1 && rise2 < r.m2)) return false;
  out.force_on_slave = {res.fx, res.fy};
  out.moment_on_master = res.mm;
  out.moment_on_slave = res.ms;
  virgin_[b] = VirginState{e.un, e.ut, e.dn, e.dt};
  elastic += energy;
  return true;
}

DEM_ALWAYS_INLINE unsigned InterfaceBondModel::resting_pair(std::size_t b, std::span<BondForce> out, double energy[2]) {
  const EdgeInput<Lanes> in = pair_input(hot_, frame_, b);
  const EdgeState<Lanes> e = edge_state(in);
  const Resting& a = resting_[b];
  const Resting& c = resting_[b + 1];
  const RestingRef<Lanes> r{{a.un, c.un},   {a.ut, c.ut},   {a.dn, c.dn},   {a.dt, c.dt},
                            {a.S_n, c.S_n}, {a.S_t, c.S_t}, {a.X_n, c.X_n}, {a.X_t, c.X_t},
                            {a.Q_n, c.Q_n}, {a.Q_t, c.Q_t}, {a.m1, c.m1},   {a.m2, c.m2}};
  Resultant<Lanes> res;
  Lanes en, rise1, rise2;
  resting_lanes(in, e, r, static_cast<double>(n_ip_), sum_xi_half_, sum_xi_half2_, xi_half_max_, tan_gamma_, tan_phi_,
                res, en, rise1, rise2);
  const unsigned ok = (rise1[0] < a.m1 && rise2[0] < a.m2 ? 1u : 0u) | (rise1[1] < c.m1 && rise2[1] < c.m2 ? 2u : 0u);
  store_pair(ok, res, e, en, out.subspan(b, 2), &virgin_[b], energy);
  return ok;
}

StressPoint InterfaceBondModel::resting_change(std::size_t b, std::size_t k) const {
  const Resting& r = resting_[b];
  const BondHot& g = hot_[b];
  const VirginState& v = virgin_[b];
  return {g.K_n * ((v.un - r.un) + xi_half_[k] * (v.dn - r.dn)), g.K_t * ((v.ut - r.ut) + xi_half_[k] * (v.dt - r.dt))};
}

void InterfaceBondModel::leave_resting(std::size_t b) {
  double* sn = history(b);
  double* st = sn + n_ip_;
  for (std::size_t k = 0; k < n_ip_; ++k) {
    const StressPoint d = resting_change(b, k);
    sn[k] += d.sigma_n;
    st[k] += d.sigma_t;
  }
  state_[b] = kYielded;
}

DEM_ALWAYS_INLINE void InterfaceBondModel::step_bond(std::size_t b, BondForce& out, double& elastic, double& dissipated,
                                                  std::size_t& detached) {
  if (state_[b] == kVirgin && closed_form_ && closed_form_step(b, out, elastic)) return;
  if (state_[b] == kBroken) {
    out = BondForce{};
    return;
  }
  if (state_[b] == kResting) {
    if (resting_step(b, out, elastic)) return;
    leave_resting(b); // a point may yield: back to the point history
  }
  // n_ip = 8 (the §5 samples) with the point count known to the compiler:
  // the point loops unroll, the chunk and odd-point bookkeeping folds away
  // (the same operations in the same order, so the same bits).
  elastic += n_ip_ == 8 ? update_yielding<8>(b, out, dissipated, detached)
                        : update_yielding<0>(b, out, dissipated, detached);
}


std::size_t InterfaceBondModel::update(const PoseView& pose, std::span<BondForce> out) {
  if (pose.count < particle_count_ || out.size() < size())
    throw Error(ExitCode::internal, "InterfaceBondModel::update: pose or output arrays too short");
  const auto np = static_cast<std::ptrdiff_t>(particle_count_);
  // Small scenes stay on one thread: forking costs more than the work.
  constexpr std::ptrdiff_t kParallelMin = 2048;
  // Particles in pairs: two SIMD lanes of the series when both angles are
  // small (the same bits as one at a time).
  const std::ptrdiff_t npairs = np / 2;
#pragma omp parallel for schedule(static) if (np > kParallelMin)
  for (std::ptrdiff_t p = 0; p < npairs; ++p) {
    const auto q = 2 * static_cast<std::size_t>(p);
    ParticleFrame& f0 = frame_[q];
    ParticleFrame& f1 = frame_[q + 1];
    f0.x = pose.x[q];
    f0.y = pose.y[q];
    f1.x = pose.x[q + 1];
    f1.y = pose.y[q + 1];
    const double t0 = pose.theta[q], t1 = pose.theta[q + 1];
    if (std::abs(t0) < kRotationSeriesLimit && std::abs(t1) < kRotationSeriesLimit) {
      Lanes c, s;
      cos_sin_series(Lanes{t0, t1}, c, s);
      f0.c = c[0];
      f0.s = s[0];
      f1.c = c[1];
      f1.s = s[1];
    } else {
      cos_sin(t0, f0.c, f0.s);
      cos_sin(t1, f1.c, f1.s);
    }
  }
  if (np % 2 != 0) {
    ParticleFrame& f = frame_[static_cast<std::size_t>(np - 1)];
    const auto q = static_cast<std::size_t>(np - 1);
    f.x = pose.x[q];
    f.y = pose.y[q];
    cos_sin(pose.theta[q], f.c, f.s);
  }
  // Bonds in fixed blocks of kBlock: each block sums its bonds' elastic
  // energy and dissipation increment in bond order, and the block totals are
  // summed in block order, so the energies are the same bits for any thread
  // count and cost nothing extra to ask for.
  const auto nblocks = static_cast<std::ptrdiff_t>(block_elastic_.size());
  std::size_t detached = 0;
  // Dynamic schedule: yielding bonds cluster (cracks), and each block writes
  // only its own slots, so the order in which blocks run does not matter.
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : detached) if (static_cast<std::ptrdiff_t>(size()) > kParallelMin)
  for (std::ptrdiff_t bk = 0; bk < nblocks; ++bk) {
    const auto blk = static_cast<std::size_t>(bk);
    const std::size_t end = std::min(size(), (blk + 1) * kBlock);
    double elastic = 0.0, dissipated = 0.0;
    // Pairs of bonds go through the closed-form path together (two SSE2
    // lanes, the same bits as one at a time); a bond that is not virgin or
    // leaves the elastic domain takes the scalar route. Either way the
    // energies are added in bond order.
    std::size_t b = blk * kBlock;
    for (; b + 1 < end; b += 2) {
      unsigned ok = 0;
      double energy[2] = {0.0, 0.0};
      if (closed_form_ && state_[b] == kVirgin && state_[b + 1] == kVirgin) ok = closed_form_pair(b, out, energy);
      else if (state_[b] == kResting && state_[b + 1] == kResting) ok = resting_pair(b, out, energy);
      for (unsigned k = 0; k < 2; ++k) {
        if (ok & (1u << k)) elastic += energy[k];
        else step_bond(b + k, out[b + k], elastic, dissipated, detached);
      }
    }
    if (b < end) step_bond(b, out[b], elastic, dissipated, detached);
    block_elastic_[blk] = elastic;
    block_dissipated_[blk] += dissipated;
  }
  elastic_total_ = 0.0;
  dissipated_total_ = 0.0;
  for (std::size_t blk = 0; blk < block_elastic_.size(); ++blk) {
    elastic_total_ += block_elastic_[blk];
    dissipated_total_ += block_dissipated_[blk];
  }
  return detached;
}

} // namespace dem
