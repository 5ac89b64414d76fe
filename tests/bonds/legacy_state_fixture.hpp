#pragma once
// The states behind the legacy bond-state fixtures of tests/bonds/data/,
// bytes written by the version before the named snapshot records (commit
// 1f87c9f: formats "dem-interface-bonds-state 3" and "dem-beam-bonds-state 1"
// inside the text record "bond_model_state"), from exactly these procedures,
// so that a test can build the same state with today's code and compare it
// with the one the old bytes load to:
//   legacy_interface_state_v3.bin  InterfaceBondModel::save_state(std::string&)
//                                  after LegacyInterfaceCase::drive
//   legacy_beam_state_v1.bin       BeamBondModel::save_state after LegacyBeamCase::drive
//   legacy_solver_interface.dsnap, Solver::save_state (Snapshot::encode) after
//   legacy_solver_beam.dsnap       1500 steps of legacy_solver(false / true)
// (a small program compiled against that commit's libraries; the same bytes
// with DEM_SIMD=baseline, avx2 and avx512). They cannot be re-made once that
// code is gone: they are the previous version's checkpoints, kept for as long
// as its reader (docs/robustness.md).
#include "bond_fixtures.hpp"
#include "libdem/bonds/beam_bonds.hpp"
#include "libdem/solver/solver.hpp"
#include "tests/beams/grid_mesh.hpp"

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

namespace dem::test {

// Interface bonds on a 6 × 4 grid (38 bonds, n_ip = 8, scatter 0.1, seed 5):
// a seeded random walk into softening, half way back (some bonds rest), a
// corner particle torn off (its two bonds break), one more small step
// (some resting bonds yield again).
struct LegacyInterfaceCase {
  ParticleMesh mesh = square_grid(6, 4, 0.01);
  BondConfig cfg = [] {
    BondConfig c = paper_bonds(8);
    c.interface.scatter = 0.1;
    return c;
  }();
  static constexpr std::uint64_t seed = 5;

  // Drives `model` (built from mesh, cfg, seed) to the fixture's state.
  void drive(InterfaceBondModel& model) const {
    Poses pose(mesh), start(mesh);
    std::vector<BondForce> out(model.size());
    std::mt19937_64 rng(1);
    auto walk = [&](int steps, double scale) {
      for (int step = 0; step < steps; ++step) {
        for (std::size_t p = 0; p < pose.x.size(); ++p) {
          pose.x[p] += (unit_interval(rng()) - 0.4) * scale * 1e-6 * static_cast<double>(p % 4);
          pose.y[p] += (unit_interval(rng()) - 0.5) * scale * 1e-6;
          pose.theta[p] += (unit_interval(rng()) - 0.5) * scale * 1e-4;
        }
        model.update(pose.view(), out);
      }
    };
    walk(150, 1.0);
    for (std::size_t p = 0; p < pose.x.size(); ++p) {
      pose.x[p] = 0.5 * (pose.x[p] + start.x[p]);
      pose.y[p] = 0.5 * (pose.y[p] + start.y[p]);
      pose.theta[p] *= 0.5;
    }
    model.update(pose.view(), out);
    model.update(pose.view(), out);
    const std::size_t corner = pose.x.size() - 1;
    pose.x[corner] += 2e-3;
    pose.y[corner] += 2e-3;
    model.update(pose.view(), out);
    walk(1, 0.3);
  }
};

// Beam bonds on a perturbed 8 × 6 grid (82 beams, Weibull thresholds, seed
// 99), stretched by 5e-5 with noise: some beams break in the one update.
struct LegacyBeamCase {
  ParticleMesh mesh = testing::perturbed_grid(8, 6, 0.01, 0.15, 5);
  BeamConfig cfg = [] {
    BeamConfig c;
    c.E = 1.2e10;
    c.nu = 0.2;
    c.eps_th = 1e-4;
    c.theta_th = 1e-3;
    c.threshold_distribution = ThresholdDistribution::weibull;
    c.weibull_modulus = 3.0;
    return c;
  }();
  static constexpr std::uint64_t seed = 99;

  void drive(BeamBondModel& model) const {
    Poses pose(mesh);
    std::mt19937_64 rng(23);
    for (std::size_t i = 0; i < pose.x.size(); ++i) {
      pose.x[i] *= 1.0 + 5e-5;
      pose.x[i] += 1e-6 * (2.0 * unit_interval(rng()) - 1.0);
      pose.y[i] += 1e-6 * (2.0 * unit_interval(rng()) - 1.0);
      pose.theta[i] = 4e-4 * (2.0 * unit_interval(rng()) - 1.0);
    }
    std::vector<BondForce> out(model.size());
    model.update(pose.view(), out);
  }
};

// A solver with bonds for the snapshot fixtures (legacy_solver_*.dsnap: a
// Solver::save_state of the previous version after `steps` steps): a 6 × 4
// grid of 1 cm squares, bottom row fixed, top row pulled up at 0.1 m/s
// (ramped over 20 µs) with a slight sideways drift, contact on, Δt half the
// estimate. With interface bonds (n_ip = 8, scatter 0.1, seed 5) the snapshot
// after 3000 steps has yielded, resting and broken bonds; with beam bonds
// (seed 99) some beams have broken.
inline std::unique_ptr<Solver> legacy_solver(bool beams) {
  const ParticleMesh mesh = square_grid(6, 4, 0.01);
  std::vector<double> position;
  Particles particles = make_particles(mesh, 2500.0, position);
  update_world_vertices(particles, position);
  GroupConfig bottom, top;
  bottom.name = "bottom";
  bottom.select = GroupSelect::ids;
  bottom.ids = {0, 1, 2, 3, 4, 5};
  bottom.x.mode = bottom.y.mode = bottom.rotation.mode = DofMode::fixed;
  top.name = "top";
  top.select = GroupSelect::ids;
  top.ids = {18, 19, 20, 21, 22, 23};
  top.x.mode = top.y.mode = DofMode::velocity;
  top.rotation.mode = DofMode::fixed;
  top.x.history = {0.0, 0.0, 20e-6, 0.1, 1.0, 0.1};
  top.y.history = {0.0, 0.0, 20e-6, 0.5, 1.0, 0.5};
  std::vector<Group> groups{resolve_group(bottom, "bottom", particles, position),
                            resolve_group(top, "top", particles, position)};
  SolverSettings settings;
  settings.contact.stiffness = 1e9;
  settings.contact.friction = 0.3;
  settings.contact.damping_normal = 1e3;
  settings.contact.damping_tangential = 1e4;
  BondConfig cfg = paper_bonds(8);
  cfg.interface.scatter = 0.1;
  std::uint64_t seed = 5;
  if (beams) {
    cfg.model = BondModelKind::beam;
    cfg.beam = LegacyBeamCase{}.cfg;
    seed = 99;
  }
  auto solver = std::make_unique<Solver>(std::move(particles), std::move(position), settings, std::move(groups),
                                         make_bond_model(mesh, cfg, seed));
  solver->set_time_step(0.5 * solver->critical_time_step());
  return solver;
}

} // namespace dem::test
