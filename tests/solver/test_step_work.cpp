// The step does only the work a scene needs (issue 9 §3), counted by the
// StageProfile counters: bounding-circle pre-test before the polygon
// clipping, world vertices only for particles in near pairs, candidate list
// rebuilt only when the skin is used up, no contact detection among intact
// bonded particles; and the parallel gather gives the same bits on 1 and 2
// threads with contacts and breaking bonds.
#include "libdem/io/snapshot.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <omp.h>

using namespace dem;

namespace {

// Two 1 cm squares side by side, `gap` apart (negative: overlapping), at rest,
// no gravity. Bounding-circle radius 0.01/√2; default skin 0.1·d_eq with
// d_eq = 2·√(1e-4/π) ≈ 1.128 cm.
std::unique_ptr<Solver> pair_at_rest(double gap) {
  SolverSettings s;
  s.contact.stiffness = 1e9;
  auto solver = test::make_solver(square_grid_mesh(2, 1, 0.01, gap), s);
  solver->set_time_step(1e-8);
  return solver;
}

std::string state_bytes(const Solver& s) {
  Snapshot snap;
  s.save_state(snap);
  return snap.encode();
}

} // namespace

TEST_CASE("the bounding-circle test keeps apart pairs out of the clipping", "[solver][work]") {
  const double r = 0.01 / std::sqrt(2.0), skin = 0.1 * 2.0 * std::sqrt(1e-4 / M_PI);
  constexpr std::size_t steps = 50;
  SECTION("candidates whose circles are apart: no vertex update, no clipping") {
    const double gap = 0.5 * (2.0 * r + 2.0 * r + skin) - 0.01; // centre distance between 2r and 2r + skin
    auto s = pair_at_rest(gap);
    for (std::size_t n = 0; n < steps; ++n) REQUIRE(s->step().ok);
    CHECK(s->candidate_count() == 1);
    CHECK(s->profile().pair_tests == steps);
    CHECK(s->profile().overlap_tests == 0);
    CHECK(s->profile().rotations == 0);
    CHECK(s->profile().contact_evaluations == 0);
  }
  SECTION("circles overlap, squares do not: clipped, no contact force") {
    auto s = pair_at_rest(0.002); // centre distance 1.2 cm < 2r = 1.414 cm
    for (std::size_t n = 0; n < steps; ++n) REQUIRE(s->step().ok);
    CHECK(s->profile().overlap_tests == steps);
    CHECK(s->profile().rotations == 2 * steps);
    CHECK(s->profile().contact_evaluations == 0);
    CHECK(s->contact_count() == 0);
  }
  SECTION("overlapping squares: one contact-law call per step") {
    auto s = pair_at_rest(-1e-4);
    for (std::size_t n = 0; n < steps; ++n) REQUIRE(s->step().ok);
    CHECK(s->profile().contact_evaluations == steps);
    CHECK(s->contact_count() == 1);
  }
}

TEST_CASE("only the particles of near candidate pairs get their vertices refreshed", "[solver][work]") {
  // Two overlapping squares and a third one 1 m away.
  ParticleMesh mesh = square_grid_mesh(2, 1, 0.01, -1e-4);
  add_particle(mesh, {{1.0, 0.0}, {1.01, 0.0}, {1.01, 0.01}, {1.0, 0.01}});
  SolverSettings s;
  auto solver = test::make_solver(mesh, s);
  solver->set_time_step(1e-8);
  solver->set_initial_velocity(2, {0.0, 0.0}, 5.0); // spinning, but alone
  for (int n = 0; n < 20; ++n) REQUIRE(solver->step().ok);
  CHECK(solver->candidate_count() == 1);
  CHECK(solver->profile().rotations == 2 * 20);
}

TEST_CASE("the candidate list is rebuilt only when the skin is used up", "[solver][work]") {
  // Two squares 5 cm apart; particle 0 moves away at 1 m/s (no force acts, so
  // Gear 6 moves it exactly at constant speed). The list must be rebuilt each
  // time it has moved more than skin/2 since the last rebuild: after a
  // distance D, floor(D/(skin/2)) rebuilds.
  for (double speed : {0.0, 1.0}) {
    auto s = pair_at_rest(0.05);
    s->set_initial_velocity(0, {-speed, 0.0}, 0.0);
    s->set_time_step(1e-6);
    constexpr int steps = 10000; // 1 cm at 1 m/s
    for (int n = 0; n < steps; ++n) REQUIRE(s->step().ok);
    const double half = 0.5 * s->skin();
    const auto expected = static_cast<std::size_t>(std::floor(speed * 1e-6 * steps / half));
    CHECK(s->profile().rebuilds + 1 >= expected);
    CHECK(s->profile().rebuilds <= expected + 1);
    if (speed == 0.0) CHECK(s->profile().rebuilds == 0);
    else CHECK(expected > 10);
  }
}

TEST_CASE("an intact bonded specimen makes no pair test and no vertex update", "[solver][work]") {
  ParticleMesh mesh = square_grid_mesh(3, 3, 0.01, 0.0);
  std::vector<double> pos;
  Particles p = make_particles(mesh, 2500.0, pos);
  std::vector<std::pair<int, int>> pairs;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      if (i < 2) pairs.push_back({j * 3 + i, j * 3 + i + 1});
      if (j < 2) pairs.push_back({j * 3 + i, (j + 1) * 3 + i});
    }
  auto bonds = std::make_unique<test::LinearSpringBonds>(pairs, pos, 9, 1e6, 1.0);
  Solver solver(std::move(p), pos, SolverSettings{}, {}, std::move(bonds));
  solver.set_time_step(0.5 * solver.critical_time_step());
  solver.set_initial_velocity(4, {0.01, 0.0}, 1.0);
  for (int n = 0; n < 100; ++n) REQUIRE(solver.step().ok);
  CHECK(solver.profile().pair_tests == 0);
  CHECK(solver.profile().rotations == 0);
  CHECK(solver.profile().rebuilds == 0);
  CHECK(solver.profile().report().find("0 pair tests") != std::string::npos);
}

TEST_CASE("parallel gather with contacts and breaking bonds: same bits on 1 and 2 threads", "[solver][work]") {
  // 12 × 12 overlapping squares, neighbours joined by springs that break at
  // 0.2 % of the pitch, shaken at ~1 m/s: bonds break and contacts form, and
  // every parallel stage is forced on (thresholds 0).
  std::string bytes[2];
  std::size_t contacts[2] = {0, 0}, broken[2] = {0, 0};
  const std::size_t nx = 12;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    ParticleMesh mesh = square_grid_mesh(nx, nx, 0.01, -1e-5);
    std::vector<double> pos;
    Particles p = make_particles(mesh, 2500.0, pos);
    std::vector<std::pair<int, int>> pairs;
    for (std::size_t j = 0; j < nx; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        const auto a = static_cast<int>(j * nx + i);
        if (i + 1 < nx) pairs.push_back({a, a + 1});
        if (j + 1 < nx) pairs.push_back({a, a + static_cast<int>(nx)});
      }
    auto bonds = std::make_unique<test::LinearSpringBonds>(pairs, pos, nx * nx, 1e7, 2e-5);
    SolverSettings st;
    st.contact.stiffness = 1e6; // the time step is set by the bonds (contacts are not yet there)
    st.contact.damping_normal = 1e3;
    st.contact.friction = 0.3;
    st.contact.damping_tangential = 1e3;
    st.gravity = {0.0, -9.81};
    st.parallel_min_pairs = 0;
    st.parallel_min_particles = 0;
    st.parallel_min_gather_particles = 0;
    Solver s(std::move(p), pos, st, {}, std::move(bonds));
    s.set_time_step(0.3 * s.critical_time_step());
    for (std::size_t i = 0; i < nx * nx; ++i) {
      const double a = static_cast<double>(i);
      s.set_initial_velocity(i, {std::sin(1.3 * a), std::cos(0.7 * a)}, 20.0 * std::sin(2.1 * a));
    }
    for (int n = 0; n < 1500; ++n) {
      const StepResult r = s.step();
      INFO(r.message);
      REQUIRE(r.ok);
    }
    contacts[threads - 1] = s.contact_count();
    broken[threads - 1] = s.bonds()->census().broken;
    bytes[threads - 1] = state_bytes(s);
  }
  omp_set_num_threads(2);
  CHECK(broken[0] > 20);
  CHECK(contacts[0] > 20);
  CHECK(contacts[0] == contacts[1]);
  CHECK(broken[0] == broken[1]);
  CHECK(bytes[0] == bytes[1]);
}

TEST_CASE("the small-angle series for cos and sin is accurate to an ulp", "[solver][work]") {
  // Below |θ| = 1/8 the series replaces std::cos/std::sin (geometry/rotation.hpp).
  double worst = 0.0;
  for (int k = -1000; k <= 1000; ++k) {
    const double t = 0.125 * k / 1000.0 * (1.0 - 1e-12);
    double c, s;
    cos_sin(t, c, s);
    worst = std::max({worst, std::abs(c - std::cos(t)), std::abs(s - std::sin(t))});
  }
  CHECK(worst <= 2.3e-16); // one ulp of numbers near 1 is 2.2e-16
  double c, s;
  cos_sin(0.5, c, s); // above the limit: the library functions
  CHECK(c == std::cos(0.5));
  CHECK(s == std::sin(0.5));
}

TEST_CASE("separating edges of two convex polygons", "[solver][work][geometry]") {
  const std::vector<Vec2> a{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  auto shifted = [&](double dx, double dy) {
    std::vector<Vec2> b = a;
    for (Vec2& v : b) v += Vec2{dx, dy};
    return b;
  };
  // b to the right of a, 1e-3 apart: a's right edge (edge 1) or b's left edge (edge 4 + 3).
  const auto right = shifted(1.001, 0.2);
  const int e = separating_edge(a, right, -1);
  CHECK((e == 1 || e == 7));
  CHECK(separating_edge(a, right, 7) == 7); // the hint is kept while it separates
  // Overlapping, touching, or apart by less than the 1e-9 margin: no separating edge.
  CHECK(separating_edge(a, shifted(0.999, 0.2), -1) == -1);
  CHECK(separating_edge(a, shifted(1.0, 0.2), 1) == -1);
  CHECK(separating_edge(a, shifted(1.0 + 1e-12, 0.2), -1) == -1);
  // Diagonal, apart only along a direction that is not an edge of a or b
  // would need more axes; for squares rotated by 45° one of b's edges does it.
  const std::vector<Vec2> diamond{{2.0, 1.5}, {2.5, 2.0}, {2.0, 2.5}, {1.5, 2.0}};
  const int d = separating_edge(a, diamond, 2);
  REQUIRE(d >= 0);
  OverlapScratch scratch;
  OverlapGeometry g;
  CHECK_FALSE(overlap_geometry(a, diamond, {0.5, 0.5}, {2.0, 2.0}, scratch, g));
}
