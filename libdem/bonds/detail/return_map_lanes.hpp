#pragma once
// The return mapping of interface_law.hpp for several points of one law at a
// time, one point per SIMD lane: two (SSE2, the x86-64 baseline), four (AVX2)
// and eight (AVX-512), for the returns that dominate before the peak (§5
// compression: ≈ 99 % of them): a softening law (not brittle), κ0 < 1, and κ
// staying ≤ 1 in the step. Written once (return_map_lanes.inc), compiled once
// per width with that width's lane set (detail/simd_lanes.hpp).
//
// Every lane performs return_map's IEEE operations in return_map's order (no
// FMA: -ffp-contract=off), so a lane gives return_map's bits; only the
// control flow differs: all three candidate active sets (Eqs. 10, 11) are
// evaluated, and the one solve_active_set would take is selected by masks,
// without branches. A lane whose return needs anything else (κ0 ≥ 1, κ
// passing 1, no admissible set) is flagged in `fallback` and must be taken by
// return_map; its outputs are then meaningless. An elastic lane returns its
// trial state and exact zeros. Private to the bond model; the tests compare
// every width with return_map and with each other (test_return_pair.cpp).
#include "libdem/bonds/detail/simd_lanes.hpp"
#include "libdem/bonds/interface_law.hpp"

namespace dem {

// The per-law constants of the softening return: the moduli A_ij with
// a = 1/Δu_n^p, b = 1/Δu_t^p (Eq. 15), the corner's determinant, the
// tolerance, and which sets are solvable (A11 > 0, A22 > 0, det > 0), the
// very values return_map derives per point.
struct SofteningReturn {
  detail::Moduli m;
  double det = 0.0, tol = 0.0;
  bool tension_solvable = false, shear_solvable = false, corner_solvable = false;
  double K_n = 0.0, K_t = 0.0, sigma_n_max = 0.0, sigma_t_max = 0.0;
  double tan_gamma = 0.0, tan_phi = 0.0, tan_psi = 0.0;
};
DEM_ALWAYS_INLINE SofteningReturn softening_return(const InterfaceLaw& law) {
  SofteningReturn P;
  P.m = detail::moduli(law, true);
  P.det = P.m.A11 * P.m.A22 - P.m.A12 * P.m.A21;
  P.tol = 1e-13 * (law.sigma_n_max + law.sigma_t_max);
  P.tension_solvable = P.m.A11 > 0.0;
  P.shear_solvable = P.m.A22 > 0.0;
  P.corner_solvable = P.det > 0.0;
  P.K_n = law.K_n;
  P.K_t = law.K_t;
  P.sigma_n_max = law.sigma_n_max;
  P.sigma_t_max = law.sigma_t_max;
  P.tan_gamma = law.tan_gamma;
  P.tan_phi = law.tan_phi;
  P.tan_psi = law.tan_psi;
  return P;
}

// The result of one lane set's return: as PointReturn, per lane.
template <class L>
struct LaneReturn {
  typename L::V sigma_n, sigma_t, kappa, dk_n, dk_t, dissipated;
  unsigned fallback = 0;                       // bit j: lane j needs return_map
  unsigned tension = 0, shear = 0, corner = 0; // bit j: lane j's mode (else elastic)
};

using PairReturn = LaneReturn<simd::Sse2>;
#define DEM_LANES_SET simd::Sse2
#define DEM_LANES_FN DEM_ALWAYS_INLINE
#define DEM_LANES_NAME return_map_pair
#include "libdem/bonds/detail/return_map_lanes.inc"

#if defined(DEM_HAVE_WIDE_LANES)
#define DEM_LAW_QUAD 1 // return_map_quad (AVX2, chosen at run time) is available
#define DEM_LAW_OCT 1  // return_map_oct (AVX-512, chosen at run time) is available
using QuadReturn = LaneReturn<simd::Avx2>;
#define DEM_LANES_SET simd::Avx2
#define DEM_LANES_FN DEM_ALWAYS_INLINE_AVX2
#define DEM_LANES_NAME return_map_quad
#include "libdem/bonds/detail/return_map_lanes.inc"

using OctReturn = LaneReturn<simd::Avx512>;
#define DEM_LANES_SET simd::Avx512
#define DEM_LANES_FN DEM_ALWAYS_INLINE_AVX512
#define DEM_LANES_NAME return_map_oct
#include "libdem/bonds/detail/return_map_lanes.inc"
#endif

} // namespace dem
