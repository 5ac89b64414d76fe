// Gear predictor–corrector (Allen & Tildesley App. E; the scheme of the
// paper, §2, via its ref. [1]).
//
// With scaled derivatives r_k = Δt^k/k!·d^k q/dt^k the predictor is the
// Taylor series (Pascal's triangle): r_k ← Σ_{m≥k} C(m,k)·r_m. The force at
// the predicted state gives the error in the scaled acceleration,
// Δr_2 = Δt²/2·(a_new − a_pred), and the corrector adds r_k ← r_k + c_k·Δr_2.
// In unscaled form, as stored here: d_k ← d_k + c_k·(Δt²/2)·(k!/Δt^k)·Δa.
//
// Coefficients for second-order equations (Allen & Tildesley Table E.1, Gear
// 1966): 4 values 1/6, 5/6, 1, 1/3; 5 values 19/120, 3/4, 1, 1/2, 1/12;
// 6 values 3/16, 251/360, 1, 11/18, 1/6, 1/60. (A&T note 3/20 instead of
// 3/16 for c_0 of the 6-value scheme when forces depend on velocities; the
// position-only value is used, as in the model notes §3.)
#include "libdem/core/compiler.hpp"
#include "libdem/core/cpu_features.hpp"
#include "libdem/solver/integrator.hpp"

#include "libdem/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace dem {

int derivative_count(Scheme s) {
  switch (s) {
  case Scheme::gear4: return 4;
  case Scheme::gear5: return 5;
  case Scheme::gear6: return 6;
  case Scheme::verlet: return 3;
  }
  return 3;
}

std::string scheme_name(Scheme s) { return std::string(name_of(kSchemeNames, s)); }

std::array<double, 6> gear_coefficients(int values) {
  switch (values) {
  case 4: return {1.0 / 6.0, 5.0 / 6.0, 1.0, 1.0 / 3.0, 0.0, 0.0};
  case 5: return {19.0 / 120.0, 3.0 / 4.0, 1.0, 1.0 / 2.0, 1.0 / 12.0, 0.0};
  case 6: return {3.0 / 16.0, 251.0 / 360.0, 1.0, 11.0 / 18.0, 1.0 / 6.0, 1.0 / 60.0};
  default: throw Error(ExitCode::internal, "Gear scheme with " + std::to_string(values) + " values");
  }
}

namespace {

// Above this many dofs the passes are split over the OpenMP threads in static
// blocks (each dof is independent, so the result is bit-identical for any
// thread count); below it the fork costs more than the pass (a 16,500-dof
// pass takes ~45 µs on one core, a fork ~5–50 µs on a loaded machine).
constexpr std::size_t kParallelMinDofs = 65536;

// Both stages are fused into one pass over the dofs, specialised on the
// number of values K so that the K derivatives of a dof stay in registers and
// the loop over dofs vectorises (one read and one write of each array per
// step instead of K(K−1)/2 passes, which matters once the state no longer
// fits in cache: 6 arrays of 3N doubles are 0.8 MB at 5,500 particles). The
// arithmetic is the same sequence of operations as the textbook loops, so
// the results are bit-identical to them.

// Runs kernel(lo, hi) over [0, n) in blocks, in parallel above the threshold.
template <class Kernel>
void over_dofs(std::size_t n, Kernel kernel) {
  constexpr std::size_t block = 8192;
  if (n < kParallelMinDofs) {
    kernel(std::size_t{0}, n);
    return;
  }
  const auto blocks = static_cast<std::ptrdiff_t>((n + block - 1) / block);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t b = 0; b < blocks; ++b) {
    const auto lo = static_cast<std::size_t>(b) * block;
    kernel(lo, std::min(n, lo + block));
  }
}

// The loops below are compiled twice: for the baseline x86-64 target (SSE2,
// two doubles per instruction) and for AVX2 (four), chosen at run time. The
// Gear 6 predictor is arithmetic-bound at SSE2 width (30 multiplications and
// additions per dof; ≈ 50 µs per step for 16.5k dofs on one core), so the
// wider vectors roughly halve it. Only the vector width differs: each lane
// does the same IEEE operations in the same order (no FMA: the "avx2" target
// does not enable it, so GCC cannot contract a·b + c), so the bits are the
// same on either path and on any machine.

template <int K>
DEM_ALWAYS_INLINE void gear_predict_range(const DofArrays& s, const double* f, std::size_t lo, std::size_t hi) {
  // Separate restrict pointers (not an array of them): GCC then vectorises
  // the loop over dofs. Unused derivatives (K < 6) point at d0 and are never
  // touched (the `if constexpr` branches vanish).
  double* __restrict d0 = s.d[0];
  double* __restrict d1 = s.d[1];
  double* __restrict d2 = s.d[2];
  double* __restrict d3 = s.d[3];
  double* __restrict d4 = K > 4 ? s.d[4] : s.d[0];
  double* __restrict d5 = K > 5 ? s.d[5] : s.d[0];
  for (std::size_t i = lo; i < hi; ++i) {
    // d_k ← Σ_{m≥k} d_m·Δt^{m−k}/(m−k)!, each from the old higher derivatives.
    const double q0 = d0[i], q1 = d1[i], q2 = d2[i], q3 = d3[i];
    const double q4 = K > 4 ? d4[i] : 0.0;
    const double q5 = K > 5 ? d5[i] : 0.0;
    double r0 = q0 + f[1] * q1 + f[2] * q2 + f[3] * q3;
    double r1 = q1 + f[1] * q2 + f[2] * q3;
    double r2 = q2 + f[1] * q3;
    double r3 = q3;
    if constexpr (K > 4) {
      r0 += f[4] * q4, r1 += f[3] * q4, r2 += f[2] * q4, r3 += f[1] * q4;
    }
    if constexpr (K > 5) {
      r0 += f[5] * q5, r1 += f[4] * q5, r2 += f[3] * q5, r3 += f[2] * q5;
      d4[i] = q4 + f[1] * q5; // d5 is unchanged
    }
    d0[i] = r0, d1[i] = r1, d2[i] = r2, d3[i] = r3;
  }
}

template <int K>
DEM_ALWAYS_INLINE void gear_correct_range(const DofArrays& s, const double* __restrict accel, const std::array<double, 6>& g,
                        std::size_t lo, std::size_t hi) {
  double* __restrict d0 = s.d[0];
  double* __restrict d1 = s.d[1];
  double* __restrict d2 = s.d[2];
  double* __restrict d3 = s.d[3];
  double* __restrict d4 = K > 4 ? s.d[4] : s.d[0];
  double* __restrict d5 = K > 5 ? s.d[5] : s.d[0];
  const double g0 = g[0], g1 = g[1], g2 = g[2], g3 = g[3], g4 = g[4], g5 = g[5];
  for (std::size_t i = lo; i < hi; ++i) {
    const double da = accel[i] - d2[i];
    d0[i] += g0 * da, d1[i] += g1 * da, d2[i] += g2 * da, d3[i] += g3 * da;
    if constexpr (K > 4) d4[i] += g4 * da;
    if constexpr (K > 5) d5[i] += g5 * da;
  }
}

// The two instruction-set variants of each pass (the always-inline loops
// above are vectorised in the context of these callers).
template <int K>
void gear_predict_sse2(const DofArrays& s, const double* f, std::size_t lo, std::size_t hi) {
  gear_predict_range<K>(s, f, lo, hi);
}
template <int K>
void gear_correct_sse2(const DofArrays& s, const double* accel, const std::array<double, 6>& g, std::size_t lo,
                       std::size_t hi) {
  gear_correct_range<K>(s, accel, g, lo, hi);
}
#if defined(DEM_HAVE_TARGET_ATTRIBUTES)
template <int K>
[[DEM_TARGET_AVX2]] void gear_predict_avx2(const DofArrays& s, const double* f, std::size_t lo, std::size_t hi) {
  gear_predict_range<K>(s, f, lo, hi);
}
template <int K>
[[DEM_TARGET_AVX2]] void gear_correct_avx2(const DofArrays& s, const double* accel, const std::array<double, 6>& g,
                                               std::size_t lo, std::size_t hi) {
  gear_correct_range<K>(s, accel, g, lo, hi);
}
#endif

template <int K>
void gear_predict_fused(const DofArrays& s, double dt) {
  // f[j] = Δt^j / j!, as the product (Δt/1)(Δt/2)…(Δt/j).
  double f[6] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int j = 1; j < K; ++j) f[j] = f[j - 1] * (dt / j);
#if defined(DEM_HAVE_TARGET_ATTRIBUTES)
  if (cpu_has_avx2()) {
    over_dofs(s.dofs, [&](std::size_t lo, std::size_t hi) { gear_predict_avx2<K>(s, f, lo, hi); });
    return;
  }
#endif
  over_dofs(s.dofs, [&](std::size_t lo, std::size_t hi) { gear_predict_sse2<K>(s, f, lo, hi); });
}

template <int K>
void gear_correct_fused(const DofArrays& s, const double* accel, const std::array<double, 6>& g) {
#if defined(DEM_HAVE_TARGET_ATTRIBUTES)
  if (cpu_has_avx2()) {
    over_dofs(s.dofs, [&](std::size_t lo, std::size_t hi) { gear_correct_avx2<K>(s, accel, g, lo, hi); });
    return;
  }
#endif
  over_dofs(s.dofs, [&](std::size_t lo, std::size_t hi) { gear_correct_sse2<K>(s, accel, g, lo, hi); });
}

} // namespace

void gear_predict(const DofArrays& s, int values, double dt) {
  switch (values) {
  case 4: gear_predict_fused<4>(s, dt); return;
  case 5: gear_predict_fused<5>(s, dt); return;
  case 6: gear_predict_fused<6>(s, dt); return;
  default: throw Error(ExitCode::internal, "Gear scheme with " + std::to_string(values) + " values");
  }
}

void gear_correct(const DofArrays& s, int values, const double* accel, double dt) {
  const std::array<double, 6> c = gear_coefficients(values);
  // g_k = c_k·(Δt²/2)·k!/Δt^k multiplies Δa in the unscaled corrector.
  std::array<double, 6> g{};
  for (int k = 0; k < values; ++k) {
    double fact = 1.0;
    for (int q = 2; q <= k; ++q) fact *= q;
    g[static_cast<std::size_t>(k)] = c[static_cast<std::size_t>(k)] * 0.5 * fact * std::pow(dt, 2 - k);
  }
  switch (values) {
  case 4: gear_correct_fused<4>(s, accel, g); return;
  case 5: gear_correct_fused<5>(s, accel, g); return;
  case 6: gear_correct_fused<6>(s, accel, g); return;
  default: throw Error(ExitCode::internal, "Gear scheme with " + std::to_string(values) + " values");
  }
}

} // namespace dem
