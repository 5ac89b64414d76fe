#pragma once
// Beam-enhanced bonds (paper §3, after its refs. [10, 11, 20–22]): one elastic
// Timoshenko beam per edge shared by two particles, joining their centres of
// mass, with the brittle breaking rule of
//   F. Kun, H. J. Herrmann, "A study of fragmentation processes using a
//   discrete element method", Comput. Methods Appl. Mech. Engrg. 138 (1996)
//   3–18, arXiv cond-mat/9512017, and
//   G. A. D'Addetta, F. Kun, E. Ramm, "On the application of a discrete model
//   to the fracture process of cohesive granular materials", Granular Matter 4
//   (2002) 77–90.
//
// Topology. The same as the interface model's: one beam per shared edge
// (find_shared_edges), master = lower particle_id. The beam's reference length
// l0 is the distance of the two centroids at t = 0; its cross-section per unit
// thickness has width b = width_factor · h (h: length of the shared edge),
// so A = b and I = b³/12 (plane model, unit thickness).
//
// Kinematics (co-rotational). With d = c_s − c_m the current chord, l = |d|,
// e = d/l and n = e rotated by +90°, the chord has turned by α from its
// direction e0 at t = 0. The beam's end rotations relative to the chord are
// θ_m = φ_m − α and θ_s = φ_s − α (φ: the particles' rotations since t = 0),
// and its strain is ε = (l − l0)/l0. In the chord frame the transverse end
// displacements vanish, so the Timoshenko element (shear parameter
// Φ = 12EI/(κGA l0²)) gives with k_b = EI/(l0(1 + Φ)):
//   N   = (EA/l0)(l − l0)                     axial force, tension positive
//   M_m = k_b [(4 + Φ) θ_m + (2 − Φ) θ_s]      end moments on the beam
//   M_s = k_b [(2 − Φ) θ_m + (4 + Φ) θ_s]
//   V   = (M_m + M_s)/l                        end shear forces (a couple)
// The particles get the reactions: force −N e + V n on the slave, its negative
// on the master, moments −M_m and −M_s. V uses the current length l so that the
// pair's total moment about any point vanishes exactly: l e × V n = M_m + M_s.
// For small rotations this is the classical element: transverse stiffness
// 12EI/(l0³(1 + Φ)), end rotation stiffness (4 + Φ)EI/(l0(1 + Φ)).
//
// Breaking (Kun & Herrmann 1996; D'Addetta, Kun & Ramm 2002). A beam breaks
// when
//   p = (ε/ε_th)² + max(|θ_m|, |θ_s|)/θ_th ≥ 1,
// i.e. stretching and bending (end rotation) both load it, the rotation term
// linearly. Optionally only tension enters the strain term (ε⁺ = max(ε, 0)),
// the variant Kun & Herrmann also study. A beam that breaks in an update gives
// zero force from that update on; its elastic energy at that moment is booked
// as dissipated (the beam model has no softening: the release is the only
// dissipation). The pair then meets by the solver's contact law.
#include "libdem/bonds/beam_config.hpp"
#include "libdem/geometry/vec2.hpp"
#include "libdem/io/particle_mesh.hpp"
#include "libdem/solver/bond_model.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace dem {

class BeamBondModel final : public BondModel {
public:
  // Throws Error(bad_config) on inconsistent parameters, FileFormatError on a
  // mesh whose shared edges are degenerate.
  BeamBondModel(const ParticleMesh& mesh, const BeamConfig& cfg, std::uint64_t seed);

  std::string_view name() const override { return "beam"; }
  std::size_t size() const override { return master_.size(); }
  std::int32_t master(std::size_t b) const override { return master_[b]; }
  std::int32_t slave(std::size_t b) const override { return slave_[b]; }
  bool intact(std::size_t b) const override { return broken_[b] == 0; }

  std::size_t update(const PoseView& pose, std::span<BondForce> out) override;

  double elastic_energy() const override;
  double dissipated_energy() const override;
  BondCensus census() const override;
  void add_stiffness(std::span<double> k_translation, std::span<double> k_rotation) const override;
  // state 0 intact / 2 broken; mode of a broken beam: 1 the strain term of
  // the rule dominated at breaking, 2 the rotation term; mean_kappa carries
  // the breaking measure p of the last update (1 for broken beams); edge: the
  // shared edge in the master's body frame.
  void export_bonds(BondExport& out) const override;
  // Records beam_* (docs/solver.md, "Bond model records"); the thresholds
  // are not stored (they follow from the mesh, the config and the seed), but
  // a fingerprint of the set-up is, and a state of another set-up is refused.
  void save_state(Snapshot& s) const override;
  void load_state(const Snapshot& s) override;
  // Format "dem-beam-bonds-state 1" of the version before the records.
  void load_legacy_blob(std::string_view blob, const std::string& file) override;

  // Inspection, for tests, output and benchmarks.
  double rest_length(std::size_t b) const { return l0_[b]; }
  double axial_stiffness(std::size_t b) const { return k_axial_[b]; } // EA/l0, N/m per m
  double bending_factor(std::size_t b) const { return k_bend_[b]; }   // EI/(l0(1+Φ)), N·m/rad per m
  double shear_parameter(std::size_t b) const { return phi_[b]; }     // Φ = 12EI/(κGA l0²)
  double eps_threshold(std::size_t b) const { return eps_th_[b]; }
  double theta_threshold(std::size_t b) const { return theta_th_[b]; }
  // Breaking measure p of the last update (0 for a broken beam).
  double breaking_measure(std::size_t b) const { return p_[b]; }

private:
  std::size_t particle_count_ = 0;
  bool break_in_compression_ = true;

  // Per beam (set-up).
  std::vector<std::int32_t> master_, slave_;
  std::vector<double> e0x_, e0y_; // unit chord direction at t = 0
  std::vector<double> l0_, k_axial_, k_bend_, phi_;
  std::vector<double> eps_th_, theta_th_;
  std::vector<double> edge_; // 4 per beam: shared edge end points − master centroid at t = 0

  // Per beam (history and last evaluation).
  std::vector<std::uint8_t> broken_;
  std::vector<std::uint8_t> break_mode_; // 0 intact, 1 strain term dominated, 2 rotation term
  std::vector<double> energy_;     // J/m stored now
  std::vector<double> dissipated_; // J/m released at breaking
  std::vector<double> p_;          // breaking measure of the last update (not history)

  // Hash of the set-up (pairs, rest geometry, stiffnesses, thresholds, the
  // compression rule), computed when a state is saved or loaded.
  std::uint64_t setup_fingerprint() const;
};

} // namespace dem
