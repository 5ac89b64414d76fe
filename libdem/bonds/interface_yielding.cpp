// Interface bonds: the update of a yielded bond's points — trial state and
// check (Eqs. 7, 12), the return mapping of the violating points in SIMD
// lanes (detail/return_map_lanes.hpp), the sums of the resultant, detachment
// (Eq. 20) — for every SIMD level the CPU has, with the same bits.
#include "libdem/bonds/interface_bonds.hpp"
#include "libdem/bonds/detail/interface_kernels.hpp"
#include "libdem/bonds/detail/return_map_lanes.hpp"
#include "libdem/core/cpu_features.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace dem {

using namespace interface_kernels;

InterfaceLaw InterfaceBondModel::hot_law(std::size_t b) const {
  const BondHot& g = hot_[b];
  InterfaceLaw L;
  L.K_n = g.K_n;
  L.K_t = g.K_t;
  L.sigma_n_max = g.sigma_n_max;
  L.sigma_t_max = g.sigma_t_max;
  L.tan_gamma = tan_gamma_;
  L.tan_phi = tan_phi_;
  L.tan_psi = tan_psi_;
  L.inv_du_n_plastic = inv_du_[b].n; // the values law(b).finish() gives
  L.inv_du_t_plastic = inv_du_[b].t;
  L.brittle = brittle_[b] != 0;
  return L;
}

DEM_ALWAYS_INLINE double InterfaceBondModel::yield_point(const InterfaceLaw& L, double* sn, double* st, double* ka,
                                                         double sn0, double st0, KappaShares& shares,
                                                         bool& softened) {
  const PointReturn r = return_map(L, sn0, st0, *ka, *sn, *st);
  softened = softened || (r.kappa >= 1.0 && *ka < 1.0);
  *sn = r.sigma_n;
  *st = r.sigma_t;
  *ka = r.kappa;
  shares.n += r.dk_n;
  shares.t += r.dk_t;
  return r.dissipated;
}

// The lanes a vector return handed on (bit j of r.fallback: κ0 = 1, κ
// reaching 1 or no admissible set), by the general return_map. R is the
// pair's, quad's or oct's result, V its vector type (taken by reference:
// this helper is inlined into the AVX copies and has no target of its own).
template <class R, class V>
DEM_ALWAYS_INLINE static void hand_on(const InterfaceLaw& L, R& r, unsigned lanes, const V& sn0, const V& st0,
                                   const V& kappa0, const V& snt, const V& stt) {
  for (unsigned j = 0; j < lanes; ++j) {
    if (((r.fallback >> j) & 1u) == 0) continue;
    const PointReturn q = return_map(L, sn0[j], st0[j], kappa0[j], snt[j], stt[j]);
    r.sigma_n[j] = q.sigma_n;
    r.sigma_t[j] = q.sigma_t;
    r.kappa[j] = q.kappa;
    r.dk_n[j] = q.dk_n;
    r.dk_t[j] = q.dk_t;
    r.dissipated[j] = q.dissipated;
  }
}

// Pass 2 of update_yielding for a softening law, one source for every width
// (detail/return_points_lanes.inc): two points per SSE2 register, four per
// AVX2 register (return_points_quad, from the AVX2 copy of the update).
#define DEM_LANES_SET simd::Sse2
#define DEM_LANES_FN DEM_ALWAYS_INLINE
#define DEM_LANES_RETURN return_map_pair
#define DEM_LANES_NAME return_points_pairs
#include "libdem/bonds/detail/return_points_lanes.inc"
#if defined(DEM_LAW_QUAD)
#define DEM_LANES_SET simd::Avx2
#define DEM_LANES_FN DEM_ALWAYS_INLINE_AVX2
#define DEM_LANES_RETURN return_map_quad
#define DEM_LANES_NAME return_points_quads
#include "libdem/bonds/detail/return_points_lanes.inc"
#endif

// Two points per register; an odd last point goes through return_map.
DEM_ALWAYS_INLINE double InterfaceBondModel::return_points(const InterfaceLaw& L, double* sn, double* st, double* ka,
                                                           const double* sn_start, const double* st_start,
                                                           std::size_t c0, std::size_t c1, std::uint32_t violating,
                                                           KappaShares& shares, bool& softened) {
  KappaShares sh = shares; // a local: the history stores could alias the member
  std::size_t k = c0;
  double work = return_points_pairs(L, sn, st, ka, sn_start, st_start, c0, c1, violating, sh.n,
                                    sh.t, softened, k);
  if (k < c1 && ((violating >> (k - c0)) & 1u) != 0)
    work += yield_point(L, sn + k, st + k, ka + k, sn_start[k - c0], st_start[k - c0], sh, softened);
  shares = sh;
  return work;
}

#if defined(DEM_LAW_QUAD)
// Four points per register, for a chunk of a multiple of four points (n_ip = 8).
[[DEM_TARGET_AVX2, gnu::noinline]] double InterfaceBondModel::return_points_quad(
    const InterfaceLaw& L, double* sn, double* st, double* ka, const double* sn_start, const double* st_start,
    std::size_t c0, std::size_t c1, std::uint32_t violating, KappaShares& shares, bool& softened) {
  KappaShares sh = shares;
  std::size_t k = c0;
  const double work = return_points_quads(L, sn, st, ka, sn_start, st_start, c0, c1, violating,
                                          sh.n, sh.t, softened, k);
  shares = sh;
  return work;
}
#endif

template <std::size_t N, bool Wide>
DEM_ALWAYS_INLINE double InterfaceBondModel::yielding_step(std::size_t b, BondForce& out, double& dissipated,
                                                       std::size_t& detached) {
  const EdgeKinematics e = kinematics(b); // the same bits as the hot path's
  if (state_[b] == kVirgin) {
    fill_point_history(b); // from the previous end-point displacements
    state_[b] = kYielded;
  }
  // Point k's increment is δū + ½ξ_k δΔ (u is linear along the edge), so
  // the trial stress (Eq. 7) is σ_k + K (δū + ½ξ_k δΔ).
  VirginState& last = virgin_[b];
  const double dun = e.un - last.un, dut = e.ut - last.ut, ddn = e.dn - last.dn, ddt = e.dt - last.dt;
  last = VirginState{e.un, e.ut, e.dn, e.dt};
  const BondHot& g = hot_[b];
  const std::size_t n = N != 0 ? N : n_ip_;
  double* sn = history(b);
  double* st = sn + n;
  double* ka = st + n;
  const Lanes Kn{g.K_n, g.K_n}, Kt{g.K_t, g.K_t}, smn{g.sigma_n_max, g.sigma_n_max},
      smt{g.sigma_t_max, g.sigma_t_max}, zero{0.0, 0.0};
  const Lanes vdun{dun, dun}, vdut{dut, dut}, vddn{ddn, ddn}, vddt{ddt, ddt};
  Lanes s_sn = zero, s_st = zero, s_xsn = zero, s_xst = zero, s_sn2 = zero, s_st2 = zero;
  double r_sn = 0.0, r_st = 0.0, r_xsn = 0.0, r_xst = 0.0, r_sn2 = 0.0, r_st2 = 0.0; // odd n_ip: the last point
  double plastic_work = 0.0; // Σ over points, J/m² (times w below)
  // A bond detaches in the step in which its last point reaches κ = 1
  // (before, one point had κ < 1): only then are the κ scanned.
  bool softened = false;
  // Locals, not members: the history stores could alias the members, which
  // would then be reloaded in every iteration.
  const double tan_gamma = tan_gamma_, tan_phi = tan_phi_;
  const double* xi_half = xi_half_.data();
  // Chunks of kChunk points, three passes each, so that the elastic check
  // keeps its registers (no call inside it): (1) trial state and check
  // (Eq. 12) two points per register, the trial stress stored, the start
  // stress kept aside; (2) the return mapping of the points that violate f1
  // or f2; (3) the sums for the resultant and the energy.
  constexpr std::size_t kChunk = 32;
  double sn_start[kChunk], st_start[kChunk];
  bool any_returned = false; // some point took the return mapping in this step
  for (std::size_t c0 = 0; c0 < n; c0 += kChunk) {
    const std::size_t c1 = std::min(n, c0 + kChunk);
    std::uint32_t violating = 0; // bit k − c0
    // Pass 1 also sums the trial stresses into copies of the sums (the same
    // operations in the same order as pass 3): if no point of the chunk
    // violates f1 or f2 the trial state is the final one and pass 3 is
    // skipped, with the same bits.
    Lanes q_sn = s_sn, q_st = s_st, q_xsn = s_xsn, q_xst = s_xst, q_sn2 = s_sn2, q_st2 = s_st2;
    std::size_t k = c0;
    for (; k + 1 < c1; k += 2) {
      const Lanes x = load2(xi_half + k);
      const Lanes sn0 = load2(sn + k), st0 = load2(st + k), kappa = load2(ka + k);
      const Lanes snt = sn0 + Kn * (vdun + x * vddn);
      const Lanes stt = st0 + Kt * (vdut + x * vddt);
      const Lanes tau = lane_abs(stt), soft = 1.0 - kappa;
      const Lanes f1 = snt + tau * tan_gamma - soft * smn; // yield_tension
      const Lanes f2 = snt * tan_phi + tau - soft * smt;   // yield_shear
      store2(sn + k, snt);
      store2(st + k, stt);
      store2(sn_start + (k - c0), sn0);
      store2(st_start + (k - c0), st0);
      violating |= violating_lanes(f1, f2) << (k - c0);
      q_sn += snt;
      q_st += stt;
      q_xsn += x * snt;
      q_xst += x * stt;
      q_sn2 += snt * snt;
      q_st2 += stt * stt;
    }
    if (k < c1) { // the odd last point, the same operations in one lane
      const double x = xi_half[k];
      const double sn0 = sn[k], st0 = st[k];
      const double snt = sn0 + g.K_n * (dun + x * ddn);
      const double stt = st0 + g.K_t * (dut + x * ddt);
      const double tau = std::abs(stt), soft = 1.0 - ka[k];
      const double f1 = snt + tau * tan_gamma - soft * g.sigma_n_max;
      const double f2 = snt * tan_phi + tau - soft * g.sigma_t_max;
      sn[k] = snt;
      st[k] = stt;
      sn_start[k - c0] = sn0;
      st_start[k - c0] = st0;
      if (!(f1 <= 0.0 && f2 <= 0.0)) violating |= std::uint32_t{1} << (k - c0);
    }
    if (violating == 0) {
      s_sn = q_sn;
      s_st = q_st;
      s_xsn = q_xsn;
      s_xst = q_xst;
      s_sn2 = q_sn2;
      s_st2 = q_st2;
    } else {
      any_returned = true;
      // The law once per bond and chunk, not per returning point.
      const InterfaceLaw L = hot_law(b);
      if (L.brittle) {
        while (violating != 0) {
          const auto j = static_cast<std::size_t>(std::countr_zero(violating));
          violating &= violating - 1;
          plastic_work += yield_point(L, sn + c0 + j, st + c0 + j, ka + c0 + j, sn_start[j], st_start[j],
                                      shares_[b], softened);
        }
      } else {
#if defined(DEM_LAW_QUAD)
        if constexpr (Wide) {
          plastic_work +=
              return_points_quad(L, sn, st, ka, sn_start, st_start, c0, c1, violating, shares_[b], softened);
        } else
#endif
          plastic_work += return_points(L, sn, st, ka, sn_start, st_start, c0, c1, violating, shares_[b], softened);
      }
      for (k = c0; k + 1 < c1; k += 2) {
        const Lanes x = load2(xi_half + k);
        const Lanes snk = load2(sn + k), stk = load2(st + k);
        s_sn += snk;
        s_st += stk;
        s_xsn += x * snk;
        s_xst += x * stk;
        s_sn2 += snk * snk;
        s_st2 += stk * stk;
      }
    }
    // The odd last point's terms, from its final stress (the trial one if nothing returned).
    if (k < c1) {
      r_sn = sn[k];
      r_st = st[k];
      r_xsn = xi_half[k] * sn[k];
      r_xst = xi_half[k] * st[k];
      r_sn2 = sn[k] * sn[k];
      r_st2 = st[k] * st[k];
    }
  }
  const double sum_sn = s_sn[0] + s_sn[1] + r_sn, sum_st = s_st[0] + s_st[1] + r_st;
  const double sum_xsn = s_xsn[0] + s_xsn[1] + r_xsn, sum_xst = s_xst[0] + s_xst[1] + r_xst;
  const double w = g.h / static_cast<double>(n); // tributary length, Eq. (19)
  const double elastic = yielded_energy(w, g.K_n, g.K_t, s_sn2[0] + s_sn2[1] + r_sn2, s_st2[0] + s_st2[1] + r_st2);
  const double dissipated_now = w * plastic_work;
  dissipated_[b] += dissipated_now;
  dissipated += dissipated_now;
  if (softened && std::all_of(ka, ka + n, [](double kappa) { return kappa >= 1.0; })) {
    // Detachment (Eq. 20): every point fully softened. What elastic energy
    // the points still hold (compressive or frictional stress on the
    // residual surface) is released: it is booked as dissipated so that the
    // energy balance closes, and from now on the pair meets by contact only.
    dissipated_[b] += elastic;
    dissipated += elastic;
    for (std::size_t i = 0; i < n; ++i) sn[i] = st[i] = 0.0;
    state_[b] = kBroken;
    out = BondForce{};
    ++detached;
    return 0.0;
  }
  // F on the master = w Σ(σ_n n + σ_t t) with n = −p; the couple conjugate to
  // the relative rotation from −h w Σ ½ξ_k σ_n,k and −h w Σ ½ξ_k σ_t,k
  // (conjugate_couple; at small rotations the first alone).
  out = resultant(e, w * sum_st, -w * sum_sn, -g.h * w * sum_xsn, -g.h * w * sum_xst);
  if (!any_returned && resting_path_) enter_resting(b);
  return elastic;
}

#if defined(__GNUC__) && defined(__x86_64__)
// The update for n_ip = 8 compiled for AVX2, chosen at run time: the
// trial and sum passes are the same SSE2-width operations in VEX form (three
// operands, no register copies), the returns go four points at a time
// (return_points_quad). No FMA in the "avx2" target, so nothing is
// contracted: the same bits as the SSE2 update (measured: history.csv of the
// §5 compression identical, docs/bonds.md).
[[DEM_TARGET_AVX2, gnu::noinline]] double InterfaceBondModel::update_yielding_avx2(std::size_t b, BondForce& out,
                                                                                      double& dissipated,
                                                                                      std::size_t& detached) {
  return yielding_step<8, true>(b, out, dissipated, detached);
}
#endif

#if defined(DEM_LAW_OCT)
namespace {
// Σ of the eight lanes in the order of the two-lane loops of yielding_step:
// lane 0 of the pair sums points 0, 2, 4, 6 and lane 1 points 1, 3, 5, 7,
// each starting from +0.0, then lane 0 + lane 1, then the (absent) odd
// point's +0.0. Chunk i of the register is the pair (2i, 2i + 1).
DEM_ALWAYS_INLINE_AVX512 double pairwise_sum(__m512d v) {
  __m128d acc = _mm_add_pd(_mm_setzero_pd(), _mm512_extractf64x2_pd(v, 0));
  acc = _mm_add_pd(acc, _mm512_extractf64x2_pd(v, 1));
  acc = _mm_add_pd(acc, _mm512_extractf64x2_pd(v, 2));
  acc = _mm_add_pd(acc, _mm512_extractf64x2_pd(v, 3));
  const double odd_point = 0.0;
  return acc[0] + acc[1] + odd_point;
}
} // namespace

// The update of a yielded n_ip = 8 interface with all eight points in one
// AVX-512 register: trial state (Eq. 7) and check (Eq. 12), the return of
// the violating points (return_map_oct; return_map for the lanes it hands
// on) and the sums of the resultant stay in registers — the AVX2 update
// stores the trial state, reads it back for the return and again for the
// sums. Every value is computed by yielding_step<8>'s operations in its
// order (the shares and the plastic work point by point, over the groups
// of four points that have a violating point, as return_points_quad adds
// them), so the bits are the same; test_interface_bond.cpp compares the
// three paths. A brittle law takes the AVX2 update (rare, scalar returns).
[[DEM_TARGET_AVX512, gnu::noinline]] double InterfaceBondModel::update_yielding_avx512(
    std::size_t b, BondForce& out, double& dissipated, std::size_t& detached) {
  if (brittle_[b] != 0) return update_yielding_avx2(b, out, dissipated, detached);
  const EdgeKinematics e = kinematics(b);
  if (state_[b] == kVirgin) {
    fill_point_history(b);
    state_[b] = kYielded;
  }
  VirginState& last = virgin_[b];
  const double dun = e.un - last.un, dut = e.ut - last.ut, ddn = e.dn - last.dn, ddt = e.dt - last.dt;
  last = VirginState{e.un, e.ut, e.dn, e.dt};
  const BondHot& g = hot_[b];
  double* sn = history(b);
  double* st = sn + 8;
  double* ka = st + 8;
  const __m512d x = _mm512_loadu_pd(xi_half_.data());
  const __m512d sn0 = _mm512_loadu_pd(sn), st0 = _mm512_loadu_pd(st), kappa0 = _mm512_loadu_pd(ka);
  const __m512d one = _mm512_set1_pd(1.0), zero = _mm512_setzero_pd();
  // σ^tr = σ + K (δū + ½ξ_k δΔ), Eq. (7); f1, f2 of Eq. (12).
  const __m512d snt = _mm512_add_pd(
      sn0, _mm512_mul_pd(_mm512_set1_pd(g.K_n), _mm512_add_pd(_mm512_set1_pd(dun), _mm512_mul_pd(x, _mm512_set1_pd(ddn)))));
  const __m512d stt = _mm512_add_pd(
      st0, _mm512_mul_pd(_mm512_set1_pd(g.K_t), _mm512_add_pd(_mm512_set1_pd(dut), _mm512_mul_pd(x, _mm512_set1_pd(ddt)))));
  const __m512d tau = _mm512_abs_pd(stt), soft = _mm512_sub_pd(one, kappa0);
  const __m512d f1 = _mm512_sub_pd(_mm512_add_pd(snt, _mm512_mul_pd(tau, _mm512_set1_pd(tan_gamma_))),
                                   _mm512_mul_pd(soft, _mm512_set1_pd(g.sigma_n_max)));
  const __m512d f2 = _mm512_sub_pd(_mm512_add_pd(_mm512_mul_pd(snt, _mm512_set1_pd(tan_phi_)), tau),
                                   _mm512_mul_pd(soft, _mm512_set1_pd(g.sigma_t_max)));
  const unsigned violating =
      simd::Avx512::bits(simd::Avx512::and_not(simd::Avx512::both(simd::Avx512::le(f1, zero), simd::Avx512::le(f2, zero)),
                                           simd::Avx512::all(true))); // NaN violates
  __m512d s_n = snt, s_t = stt;
  double plastic_work = 0.0;
  bool softened = false;
  if (violating != 0) {
    const InterfaceLaw L = hot_law(b);
    OctReturn r = return_map_oct(softening_return(L), sn0, st0, kappa0, snt, stt);
    if (r.fallback != 0) hand_on(L, r, 8, sn0, st0, kappa0, snt, stt);
    s_n = r.sigma_n;
    s_t = r.sigma_t;
    _mm512_storeu_pd(ka, r.kappa);
    KappaShares sh = shares_[b];
    double work = 0.0;
    for (unsigned q = 0; q < 2; ++q) {
      if (((violating >> (4 * q)) & 15u) == 0) continue;
      for (unsigned j = 4 * q; j < 4 * q + 4; ++j) {
        sh.n += r.dk_n[j];
        sh.t += r.dk_t[j];
        work += r.dissipated[j];
      }
    }
    shares_[b] = sh;
    plastic_work += work;
    softened = simd::Avx512::bits(simd::Avx512::both(simd::Avx512::le(one, r.kappa), simd::Avx512::lt(kappa0, one))) != 0;
  }
  _mm512_storeu_pd(sn, s_n);
  _mm512_storeu_pd(st, s_t);
  const double sum_sn = pairwise_sum(s_n), sum_st = pairwise_sum(s_t), sum_xsn = pairwise_sum(_mm512_mul_pd(x, s_n));
  const double w = g.h / 8.0; // tributary length, Eq. (19)
  const double elastic = yielded_energy(w, g.K_n, g.K_t, pairwise_sum(_mm512_mul_pd(s_n, s_n)),
                                        pairwise_sum(_mm512_mul_pd(s_t, s_t)));
  const double dissipated_now = w * plastic_work;
  dissipated_[b] += dissipated_now;
  dissipated += dissipated_now;
  if (softened && std::all_of(ka, ka + 8, [](double kappa) { return kappa >= 1.0; })) {
    // Detachment (Eq. 20), as in yielding_step.
    dissipated_[b] += elastic;
    dissipated += elastic;
    for (std::size_t i = 0; i < 8; ++i) sn[i] = st[i] = 0.0;
    state_[b] = kBroken;
    out = BondForce{};
    ++detached;
    return 0.0;
  }
  const double sum_xst = pairwise_sum(_mm512_mul_pd(x, s_t));
  out = resultant(e, w * sum_st, -w * sum_sn, -g.h * w * sum_xsn, -g.h * w * sum_xst);
  if (violating == 0 && resting_path_) enter_resting(b);
  return elastic;
}
#endif

template <std::size_t N>
[[gnu::noinline]] double InterfaceBondModel::update_yielding(std::size_t b, BondForce& out, double& dissipated,
                                                             std::size_t& detached) {
#if defined(__GNUC__) && defined(__x86_64__)
  if constexpr (N == 8) {
#if defined(DEM_LAW_OCT)
    if (cpu_has_avx512()) return update_yielding_avx512(b, out, dissipated, detached);
#endif
    if (cpu_has_avx2()) return update_yielding_avx2(b, out, dissipated, detached);
  }
#endif
  return yielding_step<N, false>(b, out, dissipated, detached);
}

template double InterfaceBondModel::update_yielding<0>(std::size_t, BondForce&, double&, std::size_t&);
template double InterfaceBondModel::update_yielding<8>(std::size_t, BondForce&, double&, std::size_t&);

} // namespace dem
