#include "libdem/bonds/interface_law.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

StressPoint initial_corner(const InterfaceLaw& law) {
  // σ_n + τ tanγ = σ_n^max and σ_n tanφ + τ = σ_t^max, solved for (σ_n, τ).
  const double det = 1.0 - law.tan_gamma * law.tan_phi;
  const double sn = (law.sigma_n_max - law.sigma_t_max * law.tan_gamma) / det;
  return {sn, law.sigma_t_max - sn * law.tan_phi};
}

bool snaps_back(const InterfaceLaw& law) {
  // Δu^p ≤ u* = σ^max/K  ⇔  G_f = ½ σ^max Δu^p ≤ ½ σ^max u*.
  return law.K_n * law.du_n_plastic <= law.sigma_n_max || law.K_t * law.du_t_plastic <= law.sigma_t_max;
}

double advance_point(const InterfaceLaw& law, PointState& s, double du_n, double du_t, ReturnMode* mode) {
  // Elastic predictor, Eq. (7) in incremental form, then the corrector.
  const PointReturn r =
      return_map(law, s.sigma_n, s.sigma_t, s.kappa, s.sigma_n + law.K_n * du_n, s.sigma_t + law.K_t * du_t);
  s.sigma_n = r.sigma_n;
  s.sigma_t = r.sigma_t;
  s.up_n += r.dup_n;
  s.up_t += r.dup_t;
  s.kappa_n += r.dk_n;
  s.kappa_t += r.dk_t;
  s.kappa = r.kappa;
  if (mode) *mode = r.mode;
  return r.dissipated;
}

} // namespace dem
