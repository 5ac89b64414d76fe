#pragma once
// Time integrators: one file each (gear.cpp, verlet.cpp), same signatures,
// selected by the Scheme enum. Both work on the solver's degree-of-freedom
// arrays (3N numbers each, see particles.hpp):
//   d[0] position, d[1] velocity, d[2] acceleration, d[3..] higher time
//   derivatives (Gear only), all unscaled (d[k] = d^k q / dt^k), so that a
//   snapshot holds physical values whatever the scheme.
// A step is   predict(t → t+Δt)  →  forces at the predicted state  →
// correct(with the new accelerations).
#include <array>
#include <cstddef>
#include <string>

#include "libdem/core/enum_names.hpp"

namespace dem {

enum class Scheme { gear4, gear5, gear6, verlet };
// The names of the schemes (integrator.scheme, the snapshot's "integrator").
inline constexpr EnumName<Scheme> kSchemeNames[] = {
    {"gear6", Scheme::gear6}, {"gear5", Scheme::gear5}, {"gear4", Scheme::gear4}, {"verlet", Scheme::verlet}};

// Number of stored derivatives (including position) of a scheme.
int derivative_count(Scheme s);
std::string scheme_name(Scheme s);

struct DofArrays {
  std::size_t dofs = 0;
  std::array<double*, 6> d{}; // d[k] has `dofs` entries, k < derivative_count
};

// Gear predictor–corrector for second-order equations (Allen & Tildesley,
// Computer Simulation of Liquids, App. E), `values` = 4, 5 or 6.
void gear_predict(const DofArrays& s, int values, double dt);
void gear_correct(const DofArrays& s, int values, const double* accel, double dt);
// The corrector coefficients c_0 … c_{values−1} (exposed for the tests).
std::array<double, 6> gear_coefficients(int values);

// Velocity Verlet (kick–drift–kick): predict advances positions and gives
// the half-step velocity; correct completes the velocity with the new forces.
void verlet_predict(const DofArrays& s, double dt);
void verlet_correct(const DofArrays& s, const double* accel, double dt);

inline void integrator_predict(Scheme scheme, const DofArrays& s, double dt) {
  if (scheme == Scheme::verlet) verlet_predict(s, dt);
  else gear_predict(s, derivative_count(scheme), dt);
}
inline void integrator_correct(Scheme scheme, const DofArrays& s, const double* accel, double dt) {
  if (scheme == Scheme::verlet) verlet_correct(s, accel, dt);
  else gear_correct(s, derivative_count(scheme), accel, dt);
}

} // namespace dem
