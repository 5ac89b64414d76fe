#include "libdem/solver/damping.hpp"

#include <cmath>

namespace dem {

void apply_damping(const DampingSettings& d, std::size_t dofs, const std::uint16_t* prescribed, const double* v,
                   const double* inv_mass, double* accel, double* force) {
  const double alpha = d.local, c = d.viscous;
  for (std::size_t k = 0; k < dofs; ++k) {
    if (prescribed[k] != 0) {
      force[k] = 0.0;
      continue;
    }
    const double m = 1.0 / inv_mass[k];
    // The unbalanced force is m·a (a already holds interactions, gravity and
    // external forces); sign(0) = 0: a dof at rest takes no local damping.
    const double f_unbalanced = m * accel[k];
    const double sign_v = v[k] > 0.0 ? 1.0 : (v[k] < 0.0 ? -1.0 : 0.0);
    const double f = -alpha * std::abs(f_unbalanced) * sign_v - c * m * v[k];
    force[k] = f;
    accel[k] += f * inv_mass[k];
  }
}

double damping_power(std::size_t dofs, const double* force, const double* v) {
  double p = 0.0;
  for (std::size_t k = 0; k < dofs; ++k) p -= force[k] * v[k];
  return p;
}

} // namespace dem
