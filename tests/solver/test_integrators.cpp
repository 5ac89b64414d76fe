// Integrators: exactness on constant acceleration, and the stability limits
// on a single linear spring. "Theory" is the spectral radius of the one-step
// amplification matrix of each scheme on ẍ = −ω²x, built by applying the
// library's own predict/correct to the unit vectors; "measured" is a run of
// the full Solver (two particles joined by a linear spring bond) just below
// and just above that limit, with Δt set from the solver's own Δt_crit
// estimate (= 2/ω exactly for this system).
#include "libdem/solver/integrator.hpp"
#include "test_support.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

using namespace dem;

namespace {

// One step of ẍ = −x (ω = 1) with step h applied to state `s` (derivatives).
std::vector<double> one_step(Scheme scheme, std::vector<double> s, double h) {
  DofArrays d;
  d.dofs = 1;
  for (std::size_t k = 0; k < s.size(); ++k) d.d[k] = &s[k];
  integrator_predict(scheme, d, h);
  const double a = -s[0];
  integrator_correct(scheme, d, &a, h);
  return s;
}

double spectral_radius(Scheme scheme, double h) {
  const int k = derivative_count(scheme);
  Eigen::MatrixXd m(k, k);
  for (int c = 0; c < k; ++c) {
    std::vector<double> e(static_cast<std::size_t>(k), 0.0);
    e[static_cast<std::size_t>(c)] = 1.0;
    const auto r = one_step(scheme, e, h);
    for (int q = 0; q < k; ++q) m(q, c) = r[static_cast<std::size_t>(q)];
  }
  return m.eigenvalues().cwiseAbs().maxCoeff();
}

// Smallest ω·Δt in (lo, hi) at which the scheme amplifies, by bisection.
double stability_limit(Scheme scheme, double lo, double hi) {
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (spectral_radius(scheme, mid) > 1.0 + 1e-12 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// Two 1 cm squares joined by a spring; returns max kinetic energy / initial
// elastic energy over `steps` steps at ω·Δt = omega_dt (or +inf if the
// solver stopped it as unstable).
double spring_pair_growth(Scheme scheme, double omega_dt, std::size_t steps) {
  const ParticleMesh mesh = square_grid_mesh(2, 1, 0.01, 0.01);
  std::vector<double> pos;
  Particles p = make_particles(mesh, 2500.0, pos);
  const double k = 1e6;
  auto bonds = std::make_unique<test::LinearSpringBonds>(std::vector<std::pair<int, int>>{{0, 1}}, pos, 2, k, 1.0);
  pos[1] += 1e-4; // stretched: initial elastic energy ½·k·1e-8
  SolverSettings s;
  s.scheme = scheme;
  s.contact.stiffness = 0.0; // the spring only
  s.energy_factor = 1e6;
  Solver solver(std::move(p), pos, s, {}, std::move(bonds));
  const double m = 2500.0 * 1e-4, omega = std::sqrt(2.0 * k / m);
  REQUIRE(solver.oscillator_time_step() == Approx(2.0 / omega).epsilon(1e-12));
  REQUIRE(solver.critical_time_step() * omega == Approx(Solver::stability_limit(scheme)).epsilon(1e-12));
  solver.set_time_step(omega_dt / omega);
  const double e0 = 0.5 * k * 1e-8;
  double worst = 0.0;
  for (std::size_t n = 0; n < steps; ++n) {
    if (!solver.step().ok) return INFINITY;
    worst = std::max(worst, solver.energy().kinetic / e0);
  }
  return worst;
}

} // namespace

TEST_CASE("Gear corrector coefficients (Allen & Tildesley Table E.1)", "[solver][integrator]") {
  const auto c6 = gear_coefficients(6);
  CHECK(c6[0] == 3.0 / 16.0);
  CHECK(c6[1] == 251.0 / 360.0);
  CHECK(c6[3] == 11.0 / 18.0);
  CHECK(c6[5] == 1.0 / 60.0);
  // Consistency: for a trajectory that is a polynomial of degree values−1 in
  // time the predictor is exact, Δa = 0 and the corrector changes nothing,
  // so every scheme integrates x = t^(K−1) exactly.
  for (Scheme scheme : {Scheme::gear4, Scheme::gear5, Scheme::gear6}) {
    const int k = derivative_count(scheme);
    const double h = 0.01;
    std::vector<double> s(static_cast<std::size_t>(k), 0.0);
    s[static_cast<std::size_t>(k - 1)] = std::tgamma(k); // x = t^(K−1): the (K−1)th derivative is (K−1)!
    DofArrays d;
    d.dofs = 1;
    for (std::size_t q = 0; q < s.size(); ++q) d.d[q] = &s[q];
    for (int n = 1; n <= 100; ++n) {
      integrator_predict(scheme, d, h);
      const double t = n * h;
      const double a = (k - 1) * (k - 2) * std::pow(t, k - 3);
      integrator_correct(scheme, d, &a, h);
    }
    CHECK(s[0] == Approx(std::pow(1.0, k - 1)).epsilon(1e-10));
  }
}

TEST_CASE("stability limits on a linear oscillator: theory", "[solver][integrator]") {
  // Velocity Verlet: |λ| = 1 up to ω·Δt = 2, exactly.
  CHECK(stability_limit(Scheme::verlet, 0.5, 3.0) == Approx(2.0).epsilon(1e-6));
  for (double h : {0.01, 0.5, 1.9}) CHECK(spectral_radius(Scheme::verlet, h) == Approx(1.0).epsilon(1e-12));
  // 6-value Gear: the model notes' claim of ≈ 0.31 holds: 0.3130.
  const double g6 = stability_limit(Scheme::gear6, 0.1, 0.6);
  CHECK(g6 == Approx(0.3130).margin(5e-4));
  // 4-value Gear: damped (|λ| < 1) up to ω·Δt = √2.
  CHECK(stability_limit(Scheme::gear4, 0.5, 2.0) == Approx(std::sqrt(2.0)).epsilon(1e-6));
  CHECK(spectral_radius(Scheme::gear4, 0.3) < 1.0);
  // 5-value Gear: amplifies slightly at every step size (the notes' claim),
  // growing like (ω·Δt)^6.
  for (double h : {0.05, 0.1, 0.2}) CHECK(spectral_radius(Scheme::gear5, h) > 1.0);
  const double r1 = spectral_radius(Scheme::gear5, 0.1) - 1.0, r2 = spectral_radius(Scheme::gear5, 0.2) - 1.0;
  CHECK(std::log2(r2 / r1) == Approx(6.0).margin(0.3));
}

TEST_CASE("stability limits on a linear oscillator: measured with the solver", "[solver][integrator]") {
  CHECK(spring_pair_growth(Scheme::verlet, 1.98, 20000) < 1.01);
  // Above the limit the energy grows without bound (the solver stops the run
  // as unstable, or it has grown by orders of magnitude).
  CHECK(spring_pair_growth(Scheme::verlet, 2.02, 20000) > 100.0);
  CHECK(spring_pair_growth(Scheme::gear6, 0.3130 * 0.97, 20000) < 1.01);
  // Beyond its limit the 6-value scheme grows slowly: the measured energy
  // growth over n steps matches the theoretical ρ^(2n).
  const double h6 = 0.36;
  const double theory = std::pow(spectral_radius(Scheme::gear6, h6), 2.0 * 100000);
  CHECK(theory > 3.0);
  CHECK(spring_pair_growth(Scheme::gear6, h6, 100000) == Approx(theory).epsilon(0.15));
  CHECK(spring_pair_growth(Scheme::gear4, std::sqrt(2.0) * 0.99, 20000) < 1.01);
  CHECK(spring_pair_growth(Scheme::gear4, std::sqrt(2.0) * 1.01, 20000) > 100.0);
}

TEST_CASE("an unstable run stops with step, particle and dt/dt_crit", "[solver][integrator]") {
  const ParticleMesh mesh = square_grid_mesh(2, 1, 0.01, 0.01);
  std::vector<double> pos;
  Particles p = make_particles(mesh, 2500.0, pos);
  auto bonds = std::make_unique<test::LinearSpringBonds>(std::vector<std::pair<int, int>>{{0, 1}}, pos, 2, 1e6, 1.0);
  pos[1] += 1e-4;
  SolverSettings s;
  s.scheme = Scheme::verlet;
  s.contact.stiffness = 0.0;
  Solver solver(std::move(p), pos, s, {}, std::move(bonds));
  solver.set_time_step(1.5 * solver.critical_time_step());
  StepResult r;
  std::size_t n = 0;
  while (r.ok && n < 100) r = solver.step(), ++n;
  REQUIRE_FALSE(r.ok);
  CHECK(n < 20); // detected within a few steps
  CHECK(r.message.find("step ") != std::string::npos);
  CHECK(r.message.find("particle") != std::string::npos);
  CHECK(r.message.find("dt/dt_crit = 1.5") != std::string::npos); // Verlet: Δt_crit = 2/ω
}

// The passes of gear.cpp and verlet.cpp run with SSE2 or AVX2 vectors
// (chosen at run time) and in parallel blocks above 65,536 dofs; each dof
// must still get exactly the textbook operations in the textbook order. The
// reference loops below are plain scalar code in this test's own (baseline)
// compilation; the comparison is bitwise. 16,389 dofs (a remainder for any
// vector width, serial) and 70,001 (the parallel path).
TEST_CASE("integrator passes give the bits of the textbook loops on any vector width", "[solver][integrator]") {
  for (const std::size_t n : {std::size_t{16389}, std::size_t{70001}}) {
    std::uint64_t state = 0x9e3779b97f4a7c15ULL ^ n;
    const auto uniform = [&state] { // xorshift64*, in [−1, 1)
      state ^= state >> 12, state ^= state << 25, state ^= state >> 27;
      return static_cast<double>((state * 2685821657736338717ULL) >> 11) * 0x1.0p-52 - 1.0;
    };
    const double dt = 5.0e-7;
    std::vector<double> accel(n);
    for (double& a : accel) a = 1e3 * uniform();
    for (const int values : {3, 4, 5, 6}) { // 3: velocity Verlet
      std::vector<std::vector<double>> d(6, std::vector<double>(n)), ref;
      for (int k = 0; k < values; ++k)
        for (double& v : d[static_cast<std::size_t>(k)]) v = std::pow(1e3, k) * uniform();
      ref = d;
      DofArrays s;
      s.dofs = n;
      for (std::size_t k = 0; k < 6; ++k) s.d[k] = d[k].data();
      if (values == 3) {
        verlet_predict(s, dt);
        verlet_correct(s, accel.data(), dt);
        const double h = 0.5 * dt, h2 = 0.5 * dt * dt;
        for (std::size_t i = 0; i < n; ++i) {
          ref[0][i] += dt * ref[1][i] + h2 * ref[2][i];
          ref[1][i] += h * ref[2][i];
          ref[1][i] += h * accel[i];
          ref[2][i] = accel[i];
        }
      } else {
        gear_predict(s, values, dt);
        gear_correct(s, values, accel.data(), dt);
        // Predictor: d_k ← d_k + Σ_{m>k} Δt^{m−k}/(m−k)!·d_m, summed left to right.
        double f[6] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        for (int j = 1; j < values; ++j) f[j] = f[j - 1] * (dt / j);
        const auto K = static_cast<std::size_t>(values);
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t k = 0; k + 1 < K; ++k) {
            double r = ref[k][i];
            for (std::size_t m = k + 1; m < K; ++m) r += f[m - k] * ref[m][i];
            ref[k][i] = r;
          }
        // Corrector: d_k ← d_k + c_k·(Δt²/2)·k!/Δt^k·(a − d_2).
        const std::array<double, 6> c = gear_coefficients(values);
        double g[6] = {};
        for (std::size_t k = 0; k < K; ++k) {
          double fact = 1.0;
          for (std::size_t q = 2; q <= k; ++q) fact *= static_cast<double>(q);
          g[k] = c[k] * 0.5 * fact * std::pow(dt, 2 - static_cast<int>(k));
        }
        for (std::size_t i = 0; i < n; ++i) {
          const double da = accel[i] - ref[2][i];
          for (std::size_t k = 0; k < K; ++k) ref[k][i] += g[k] * da;
        }
      }
      INFO("values " << values << ", dofs " << n);
      for (int k = 0; k < values; ++k) {
        const auto& a = d[static_cast<std::size_t>(k)];
        const auto& b = ref[static_cast<std::size_t>(k)];
        CHECK(std::memcmp(a.data(), b.data(), n * sizeof(double)) == 0);
      }
    }
  }
}
