#pragma once
// The load clock: a time warp of every prescribed velocity history, so that
// a controller can run the loading faster or slower than written without
// changing the path (issue 20; docs/time-to-solution.md, "Adaptive loading").
//
// Each velocity-driven dof follows its history v(·) at the load time τ
// instead of t, with dτ/dt = r(t) the rate factor:
//   s(t) = S(τ(t)),   ṡ = v(τ)·r,   s̈ = a(τ)·r² + v(τ)·ṙ,
// S the history's displacement and a = dv/dτ. The factor r is linear in t
// between control points (slope ṙ), so τ is the exact quadratic
//   τ(t) = τ_c + (t − t_c)·r_c + ½ (t − t_c)²·ṙ
// from the last control point t_c, and the imposed velocity and
// acceleration are consistent with the imposed displacement (the support
// work of the ledger stays exact). Inactive (the default), τ = t and the
// histories are evaluated as written: the same bits as without the clock.
#include "libdem/solver/kinematics.hpp"

namespace dem {

struct LoadClock {
  bool active = false;
  double t_c = 0.0;   // s, time of the last control point
  double tau_c = 0.0; // s, load time there
  double rate = 1.0;  // r at t_c
  double slope = 0.0; // ṙ, 1/s, until the next control point
  double mark = 0.0;  // the controller's reading at t_c (load_rate_controller.cpp: bonds detached so far)

  double load_time(double t) const {
    const double h = t - t_c;
    return tau_c + h * rate + 0.5 * h * h * slope;
  }
  double rate_at(double t) const { return rate + (t - t_c) * slope; }
  // Moves the control point to t and makes r go linearly from its value at
  // t to `target` over the next `span` seconds.
  void retarget(double t, double target, double span) {
    tau_c = load_time(t);
    rate = rate_at(t);
    t_c = t;
    slope = span > 0.0 ? (target - rate) / span : 0.0;
  }
};

// Displacement, velocity and acceleration of a prescribed history at time t.
struct Drive {
  double s = 0.0, v = 0.0, a = 0.0;
};
inline Drive drive_at(const VelocityProfile& p, const LoadClock& clock, double t) {
  if (!clock.active) return {p.displacement(t), p.velocity(t), p.acceleration(t)};
  const double tau = clock.load_time(t), r = clock.rate_at(t);
  const double v = p.velocity(tau);
  return {p.displacement(tau), v * r, p.acceleration(tau) * r * r + v * clock.slope};
}

} // namespace dem
