#pragma once
// Scene-config keys of the cohesive bonds (section `bonds:`) and the factory
// that builds the chosen bond model from a particle mesh.
#include "libdem/bonds/beam_config.hpp"
#include "libdem/bonds/interface_class.hpp"
#include "libdem/core/config.hpp"
#include "libdem/io/particle_mesh.hpp"
#include "libdem/solver/bond_model.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace dem {

// Reading of the interface stiffnesses, Eqs. (18)-(19): the whole bond's
// (model notes §1) or per unit interface length.
enum class StiffnessReading { whole_bond, per_length };
// same: one draw scales both strengths; independent: one draw each.
enum class ScatterMode { same, independent };

// Parameters of the interface model (paper §4). Defaults: the paper's §4
// parameter set in SI (configs/materials/paper-s4-interface.yaml).
struct InterfaceConfig {
  double k_n = 1.2e10;           // N/m² whole-bond reading (1200 kN/cm²); Pa/m per_length reading
  double k_t = 3.6e9;            // N/m² (360 kN/cm²)
  StiffnessReading stiffness_reading = StiffnessReading::whole_bond;
  double sigma_n_max = 1.2e6;    // Pa, mean tensile strength (0.12 kN/cm²)
  double sigma_t_max = 1.2e6;    // Pa, mean cohesion (0.12 kN/cm²)
  double gamma_deg = 10.0;       // deg, angle of the tension surface f1
  double phi_deg = 26.6;         // deg, friction angle of f2
  double psi_deg = 0.0;          // deg, dilatancy angle of g2
  double G_fn = 59.4;            // J/m², mode-I fracture energy (5.94e-4 kN/cm)
  double G_ft = 298.0;           // J/m², mode-II fracture energy (2.98e-3 kN/cm)
  double scatter = 0.10;         // 1, half-width a of the strength scatter (uniform on mean·[1−a, 1+a])
  ScatterMode scatter_mode = ScatterMode::same;
  bool allow_snap_back = false;  // accept interfaces with G_f ≤ ½ σ^max u*
  bool closed_form_elastic = true; // closed-form path for never-yielded bonds (off: verification)
};

// Whether the interface classes are in use; automatic: if any particle has phase 1 (aggregate).
enum class PhasesMode { automatic, on, off };

// Interface classes of the artificial microstructure (paper §5.1, Eq. 21),
// section `bonds.phases`: the mode, the class of a bond between two different
// aggregates, and (inherited, keys bonds.phases.matrix.*, .ratios.*,
// .fracture_energy.*) the matrix values, the Eq. (21) ratios and G_f of (a)
// and (i). When in use, k_n, k_t, σ^max and G_f of each interface come from
// its class instead of bonds.interface.*; the angles, the reading, the
// scatter and allow_snap_back stay shared.
struct PhasesConfig : PhaseParameters {
  PhasesMode mode = PhasesMode::automatic;
  AggregatePairPolicy aggregate_pairs = AggregatePairPolicy::as_interface_layer;
};

// none: non-cohesive; interface: paper §4; beam: paper §3, docs/beams.md.
enum class BondModelKind { none, interface, beam };

struct BondConfig {
  BondModelKind model = BondModelKind::none;
  long long n_ip = 8;         // integration points (spring sets) per interface
  InterfaceConfig interface;
  PhasesConfig phases;
  BeamConfig beam;
};

// Declares the `bonds.*` keys on the scene schema.
void declare_bond_config(config::Schema& schema, BondConfig& cfg);

// Checks cross-field consistency after loading (throws ConfigError at the key).
void validate_bond_config(const config::Schema& schema, const BondConfig& cfg);

// Builds the bond model for `mesh` (one bond per shared edge), or nullptr for
// model "none". `seed` drives the per-bond scatter of strengths. Throws
// Error(bad_config) naming bonds.interface.allow_snap_back, with the count,
// if some interfaces would snap back and that is not allowed.
std::unique_ptr<BondModel> make_bond_model(const ParticleMesh& mesh, const BondConfig& cfg, std::uint64_t seed);

} // namespace dem
