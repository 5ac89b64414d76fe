#pragma once
// Constitutive law of one integration point (spring set) of an interface:
// two-surface Mohr–Coulomb softening plasticity, paper §4.2, Eqs. (6)–(17),
// written in stresses (tractions) and relative displacements.
//
//   f1 = σ_n + |σ_t| tan γ − (1 − κ) σ_n^max ≤ 0      tension cut-off  (12)
//   f2 = σ_n tan φ + |σ_t| − (1 − κ) σ_t^max ≤ 0      Mohr–Coulomb     (12)
//   g1 = σ_n − (1 − κ) σ_n^max                        potentials       (13)
//   g2 = σ_n tan ψ + |σ_t| − (1 − κ) σ_t^max
//   κ  = u_n^p,1 / Δu_n^p + u_t^p,2 / Δu_t^p ≤ 1       coupled softening (15)
//   Δu^p = u^max − u* = 2 G_f / σ^max                 from Eq. (17)
//
// The surfaces and potentials are symmetric in σ_t (|σ_t|), the cap is open
// in compression. u_n^p,1 is the normal plastic displacement of surface 1
// only (the paper: dilatancy of shear flow does not soften), u_t^p,2 the
// accumulated plastic slip of surface 2. Everything is linear, so the
// one-step return mapping (Eq. 10 for one surface, Eq. 11 with λ1, λ2 ≥ 0 for
// the corner) is exact: no iteration.
#include "libdem/core/compiler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace dem {

// Parameters of one interface's points. K are traction stiffnesses (Pa/m):
// with the default reading of Eqs. (18)–(19) (notes §1) K = k/h.
struct InterfaceLaw {
  double K_n = 0.0, K_t = 0.0;             // Pa/m
  double sigma_n_max = 0.0;                 // Pa, tensile strength
  double sigma_t_max = 0.0;                 // Pa, cohesion
  double tan_gamma = 0.0, tan_phi = 0.0, tan_psi = 0.0;
  double du_n_plastic = 0.0;                // m, 2 G_f,n / σ_n^max
  double du_t_plastic = 0.0;                // m, 2 G_f,t / σ_t^max
  double inv_du_n_plastic = 0.0, inv_du_t_plastic = 0.0; // 1/m, dκ/dλ1 and dκ/dλ2 (Eq. 15), set by finish()
  // A snapping law (G_f ≤ ½ σ^max u*, accepted only on request) has no
  // stable softening branch: its points soften fully (κ = 1) at first yield.
  bool brittle = false;
  // Derived members from the ones above (call after setting them).
  void finish() {
    inv_du_n_plastic = 1.0 / du_n_plastic;
    inv_du_t_plastic = 1.0 / du_t_plastic;
  }
};

// History of one point.
struct PointState {
  double sigma_n = 0.0, sigma_t = 0.0; // Pa (σ_n > 0 is tension)
  double kappa = 0.0;                  // softening variable, 0 … 1
  double kappa_n = 0.0, kappa_t = 0.0; // shares of κ from surface 1 and 2 (κ = κ_n + κ_t)
  double up_n = 0.0, up_t = 0.0;       // m, plastic relative displacement (Eq. 6)
};

// Which return was taken (for tests and the census).
enum class ReturnMode : std::uint8_t { elastic = 0, tension = 1, shear = 2, corner = 3 };

// Yield functions (12) at the state's stress and κ.
inline double yield_tension(const InterfaceLaw& law, double sigma_n, double sigma_t, double kappa) {
  return sigma_n + std::abs(sigma_t) * law.tan_gamma - (1.0 - kappa) * law.sigma_n_max;
}
inline double yield_shear(const InterfaceLaw& law, double sigma_n, double sigma_t, double kappa) {
  return sigma_n * law.tan_phi + std::abs(sigma_t) - (1.0 - kappa) * law.sigma_t_max;
}

// The corner of the initial surface (f1 = f2 = 0 at κ = 0, σ_t ≥ 0).
struct StressPoint {
  double sigma_n = 0.0, sigma_t = 0.0;
};
StressPoint initial_corner(const InterfaceLaw& law);

// The plastic corrector of one point, given its stress σ0 and softening κ0 at
// the start of the increment and the elastic trial stress σ^tr (Eq. 7). Also
// valid for an elastic trial state (then σ = σ^tr and nothing else moves).
// The bond model calls it only for the points whose trial state violates
// f1 or f2; advance_point() is the whole update of one PointState.
struct PointReturn {
  double sigma_n = 0.0, sigma_t = 0.0; // Pa, after the return
  double kappa = 0.0;                  // after the return
  double dk_n = 0.0, dk_t = 0.0;       // shares of the increment of κ (surface 1, 2)
  double dup_n = 0.0, dup_t = 0.0;     // m, plastic increment (flow rule, Eq. 11)
  double dissipated = 0.0;             // J/m², trapezoidal ∫σ·du^p over the increment
  ReturnMode mode = ReturnMode::elastic;
};

// (return_map is defined at the end of this header.)

// Advances one point by the relative-displacement increment (Δu_n, Δu_t):
// elastic predictor (Eq. 7), then if needed the return mapping. Returns the
// energy per unit interface area (J/m²) dissipated in this increment.
double advance_point(const InterfaceLaw& law, PointState& s, double du_n, double du_t,
                     ReturnMode* mode = nullptr);

// True if the law's softening branch would snap back (G_f ≤ ½ σ^max u*), so
// that the return mapping's denominator (Eq. 10) is not positive.
bool snaps_back(const InterfaceLaw& law);

// ---------------------------------------------------------------- return mapping


namespace detail {

// The linearised return. With σ = σ^tr − λ1 K ∂g1/∂σ − λ2 K ∂g2/∂σ,
// ∂g1/∂σ = (1, 0), ∂g2/∂σ = (tanψ, sign σ_t), and κ = κ0 + a λ1 + b λ2
// (a = 1/Δu_n^p, b = 1/Δu_t^p from Eq. 15), the yield functions after the
// return are exactly
//   f1 = f1^tr − A11 λ1 − A12 λ2,   f2 = f2^tr − A21 λ1 − A22 λ2
// with A_ij = ∂f_i/∂σ · K · ∂g_j/∂σ − ∂f_i/∂κ · ∂κ/∂λ_j. For one surface this
// is Eq. (10): λ = f^tr / A_ii. (Eq. 10 prints "+" between the two terms of
// the denominator; with Eq. (9)'s h = −∂f/∂κ ∂κ/∂u^p ∂g/∂σ the consistent
// denominator is ∂f/∂σ K ∂g/∂σ + h, i.e. the softening term subtracts.)
struct Moduli {
  double a = 0.0, b = 0.0;
  double A11 = 0.0, A12 = 0.0, A21 = 0.0, A22 = 0.0;
};

DEM_ALWAYS_INLINE Moduli moduli(const InterfaceLaw& law, bool softening) {
  Moduli m;
  if (softening) {
    m.a = law.inv_du_n_plastic;
    m.b = law.inv_du_t_plastic;
  }
  m.A11 = law.K_n - law.sigma_n_max * m.a;
  m.A12 = law.K_n * law.tan_psi + law.K_t * law.tan_gamma - law.sigma_n_max * m.b;
  m.A21 = law.K_n * law.tan_phi - law.sigma_t_max * m.a;
  m.A22 = law.K_n * law.tan_phi * law.tan_psi + law.K_t - law.sigma_t_max * m.b;
  return m;
}

struct Multipliers {
  double l1 = 0.0, l2 = 0.0;
  ReturnMode mode = ReturnMode::elastic;
  bool ok = false;
};

// The three candidate active sets of the return (Eq. 10 for one surface,
// Eq. 11 for the corner), each with its admissibility: λ ≥ 0, the other
// surface not violated, |σ_t| not pushed through zero.
DEM_ALWAYS_INLINE Multipliers tension_set(const Moduli& m, double f1, double f2, double tol) {
  Multipliers r{0.0, 0.0, ReturnMode::tension, false};
  if (m.A11 <= 0.0) return r;
  r.l1 = f1 / m.A11;
  r.ok = r.l1 >= 0.0 && f2 - m.A21 * r.l1 <= tol;
  return r;
}
DEM_ALWAYS_INLINE Multipliers shear_set(const InterfaceLaw& law, const Moduli& m, double f1, double f2, double tau,
                                     double tol) {
  Multipliers r{0.0, 0.0, ReturnMode::shear, false};
  if (m.A22 <= 0.0) return r;
  r.l2 = f2 / m.A22;
  r.ok = r.l2 >= 0.0 && f1 - m.A12 * r.l2 <= tol && tau - law.K_t * r.l2 >= -tol;
  return r;
}
DEM_ALWAYS_INLINE Multipliers corner_set(const InterfaceLaw& law, const Moduli& m, double f1, double f2, double tau,
                                      double tol) {
  Multipliers r{0.0, 0.0, ReturnMode::corner, false};
  const double det = m.A11 * m.A22 - m.A12 * m.A21;
  if (det <= 0.0) return r;
  r.l1 = (f1 * m.A22 - m.A12 * f2) / det;
  r.l2 = (m.A11 * f2 - m.A21 * f1) / det;
  r.ok = r.l1 >= 0.0 && r.l2 >= 0.0 && tau - law.K_t * r.l2 >= -tol;
  return r;
}

// Tries the active sets in the order suggested by the trial state and keeps
// the first admissible one. Trying the single surfaces after a predicted
// corner is the paper's a-posteriori check: a corner can be predicted wrongly
// because the final position of the shrinking surfaces is not known in
// advance (e.g. a tensile trial state that ends on the shear surface).
DEM_ALWAYS_INLINE Multipliers solve_active_set(const InterfaceLaw& law, const Moduli& m, double f1, double f2,
                                            double tau, double tol) {
  Multipliers r;
  if (f1 > 0.0 && f2 <= 0.0) {
    if ((r = tension_set(m, f1, f2, tol)).ok || (r = corner_set(law, m, f1, f2, tau, tol)).ok ||
        (r = shear_set(law, m, f1, f2, tau, tol)).ok)
      return r;
  } else if (f2 > 0.0 && f1 <= 0.0) {
    if ((r = shear_set(law, m, f1, f2, tau, tol)).ok || (r = corner_set(law, m, f1, f2, tau, tol)).ok ||
        (r = tension_set(m, f1, f2, tol)).ok)
      return r;
  } else {
    if ((r = corner_set(law, m, f1, f2, tau, tol)).ok || (r = tension_set(m, f1, f2, tol)).ok ||
        (r = shear_set(law, m, f1, f2, tau, tol)).ok)
      return r;
  }
  // No admissible set (only possible for degenerate input such as a snapping
  // law): take the corner with the multipliers clipped at zero.
  r = corner_set(law, m, f1, f2, tau, tol);
  r.l1 = std::max(r.l1, 0.0);
  r.l2 = std::max(r.l2, 0.0);
  r.ok = false;
  return r;
}

} // namespace detail

// Inline: the bond model calls it in its point loop.
DEM_ALWAYS_INLINE PointReturn return_map(const InterfaceLaw& law, double sigma_n0, double sigma_t0, double kappa0,
                                      double sn_tr, double st_tr) {
  PointReturn out;
  const double tau_tr = std::abs(st_tr);
  const double sign_t = st_tr >= 0.0 ? 1.0 : -1.0;
  const double f1 = yield_tension(law, sn_tr, st_tr, kappa0);
  const double f2 = yield_shear(law, sn_tr, st_tr, kappa0);
  out.kappa = kappa0;
  if (f1 <= 0.0 && f2 <= 0.0) {
    out.sigma_n = sn_tr;
    out.sigma_t = st_tr;
    return out;
  }

  const double tol = 1e-13 * (law.sigma_n_max + law.sigma_t_max);
  const bool softening = kappa0 < 1.0;
  detail::Moduli m;
  detail::Multipliers r;
  double dk_n = 0.0, dk_t = 0.0;
  // The common case after the peak (about half of all returns): a softening
  // tension return that stays below κ = 1. It is the first set that
  // solve_active_set tries for f1 > 0 ≥ f2, with the same expressions, so
  // the same bits; only A11 and A21 are needed to decide it.
  if (f1 > 0.0 && f2 <= 0.0 && softening && !law.brittle) {
    m.a = law.inv_du_n_plastic;
    m.b = law.inv_du_t_plastic;
    m.A11 = law.K_n - law.sigma_n_max * m.a;
    m.A21 = law.K_n * law.tan_phi - law.sigma_t_max * m.a;
    if (m.A11 > 0.0) {
      r.l1 = f1 / m.A11;
      dk_n = m.a * r.l1;
      dk_t = m.b * r.l2;
      if (r.l1 >= 0.0 && f2 - m.A21 * r.l1 <= tol && !(kappa0 + dk_n + dk_t > 1.0)) {
        r.mode = ReturnMode::tension;
        goto plastic_corrector;
      }
    }
  }
  m = detail::moduli(law, softening);
  r = detail::solve_active_set(law, m, f1, f2, tau_tr, tol);
  dk_n = m.a * r.l1;
  dk_t = m.b * r.l2;
  if (softening && law.brittle) {
    // Snapping law: no softening branch to follow; split the loss of
    // cohesion in the proportion of the two surfaces' violations.
    const double v1 = std::max(f1, 0.0) / law.sigma_n_max, v2 = std::max(f2, 0.0) / law.sigma_t_max;
    dk_n = v1 / (v1 + v2);
    dk_t = 1.0 - dk_n;
    dk_n *= 1.0 - kappa0;
    dk_t *= 1.0 - kappa0;
    m = detail::moduli(law, false);
    r = detail::solve_active_set(law, m, yield_tension(law, sn_tr, st_tr, 1.0), yield_shear(law, sn_tr, st_tr, 1.0),
                         tau_tr, tol);
  } else if (softening && kappa0 + dk_n + dk_t > 1.0) {
    // The surfaces would shrink past the residual (cohesionless) state within
    // this increment: return to the κ = 1 surfaces, which no longer soften,
    // and split the remaining 1 − κ0 in the proportion of the softening return.
    const double share = (1.0 - kappa0) / (dk_n + dk_t);
    dk_n *= share;
    dk_t = (1.0 - kappa0) - dk_n;
    m = detail::moduli(law, false);
    r = detail::solve_active_set(law, m, yield_tension(law, sn_tr, st_tr, 1.0), yield_shear(law, sn_tr, st_tr, 1.0),
                         tau_tr, tol);
  }

plastic_corrector:
  // Plastic corrector with the flow rule (11).
  out.dup_n = r.l1 + law.tan_psi * r.l2;
  out.dup_t = sign_t * r.l2;
  out.sigma_n = sn_tr - law.K_n * out.dup_n;
  out.sigma_t = sign_t * std::max(tau_tr - law.K_t * r.l2, 0.0);
  // Plastic work ∫σ·du^p over the increment by the trapezoidal rule between
  // the stress at the start and at the end of the increment (exact while the
  // point stays on one linear branch; first-order error in the one increment
  // where yielding starts).
  out.dissipated = 0.5 * ((sigma_n0 + out.sigma_n) * out.dup_n + (sigma_t0 + out.sigma_t) * out.dup_t);
  out.dk_n = dk_n;
  out.dk_t = dk_t;
  out.kappa = softening ? std::min(kappa0 + dk_n + dk_t, 1.0) : 1.0;
  if (out.kappa >= 1.0) out.kappa = 1.0;
  out.mode = r.mode;
  return out;
}

} // namespace dem
