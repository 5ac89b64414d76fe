// Stability under the extreme contrasts of the artificial microstructure
// (issue 9 §2a, paper §5.1 Eq. 21): aggregate bonds 100× stronger and 2.8×
// stiffer than the matrix, the interface layer 4× weaker. A 10 × 10 lattice of
// 1 cm squares with a 4 × 4 aggregate in its middle is torn apart by an initial
// uniform stretching velocity field (free in space, no groups, undamped): the
// matrix and interface-layer bonds soften and break, the aggregate stays whole,
// the fragments then fly apart and rattle through the undamped contact law.
// Numbers in docs/accuracy.md §3.
#include "../bonds/bond_fixtures.hpp"

#include "libdem/solver/solver.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

using namespace dem;

namespace {

constexpr int kN = 10;         // particles per side
constexpr double kSide = 0.01; // m

struct OneThread {
  int before = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(before); }
};

// The lattice with (with_aggregate) or without the 4 × 4 aggregate at columns
// and rows 3..6, aggregate id 0.
ParticleMesh contrast_mesh(bool with_aggregate) {
  ParticleMesh m = test::square_grid(kN, kN, kSide);
  if (with_aggregate)
    for (int j = 3; j <= 6; ++j)
      for (int i = 3; i <= 6; ++i) {
        m.phase[static_cast<std::size_t>(j * kN + i)] = 1;
        m.aggregate_id[static_cast<std::size_t>(j * kN + i)] = 0;
      }
  return m;
}

// Paper §5 classes: matrix values and Eq. (21) ratios are the defaults of
// PhaseParameters; no scatter, n_ip = 4.
BondConfig contrast_bonds() {
  BondConfig c = test::paper_bonds(4);
  c.phases.mode = PhasesMode::on;
  return c;
}

std::unique_ptr<Solver> contrast_solver(Scheme scheme, bool with_aggregate) {
  const ParticleMesh mesh = contrast_mesh(with_aggregate);
  std::vector<double> position;
  Particles particles = make_particles(mesh, 2500.0, position);
  SolverSettings settings;
  settings.scheme = scheme;
  settings.contact.stiffness = 1e9;
  return std::make_unique<Solver>(std::move(particles), std::move(position), settings, std::vector<Group>{},
                                  make_bond_model(mesh, contrast_bonds(), 1));
}

struct TearOutcome {
  std::size_t broken[kInterfaceClassCount] = {0, 0, 0};
  std::size_t total[kInterfaceClassCount] = {0, 0, 0};
  double worst_balance = 0.0; // max |balance error| / initial kinetic energy
  double dissipated = 0.0;    // bond dissipation at the end / initial kinetic energy
  std::size_t contacts_seen = 0;
};

// Tears the lattice with v_y = v0 (y − y_c)/(H/2) (v0 = 3 m/s: 37.5 J/m of
// kinetic energy against ≈ 5 J/m to break a row of ten matrix bonds in mode I)
// for 2 ms at dt_fraction × the scheme's critical step.
TearOutcome tear(Scheme scheme, double dt_fraction) {
  auto s = contrast_solver(scheme, true);
  const double half = 0.5 * kN * kSide;
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      const double y = (j + 0.5) * kSide;
      s->set_initial_velocity(static_cast<std::size_t>(j * kN + i), {0.0, 3.0 * (y - half) / half}, 0.0);
    }
  s->set_time_step(dt_fraction * s->critical_time_step());
  const double e0 = s->energy().kinetic;
  TearOutcome o;
  const auto steps = static_cast<std::size_t>(std::ceil(2e-3 / s->time_step()));
  for (std::size_t k = 0; k < steps; ++k) {
    const StepResult r = s->step();
    INFO(scheme_name(scheme) << " at " << dt_fraction << ", step " << k << ": " << r.message);
    REQUIRE(r.ok);
    o.worst_balance = std::max(o.worst_balance, std::abs(s->energy().balance_error()) / e0);
    o.contacts_seen = std::max(o.contacts_seen, s->contact_count());
  }
  for (double v : s->position()) REQUIRE(std::isfinite(v));
  for (double v : s->velocity()) REQUIRE(std::isfinite(v));
  std::vector<std::int32_t> cls;
  REQUIRE(s->bonds()->bond_classes(cls));
  for (std::size_t b = 0; b < s->bonds()->size(); ++b) {
    const auto c = static_cast<std::size_t>(cls[b]);
    ++o.total[c];
    if (!s->bonds()->intact(b)) ++o.broken[c];
  }
  o.dissipated = s->energy().bond_dissipated / e0;
  return o;
}

} // namespace

TEST_CASE("the critical-step estimate follows the 2.8x stiffer aggregate bonds", "[stability][contrast]") {
  // Δt_crit ∝ sqrt(m / ΣK) (a Gershgorin bound on ω_max): a particle inside
  // the aggregate has four (a) bonds, 2.8× the stiffness of a matrix particle's
  // four (m) bonds, so the estimate must shrink by 1/sqrt(2.8) = 0.598.
  // Missing the class stiffness here would give a step 1.67× too large.
  for (Scheme scheme : {Scheme::verlet, Scheme::gear6}) {
    const double matrix_only = contrast_solver(scheme, false)->critical_time_step();
    const double with_aggregate = contrast_solver(scheme, true)->critical_time_step();
    INFO(scheme_name(scheme) << ": " << matrix_only << " s without, " << with_aggregate << " s with the aggregate");
    CHECK(with_aggregate / matrix_only == Approx(1.0 / std::sqrt(2.8)).epsilon(0.03));
  }
}

TEST_CASE("strength ratio 100, stiffness ratio 2.8: torn apart without NaN or blow-up, energy balance within 1 %",
          "[stability][contrast]") {
  const OneThread one;
  struct Case {
    Scheme scheme;
    double dt_fraction;
  };
  // Verlet at 0.25 and 1.0 (the default) of its estimate, Gear 6 at 1.0 and
  // 2.0 (the paper's 5e-7 s is ≈ 2.8 on the §4 plates).
  for (const Case c : {Case{Scheme::verlet, 0.25}, Case{Scheme::verlet, 1.0}, Case{Scheme::gear6, 1.0},
                       Case{Scheme::gear6, 2.0}}) {
    const TearOutcome o = tear(c.scheme, c.dt_fraction);
    INFO(scheme_name(c.scheme) << " at " << c.dt_fraction << " dt_crit: broken a/m/i " << o.broken[0] << "/"
                               << o.broken[1] << "/" << o.broken[2] << " of " << o.total[0] << "/" << o.total[1] << "/"
                               << o.total[2] << ", worst balance " << o.worst_balance << ", dissipated "
                               << o.dissipated << ", contacts " << o.contacts_seen);
    // The aggregate is 100× stronger: the crack must go around it.
    CHECK(o.broken[static_cast<std::size_t>(InterfaceClass::aggregate)] == 0);
    CHECK(o.broken[static_cast<std::size_t>(InterfaceClass::matrix)] +
              o.broken[static_cast<std::size_t>(InterfaceClass::interface_layer)] >=
          static_cast<std::size_t>(kN)); // at least one crack across the specimen
    CHECK(o.dissipated > 0.05);
    CHECK(o.worst_balance < 0.01);
  }
}
