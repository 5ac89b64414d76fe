#pragma once
// Adaptive loading rate (issue 20; docs/time-to-solution.md, "Adaptive
// loading"): the prescribed boundary motion runs r times faster than written
// while the specimen is near equilibrium, and back at its written rate when
// it is not, through the load clock (load_clock.hpp).
//
// Measured quantity: the kinetic share q = KE_f / (E_bond + E_contact), the
// fluctuating kinetic energy over the elastic energy stored in the bonds and
// contacts. KE_f is the kinetic energy less that of the mass-weighted best
// affine fit of the particles' velocities, v ≈ v̄ + G·(x − x̄) (x̄ the mass
// centre, G the 2 × 2 least-squares velocity gradient): the steady drift of
// a specimen loaded at a constant rate — its homogeneous deformation and
// rigid motion — is removed, so that what is left is ringing, waves and the
// motion of breaking parts. The least-squares fit is an orthogonal
// projection in the mass-weighted inner product, so KE = KE_affine + KE_f
// exactly and KE_f ≥ 0. A burst of breaking bonds raises q at once.
//
// Law, at every control point (every `interval` steps):
//   r_target = clamp(r · clamp(√(q*/q), 1/c_down, c_up), 1, r_max),
// the square root because q ∝ r² in steady loading (one update would then
// reach q*); c_up = max_change, c_down = max_change² (slowing down is more
// urgent than speeding up). With `slow_on_breakage`, an interval in which a
// bond detached counts as far off target (factor 1/c_down): fracture events
// start before their kinetic energy shows (measured on the §5 compression:
// the first detachments at ε ≈ 1.1e-3, the kinetic share rising only from
// ε ≈ 1.8e-3). r then goes linearly to r_target over the next
// interval, so the boundary velocity is continuous and its acceleration
// bounded (smooth changes). r ≥ 1: the written history is the slowest the
// controller runs, so time.end stays an upper bound of the run.
#include "libdem/solver/solver.hpp"

namespace dem {

struct LoadRateSettings {
  double max_factor = 10.0;       // r_max
  double kinetic_target = 1.0e-3; // q*
  long long interval = 100;       // steps between control points
  double max_change = 1.2;        // c_up per interval
  bool slow_on_breakage = true;   // a detachment in the interval slows down
};

// KE_f above: the kinetic energy (J/m, rotations included) less the
// translational kinetic energy of the best affine velocity field.
double fluctuating_kinetic_energy(const Solver& s);
// q = KE_f / (E_bond + E_contact); +inf while nothing is stored.
double kinetic_share(const Solver& s);

// The rate factor to go to from `rate` given the kinetic share `share`.
// `detached`: bonds detached since the last control point.
double next_load_rate(const LoadRateSettings& c, double rate, double share, double detached = 0.0);

// At a control point: retargets the solver's load clock (activated on the
// first call).
void control_load_rate(const LoadRateSettings& c, Solver& s);

} // namespace dem
