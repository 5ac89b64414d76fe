#include "libdem/solver/platens.hpp"

#include <cmath>

namespace dem {

void predict_hinge(HingedPlaten& h, double dt) {
  h.angle += dt * h.rate + 0.5 * dt * dt * h.accel;
  h.rate += dt * h.accel;
}

void advance_hinge(HingedPlaten& h, std::span<const std::uint32_t> members, std::size_t n, const double* f_int,
                   const double* f_ext, double a_y, double dt, bool within_step, double* acc) {
  double moment = 0.0;
  for (std::size_t m = 0; m < members.size(); ++m) {
    const std::size_t dof = n + members[m];
    moment += h.arm[m] * (f_int[dof] + f_ext[dof]);
    moment += f_int[dof + n] + f_ext[dof + n]; // the θ dof (glued members turn with the platen)
  }
  const double accel = moment / h.inertia;
  if (within_step) h.rate += 0.5 * dt * (accel - h.accel);
  h.accel = accel;
  for (std::size_t m = 0; m < members.size(); ++m) {
    acc[n + members[m]] = a_y + h.arm[m] * accel;
    acc[2 * n + members[m]] = accel;
  }
}

void apply_platen_friction(FrictionPlaten& fp, std::span<const std::uint32_t> members, std::size_t n, const double* x,
                           const double* f_int, const double* mass, const double* inv_mass, double a_y, double* f_ext,
                           double* acc) {
  for (std::size_t m = 0; m < members.size(); ++m) {
    const std::size_t i = members[m];
    // Support force in y: what the platen adds so that the particle follows
    // the prescribed acceleration, m·a_y = f_int,y + f_ext,y + N. (A friction
    // platen does not turn: uniaxial.platen_rotation = free is refused with it.)
    const double normal = mass[i] * a_y - f_int[n + i] - f_ext[n + i];
    const double limit = fp.mu * std::abs(normal);
    const double k = fp.stiffness[m];
    double& anchor = fp.anchor[m];
    double f = -k * (x[i] - anchor);
    if (std::abs(f) > limit) { // slip: the spring stays at the Coulomb limit
      f = f > 0.0 ? limit : -limit;
      anchor = x[i] + f / k;
    }
    const double moment = -fp.arm[m] * f; // F_x applied at (x_i, y_i + arm): r × F = −arm·F_x
    f_ext[i] += f, acc[i] += f * inv_mass[i];
    f_ext[2 * n + i] += moment, acc[2 * n + i] += moment * inv_mass[2 * n + i];
  }
}

} // namespace dem
