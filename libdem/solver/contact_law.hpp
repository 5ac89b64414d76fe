#pragma once
// The contact force law of the standard DEM, paper Eq. (2)–(3):
//   f_n = E_p·A_p/d_c − m_eff·γ_n·v_rel,n             (along n, on particle j)
//   f_t = −min(m_eff·γ_t·|v_rel,t|, μ·|f_n|)·sign(v_rel,t)
// with 1/d_c = 1/d_i + 1/d_j, m_eff = m_i·m_j/(m_i+m_j), v_rel = v_j − v_i.
// The paper leaves the angular velocities out of v_rel (§2); the option
// `rotation_in_relative_velocity` puts ω×r at the contact point back in.
// The paper names the Cundall–Strack tangential spring as the alternative
// that can hold a heap at rest: ξ += v_rel,t·Δt, f_t = −k_s·ξ − m_eff·γ_t·v_rel,t,
// capped at μ·|f_n| by resetting ξ so that k_s·|ξ| = μ·|f_n| (sliding).
#include "libdem/geometry/vec2.hpp"
#include "libdem/solver/contact_geometry.hpp"

namespace dem {

enum class TangentialModel { viscous, spring };

struct ContactLaw {
  double stiffness = 1e9;            // E_p, Pa (paper: 100 kN/cm²)
  double damping_normal = 0.0;       // γ_n, 1/s
  double damping_tangential = 0.0;   // γ_t, 1/s
  double friction = 0.0;             // μ, 1
  TangentialModel tangential = TangentialModel::viscous;
  double tangential_stiffness = 0.0; // k_s, N/m² (per unit thickness), spring model only
  bool rotation_in_relative_velocity = false;
  bool tension_cutoff = false;       // clip an attractive (damping-made) normal force to zero
};

// What the law needs to know about the two bodies.
struct PairBodies {
  Vec2 ci, cj;   // centres of mass
  Vec2 vi, vj;   // their velocities
  double wi = 0.0, wj = 0.0; // angular velocities
  double mi = 0.0, mj = 0.0; // masses
  double di = 0.0, dj = 0.0; // equivalent diameters
};

// The kinematics of the pair (i, j) from the solver's pose and velocity
// arrays x, v (3N each: x, y, θ blocks of n); masses and diameters are left 0.
inline PairBodies pair_kinematics(const double* x, const double* v, std::size_t n, std::size_t i, std::size_t j) {
  PairBodies b;
  b.ci = {x[i], x[n + i]};
  b.cj = {x[j], x[n + j]};
  b.vi = {v[i], v[n + i]};
  b.vj = {v[j], v[n + j]};
  b.wi = v[2 * n + i];
  b.wj = v[2 * n + j];
  return b;
}

struct ContactForce {
  Vec2 on_j;         // total force on j (−on_j on i), acting at the overlap centroid
  Vec2 elastic_on_j; // its conservative part (E_p·A_p/d_c·n and the tangential spring)
};

// Velocity of the material point at c of body j relative to that of body i,
// including the rotations: the velocity that the contact forces do work on.
inline Vec2 relative_velocity_at(const PairBodies& b, Vec2 c) {
  return (b.vj + perp(c - b.cj) * b.wj) - (b.vi + perp(c - b.ci) * b.wi);
}

// `spring` is the tangential spring elongation ξ of this pair (m), advanced
// in place when the spring model is used.
ContactForce contact_force(const ContactLaw& law, const OverlapGeometry& g, const PairBodies& b, double dt,
                           double& spring);

} // namespace dem
