// Verification ladder, steps 3 and 4: the interface model inside the solver
// (libdem/solver), with the contact law and the time stepping.
#include "bond_fixtures.hpp"

#include "libdem/solver/solver.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>

using namespace dem;
using dem::test::paper_bonds;
using dem::test::square_grid;

namespace {

constexpr double a = 0.01;     // 1 cm particles
constexpr double dt = 5e-7;    // s, the paper's time step
constexpr double rho = 2500.0; // kg/m³

GroupConfig fixed_group(std::vector<double> ids) {
  GroupConfig g;
  g.name = "fixed";
  g.select = GroupSelect::ids;
  g.ids = std::move(ids);
  g.x.mode = g.y.mode = g.rotation.mode = DofMode::fixed;
  return g;
}

Solver make_solver(const ParticleMesh& mesh, const std::vector<GroupConfig>& group_cfgs,
                   std::unique_ptr<BondModel> bonds, const ContactLaw& contact) {
  std::vector<double> position;
  Particles particles = make_particles(mesh, rho, position);
  update_world_vertices(particles, position);
  std::vector<Group> groups;
  for (std::size_t g = 0; g < group_cfgs.size(); ++g)
    groups.push_back(resolve_group(group_cfgs[g], "groups[" + std::to_string(g) + "]", particles, position));
  SolverSettings settings;
  settings.contact = contact;
  Solver s(std::move(particles), std::move(position), settings, std::move(groups), std::move(bonds));
  s.set_time_step(dt);
  return s;
}

// Two-to-ten-particle scenes: one thread (forking per stage costs more than
// the work, and much more on a loaded machine).
struct OneThread {
  int before = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(before); }
};

} // namespace

TEST_CASE("a fully softened interface then compressed behaves exactly like a never-bonded pair",
          "[bonds][solver]") {
  // Master fixed; the slave opens at 1 m/s for 150 µs (beyond Δu_n^p = 99 µm,
  // so the interface detaches), then turns round within 20 µs and closes at
  // 1 m/s while sliding at 0.2 m/s until it overlaps its neighbour by ~90 µm. Both dofs are
  // prescribed, so both runs see the same poses and must give the same
  // interaction forces once the bond is gone.
  const OneThread one_thread;
  const ParticleMesh mesh = square_grid(2, 1, a);
  GroupConfig pull;
  pull.name = "pull";
  pull.select = GroupSelect::ids;
  pull.ids = {1};
  pull.x.mode = pull.y.mode = DofMode::velocity;
  pull.rotation.mode = DofMode::fixed;
  const double t1 = 150e-6, t2 = 400e-6;
  const double tr = 20e-6; // smooth reversal (the solver's energy check rejects velocity jumps)
  pull.x.history = {0.0, 1.0, t1, 1.0, t1 + tr, -1.0, t2, -1.0};
  pull.y.history = {0.0, 0.0, t1, 0.0, t1 + tr, 0.2, t2, 0.2};
  ContactLaw contact; // paper §4: E_p = 100 kN/cm²; some friction and damping to exercise the law
  contact.stiffness = 1e9;
  contact.friction = 0.3;
  contact.damping_tangential = 1e4;
  contact.damping_normal = 1e3;
  const std::vector<GroupConfig> groups{fixed_group({0}), pull};

  Solver bonded = make_solver(mesh, groups, make_bond_model(mesh, paper_bonds(8), 1), contact);
  Solver plain = make_solver(mesh, groups, nullptr, contact);
  std::size_t broken_at = 0, compared = 0, touching = 0;
  double max_diff = 0.0, max_force = 0.0;
  const auto steps = static_cast<std::size_t>(std::llround(t2 / dt));
  for (std::size_t i = 1; i <= steps; ++i) {
    const StepResult ra = bonded.step(), rb = plain.step();
    INFO("step " << i << ": " << ra.message << " / " << rb.message);
    REQUIRE(ra.ok);
    REQUIRE(rb.ok);
    if (broken_at == 0 && !bonded.bonds()->intact(0)) broken_at = i;
    if (broken_at == 0) continue;
    const auto fa = bonded.interaction_force(), fb = plain.interaction_force();
    for (std::size_t k = 0; k < fa.size(); ++k) {
      max_diff = std::max(max_diff, std::abs(fa[k] - fb[k]));
      max_force = std::max(max_force, std::abs(fb[k]));
    }
    ++compared;
    touching += plain.contact_count() > 0 ? 1 : 0;
  }
  INFO("broken at step " << broken_at << ", compared " << compared << " steps, " << touching
                          << " in contact, max |Δf| " << max_diff << " of " << max_force);
  REQUIRE(broken_at > 0);
  CHECK(static_cast<double>(broken_at) * dt == Approx(99e-6).epsilon(0.02)); // opens at 1 m/s to Δu^p
  CHECK(touching > 100);        // the pair really was pressed together afterwards
  CHECK(max_force > 1e4);       // N/m: a real contact force
  CHECK(max_diff <= 1e-12 * max_force);
  CHECK(bonded.energy().bond_dissipated == Approx(59.4 * a).epsilon(0.01));
}

TEST_CASE("a row of particles pulled apart localises in one interface that dissipates G_f,n·h",
          "[bonds][solver]") {
  // The paper's first structural test (§4.4): a row one particle thick, the
  // left end fixed, the right end pulled at a velocity ramped up to 5 cm/s.
  // With ±10 % strength scatter the weakest interface localises; the others
  // unload elastically.
  const OneThread one_thread;
  const int n = 10;
  const ParticleMesh mesh = square_grid(n, 1, a);
  BondConfig cfg = paper_bonds(8);
  cfg.interface.scatter = 0.1;
  auto bonds = make_bond_model(mesh, cfg, 12345);
  const auto& model = dynamic_cast<const InterfaceBondModel&>(*bonds);
  std::size_t weakest = 0;
  for (std::size_t b = 1; b < model.size(); ++b)
    if (model.law(b).sigma_n_max < model.law(weakest).sigma_n_max) weakest = b;
  const double h = model.length(weakest);

  GroupConfig pull;
  pull.name = "pull";
  pull.select = GroupSelect::ids;
  pull.ids = {static_cast<double>(n - 1)};
  pull.x.mode = DofMode::velocity;
  pull.x.velocity = 0.05;
  pull.x.ramp_time = 2e-4;
  pull.y.mode = pull.rotation.mode = DofMode::fixed;
  ContactLaw contact;
  contact.stiffness = 1e9;
  Solver s = make_solver(mesh, {fixed_group({0}), pull}, std::move(bonds), contact);
  const BondModel& bm = *s.bonds();
  std::size_t after = 0;
  for (int i = 0; i < 20000 && after < 400; ++i) {
    const StepResult r = s.step();
    INFO("step " << i << ": " << r.message);
    REQUIRE(r.ok);
    if (bm.census().broken > 0) ++after;
  }
  const BondCensus c = bm.census();
  INFO("t = " << s.time() << " s, broken " << c.broken << ", yielding " << c.yielding << ", dissipated "
              << s.energy().bond_dissipated << " J/m, G_f,n h = " << 59.4 * h << ", balance error "
              << s.energy().balance_error());
  double others = 0.0; // largest ⟨κ⟩ of the interfaces that did not fail
  for (std::size_t b = 0; b < model.size(); ++b)
    if (b != weakest) others = std::max(others, model.mean_kappa(b));
  INFO("largest <kappa> elsewhere " << others);
  REQUIRE(c.broken == 1);
  CHECK(!bm.intact(weakest)); // it is the weakest interface that failed
  CHECK(others < 0.01);       // the others barely started to soften before it took over
  CHECK(s.energy().bond_dissipated == Approx(59.4 * h).epsilon(0.02));
  // And the solver's energy ledger closes (undamped: the released elastic
  // energy stays as kinetic energy).
  CHECK(std::abs(s.energy().balance_error()) < 1e-3 * 59.4 * h);
}
