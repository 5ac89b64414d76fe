#pragma once
// The hook through which cohesive bonds (interfaces, paper §4; beams, §3)
// enter the solver's step (Eq. 5: f_i = Σ contact forces + Σ bond forces).
//
// A bond joins a master particle (the lower id) and a slave particle. While a
// bond is intact the solver computes no contact force between its two
// particles and the broad phase never returns the pair; once it is detached
// the pair is an ordinary contact candidate again (paper §4.1).
//
// Determinism: update() may split the work over threads, but each bond writes
// only its own slot of `out`, and the solver sums the slots into particles in
// a fixed order, so the result does not depend on the thread count.
#include "libdem/core/error.hpp"
#include "libdem/geometry/vec2.hpp"
#include "libdem/io/snapshot.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dem {

// Current poses of all particles (centre of mass and rotation angle from the
// reference configuration), structure of arrays.
struct PoseView {
  const double* x = nullptr;
  const double* y = nullptr;
  const double* theta = nullptr;
  std::size_t count = 0;
};

// Resultant of one bond: the force on the slave (the master gets its
// negative) and the moments about each particle's centre of mass.
struct BondForce {
  Vec2 force_on_slave;
  double moment_on_master = 0.0;
  double moment_on_slave = 0.0;
};

// Counts of bond states after an update.
struct BondCensus {
  std::size_t intact_elastic = 0; // intact, every point elastic
  std::size_t yielding = 0;       // intact, some point softening
  std::size_t broken = 0;         // detached
};

// Per-bond data for post-processing and crack maps (paper Figs. 7, 10b, 12b).
struct BondExport {
  std::vector<std::int32_t> master, slave;
  std::vector<std::int32_t> state; // 0 intact and elastic, 1 yielding (softening), 2 detached
  std::vector<std::int32_t> mode;  // dominant mode of plastic flow: 0 none, 1 tension, 2 shear, 3 mixed
  std::vector<double> mean_kappa;  // ⟨κ⟩ of Eq. (20), 0 … 1
  // Reference edge end points in the master's body frame (relative to its
  // centre of mass at θ = 0): x0, y0, x1, y1 per bond, m.
  std::vector<double> edge;
};

class BondModel {
public:
  virtual ~BondModel() = default;
  virtual std::string_view name() const = 0;
  virtual std::size_t size() const = 0;
  virtual std::int32_t master(std::size_t b) const = 0;
  virtual std::int32_t slave(std::size_t b) const = 0;
  virtual bool intact(std::size_t b) const = 0;

  // Advances every intact bond to `pose` and writes its resultant to out[b]
  // (zero for detached bonds). Returns how many bonds detached in this call.
  virtual std::size_t update(const PoseView& pose, std::span<BondForce> out) = 0;

  // Energies per unit thickness (J/m): stored elastically now, and dissipated
  // by plastic flow since the start.
  virtual double elastic_energy() const = 0;
  virtual double dissipated_energy() const = 0;
  virtual BondCensus census() const = 0;

  // Adds to each particle the translational (N/m per m, i.e. N/m²) and
  // rotational (N·m/rad per m) stiffness its intact bonds give it, for the
  // critical time-step estimate.
  virtual void add_stiffness(std::span<double> k_translation, std::span<double> k_rotation) const = 0;

  // Fills `out` for every bond. The default gives master, slave and state
  // (elastic or detached) only, with ⟨κ⟩ 0 or 1, no mode and no edge
  // (edge left empty); models override it to give the full picture.
  virtual void export_bonds(BondExport& out) const;
  // The class of every bond (e.g. InterfaceClass of interface_class.hpp), if
  // the model has classes in use; false (and `out` untouched) otherwise.
  virtual bool bond_classes(std::vector<std::int32_t>& out) const {
    (void)out;
    return false;
  }

  // Complete history state, for checkpoint and restart (byte-exact), as
  // named snapshot records whose names start with the model's name() and '_'
  // ("interface_state", "beam_broken", ...; docs/solver.md lists them).
  // load_state checks every record's type, length and values before it
  // changes anything, and throws FileFormatError naming the file and the
  // record; a state of another set-up (mesh, seed, parameters) is refused.
  virtual void save_state(Snapshot& s) const = 0;
  virtual void load_state(const Snapshot& s) = 0;

  // The state as the version before the named records wrote it: one blob in
  // the model's own format, the text record "bond_model_state" (older:
  // "bond_state") of the snapshot `file`. Kept so that a run checkpointed by
  // that version can be restarted (docs/robustness.md says for how long).
  // The default refuses: a model without a legacy format has no such blobs.
  virtual void load_legacy_blob(std::string_view blob, const std::string& file);
};

// The default (inline: bond_model.cpp holds export_bonds).
inline void BondModel::load_legacy_blob(std::string_view, const std::string& file) {
  throw FileFormatError(file, "snapshot holds the state of bond model '" + std::string(name()) +
                                  "' as one blob (record 'bond_model_state'), a format this model never had");
}

} // namespace dem
