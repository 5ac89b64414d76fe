#include "libdem/bonds/beam_config.hpp"

namespace dem {

using config::Range;

void declare_beam_config(config::Schema& schema, BeamConfig& cfg) {
  schema.real("bonds.beam.E", &cfg.E, "Pa",
              "Young's modulus of the beams (default: axial stiffness E·b/l equal to the interface k_n of paper "
              "§4 for a beam as wide as it is long)",
              Range::greater_than(0));
  schema.real("bonds.beam.nu", &cfg.nu, "1",
              "Poisson's ratio; gives the shear modulus G = E/(2(1+nu)) when G = 0",
              Range{-1.0, 0.5, true, false});
  schema.real("bonds.beam.G", &cfg.G, "Pa", "shear modulus of the beams; 0: derived from E and nu",
              Range::at_least(0));
  schema.real("bonds.beam.shear_factor", &cfg.shear_factor, "1",
              "Timoshenko shear coefficient kappa of the cross-section (shear area kappa·A; 5/6 for a rectangle)",
              Range{0.0, 1.0, true, false});
  schema.real("bonds.beam.width_factor", &cfg.width_factor, "1",
              "beam width b as a multiple of the shared edge's length (unit thickness: A = b, I = b^3/12)",
              Range::greater_than(0));
  schema.real("bonds.beam.eps_th", &cfg.eps_th, "1",
              "longitudinal-strain threshold eps_th: a beam breaks when "
              "(eps/eps_th)^2 + max(|theta_i|,|theta_j|)/theta_th >= 1 (Kun & Herrmann 1996; D'Addetta, Kun & Ramm 2002)",
              Range::greater_than(0));
  schema.real("bonds.beam.theta_th", &cfg.theta_th, "rad",
              "end-rotation threshold theta_th of the same rule; theta_i is particle i's rotation relative to the "
              "beam's chord",
              Range::greater_than(0));
  schema.boolean("bonds.beam.break_in_compression", &cfg.break_in_compression,
                 "true: the strain term counts in compression as in tension (the rule as printed); false: only a "
                 "stretched beam's strain enters the rule");
  schema.choice("bonds.beam.threshold_distribution", &cfg.threshold_distribution,
                {{"fixed", ThresholdDistribution::fixed},
                 {"uniform", ThresholdDistribution::uniform},
                 {"weibull", ThresholdDistribution::weibull}},
                "per-beam disorder of eps_th and theta_th (independent draws): fixed (every beam the same), uniform "
                "(threshold·[1-a, 1+a], a = scatter) or weibull (threshold is the scale, weibull_modulus the shape)");
  schema.real("bonds.beam.scatter", &cfg.scatter, "1",
              "half-width a of the uniform threshold distribution", Range{0.0, 1.0, false, true});
  schema.real("bonds.beam.weibull_modulus", &cfg.weibull_modulus, "1",
              "shape parameter m of the Weibull threshold distribution", Range::greater_than(0));
}

} // namespace dem
