#pragma once
// Classes of the cohesive interfaces of the artificial microstructure (paper
// §5.1, Fig. 9b) and their material parameters (paper Eq. 21).
//
// A bond between particles i and j is classed from the two particles' phase
// and aggregate id (stored per particle in the particle-mesh file):
//   (a) both in the same aggregate (macro particle),
//   (m) both in the matrix,
//   (i) one in an aggregate, the other in the matrix: the "interface layer".
// The paper does not class a bond between two *different* aggregates that
// touch. Default: (i). Two grains of real concrete never fuse; what joins them
// is the weak transition zone of the cement paste, so the contact of two
// aggregates is at least as weak as an aggregate–matrix boundary, and giving
// it (a) strength (100x the matrix) would weld them into one stiff cluster.
// The alternative (a) is selectable (AggregatePairPolicy::as_aggregate).
//
// Header-only, so that libmesh (the microstructure tool) and libdem (the bond
// models) use the very same rule without linking each other.
#include "libdem/core/config.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace dem {

enum class InterfaceClass : std::int32_t { aggregate = 0, matrix = 1, interface_layer = 2 };
inline constexpr std::size_t kInterfaceClassCount = 3;

// "a", "m", "i" as in the paper.
constexpr std::string_view interface_class_letter(InterfaceClass c) {
  switch (c) {
  case InterfaceClass::aggregate: return "a";
  case InterfaceClass::matrix: return "m";
  case InterfaceClass::interface_layer: return "i";
  }
  return "?";
}

// How a bond between two different aggregates is classed (see above).
enum class AggregatePairPolicy : std::int32_t { as_interface_layer = 0, as_aggregate = 1 };

// phase: 0 = matrix, 1 = aggregate (dem::Phase); agg: macro-particle id (-1 in the matrix).
constexpr InterfaceClass classify_interface(std::int32_t phase_i, std::int32_t agg_i, std::int32_t phase_j,
                                            std::int32_t agg_j,
                                            AggregatePairPolicy policy = AggregatePairPolicy::as_interface_layer) {
  const bool ai = phase_i == 1, aj = phase_j == 1;
  if (!ai && !aj) return InterfaceClass::matrix;
  if (ai != aj) return InterfaceClass::interface_layer;
  if (agg_i == agg_j) return InterfaceClass::aggregate;
  return policy == AggregatePairPolicy::as_aggregate ? InterfaceClass::aggregate : InterfaceClass::interface_layer;
}

// Parameters of one interface class (SI, per unit thickness; see
// /work/shared/notes/model-notes.md §1 for the reading of k).
struct InterfaceParameters {
  double k_n = 0.0;         // N/m², normal stiffness of the whole bond
  double k_t = 0.0;         // N/m², tangential stiffness
  double sigma_n_max = 0.0; // Pa, tensile strength
  double sigma_t_max = 0.0; // Pa, shear strength (cohesion)
  double G_fn = 0.0;        // N/m, mode-I fracture energy
  double G_ft = 0.0;        // N/m, mode-II fracture energy
};

// Ratios of class (a) and (i) to the matrix, Eq. (21); the paper's values as defaults.
struct ClassRatios {
  double k_n = 1.0, k_t = 1.0, sigma_n = 1.0, sigma_t = 1.0;
};
inline constexpr ClassRatios kPaperRatiosInterfaceLayer{0.1, 0.4, 0.25, 0.25};
inline constexpr ClassRatios kPaperRatiosAggregate{2.8, 2.8, 100.0, 100.0};

// Everything needed to parametrise all three classes: matrix values, the
// ratios of Eq. (21) and the fracture energies per class (which the paper
// does not give for (a) and (i), so they are plain inputs, not ratios).
struct PhaseParameters {
  InterfaceParameters matrix{2.0e10, 6.0e9, 4.0e5, 1.2e6, 49.96, 598.8}; // paper §5 (kN/cm² → SI)
  ClassRatios aggregate_ratios = kPaperRatiosAggregate;
  ClassRatios interface_ratios = kPaperRatiosInterfaceLayer;
  // Defaults: G scaled like σ^max, so every class keeps the matrix's plastic
  // range Δu^p = 2 G_f/σ^max (250 µm normal, 998 µm tangential).
  double G_fn_aggregate = 100.0 * 49.96, G_ft_aggregate = 100.0 * 598.8;  // N/m
  double G_fn_interface = 0.25 * 49.96, G_ft_interface = 0.25 * 598.8;    // N/m
};

// Eq. (21): k^(c) = r_k^(c) k^(m), σ^max,(c) = r_σ^(c) σ^max,(m); G_f of (a) and (i) from the config.
constexpr InterfaceParameters class_parameters(InterfaceClass c, const PhaseParameters& p) {
  if (c == InterfaceClass::matrix) return p.matrix;
  const bool agg = c == InterfaceClass::aggregate;
  const ClassRatios& r = agg ? p.aggregate_ratios : p.interface_ratios;
  InterfaceParameters out;
  out.k_n = r.k_n * p.matrix.k_n;
  out.k_t = r.k_t * p.matrix.k_t;
  out.sigma_n_max = r.sigma_n * p.matrix.sigma_n_max;
  out.sigma_t_max = r.sigma_t * p.matrix.sigma_t_max;
  out.G_fn = agg ? p.G_fn_aggregate : p.G_fn_interface;
  out.G_ft = agg ? p.G_ft_aggregate : p.G_ft_interface;
  return out;
}

// Declares the matrix values, the ratios and the per-class fracture energies
// under `prefix` (e.g. "bonds.phases"): prefix.matrix.k_n, prefix.ratios.aggregate.k_n, ...
inline void declare_phase_parameters(config::Schema& s, const std::string& prefix, PhaseParameters& p) {
  using config::Range;
  const std::string m = prefix + ".matrix.";
  s.real(m + "k_n", &p.matrix.k_n, "N/m^2", "matrix normal stiffness k_n^(m) (paper §5: 2000 kN/cm^2)",
         Range::greater_than(0));
  s.real(m + "k_t", &p.matrix.k_t, "N/m^2", "matrix tangential stiffness k_t^(m) (paper: 600 kN/cm^2)",
         Range::greater_than(0));
  s.real(m + "sigma_n_max", &p.matrix.sigma_n_max, "Pa",
         "matrix tensile strength sigma_n^max,(m) (paper: 0.04 kN/cm^2)", Range::greater_than(0));
  s.real(m + "sigma_t_max", &p.matrix.sigma_t_max, "Pa",
         "matrix shear strength sigma_t^max,(m) (paper: 0.12 kN/cm^2)", Range::greater_than(0));
  s.real(m + "G_fn", &p.matrix.G_fn, "N/m", "matrix mode-I fracture energy (paper: 4.996e-4 kN/cm)",
         Range::greater_than(0));
  s.real(m + "G_ft", &p.matrix.G_ft, "N/m", "matrix mode-II fracture energy (paper: 5.988e-3 kN/cm)",
         Range::greater_than(0));
  auto ratios = [&](const std::string& cls, ClassRatios& r, const char* what) {
    const std::string k = prefix + ".ratios." + cls + ".";
    s.real(k + "k_n", &r.k_n, "1", std::string("k_n ratio ") + what + " (Eq. 21)", Range::greater_than(0));
    s.real(k + "k_t", &r.k_t, "1", std::string("k_t ratio ") + what + " (Eq. 21)", Range::greater_than(0));
    s.real(k + "sigma_n", &r.sigma_n, "1", std::string("sigma_n^max ratio ") + what + " (Eq. 21)",
           Range::greater_than(0));
    s.real(k + "sigma_t", &r.sigma_t, "1", std::string("sigma_t^max ratio ") + what + " (Eq. 21)",
           Range::greater_than(0));
  };
  ratios("aggregate", p.aggregate_ratios, "(a)/(m)");
  ratios("interface", p.interface_ratios, "(i)/(m)");
  const std::string g = prefix + ".fracture_energy.";
  s.real(g + "aggregate.G_fn", &p.G_fn_aggregate, "N/m",
         "mode-I fracture energy of class (a); not in the paper, default keeps the matrix's plastic range",
         Range::greater_than(0));
  s.real(g + "aggregate.G_ft", &p.G_ft_aggregate, "N/m", "mode-II fracture energy of class (a)",
         Range::greater_than(0));
  s.real(g + "interface.G_fn", &p.G_fn_interface, "N/m",
         "mode-I fracture energy of class (i); not in the paper, default keeps the matrix's plastic range",
         Range::greater_than(0));
  s.real(g + "interface.G_ft", &p.G_ft_interface, "N/m", "mode-II fracture energy of class (i)",
         Range::greater_than(0));
}

} // namespace dem
