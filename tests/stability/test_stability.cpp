// Stability stress tests (issue 9 §2): the time step swept to and beyond the
// estimated critical step for each integrator on a bonded lattice with the
// paper's interface model, and long undamped elastic runs (energy drift).
// The numbers are documented in docs/performance.md.
//
// Scene: an 8 × 8 lattice of 1 cm squares joined by interfaces (paper §4
// parameters, no scatter), free in space, started with small pseudo-random
// velocities (1 mm/s: displacements ~1e-9 m, far below yield, so the run is
// linear elastic and undamped). All bonds stay intact, so the solver does no
// contact detection (tested in tests/solver).
#include "../bonds/bond_fixtures.hpp"

#include "libdem/solver/solver.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

using namespace dem;

namespace {

struct OneThread {
  int before = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(before); }
};

std::unique_ptr<Solver> lattice(Scheme scheme, int n) {
  const ParticleMesh mesh = test::square_grid(n, n, 0.01);
  std::vector<double> position;
  Particles particles = make_particles(mesh, 2500.0, position);
  SolverSettings settings;
  settings.scheme = scheme;
  settings.contact.stiffness = 1e9;
  auto bonds = make_bond_model(mesh, test::paper_bonds(4), 1);
  auto s = std::make_unique<Solver>(std::move(particles), std::move(position), settings, std::vector<Group>{},
                                    std::move(bonds));
  // Deterministic pseudo-random velocities and spins (a linear congruential
  // generator, so the test does not depend on a library's distribution).
  std::uint64_t state = 12345;
  auto uniform = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0 * 2.0 - 1.0;
  };
  for (std::size_t i = 0; i < s->particle_count(); ++i) {
    const double vx = 1e-3 * uniform(), vy = 1e-3 * uniform(), w = 0.1 * uniform();
    s->set_initial_velocity(i, {vx, vy}, w);
  }
  return s;
}

struct Outcome {
  bool stopped = false;     // the solver reported an instability
  std::size_t stop_step = 0;
  std::string message;
  double growth = 0.0;      // max KE over the last tenth / max KE over the first tenth
  double drift = 0.0;       // |KE + bond elastic − initial| / initial at the end
  double balance = 0.0;     // |energy balance error| / initial energy, max over the run
};

Outcome run(Scheme scheme, double dt_factor, std::size_t steps, int n = 8) {
  auto s = lattice(scheme, n);
  s->set_time_step(dt_factor * s->critical_time_step());
  const double e0 = s->energy().kinetic + s->energy().bond_elastic;
  Outcome o;
  double first = 0.0, last = 0.0;
  const std::size_t tenth = std::max<std::size_t>(1, steps / 10);
  for (std::size_t k = 0; k < steps; ++k) {
    const StepResult r = s->step();
    if (!r.ok) {
      o.stopped = true;
      o.stop_step = s->step_count();
      o.message = r.message;
      return o;
    }
    const double ke = s->energy().kinetic;
    if (k < tenth) first = std::max(first, ke);
    if (k >= steps - tenth) last = std::max(last, ke);
    o.balance = std::max(o.balance, std::abs(s->energy().balance_error()) / e0);
  }
  o.growth = last / first;
  o.drift = std::abs(s->energy().kinetic + s->energy().bond_elastic - e0) / e0;
  return o;
}

// Largest Δt/Δt_crit (bisection to 2 %) at which `steps` steps stay bounded:
// no instability stop and the kinetic energy envelope grows by < 10 %.
double measured_limit(Scheme scheme, std::size_t steps) {
  double lo = 0.5, hi = 8.0;
  while (hi / lo > 1.02) {
    const double mid = std::sqrt(lo * hi);
    const Outcome o = run(scheme, mid, steps);
    if (!o.stopped && o.growth < 1.1) lo = mid;
    else hi = mid;
  }
  return lo;
}

} // namespace

TEST_CASE("the measured stability limit of each integrator agrees with the estimate", "[stability]") {
  // critical_time_step() = h_s/ω_max with a Gershgorin bound on ω_max (and
  // max(K_n, K_t) for both directions), so the true limit can only be at or
  // above it. Measured on this lattice: verlet 1.74, gear4 1.76 (bisection,
  // 4000 steps), gear6 2.43 (20000 steps: beyond its limit gear6 grows only
  // slowly, so a longer window is needed to see it). The bound is thus
  // conservative by a factor < 2 for the stable schemes; gear6's larger
  // ratio reflects its weak, slow instability (docs/solver.md).
  const OneThread one;
  for (Scheme scheme : {Scheme::verlet, Scheme::gear4, Scheme::gear6}) {
    const bool gear6 = scheme == Scheme::gear6;
    const double limit = measured_limit(scheme, gear6 ? 20000 : 4000);
    INFO(scheme_name(scheme) << ": measured limit " << limit << " x the estimate");
    CHECK(limit >= 0.98);
    CHECK(limit <= (gear6 ? 3.0 : 2.0));
  }
}

TEST_CASE("a run beyond the critical step is stopped within a few steps with a clear message", "[stability]") {
  // Verlet and gear4 at 2× the estimate (above their measured limit of
  // ~1.75×) stop within a handful of steps (measured: 2 and 7); gear6 at 6×
  // (measured: 10 steps; at 4× its slow growth takes ~500 steps).
  const OneThread one;
  struct Case {
    Scheme scheme;
    double factor;
    std::size_t within;
    const char* ratio;
  };
  for (const Case c : {Case{Scheme::verlet, 2.0, 10, "dt/dt_crit = 2"}, Case{Scheme::gear4, 2.0, 20, "dt/dt_crit = 2"},
                       Case{Scheme::gear6, 6.0, 30, "dt/dt_crit = 6"}}) {
    const Outcome o = run(c.scheme, c.factor, 2000);
    INFO(scheme_name(c.scheme) << ": " << o.message);
    REQUIRE(o.stopped);
    CHECK(o.stop_step <= c.within);
    CHECK(o.message.find(c.ratio) != std::string::npos);
    CHECK(o.message.find("step ") != std::string::npos);
  }
  // Just below the measured limits the runs stay bounded (no false alarm).
  CHECK_FALSE(run(Scheme::verlet, 1.6, 4000).stopped);
  CHECK_FALSE(run(Scheme::gear6, 2.0, 4000).stopped);
}

TEST_CASE("long undamped elastic runs: no energy drift, balance closed", "[stability]") {
  // 2e4 steps at Δt = 0.1·Δt_crit, pinned (the former default; docs/performance.md has the
  // drift per 1e5 steps from bench_perf). Verlet is symplectic (bounded
  // energy error); Gear damps or amplifies weakly at this step.
  const OneThread one;
  for (Scheme scheme : {Scheme::verlet, Scheme::gear4, Scheme::gear5, Scheme::gear6}) {
    const Outcome o = run(scheme, 0.1, 20000);
    INFO(scheme_name(scheme) << ": drift " << o.drift << ", balance " << o.balance << ", growth " << o.growth);
    REQUIRE_FALSE(o.stopped);
    CHECK(o.drift < 1e-2);
    CHECK(o.balance < 1e-2);
  }
}

TEST_CASE("integrator passes split over threads give bit-identical states", "[stability][threads]") {
  // 152 × 152 particles = 69,312 dofs: above the 65,536-dof threshold at
  // which gear.cpp and verlet.cpp run their passes in parallel.
  for (Scheme scheme : {Scheme::verlet, Scheme::gear6}) {
    std::vector<double> state[2];
    for (int threads : {1, 2}) {
      const int before = omp_get_max_threads();
      omp_set_num_threads(threads);
      auto s = lattice(scheme, 152);
      s->set_time_step(0.5 * s->critical_time_step());
      for (int k = 0; k < 10; ++k) REQUIRE(s->step().ok);
      auto& out = state[threads - 1];
      out.assign(s->position().begin(), s->position().end());
      out.insert(out.end(), s->velocity().begin(), s->velocity().end());
      omp_set_num_threads(before);
    }
    INFO(scheme_name(scheme));
    REQUIRE(state[0].size() == state[1].size());
    CHECK(std::memcmp(state[0].data(), state[1].data(), state[0].size() * sizeof(double)) == 0);
  }
}

namespace {

// Centre particle of a 5 × 5 lattice shot upwards at 50 m/s: its interfaces
// soften and detach (9 of the 40 break), it then hits and rattles against its
// former neighbours through the contact law (contact detection switches on
// for it alone). Undamped contacts, so the energy must stay with the kinetic,
// elastic and dissipated (bond fracture) terms. Returns the worst relative
// energy-balance error over 4000 steps.
double torn_particle_balance(Scheme scheme, double factor) {
  const ParticleMesh mesh = test::square_grid(5, 5, 0.01);
  std::vector<double> position;
  Particles particles = make_particles(mesh, 2500.0, position);
  SolverSettings settings;
  settings.scheme = scheme;
  settings.contact.stiffness = 1e9;
  Solver s(std::move(particles), std::move(position), settings, std::vector<Group>{},
           make_bond_model(mesh, test::paper_bonds(4), 1));
  s.set_initial_velocity(12, {0.0, 50.0}, 0.0);
  s.set_time_step(factor * s.critical_time_step());
  const double e0 = s.energy().kinetic;
  double worst = 0.0;
  for (int k = 0; k < 4000; ++k) {
    const StepResult r = s.step();
    INFO(scheme_name(scheme) << " at " << factor << ": " << r.message);
    REQUIRE(r.ok);
    worst = std::max(worst, std::abs(s.energy().balance_error()) / e0);
  }
  std::size_t broken = 0;
  for (std::size_t b = 0; b < s.bonds()->size(); ++b)
    if (!s.bonds()->intact(b)) ++broken;
  CHECK(broken >= 4); // at least the centre particle's own four
  CHECK(s.candidate_count() > 0);
  for (double v : s.position()) REQUIRE(std::isfinite(v));
  return worst;
}

} // namespace

TEST_CASE("a particle torn out of its interfaces: no NaN, no blow-up, energy balance within 1 %", "[stability]") {
  // Measured worst balance errors: verlet 6.1e-2 (Δt = 1.0 Δt_crit),
  // 1.4e-2 (0.5), 3.4e-3 (0.25), 5.3e-4 (0.1); gear6 6.2e-4 (0.5), 8.2e-3
  // (2.0). Verlet's error is second order in Δt (halving Δt divides it by
  // ≈ 4), so the 1 % budget limits Verlet to ≈ 0.4 Δt_crit in such events.
  const OneThread one;
  const double verlet_half = torn_particle_balance(Scheme::verlet, 0.5);
  const double verlet_quarter = torn_particle_balance(Scheme::verlet, 0.25);
  CHECK(verlet_quarter < 0.01);
  CHECK(verlet_half / verlet_quarter == Approx(4.0).margin(1.5));
  CHECK(torn_particle_balance(Scheme::gear6, 0.5) < 0.01);
  CHECK(torn_particle_balance(Scheme::gear6, 2.0) < 0.01);
}

namespace {

// Four 1 cm cells around a point split into two nearly coincident vertices
// A = c − (δ, δ), B = c + (δ, δ): the lower-right and upper-left cells (both
// pentagons) then share the tiny edge AB of length 2√2·δ, the Voronoi
// degeneracy that makes tiny interfaces.
ParticleMesh split_vertex_mesh(double delta) {
  const double a = 0.01;
  ParticleMesh m;
  m.points = {{0, 0}, {a, 0}, {2 * a, 0}, {0, a}, {a - delta, a - delta}, {a + delta, a + delta},
              {2 * a, a}, {0, 2 * a}, {a, 2 * a}, {2 * a, 2 * a}};
  const std::vector<std::vector<std::int64_t>> cells = {
      {0, 1, 4, 3}, {1, 2, 6, 5, 4}, {3, 4, 5, 8, 7}, {5, 6, 9, 8}}; // LL, LR, UL, UR (ccw)
  m.offsets = {0};
  for (const auto& c : cells) {
    for (auto q : c) m.vertices.push_back(q);
    m.offsets.push_back(static_cast<std::int64_t>(m.vertices.size()));
    m.particle_id.push_back(static_cast<std::int32_t>(m.particle_id.size()));
    m.phase.push_back(0);
    m.aggregate_id.push_back(-1);
  }
  m.bounds[2] = m.bounds[3] = 2 * a;
  return m;
}

} // namespace

TEST_CASE("tiny interfaces from nearly coincident vertices: no NaN, no blow-up, energy balance within 1 %",
          "[stability]") {
  // Measured: 5 interfaces for every δ (the tiny one is kept); worst balance
  // 3.1e-3 (verlet, 0.25 Δt_crit) and 6.8e-4 (gear6, 0.5 Δt_crit), the same
  // for δ = 1e-6, 1e-9 and 1e-12 m; Δt_crit is unchanged by the tiny edge.
  const OneThread one;
  for (double delta : {1e-6, 1e-9, 1e-12}) {
    for (Scheme scheme : {Scheme::verlet, Scheme::gear6}) {
      const ParticleMesh mesh = split_vertex_mesh(delta);
      std::vector<double> position;
      Particles particles = make_particles(mesh, 2500.0, position);
      SolverSettings settings;
      settings.scheme = scheme;
      settings.contact.stiffness = 1e9;
      Solver s(std::move(particles), std::move(position), settings, std::vector<Group>{},
               make_bond_model(mesh, test::paper_bonds(4), 1));
      INFO("delta " << delta << ", " << scheme_name(scheme) << ", bonds " << s.bonds()->size());
      CHECK(s.bonds()->size() >= 4); // the four unit edges (the tiny one may be merged away)
      s.set_initial_velocity(1, {0.5, -0.3}, 20.0); // shake the lower-right pentagon hard
      s.set_time_step((scheme == Scheme::verlet ? 0.25 : 0.5) * s.critical_time_step());
      const double e0 = s.energy().kinetic;
      double worst = 0.0;
      for (int k = 0; k < 4000; ++k) {
        const StepResult r = s.step();
        INFO(r.message);
        REQUIRE(r.ok);
        worst = std::max(worst, std::abs(s.energy().balance_error()) / e0);
      }
      for (double v : s.position()) REQUIRE(std::isfinite(v));
      INFO("worst balance " << worst);
      CHECK(worst < 0.01);
    }
  }
}
