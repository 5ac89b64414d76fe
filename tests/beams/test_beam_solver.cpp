// A broken beam pair behaves exactly like an unbonded pair in the solver
// (the standard contact law takes over); an intact beam does not.
#include "grid_mesh.hpp"
#include "libdem/bonds/beam_bonds.hpp"
#include "libdem/solver/solver.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

using namespace dem;

namespace {

// Pushes the slave of a rectangle pair into the fixed master (velocity ramped
// to 0.1 m/s over 50 µs) and records the x-reaction on the master over
// `steps` steps, and the slave's final displacement.
struct PushRun {
  std::vector<double> reaction;
  double displacement = 0.0;
};

PushRun push_history(std::unique_ptr<BondModel> bonds, const ParticleMesh& mesh, int steps) {
  std::vector<double> position;
  Particles p = make_particles(mesh, 2500.0, position);
  GroupConfig fixed;
  fixed.name = "master";
  fixed.select = GroupSelect::ids;
  fixed.ids = {0};
  fixed.x.mode = fixed.y.mode = fixed.rotation.mode = DofMode::fixed;
  GroupConfig pushed;
  pushed.name = "slave";
  pushed.select = GroupSelect::ids;
  pushed.ids = {1};
  pushed.x.mode = DofMode::velocity;
  pushed.x.velocity = -0.1;
  pushed.x.ramp_time = 5e-5;
  pushed.y.mode = pushed.rotation.mode = DofMode::fixed;
  std::vector<Group> groups{resolve_group(fixed, "groups[0]", p, position),
                            resolve_group(pushed, "groups[1]", p, position)};
  SolverSettings settings;
  settings.contact.stiffness = 1e9;
  Solver solver(std::move(p), position, settings, std::move(groups), std::move(bonds));
  solver.set_time_step(1e-7);
  PushRun run;
  for (int k = 0; k < steps; ++k) {
    const StepResult r = solver.step();
    INFO(r.message);
    REQUIRE(r.ok);
    run.reaction.push_back(solver.reaction(0)[0]);
  }
  run.displacement = -solver.mean_displacement(1)[0];
  return run;
}

} // namespace

TEST_CASE("a broken beam pair meets by contact exactly like an unbonded pair", "[beams]") {
  // Every dof is prescribed, so the poses are the same in every run and the
  // reactions show the interaction alone. With the default thresholds the
  // push breaks the beam in compression once |ε| = δ/l reaches ε_th (δ = 1 µm);
  // from the next step on the reactions must be those of an unbonded pair,
  // bit for bit.
  const ParticleMesh mesh = testing::rectangle_pair(0.01, 0.01);
  const BeamConfig cfg;
  const int steps = 2000; // 2e-4 s: the slave moves 17.5 µm into the master
  const PushRun free_run = push_history(nullptr, mesh, steps);
  const auto& unbonded = free_run.reaction;
  const double delta = free_run.displacement;
  REQUIRE(delta == Approx(0.1 * (2e-4 - 0.5 * 5e-5)).epsilon(1e-6));
  const auto breaking = push_history(std::make_unique<BeamBondModel>(mesh, cfg, 1), mesh, steps).reaction;
  REQUIRE(breaking.size() == unbonded.size());

  // The step at which the beam broke: the last one whose reaction differs.
  std::size_t last_different = 0;
  for (std::size_t k = 0; k < unbonded.size(); ++k)
    if (breaking[k] != unbonded[k]) last_different = k;
  // On the ramp the push is δ(t) = 0.1 m/s · t²/(2 · 50 µs): δ = ε_th·l = 1 µm
  // at t = 31.6 µs, step 316. The contact may join a step or two later (the
  // solver re-admits the pair at its next broad phase).
  INFO("last step with a different reaction: " << last_different);
  CHECK(last_different >= 315);
  CHECK(last_different <= 320);
  // The contact force at the end, E_p·A_p/d_c with A_p = δ × 1 cm and
  // d_c = d/2 (d: equivalent diameter of a 1 cm² square), Eq. (2).
  const double d = std::sqrt(4 * 1e-4 / std::numbers::pi);
  CHECK(-unbonded.back() == Approx(1e9 * delta * 0.01 / (d / 2)).epsilon(1e-6));
  CHECK(breaking.back() == unbonded.back());

  // An intact beam (thresholds out of reach) holds the fully prescribed pair
  // with its axial force E·h/l·δ = 1.2e10 N/m² × δ, and no contact acts.
  BeamConfig strong = cfg;
  strong.eps_th = strong.theta_th = 1.0;
  const auto intact = push_history(std::make_unique<BeamBondModel>(mesh, strong, 1), mesh, steps).reaction;
  CHECK(-intact.back() == Approx(1.2e10 * delta).epsilon(1e-6));
}

TEST_CASE("in the solver the beam's stored energy balances the work done on it", "[beams]") {
  // Master clamped, a constant force (axial and transverse) on the free
  // slave: the undamped pair oscillates about its static equilibrium, and
  // kinetic + beam elastic energy must equal the external work (energy
  // ledger), up to a time-discretisation error that falls as Δt². That holds
  // only if the stored energy is the potential of the beam's forces and
  // moments, rotations included.
  const ParticleMesh mesh = testing::rectangle_pair(0.01, 0.01);
  BeamConfig cfg;
  cfg.eps_th = cfg.theta_th = 1.0; // elastic throughout
  auto worst_relative_error = [&](double dt_fraction, int steps) {
    std::vector<double> position;
    Particles p = make_particles(mesh, 2500.0, position);
    GroupConfig fixed;
    fixed.name = "master";
    fixed.select = GroupSelect::ids;
    fixed.ids = {0};
    fixed.x.mode = fixed.y.mode = fixed.rotation.mode = DofMode::fixed;
    GroupConfig loaded;
    loaded.name = "slave";
    loaded.select = GroupSelect::ids;
    loaded.ids = {1};
    loaded.force = {4.0e3, 1.0e3, 0.0}; // N/m: below the breaking load even with dynamic overshoot
    std::vector<Group> groups{resolve_group(fixed, "groups[0]", p, position),
                              resolve_group(loaded, "groups[1]", p, position)};
    Solver solver(std::move(p), position, SolverSettings{}, std::move(groups),
                  std::make_unique<BeamBondModel>(mesh, cfg, 1));
    solver.set_time_step(dt_fraction * solver.critical_time_step());
    double max_error = 0.0, max_work = 0.0, max_elastic = 0.0;
    for (int k = 0; k < steps; ++k) {
      REQUIRE(solver.step().ok);
      max_error = std::max(max_error, std::abs(solver.energy().balance_error()));
      max_work = std::max(max_work, std::abs(solver.energy().external_work));
      max_elastic = std::max(max_elastic, solver.energy().bond_elastic);
    }
    REQUIRE(max_elastic > 0.1 * max_work); // the beam really stores the work
    return max_error / max_work;
  };
  const double coarse = worst_relative_error(0.1, 2000);
  const double fine = worst_relative_error(0.05, 4000); // the same simulated time
  CHECK(fine <= 1e-3);
  CHECK(coarse / fine == Approx(4.0).margin(1.0)); // second order in Δt
}
