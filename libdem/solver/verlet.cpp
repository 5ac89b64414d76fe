// Velocity Verlet (Swope et al. 1982), kick–drift–kick form:
//   predict: q ← q + Δt·v + Δt²/2·a,   v ← v + Δt/2·a   (half kick)
//   correct: v ← v + Δt/2·a_new,        a ← a_new
// Symplectic and time-reversible; on a linear oscillator stable up to
// ω·Δt = 2 with bounded energy error. Velocity-dependent forces (damping)
// see the half-step velocity, which makes them first-order accurate only.
#include "libdem/core/compiler.hpp"
#include "libdem/core/cpu_features.hpp"
#include "libdem/solver/integrator.hpp"

#include <algorithm>

namespace dem {
namespace {
// As in gear.cpp: static blocks over independent dofs (bit-identical for any
// thread count), only where the pass is worth a fork.
constexpr std::size_t kParallelMinDofs = 65536;

// As in gear.cpp, each pass is compiled for baseline x86-64 (SSE2) and for
// AVX2, chosen at run time: same IEEE operations per lane in the same order
// (no FMA in the "avx2" target, so nothing is contracted), same bits.

struct PredictPass {
  double* __restrict q;
  double* __restrict v;
  const double* __restrict a;
  double dt, h, h2;
  DEM_ALWAYS_INLINE void run(std::size_t lo, std::size_t hi) const {
    double* __restrict qq = q;
    double* __restrict vv = v;
    const double* __restrict aa = a;
    for (std::size_t i = lo; i < hi; ++i) {
      qq[i] += dt * vv[i] + h2 * aa[i];
      vv[i] += h * aa[i];
    }
  }
};

struct CorrectPass {
  double* __restrict v;
  double* __restrict a;
  const double* __restrict accel;
  double h;
  DEM_ALWAYS_INLINE void run(std::size_t lo, std::size_t hi) const {
    double* __restrict vv = v;
    double* __restrict aa = a;
    const double* __restrict an = accel;
    for (std::size_t i = lo; i < hi; ++i) {
      vv[i] += h * an[i];
      aa[i] = an[i];
    }
  }
};

template <class Pass>
void run_sse2(const Pass& p, std::size_t lo, std::size_t hi) {
  p.run(lo, hi);
}
#if defined(DEM_HAVE_TARGET_ATTRIBUTES)
template <class Pass>
[[DEM_TARGET_AVX2]] void run_avx2(const Pass& p, std::size_t lo, std::size_t hi) {
  p.run(lo, hi);
}
#endif

// Runs the pass over [0, n): serially below the threshold, else in static
// blocks over the OpenMP threads.
template <class Pass>
void over_dofs(const Pass& p, std::size_t n) {
#if defined(DEM_HAVE_TARGET_ATTRIBUTES)
  const bool wide = cpu_has_avx2();
#else
  const bool wide = false;
#endif
  const auto range = [&](std::size_t lo, std::size_t hi) {
#if defined(DEM_HAVE_TARGET_ATTRIBUTES)
    if (wide) return run_avx2(p, lo, hi);
#endif
    run_sse2(p, lo, hi);
  };
  (void)wide;
  if (n < kParallelMinDofs) {
    range(0, n);
    return;
  }
  constexpr std::size_t block = 8192;
  const auto blocks = static_cast<std::ptrdiff_t>((n + block - 1) / block);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t b = 0; b < blocks; ++b) {
    const auto lo = static_cast<std::size_t>(b) * block;
    range(lo, std::min(n, lo + block));
  }
}
} // namespace

void verlet_predict(const DofArrays& s, double dt) {
  over_dofs(PredictPass{s.d[0], s.d[1], s.d[2], dt, 0.5 * dt, 0.5 * dt * dt}, s.dofs);
}

void verlet_correct(const DofArrays& s, const double* accel, double dt) {
  over_dofs(CorrectPass{s.d[1], s.d[2], accel, 0.5 * dt}, s.dofs);
}

} // namespace dem
