#pragma once
// Particle damping for quasi-static runs (issue 20; docs/time-to-solution.md).
//
// Two classical forms, acting on every free degree of freedom k (prescribed
// dofs are driven and take no damping):
//
//   local (Cundall's non-viscous damping, Cundall 1987; YADE, PFC):
//     F_d,k = −α |F_k| sign(v_k),   0 ≤ α < 1,
//     F_k the unbalanced force (interactions, gravity, external forces) on
//     the dof. It vanishes in equilibrium, so it does not resist a steady
//     drift and leaves the quasi-static answer unchanged; it removes the
//     fraction ≈ 2α/(1 + α) of a free oscillation's energy per half cycle
//     whatever its frequency (for a linear oscillator the ratio of
//     successive amplitudes is (1 − α)/(1 + α)).
//   viscous, mass-proportional (Rayleigh's α-term):
//     F_d,k = −c m_k v_k,           c ≥ 0 in 1/s,
//     the damping ratio of a mode of circular frequency ω is c/(2ω): it acts
//     most on the slow global modes and little on the stiff ones. For the
//     explicit integrators it is stable while c·Δt < 1 (Verlet's velocity
//     step with a drag of c: |1 − c Δt| < 1 with margin).
//
// Both are applied to the accelerations after the forces are gathered and
// before the corrector: a_k ← a_k + F_d,k / m_k, with v_k the velocity the
// integrator holds at that moment (velocity Verlet: the half-step velocity,
// so the damping force is first-order accurate in Δt, like the contact
// damping of Eq. 2). The damping forces are kept per dof so that the energy
// ledger can book their work as a column of its own: its rate of
// dissipation is D = −Σ_k F_d,k v_k (≥ 0), integrated by the trapezoid rule
// at the step's end velocities like every other power of the ledger.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dem {

struct DampingSettings {
  double local = 0.0;   // α of the local (non-viscous) damping, [0, 1)
  double viscous = 0.0; // c of the mass-proportional damping, 1/s, ≥ 0
  bool enabled() const { return local > 0.0 || viscous > 0.0; }
};

// Adds the damping accelerations Δa_k = F_d,k / m_k = −α|a_k| sign(v_k) − c v_k
// to `accel` (3N) and stores them in `delta` (3N), times `free` (1 on a free
// dof, 0 on a prescribed one), from the velocities `v`. No mass enters: the
// local force is proportional to the unbalanced force m a, the viscous one
// to m v. Branch-free over the dofs in ascending order (it vectorises).
void apply_damping(const DampingSettings& d, std::size_t dofs, const double* free, const double* v, double* accel,
                   double* delta);

// Rate of dissipation −Σ m_k Δa_k v_k of the damping accelerations `delta`
// at the velocities `v`, with the dof masses `mass` (m, m, I per particle).
double damping_power(std::size_t dofs, const double* mass, const double* delta, const double* v);

} // namespace dem
