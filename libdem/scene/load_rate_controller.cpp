#include "libdem/scene/load_rate_controller.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

double fluctuating_kinetic_energy(const Solver& s) {
  const std::size_t n = s.particle_count();
  const auto x = s.position();
  const auto v = s.velocity();
  const auto& m = s.particles().mass;
  // Mass centre and mean velocity.
  double mt = 0, cx = 0, cy = 0, vx = 0, vy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mt += m[i];
    cx += m[i] * x[i], cy += m[i] * x[n + i];
    vx += m[i] * v[i], vy += m[i] * v[n + i];
  }
  if (!(mt > 0.0)) return 0.0;
  cx /= mt, cy /= mt, vx /= mt, vy /= mt;
  // G = B A⁻¹ with A = Σ m d dᵀ, B = Σ m (v − v̄) dᵀ, d = x − x̄.
  double axx = 0, axy = 0, ayy = 0, bxx = 0, bxy = 0, byx = 0, byy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - cx, dy = x[n + i] - cy, ux = v[i] - vx, uy = v[n + i] - vy;
    axx += m[i] * dx * dx, axy += m[i] * dx * dy, ayy += m[i] * dy * dy;
    bxx += m[i] * ux * dx, bxy += m[i] * ux * dy, byx += m[i] * uy * dx, byy += m[i] * uy * dy;
  }
  const double det = axx * ayy - axy * axy;
  // KE of the affine field: ½ mt |v̄|² + ½ tr(G A Gᵀ) = ½ mt |v̄|² + ½ tr(B A⁻¹ Bᵀ).
  double affine = 0.5 * mt * (vx * vx + vy * vy);
  if (det > 0.0) {
    const double ixx = ayy / det, ixy = -axy / det, iyy = axx / det; // A⁻¹
    const double gxx = bxx * ixx + bxy * ixy, gxy = bxx * ixy + bxy * iyy;
    const double gyx = byx * ixx + byy * ixy, gyy = byx * ixy + byy * iyy;
    affine += 0.5 * (gxx * bxx + gxy * bxy + gyx * byx + gyy * byy);
  }
  return std::max(0.0, s.energy().kinetic - affine);
}

double kinetic_share(const Solver& s) {
  const EnergyLedger& e = s.energy();
  const double stored = e.bond_elastic + e.contact_elastic;
  return stored > 0.0 ? fluctuating_kinetic_energy(s) / stored : INFINITY;
}

double next_load_rate(const LoadRateSettings& c, double rate, double share, double detached) {
  const double up = c.max_change, down = 1.0 / (c.max_change * c.max_change);
  double factor = up;
  if (!(share <= 0.0)) factor = std::isfinite(share) ? std::sqrt(c.kinetic_target / share) : down; // NaN: slow down
  if (c.slow_on_breakage && detached > 0.0) factor = down;
  factor = std::clamp(factor, down, up);
  return std::clamp(rate * factor, 1.0, c.max_factor);
}

void control_load_rate(const LoadRateSettings& c, Solver& s) {
  s.activate_load_clock();
  const double rate = s.load_clock().rate_at(s.time());
  const double broken = s.bonds() ? static_cast<double>(s.bonds()->census().broken) : 0.0;
  const double target = next_load_rate(c, rate, kinetic_share(s), broken - s.load_clock().mark);
  s.retarget_load_rate(target, static_cast<double>(c.interval) * s.time_step(), broken);
}

} // namespace dem
