#pragma once
// The return mapping of interface_law.hpp for several points of one law at a
// time, in SIMD lanes: two (SSE2, the x86-64 baseline), four (AVX2) and eight
// (AVX-512). Private to the bond model (libdem/bonds/); the tests compare
// every width with the scalar return_map.
#include "libdem/bonds/interface_law.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define DEM_LAW_QUAD 1 // return_map_quad (AVX, chosen at run time) is available
#endif

namespace dem {

// ---------------------------------------------------------------- two points at a time
//
// return_map for two points of one law in the two lanes of an SSE2 register
// (the GCC/Clang vector extension), for the returns that dominate before the
// peak (§5 compression: ≈ 99 % of them): a softening law (not brittle),
// κ0 < 1, and κ staying ≤ 1 in the step. Every lane performs return_map's
// IEEE operations in return_map's order (no FMA on the x86-64 baseline), so
// a lane gives return_map's bits; only the control flow differs: all three
// candidate active sets (Eqs. 10, 11) are evaluated, and the one
// solve_active_set would take is selected by masks, without branches. A
// lane whose return needs anything else (κ0 ≥ 1, κ passing 1, no admissible
// set) is flagged in `fallback` and must be taken by return_map; its
// outputs are then meaningless. An elastic lane returns its trial state.

namespace detail {
typedef double Lanes2 __attribute__((vector_size(16))); // two doubles (the type of __m128d)

// Lane masks (all bits of a lane set or clear) and their operations. With
// SSE2 they stay in the vector unit (cmppd, andpd, andnpd, orpd; GCC lowers
// the generic vector ?: and & of compare results through scalar registers,
// measured in perf annotate); the generic form is the fallback elsewhere.
#if defined(__SSE2__)
using Mask2 = __m128d;
DEM_LAW_INLINE Mask2 lanes_le(Lanes2 a, Lanes2 b) { return _mm_cmple_pd(a, b); }
DEM_LAW_INLINE Mask2 lanes_lt(Lanes2 a, Lanes2 b) { return _mm_cmplt_pd(a, b); }
DEM_LAW_INLINE Mask2 mask_and(Mask2 a, Mask2 b) { return _mm_and_pd(a, b); }
DEM_LAW_INLINE Mask2 mask_or(Mask2 a, Mask2 b) { return _mm_or_pd(a, b); }
DEM_LAW_INLINE Mask2 mask_andnot(Mask2 a, Mask2 b) { return _mm_andnot_pd(a, b); } // ~a & b
DEM_LAW_INLINE Mask2 mask_all(bool on) { return _mm_castsi128_pd(_mm_set1_epi64x(on ? -1 : 0)); }
DEM_LAW_INLINE Lanes2 blend(Mask2 m, Lanes2 a, Lanes2 b) { // m ? a : b per lane
  return _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b));
}
DEM_LAW_INLINE unsigned mask_bits(Mask2 m) { return static_cast<unsigned>(_mm_movemask_pd(m)); }
DEM_LAW_INLINE Lanes2 abs2(Lanes2 a) { return _mm_andnot_pd(_mm_set1_pd(-0.0), a); } // std::abs, also of −0.0
#else
using Mask2 = decltype(Lanes2{} < Lanes2{});
DEM_LAW_INLINE Mask2 lanes_le(Lanes2 a, Lanes2 b) { return a <= b; }
DEM_LAW_INLINE Mask2 lanes_lt(Lanes2 a, Lanes2 b) { return a < b; }
DEM_LAW_INLINE Mask2 mask_and(Mask2 a, Mask2 b) { return a & b; }
DEM_LAW_INLINE Mask2 mask_or(Mask2 a, Mask2 b) { return a | b; }
DEM_LAW_INLINE Mask2 mask_andnot(Mask2 a, Mask2 b) { return ~a & b; }
DEM_LAW_INLINE Mask2 mask_all(bool on) { return Mask2{on ? -1 : 0, on ? -1 : 0}; }
DEM_LAW_INLINE Lanes2 blend(Mask2 m, Lanes2 a, Lanes2 b) { return m ? a : b; }
DEM_LAW_INLINE unsigned mask_bits(Mask2 m) { return static_cast<unsigned>((m[0] & 1) | (m[1] & 2)); }
DEM_LAW_INLINE Lanes2 abs2(Lanes2 a) { return Lanes2{std::abs(a[0]), std::abs(a[1])}; }
#endif
} // namespace detail

// The per-law constants of the softening return: the moduli A_ij with
// a = 1/Δu_n^p, b = 1/Δu_t^p (Eq. 15), the corner's determinant, the
// tolerance, and which sets are solvable (A11 > 0, A22 > 0, det > 0), the
// very values return_map derives per point.
struct SofteningReturn {
  detail::Moduli m;
  double det = 0.0, tol = 0.0;
  detail::Mask2 tension_solvable{}, shear_solvable{}, corner_solvable{};
  double K_n = 0.0, K_t = 0.0, sigma_n_max = 0.0, sigma_t_max = 0.0;
  double tan_gamma = 0.0, tan_phi = 0.0, tan_psi = 0.0;
};
DEM_LAW_INLINE SofteningReturn softening_return(const InterfaceLaw& law) {
  SofteningReturn P;
  P.m = detail::moduli(law, true);
  P.det = P.m.A11 * P.m.A22 - P.m.A12 * P.m.A21;
  P.tol = 1e-13 * (law.sigma_n_max + law.sigma_t_max);
  P.tension_solvable = detail::mask_all(P.m.A11 > 0.0);
  P.shear_solvable = detail::mask_all(P.m.A22 > 0.0);
  P.corner_solvable = detail::mask_all(P.det > 0.0);
  P.K_n = law.K_n;
  P.K_t = law.K_t;
  P.sigma_n_max = law.sigma_n_max;
  P.sigma_t_max = law.sigma_t_max;
  P.tan_gamma = law.tan_gamma;
  P.tan_phi = law.tan_phi;
  P.tan_psi = law.tan_psi;
  return P;
}

struct PairReturn {
  detail::Lanes2 sigma_n, sigma_t, kappa, dk_n, dk_t, dissipated; // as PointReturn, per lane
  unsigned fallback = 0;                                         // bit j: lane j needs return_map
  unsigned tension = 0, shear = 0, corner = 0;                   // bit j: lane j's mode (else elastic)
};

DEM_LAW_INLINE PairReturn return_map_pair(const SofteningReturn& P, detail::Lanes2 sigma_n0, detail::Lanes2 sigma_t0,
                                          detail::Lanes2 kappa0, detail::Lanes2 sn_tr, detail::Lanes2 st_tr) {
  using namespace detail;
  const Lanes2 zero = {0.0, 0.0}, one = {1.0, 1.0}, tol = {P.tol, P.tol}, minus_tol = {-P.tol, -P.tol};
  const Moduli& m = P.m;
  const Lanes2 tau = abs2(st_tr);
  const Lanes2 sign_t = blend(lanes_le(zero, st_tr), one, -one); // st ≥ 0 ? 1 : −1
  // Eq. (12), as yield_tension and yield_shear.
  const Lanes2 f1 = sn_tr + tau * P.tan_gamma - (one - kappa0) * P.sigma_n_max;
  const Lanes2 f2 = sn_tr * P.tan_phi + tau - (one - kappa0) * P.sigma_t_max;
  const Mask2 f1_le = lanes_le(f1, zero), f2_le = lanes_le(f2, zero);
  const Mask2 f1_gt = lanes_lt(zero, f1), f2_gt = lanes_lt(zero, f2);
  const Mask2 elastic = mask_and(f1_le, f2_le);
  const Mask2 tension_trial = mask_and(f1_gt, f2_le), shear_trial = mask_and(f2_gt, f1_le);
  // The three candidate sets, with the admissibility of tension_set,
  // shear_set and corner_set.
  const Lanes2 l1_t = f1 / m.A11;
  const Mask2 ok_t = mask_and(P.tension_solvable, mask_and(lanes_le(zero, l1_t), lanes_le(f2 - m.A21 * l1_t, tol)));
  const Lanes2 l2_s = f2 / m.A22;
  const Mask2 ok_s = mask_and(mask_and(P.shear_solvable, lanes_le(zero, l2_s)),
                              mask_and(lanes_le(f1 - m.A12 * l2_s, tol), lanes_le(minus_tol, tau - P.K_t * l2_s)));
  const Lanes2 l1_c = (f1 * m.A22 - m.A12 * f2) / P.det;
  const Lanes2 l2_c = (m.A11 * f2 - m.A21 * f1) / P.det;
  const Mask2 ok_c = mask_and(mask_and(P.corner_solvable, lanes_le(zero, l1_c)),
                              mask_and(lanes_le(zero, l2_c), lanes_le(minus_tol, tau - P.K_t * l2_c)));
  // solve_active_set's order: tension, corner, shear for a tensile trial
  // state; shear, corner, tension for a shear one; else corner, tension, shear.
  //   pick_t = ok_t ∧ (tensile ∨ ¬ok_c ∧ (¬shear ∨ ¬ok_s)),  pick_s = ok_s ∧ (shear ∨ ¬ok_c ∧ ¬ok_t),
  //   pick_c = ok_c ∧ ¬pick_t ∧ ¬pick_s.
  const Mask2 pick_t = mask_and(ok_t, mask_or(tension_trial, mask_andnot(ok_c, mask_andnot(mask_and(shear_trial, ok_s),
                                                                                           mask_all(true)))));
  const Mask2 pick_s = mask_and(ok_s, mask_or(shear_trial, mask_andnot(mask_or(ok_c, ok_t), mask_all(true))));
  const Mask2 pick_c = mask_andnot(mask_or(pick_t, pick_s), ok_c);
  const Lanes2 l1 = blend(pick_t, l1_t, blend(pick_c, l1_c, zero)); // 0 for shear
  const Lanes2 l2 = blend(pick_s, l2_s, blend(pick_c, l2_c, zero)); // 0 for tension
  const Lanes2 dk_n = m.a * l1, dk_t = m.b * l2;
  const Lanes2 kappa = kappa0 + dk_n + dk_t;
  // Handed on: κ0 ≥ 1 (or NaN), no admissible set, κ passing 1.
  const Mask2 decided = mask_and(mask_or(mask_or(pick_t, pick_s), pick_c),
                                 mask_and(lanes_lt(kappa0, one), lanes_le(kappa, one)));
  const Mask2 fallback = mask_andnot(mask_or(elastic, decided), mask_all(true));
  // Plastic corrector with the flow rule (11), as return_map.
  const Lanes2 dup_n = l1 + P.tan_psi * l2;
  const Lanes2 dup_t = sign_t * l2;
  const Lanes2 sigma_n = sn_tr - P.K_n * dup_n;
  const Lanes2 tau_end = tau - P.K_t * l2;
  const Lanes2 sigma_t = sign_t * blend(lanes_lt(tau_end, zero), zero, tau_end); // std::max(·, 0)
  const Lanes2 dissipated = 0.5 * ((sigma_n0 + sigma_n) * dup_n + (sigma_t0 + sigma_t) * dup_t);
  PairReturn out;
  out.sigma_n = blend(elastic, sn_tr, sigma_n);
  out.sigma_t = blend(elastic, st_tr, sigma_t);
  out.kappa = blend(elastic, kappa0, kappa); // κ ≤ 1 in the lanes not handed on: min(κ, 1) = κ
  out.dk_n = blend(elastic, zero, dk_n);
  out.dk_t = blend(elastic, zero, dk_t);
  out.dissipated = blend(elastic, zero, dissipated);
  out.fallback = mask_bits(fallback);
  const Mask2 plastic = mask_andnot(elastic, decided);
  out.tension = mask_bits(mask_and(plastic, pick_t));
  out.shear = mask_bits(mask_and(plastic, pick_s));
  out.corner = mask_bits(mask_and(plastic, pick_c));
  return out;
}

#if defined(DEM_LAW_QUAD)
// The same return for four points in one AVX register, for a caller
// compiled for AVX2 (the bond model's update for n_ip = 8 on a CPU that has
// it). Line by line the operations of return_map_pair, so the same bits
// (the ordered, quiet compares give C's comparisons; no FMA).
struct QuadReturn {
  __m256d sigma_n, sigma_t, kappa, dk_n, dk_t, dissipated;
  unsigned fallback = 0; // bit j: lane j needs return_map
};

namespace detail {
#define DEM_QUAD_INLINE [[gnu::target("avx2"), gnu::always_inline]] inline
DEM_QUAD_INLINE __m256d le(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
DEM_QUAD_INLINE __m256d lt(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
DEM_QUAD_INLINE __m256d all(bool on) { return _mm256_castsi256_pd(_mm256_set1_epi64x(on ? -1 : 0)); }
DEM_QUAD_INLINE __m256d blend(__m256d m, __m256d a, __m256d b) { return _mm256_blendv_pd(b, a, m); } // m ? a : b
DEM_QUAD_INLINE __m256d bc(double x) { return _mm256_set1_pd(x); }
} // namespace detail

[[gnu::target("avx2"), gnu::always_inline]] inline QuadReturn return_map_quad(const SofteningReturn& P, __m256d sigma_n0,
                                                                               __m256d sigma_t0, __m256d kappa0,
                                                                               __m256d sn_tr, __m256d st_tr) {
  using detail::all, detail::bc, detail::blend, detail::le, detail::lt;
  const __m256d zero = _mm256_setzero_pd(), one = bc(1.0), tol = bc(P.tol), minus_tol = bc(-P.tol);
  const __m256d ones = all(true);
  const detail::Moduli& m = P.m;
  const __m256d tau = _mm256_andnot_pd(bc(-0.0), st_tr);
  const __m256d sign_t = blend(le(zero, st_tr), one, bc(-1.0));
  const __m256d soft = _mm256_sub_pd(one, kappa0);
  const __m256d f1 = _mm256_sub_pd(_mm256_add_pd(sn_tr, _mm256_mul_pd(tau, bc(P.tan_gamma))),
                                   _mm256_mul_pd(soft, bc(P.sigma_n_max)));
  const __m256d f2 = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(sn_tr, bc(P.tan_phi)), tau),
                                   _mm256_mul_pd(soft, bc(P.sigma_t_max)));
  const __m256d f1_le = le(f1, zero), f2_le = le(f2, zero), f1_gt = lt(zero, f1), f2_gt = lt(zero, f2);
  const __m256d elastic = _mm256_and_pd(f1_le, f2_le);
  const __m256d tension_trial = _mm256_and_pd(f1_gt, f2_le), shear_trial = _mm256_and_pd(f2_gt, f1_le);
  const __m256d A11 = bc(m.A11), A12 = bc(m.A12), A21 = bc(m.A21), A22 = bc(m.A22), det = bc(P.det), Kt = bc(P.K_t);
  const __m256d l1_t = _mm256_div_pd(f1, A11);
  const __m256d ok_t = _mm256_and_pd(all(m.A11 > 0.0), _mm256_and_pd(le(zero, l1_t), le(_mm256_sub_pd(f2, _mm256_mul_pd(A21, l1_t)), tol)));
  const __m256d l2_s = _mm256_div_pd(f2, A22);
  const __m256d ok_s = _mm256_and_pd(_mm256_and_pd(all(m.A22 > 0.0), le(zero, l2_s)),
                                     _mm256_and_pd(le(_mm256_sub_pd(f1, _mm256_mul_pd(A12, l2_s)), tol),
                                                   le(minus_tol, _mm256_sub_pd(tau, _mm256_mul_pd(Kt, l2_s)))));
  const __m256d l1_c = _mm256_div_pd(_mm256_sub_pd(_mm256_mul_pd(f1, A22), _mm256_mul_pd(A12, f2)), det);
  const __m256d l2_c = _mm256_div_pd(_mm256_sub_pd(_mm256_mul_pd(A11, f2), _mm256_mul_pd(A21, f1)), det);
  const __m256d ok_c = _mm256_and_pd(_mm256_and_pd(all(P.det > 0.0), le(zero, l1_c)),
                                     _mm256_and_pd(le(zero, l2_c), le(minus_tol, _mm256_sub_pd(tau, _mm256_mul_pd(Kt, l2_c)))));
  const __m256d pick_t = _mm256_and_pd(
      ok_t, _mm256_or_pd(tension_trial, _mm256_andnot_pd(ok_c, _mm256_andnot_pd(_mm256_and_pd(shear_trial, ok_s), ones))));
  const __m256d pick_s = _mm256_and_pd(ok_s, _mm256_or_pd(shear_trial, _mm256_andnot_pd(_mm256_or_pd(ok_c, ok_t), ones)));
  const __m256d pick_c = _mm256_andnot_pd(_mm256_or_pd(pick_t, pick_s), ok_c);
  const __m256d l1 = blend(pick_t, l1_t, _mm256_and_pd(pick_c, l1_c));
  const __m256d l2 = blend(pick_s, l2_s, _mm256_and_pd(pick_c, l2_c));
  const __m256d dk_n = _mm256_mul_pd(bc(m.a), l1), dk_t = _mm256_mul_pd(bc(m.b), l2);
  const __m256d kappa = _mm256_add_pd(_mm256_add_pd(kappa0, dk_n), dk_t);
  const __m256d decided = _mm256_and_pd(_mm256_or_pd(_mm256_or_pd(pick_t, pick_s), pick_c),
                                        _mm256_and_pd(lt(kappa0, one), le(kappa, one)));
  const __m256d fallback = _mm256_andnot_pd(_mm256_or_pd(elastic, decided), ones);
  const __m256d dup_n = _mm256_add_pd(l1, _mm256_mul_pd(bc(P.tan_psi), l2));
  const __m256d dup_t = _mm256_mul_pd(sign_t, l2);
  const __m256d sigma_n = _mm256_sub_pd(sn_tr, _mm256_mul_pd(bc(P.K_n), dup_n));
  const __m256d tau_end = _mm256_sub_pd(tau, _mm256_mul_pd(Kt, l2));
  const __m256d sigma_t = _mm256_mul_pd(sign_t, blend(lt(tau_end, zero), zero, tau_end));
  const __m256d dissipated =
      _mm256_mul_pd(bc(0.5), _mm256_add_pd(_mm256_mul_pd(_mm256_add_pd(sigma_n0, sigma_n), dup_n),
                                           _mm256_mul_pd(_mm256_add_pd(sigma_t0, sigma_t), dup_t)));
  QuadReturn out;
  out.sigma_n = blend(elastic, sn_tr, sigma_n);
  out.sigma_t = blend(elastic, st_tr, sigma_t);
  out.kappa = blend(elastic, kappa0, kappa);
  out.dk_n = _mm256_andnot_pd(elastic, dk_n);
  out.dk_t = _mm256_andnot_pd(elastic, dk_t);
  out.dissipated = _mm256_andnot_pd(elastic, dissipated);
  out.fallback = static_cast<unsigned>(_mm256_movemask_pd(fallback));
  return out;
}

// The same return for eight points in one AVX-512 register (all points of an
// n_ip = 8 interface), for a caller compiled for "avx512f,avx512dq". Again
// return_map_pair's operations line by line; the lane masks live in mask
// registers, `blend` becomes a masked move and an and-with-mask a zeroing
// move (+0.0 where the mask is clear, as _mm256_and_pd gives). No FMA: the
// project compiles with -ffp-contract=off, so a·b + c stays two roundings.
#define DEM_LAW_OCT 1
struct OctReturn {
  __m512d sigma_n, sigma_t, kappa, dk_n, dk_t, dissipated;
  unsigned fallback = 0; // bit j: lane j needs return_map
};

#define DEM_OCT_INLINE [[gnu::target("avx512f,avx512dq"), gnu::always_inline]] inline
namespace detail {
DEM_OCT_INLINE __mmask8 le(__m512d a, __m512d b) { return _mm512_cmp_pd_mask(a, b, _CMP_LE_OQ); }
DEM_OCT_INLINE __mmask8 lt(__m512d a, __m512d b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
DEM_OCT_INLINE __m512d bc8(double x) { return _mm512_set1_pd(x); }
DEM_OCT_INLINE __mmask8 all8(bool on) { return on ? __mmask8{0xFF} : __mmask8{0}; }
DEM_OCT_INLINE __mmask8 not8(__mmask8 m) { return static_cast<__mmask8>(~m); }
} // namespace detail

DEM_OCT_INLINE OctReturn return_map_oct(const SofteningReturn& P, __m512d sigma_n0, __m512d sigma_t0, __m512d kappa0,
                                        __m512d sn_tr, __m512d st_tr) {
  using detail::le, detail::lt, detail::not8, detail::bc8, detail::all8;
  const __m512d zero = _mm512_setzero_pd(), one = bc8(1.0), tol = bc8(P.tol), minus_tol = bc8(-P.tol);
  const detail::Moduli& m = P.m;
  const __m512d tau = _mm512_abs_pd(st_tr);
  const __m512d sign_t = _mm512_mask_blend_pd(le(zero, st_tr), bc8(-1.0), one); // st ≥ 0 ? 1 : −1
  const __m512d soft = _mm512_sub_pd(one, kappa0);
  const __m512d f1 = _mm512_sub_pd(_mm512_add_pd(sn_tr, _mm512_mul_pd(tau, bc8(P.tan_gamma))),
                                   _mm512_mul_pd(soft, bc8(P.sigma_n_max)));
  const __m512d f2 = _mm512_sub_pd(_mm512_add_pd(_mm512_mul_pd(sn_tr, bc8(P.tan_phi)), tau),
                                   _mm512_mul_pd(soft, bc8(P.sigma_t_max)));
  const __mmask8 f1_le = le(f1, zero), f2_le = le(f2, zero), f1_gt = lt(zero, f1), f2_gt = lt(zero, f2);
  const __mmask8 elastic = f1_le & f2_le;
  const __mmask8 tension_trial = f1_gt & f2_le, shear_trial = f2_gt & f1_le;
  const __m512d A11 = bc8(m.A11), A12 = bc8(m.A12), A21 = bc8(m.A21), A22 = bc8(m.A22), det = bc8(P.det), Kt = bc8(P.K_t);
  const __m512d l1_t = _mm512_div_pd(f1, A11);
  const __mmask8 ok_t = all8(m.A11 > 0.0) & le(zero, l1_t) & le(_mm512_sub_pd(f2, _mm512_mul_pd(A21, l1_t)), tol);
  const __m512d l2_s = _mm512_div_pd(f2, A22);
  const __mmask8 ok_s = all8(m.A22 > 0.0) & le(zero, l2_s) & le(_mm512_sub_pd(f1, _mm512_mul_pd(A12, l2_s)), tol) &
                        le(minus_tol, _mm512_sub_pd(tau, _mm512_mul_pd(Kt, l2_s)));
  const __m512d l1_c = _mm512_div_pd(_mm512_sub_pd(_mm512_mul_pd(f1, A22), _mm512_mul_pd(A12, f2)), det);
  const __m512d l2_c = _mm512_div_pd(_mm512_sub_pd(_mm512_mul_pd(A11, f2), _mm512_mul_pd(A21, f1)), det);
  const __mmask8 ok_c = all8(P.det > 0.0) & le(zero, l1_c) & le(zero, l2_c) &
                        le(minus_tol, _mm512_sub_pd(tau, _mm512_mul_pd(Kt, l2_c)));
  const __mmask8 pick_t = ok_t & (tension_trial | (not8(ok_c) & not8(shear_trial & ok_s)));
  const __mmask8 pick_s = ok_s & (shear_trial | not8(ok_c | ok_t));
  const __mmask8 pick_c = not8(pick_t | pick_s) & ok_c;
  const __m512d l1 = _mm512_mask_blend_pd(pick_t, _mm512_maskz_mov_pd(pick_c, l1_c), l1_t);
  const __m512d l2 = _mm512_mask_blend_pd(pick_s, _mm512_maskz_mov_pd(pick_c, l2_c), l2_s);
  const __m512d dk_n = _mm512_mul_pd(bc8(m.a), l1), dk_t = _mm512_mul_pd(bc8(m.b), l2);
  const __m512d kappa = _mm512_add_pd(_mm512_add_pd(kappa0, dk_n), dk_t);
  const __mmask8 decided = (pick_t | pick_s | pick_c) & lt(kappa0, one) & le(kappa, one);
  const __mmask8 fallback = not8(elastic | decided);
  const __m512d dup_n = _mm512_add_pd(l1, _mm512_mul_pd(bc8(P.tan_psi), l2));
  const __m512d dup_t = _mm512_mul_pd(sign_t, l2);
  const __m512d sigma_n = _mm512_sub_pd(sn_tr, _mm512_mul_pd(bc8(P.K_n), dup_n));
  const __m512d tau_end = _mm512_sub_pd(tau, _mm512_mul_pd(Kt, l2));
  const __m512d sigma_t = _mm512_mul_pd(sign_t, _mm512_mask_blend_pd(lt(tau_end, zero), tau_end, zero));
  const __m512d dissipated =
      _mm512_mul_pd(bc8(0.5), _mm512_add_pd(_mm512_mul_pd(_mm512_add_pd(sigma_n0, sigma_n), dup_n),
                                           _mm512_mul_pd(_mm512_add_pd(sigma_t0, sigma_t), dup_t)));
  const __mmask8 plastic = not8(elastic);
  OctReturn out;
  out.sigma_n = _mm512_mask_blend_pd(elastic, sigma_n, sn_tr);
  out.sigma_t = _mm512_mask_blend_pd(elastic, sigma_t, st_tr);
  out.kappa = _mm512_mask_blend_pd(elastic, kappa, kappa0);
  out.dk_n = _mm512_maskz_mov_pd(plastic, dk_n);
  out.dk_t = _mm512_maskz_mov_pd(plastic, dk_t);
  out.dissipated = _mm512_maskz_mov_pd(plastic, dissipated);
  out.fallback = fallback;
  return out;
}
#endif

} // namespace dem
