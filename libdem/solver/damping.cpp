#include "libdem/solver/damping.hpp"

#include <cmath>

namespace dem {

void apply_damping(const DampingSettings& d, std::size_t dofs, const double* free, const double* v, double* accel,
                   double* delta) {
  const double alpha = d.local, c = d.viscous;
  for (std::size_t k = 0; k < dofs; ++k) {
    // sign(v) with sign(0) = 0: a dof at rest takes no local damping.
    const double sign_v = static_cast<double>(v[k] > 0.0) - static_cast<double>(v[k] < 0.0);
    const double da = free[k] * (-alpha * std::abs(accel[k]) * sign_v - c * v[k]);
    delta[k] = da;
    accel[k] += da;
  }
}

double damping_power(std::size_t dofs, const double* mass, const double* delta, const double* v) {
  double p = 0.0;
  for (std::size_t k = 0; k < dofs; ++k) p -= mass[k] * delta[k] * v[k];
  return p;
}

} // namespace dem
