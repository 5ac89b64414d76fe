// Particle damping (damping.hpp) against the closed-form decay of a linear
// oscillator, with its work booked in the energy ledger; the load clock
// (load_clock.hpp) against the time-warped history it promises; the rate
// controller's law and its measured quantity (load_rate_controller.hpp).
#include "libdem/scene/load_rate_controller.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace dem;

namespace {

// Two 1 cm squares joined by a linear spring, the right one pulled by 1e-4 m
// and let go: the stretch s = x1 − x0 − L0 oscillates with ω = √(2k/m).
struct SpringPair {
  double k = 1e6, m = 2500.0 * 1e-4;
  double omega() const { return std::sqrt(2.0 * k / m); }
  std::unique_ptr<Solver> make(DampingSettings d, double omega_dt) const {
    const ParticleMesh mesh = square_grid_mesh(2, 1, 0.01, 0.01);
    std::vector<double> pos;
    Particles p = make_particles(mesh, 2500.0, pos);
    auto bonds = std::make_unique<test::LinearSpringBonds>(std::vector<std::pair<int, int>>{{0, 1}}, pos, 2, k, 1.0);
    pos[1] += 1e-4;
    SolverSettings s;
    s.scheme = Scheme::verlet;
    s.contact.stiffness = 0.0;
    s.damping = d;
    auto solver = std::make_unique<Solver>(std::move(p), pos, s, std::vector<Group>{}, std::move(bonds));
    solver->set_time_step(omega_dt / omega());
    return solver;
  }
};

// Pitch of the pair: 1 cm squares with a 1 cm gap (square_grid_mesh).
double stretch(const Solver& s) { return s.position()[1] - s.position()[0] - 0.02; }

// The successive maxima of the stretch over `steps` steps.
std::vector<double> maxima(Solver& s, std::size_t steps) {
  std::vector<double> out;
  double prev2 = stretch(s), prev = prev2;
  for (std::size_t n = 0; n < steps; ++n) {
    REQUIRE(s.step().ok);
    const double now = stretch(s);
    if (prev > prev2 && prev >= now && prev > 0.0) out.push_back(prev);
    prev2 = prev, prev = now;
  }
  return out;
}

} // namespace

TEST_CASE("local damping: amplitude falls by (1 - alpha)/(1 + alpha) per period, the ledger books it",
          "[solver][damping]") {
  // x'' = −ω²x − αω²|x| sign(ẋ): on the quarter cycles towards the rest
  // position the restoring force is (1 − α)ω²x, away from it (1 + α)ω²x, so
  // ½ẋ² + ½ω²(1 ∓ α)x² is conserved on each and successive maxima one period
  // apart have the ratio (1 − α)/(1 + α), independent of the amplitude (the
  // force is proportional to the unbalanced force). Both particles move
  // symmetrically, so the stretch obeys the same law.
  const SpringPair pair;
  for (double alpha : {0.05, 0.2, 0.5}) {
    INFO("alpha = " << alpha);
    auto s = pair.make({alpha, 0.0}, 0.002);
    const std::vector<double> peaks = maxima(*s, 20000); // ≈ 6 periods
    REQUIRE(peaks.size() >= 3);
    const double expected = (1.0 - alpha) / (1.0 + alpha);
    // The first maximum is the release point itself (not a sampled peak):
    // ratios from the second one on. Sampling at ω·Δt = 0.002 puts a maximum
    // within (ωΔt)²/2 = 2e-6 of its true value; the half-step velocity of the
    // damping term shifts the ratio by O(ωΔt): 5e-3 bounds both.
    for (std::size_t q = 1; q + 1 < peaks.size(); ++q)
      CHECK(peaks[q + 1] / peaks[q] == Approx(expected).epsilon(5e-3));
    // The ledger: kinetic + elastic + damping work = the initial elastic
    // energy, to the trapezoid rule's accuracy.
    const EnergyLedger& e = s->energy();
    const double e0 = 0.5 * pair.k * 1e-8;
    CHECK(e.damping_dissipated > 0.5 * e0); // most of the energy has gone into the damping
    CHECK(std::abs(e.balance_error()) < 1e-3 * e0);
  }
}

TEST_CASE("mass-proportional damping: exponential decay exp(-c t / 2)", "[solver][damping]") {
  // x'' = −ω²x − c ẋ: maxima one damped period T_d = 2π/√(ω² − c²/4) apart
  // have the ratio exp(−c T_d / 2).
  const SpringPair pair;
  const double omega = pair.omega();
  for (double zeta : {0.01, 0.1}) {
    const double c = 2.0 * zeta * omega;
    INFO("damping ratio " << zeta);
    auto s = pair.make({0.0, c}, 0.002);
    const std::vector<double> peaks = maxima(*s, 20000);
    REQUIRE(peaks.size() >= 3);
    const double td = 2.0 * M_PI / std::sqrt(omega * omega - 0.25 * c * c);
    const double expected = std::exp(-0.5 * c * td);
    for (std::size_t q = 1; q + 1 < peaks.size(); ++q)
      CHECK(peaks[q + 1] / peaks[q] == Approx(expected).epsilon(5e-3));
    CHECK(std::abs(s->energy().balance_error()) < 1e-3 * 0.5 * pair.k * 1e-8);
  }
}

TEST_CASE("damping leaves prescribed dofs alone and is off by default", "[solver][damping]") {
  // Without damping the oscillator keeps its amplitude (velocity Verlet is
  // symplectic): the damped cases above are the damping's doing.
  const SpringPair pair;
  auto s = pair.make({}, 0.002);
  const std::vector<double> peaks = maxima(*s, 20000);
  REQUIRE(peaks.size() >= 3);
  CHECK(peaks.back() / peaks[1] == Approx(1.0).epsilon(1e-5));
  CHECK(s->energy().damping_dissipated == 0.0);
  // The function on a prescribed dof: no change; a free one moving along a:
  // a (1 − α); against a: a (1 + α); at rest: nothing.
  const double free[4] = {0.0, 1.0, 1.0, 1.0};
  const double v[4] = {1.0, 1.0, -1.0, 0.0}, mass[4] = {0.5, 0.5, 0.5, 0.5};
  double accel[4] = {3.0, 3.0, 3.0, 3.0}, delta[4] = {9.0, 9.0, 9.0, 9.0};
  apply_damping({0.5, 0.0}, 4, free, v, accel, delta);
  CHECK(accel[0] == 3.0);
  CHECK(delta[0] == 0.0);
  CHECK(delta[1] == Approx(-1.5));          // −α |a| sign(v)
  CHECK(accel[1] == Approx(3.0 * 0.5));
  CHECK(accel[2] == Approx(3.0 * 1.5));
  CHECK(accel[3] == 3.0);
  // Power −Σ m Δa v: the dofs 1 and 2 each dissipate ½ · 1.5 · 1.
  CHECK(damping_power(4, mass, delta, v) == Approx(1.5));
}

TEST_CASE("load clock: the warped history's displacement, velocity and acceleration agree", "[solver][loading]") {
  const VelocityProfile p = VelocityProfile::ramp(2.0, 0.01); // v rises to 2 m/s over 10 ms
  LoadClock c;
  // Inactive: the history as written, bit for bit.
  for (double t : {0.0, 0.003, 0.02}) {
    const Drive d = drive_at(p, c, t);
    CHECK(d.s == p.displacement(t));
    CHECK(d.v == p.velocity(t));
    CHECK(d.a == p.acceleration(t));
  }
  c.active = true;
  c.retarget(0.0, 3.0, 0.004); // r from 1 to 3 over 4 ms, then held
  // Central differences of s and v against the drive's v and a.
  for (double t : {0.001, 0.0025, 0.0039}) {
    const double h = 1e-7;
    const Drive d = drive_at(p, c, t), lo = drive_at(p, c, t - h), hi = drive_at(p, c, t + h);
    CHECK((hi.s - lo.s) / (2 * h) == Approx(d.v).epsilon(1e-6));
    CHECK((hi.v - lo.v) / (2 * h) == Approx(d.a).epsilon(1e-5));
  }
  // Closed form: τ(t) = t + t²/4ms·… i.e. τ = t + ½ (2/0.004) t² over the first 4 ms.
  CHECK(c.load_time(0.004) == Approx(0.004 + 0.5 * 500.0 * 0.004 * 0.004).epsilon(1e-14));
  // A new control point keeps τ and r continuous.
  const double tau = c.load_time(0.004), r = c.rate_at(0.004);
  c.retarget(0.004, 3.0, 0.004);
  CHECK(c.load_time(0.004) == tau);
  CHECK(c.rate_at(0.004) == r);
  CHECK(c.rate_at(0.006) == Approx(3.0));
  CHECK(c.load_time(0.006) == Approx(tau + 3.0 * 0.002));
}

TEST_CASE("rate controller: bounded, smooth, slows down at once when the kinetic share jumps",
          "[solver][loading]") {
  LoadRateSettings c;
  c.max_factor = 10.0, c.kinetic_target = 1e-3, c.max_change = 1.2;
  CHECK(next_load_rate(c, 1.0, 1e-3) == Approx(1.0));       // on target: stays
  CHECK(next_load_rate(c, 2.0, 1e-5) == Approx(2.4));       // far below: at most ×1.2
  CHECK(next_load_rate(c, 2.0, 1.1e-3) == Approx(2.0 * std::sqrt(1.0 / 1.1)));
  CHECK(next_load_rate(c, 5.0, 1.0) == Approx(5.0 / 1.44)); // far above: at most ÷1.2²
  CHECK(next_load_rate(c, 9.5, 0.0) == Approx(10.0));       // never above r_max
  CHECK(next_load_rate(c, 1.1, 1.0) == Approx(1.0));        // never below the written rate
  CHECK(next_load_rate(c, 3.0, INFINITY) == Approx(3.0 / 1.44));
  CHECK(next_load_rate(c, 3.0, NAN) == Approx(3.0 / 1.44));
}

TEST_CASE("fluctuating kinetic energy: zero for an affine velocity field, the perturbation's energy otherwise",
          "[solver][loading]") {
  // A 4 × 4 grid moving with v = v̄ + G x (translation, stretch, shear and
  // spin): nothing fluctuates. Adding a checkerboard of ±b in the x velocity,
  // which is orthogonal (equal masses) to constants and to x and y (every
  // row and column alternates, and the rows' sums alternate in sign), adds
  // exactly its kinetic energy ½ · 16 m b².
  const ParticleMesh mesh = square_grid_mesh(4, 4, 0.01, 0.01);
  SolverSettings st;
  st.contact.stiffness = 0.0;
  const std::size_t n = 16;
  auto field = [&](double bump) {
    std::vector<double> pos;
    Particles p = make_particles(mesh, 2500.0, pos);
    Solver t(std::move(p), pos, st, {}, nullptr);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = pos[i], y = pos[n + i];
      const long col = std::lround((x - 0.005) / 0.02), row = std::lround((y - 0.005) / 0.02); // pitch 2 cm
      const double chk = ((col + row) % 2 == 0 ? 1.0 : -1.0) * bump;
      t.set_initial_velocity(i, {0.3 + 2.0 * x - 1.0 * y + chk, -0.2 + 0.5 * x + 3.0 * y}, 0.0);
    }
    return fluctuating_kinetic_energy(t);
  };
  const double m = 2500.0 * 1e-4, b = 0.01;
  const double affine_ke = [&] {
    std::vector<double> pos;
    make_particles(mesh, 2500.0, pos);
    double e = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = pos[i], y = pos[n + i];
      const double vx = 0.3 + 2.0 * x - 1.0 * y, vy = -0.2 + 0.5 * x + 3.0 * y;
      e += 0.5 * m * (vx * vx + vy * vy);
    }
    return e;
  }();
  CHECK(std::abs(field(0.0)) < 1e-12 * affine_ke);
  CHECK(field(b) == Approx(0.5 * 16.0 * m * b * b).epsilon(1e-9));
}
