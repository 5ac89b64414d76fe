#pragma once
// Scene-config keys of the beam-enhanced bonds (section `bonds.beam`, paper §3
// and its refs. [10, 11, 20–22]): an elastic Timoshenko beam between the
// centres of mass of two particles that share an edge, broken by the rule of
// Kun & Herrmann (1996) and D'Addetta, Kun & Ramm (2002). The meaning of every
// parameter is documented in docs/beams.md.
#include "libdem/core/config.hpp"

#include <string>

namespace dem {

// Per-beam disorder of the breaking thresholds.
enum class ThresholdDistribution { fixed, uniform, weibull };

struct BeamConfig {
  double E = 1.2e10;          // Pa, Young's modulus of the beam material
  double nu = 0.2;            // 1, Poisson's ratio (gives G = E / (2(1 + ν)) when G = 0)
  double G = 0.0;             // Pa, shear modulus; 0: derived from ν
  double shear_factor = 5.0 / 6.0; // 1, Timoshenko shear coefficient κ (5/6: rectangular section)
  double width_factor = 1.0;  // 1, beam width b = width_factor · (length of the shared edge)
  double eps_th = 1.0e-4;     // 1, longitudinal-strain threshold ε_th of the breaking rule
  double theta_th = 1.0e-3;   // rad, end-rotation threshold θ_th of the breaking rule
  bool break_in_compression = true; // false: only a stretched beam's strain enters the rule
  ThresholdDistribution threshold_distribution = ThresholdDistribution::fixed; // per beam, per threshold
  double scatter = 0.0;       // 1, half-width a of the uniform distribution: threshold·[1 − a, 1 + a]
  double weibull_modulus = 6.0; // 1, shape m of the Weibull distribution (threshold = its scale)
};

// Declares the `bonds.beam.*` keys on the scene schema.
void declare_beam_config(config::Schema& schema, BeamConfig& cfg);

} // namespace dem
