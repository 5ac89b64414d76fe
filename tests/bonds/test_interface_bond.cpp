// Verification ladder, step 2: one interface between two particles with
// n_ip points, driven by prescribed poses; plus topology, resultants,
// conservation and determinism (the state records and the checkpoint round
// trip: test_bond_state.cpp).
#include "bond_fixtures.hpp"
#include "libdem/core/cpu_features.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <random>

using namespace dem;
using dem::test::paper_bonds;
using dem::test::Poses;
using dem::test::square_grid;

namespace {

constexpr double a = 0.01; // 1 cm particles

// Rigid rotation of particle p by `angle` about the point q.
void rotate_about(Poses& pose, std::size_t p, Vec2 q, double angle, Vec2 c0) {
  const Vec2 r = rotate(c0 - q, std::cos(angle), std::sin(angle));
  pose.x[p] = q.x + r.x;
  pose.y[p] = q.y + r.y;
  pose.theta[p] = angle;
}

// Force-displacement of a pair pulled (shear = false) or slid by u_end.
std::vector<double> pair_curve(long long n_ip, bool shear, double u_end, int steps, bool closed_form = true) {
  const ParticleMesh mesh = square_grid(2, 1, a);
  BondConfig cfg = paper_bonds(n_ip);
  cfg.interface.closed_form_elastic = closed_form;
  InterfaceBondModel model(mesh, cfg, 1);
  Poses pose(mesh);
  const double x0 = pose.x[1], y0 = pose.y[1];
  std::vector<BondForce> out(1);
  std::vector<double> f;
  for (int i = 1; i <= steps; ++i) {
    const double u = u_end * i / steps;
    (shear ? pose.y[1] : pose.x[1]) = (shear ? y0 : x0) + u;
    model.update(pose.view(), out);
    f.push_back(shear ? -out[0].force_on_slave.y : -out[0].force_on_slave.x);
  }
  return f;
}

// Relative moment error of the pair's total moment about the origin.
double angular_momentum_residual(const Poses& pose, const InterfaceBondModel& model,
                                 const std::vector<BondForce>& out) {
  double total = 0.0, scale = 0.0;
  for (std::size_t b = 0; b < model.size(); ++b) {
    const auto m = static_cast<std::size_t>(model.master(b)), s = static_cast<std::size_t>(model.slave(b));
    const Vec2 cm{pose.x[m], pose.y[m]}, cs{pose.x[s], pose.y[s]};
    const Vec2 F = out[b].force_on_slave;
    total += cross(cs, F) + cross(cm, -F) + out[b].moment_on_master + out[b].moment_on_slave;
    scale += norm(F) * (norm(cm) + norm(cs)) + std::abs(out[b].moment_on_master) + std::abs(out[b].moment_on_slave);
  }
  return scale > 0 ? std::abs(total) / scale : 0.0;
}

} // namespace

TEST_CASE("topology: one interface per shared edge, master = lower id, normal towards the slave", "[bonds][topology]") {
  const int nx = 5, ny = 4;
  const ParticleMesh mesh = square_grid(nx, ny, a);
  InterfaceBondModel model(mesh, paper_bonds(4), 7);
  CHECK(model.size() == static_cast<std::size_t>((nx - 1) * ny + nx * (ny - 1)));
  Poses pose(mesh);
  for (std::size_t b = 0; b < model.size(); ++b) {
    const auto m = static_cast<std::size_t>(model.master(b)), s = static_cast<std::size_t>(model.slave(b));
    CHECK(mesh.particle_id[m] < mesh.particle_id[s]);
    CHECK(model.length(b) == Approx(a).epsilon(1e-12));
    // Opening the pair along the master→slave direction gives u_n > 0: tension.
    Poses p = pose;
    const Vec2 dir = Vec2{pose.x[s] - pose.x[m], pose.y[s] - pose.y[m]} / a;
    p.x[s] += 1e-7 * dir.x;
    p.y[s] += 1e-7 * dir.y;
    InterfaceBondModel fresh(mesh, paper_bonds(4), 7);
    std::vector<BondForce> out(fresh.size());
    fresh.update(p.view(), out);
    CHECK(fresh.point(b, 0).sigma_n > 0.0);
    CHECK(dot(out[b].force_on_slave, dir) < 0.0); // the bond pulls the slave back
  }
}

TEST_CASE("pulling and sliding an interface gives the point result times h, for any n_ip", "[bonds][interface]") {
  for (bool shear : {false, true}) {
    const double u_end = shear ? 6e-4 : 1.2e-4;
    const auto one = pair_curve(1, shear, u_end, 3000);
    for (long long n : {2LL, 8LL, 16LL}) {
      const auto many = pair_curve(n, shear, u_end, 3000);
      double err = 0.0;
      for (std::size_t i = 0; i < one.size(); ++i) err = std::max(err, std::abs(many[i] - one[i]));
      INFO("shear " << shear << " n_ip " << n);
      CHECK(err < 1e-9 * 1.2e6 * a);
    }
    // The point result: σ·h with σ from the closed-form elastic branch.
    const double K = shear ? 3.6e9 / a : 1.2e10 / a;
    CHECK(one[0] == Approx(K * u_end / 3000 * a).epsilon(1e-9));
  }
}

TEST_CASE("closed-form elastic path equals the point-by-point path", "[bonds][interface]") {
  const ParticleMesh mesh = square_grid(3, 3, a);
  BondConfig fast = paper_bonds(8), slow = paper_bonds(8);
  slow.interface.closed_form_elastic = false;
  fast.interface.scatter = slow.interface.scatter = 0.1;
  InterfaceBondModel mf(mesh, fast, 3), ms(mesh, slow, 3);
  Poses pose(mesh);
  std::vector<BondForce> of(mf.size()), os(ms.size());
  std::mt19937_64 rng(5);
  double max_err = 0.0;
  // Random walk of all particles: elastic at first, then yielding and breaking.
  for (int step = 0; step < 400; ++step) {
    for (std::size_t p = 0; p < pose.x.size(); ++p) {
      pose.x[p] += (unit_interval(rng()) - 0.45) * 2e-7 * static_cast<double>(p % 3);
      pose.y[p] += (unit_interval(rng()) - 0.5) * 2e-7;
      pose.theta[p] += (unit_interval(rng()) - 0.5) * 2e-5;
    }
    mf.update(pose.view(), of);
    ms.update(pose.view(), os);
    for (std::size_t b = 0; b < mf.size(); ++b) {
      REQUIRE(mf.intact(b) == ms.intact(b));
      const double scale = 1.2e6 * a;
      max_err = std::max({max_err, norm(of[b].force_on_slave - os[b].force_on_slave) / scale,
                          std::abs(of[b].moment_on_master - os[b].moment_on_master) / (scale * a),
                          std::abs(of[b].moment_on_slave - os[b].moment_on_slave) / (scale * a)});
    }
  }
  const BondCensus c = mf.census();
  INFO("census elastic " << c.intact_elastic << " yielding " << c.yielding << " broken " << c.broken);
  CHECK(c.yielding + c.broken > 0); // the walk did reach the plastic range
  CHECK(max_err < 1e-9);
  CHECK(mf.elastic_energy() == Approx(ms.elastic_energy()).epsilon(1e-9));
  CHECK(mf.dissipated_energy() == Approx(ms.dissipated_energy()).epsilon(1e-9));
}

TEST_CASE("a relative rotation gives the linear distribution and the moment it implies", "[bonds][interface]") {
  const ParticleMesh mesh = square_grid(2, 1, a);
  for (long long n : {1LL, 4LL, 8LL, 16LL}) {
    InterfaceBondModel model(mesh, paper_bonds(n), 1);
    Poses pose(mesh);
    const Vec2 mid{a, a / 2}, c0{pose.x[1], pose.y[1]};
    const double theta = 1e-6;
    rotate_about(pose, 1, mid, theta, c0);
    std::vector<BondForce> out(1);
    model.update(pose.view(), out);
    const double Kn = model.law(0).K_n;
    // Slave rotated counter-clockwise about the edge midpoint: the lower end
    // (ξ = −1) opens by θh/2, the upper end closes: σ_n(ξ) = −K_n ξ θ h/2.
    for (std::size_t k = 0; k < model.points_per_bond(); ++k)
      CHECK(model.point(0, k).sigma_n == Approx(-Kn * model.xi(k) * theta * a / 2).epsilon(1e-5).margin(1e-5 * Kn * theta * a));
    // Moment about the midpoint: K_n θ (h/2)² h ⟨ξ²⟩, ⟨ξ²⟩ = (1 − 1/n²)/3.
    const double xi2 = (1.0 - 1.0 / static_cast<double>(n * n)) / 3.0;
    const double expected = Kn * theta * a * a / 4 * a * xi2;
    const Vec2 Fm = -out[0].force_on_slave;
    const double about_mid = out[0].moment_on_master + cross(Vec2{pose.x[0], pose.y[0]} - mid, Fm);
    INFO("n_ip " << n);
    if (n == 1) {
      CHECK(std::abs(about_mid) < 1e-6 * Kn * theta * a * a * a);
    } else {
      CHECK(about_mid == Approx(expected).epsilon(1e-5));
    }
    CHECK(norm(Fm) < 1e-5 * Kn * theta * a * a);
    CHECK(angular_momentum_residual(pose, model, out) < 1e-14);
  }
}

TEST_CASE("bending an interface to failure converges with n_ip (report 8 -> 16)", "[bonds][interface][convergence]") {
  const ParticleMesh mesh = square_grid(2, 1, a);
  std::vector<long long> ns{2, 4, 8, 16, 32, 64};
  std::vector<double> peak_moment, energy_at_end;
  for (long long n : ns) {
    InterfaceBondModel model(mesh, paper_bonds(n), 1);
    Poses pose(mesh);
    const Vec2 mid{a, a / 2}, c0{pose.x[1], pose.y[1]};
    std::vector<BondForce> out(1);
    double peak = 0.0;
    const int steps = 4000;
    for (int i = 1; i <= steps; ++i) {
      // Rotation about the edge midpoint up to an end opening of 2 Δu_n^p,
      // with a slight opening so that the whole edge ends in tension.
      const double theta = 0.04 * i / steps;
      rotate_about(pose, 1, mid, theta, c0);
      pose.x[1] += 5e-5 * i / steps;
      model.update(pose.view(), out);
      const Vec2 Fm = -out[0].force_on_slave;
      peak = std::max(peak, out[0].moment_on_master + cross(Vec2{pose.x[0], pose.y[0]} - mid, Fm));
    }
    peak_moment.push_back(peak);
    energy_at_end.push_back(model.dissipated_energy());
  }
  for (std::size_t i = 0; i < ns.size(); ++i)
    std::cout << "[bonds convergence] n_ip " << ns[i] << ": peak moment " << peak_moment[i]
              << " N, dissipated " << energy_at_end[i] << " J/m\n";
  const double dm = std::abs(peak_moment[3] / peak_moment[2] - 1.0);
  const double de = std::abs(energy_at_end[3] / energy_at_end[2] - 1.0);
  std::cout << "[bonds convergence] change 8 -> 16: peak moment " << 100 * dm << " %, dissipated " << 100 * de
            << " %\n";
  CHECK(dm < 0.02);
  CHECK(de < 0.02);
  // And the changes shrink with refinement.
  CHECK(std::abs(peak_moment[4] / peak_moment[3] - 1.0) < dm);
}

TEST_CASE("resultants conserve momentum and angular momentum in arbitrary poses", "[bonds][interface]") {
  const ParticleMesh mesh = square_grid(4, 3, a);
  BondConfig cfg = paper_bonds(5);
  cfg.interface.scatter = 0.3;
  InterfaceBondModel model(mesh, cfg, 11);
  Poses pose(mesh);
  std::vector<BondForce> out(model.size());
  std::mt19937_64 rng(9);
  for (int step = 0; step < 200; ++step) {
    for (std::size_t p = 0; p < pose.x.size(); ++p) {
      pose.x[p] += 0.5 + (unit_interval(rng()) - 0.5) * 4e-7 - 0.5; // offset from the origin changes nothing
      pose.y[p] += (unit_interval(rng()) - 0.5) * 4e-7;
      pose.theta[p] += (unit_interval(rng()) - 0.5) * 4e-5;
    }
    model.update(pose.view(), out);
    REQUIRE(angular_momentum_residual(pose, model, out) < 1e-13);
  }
}

TEST_CASE("strength scatter: uniform within ±a, reproducible from the seed", "[bonds][scatter]") {
  const ParticleMesh mesh = square_grid(30, 30, a);
  BondConfig cfg = paper_bonds(1);
  cfg.interface.scatter = 0.1;
  InterfaceBondModel m1(mesh, cfg, 2024), m2(mesh, cfg, 2024), m3(mesh, cfg, 2025);
  double sum = 0.0, lo = 1e300, hi = 0.0;
  bool same_seed_same = true, other_seed_differs = false;
  for (std::size_t b = 0; b < m1.size(); ++b) {
    const double s = m1.law(b).sigma_n_max;
    sum += s;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
    same_seed_same = same_seed_same && s == m2.law(b).sigma_n_max;
    other_seed_differs = other_seed_differs || s != m3.law(b).sigma_n_max;
    REQUIRE(m1.law(b).sigma_t_max / 1.2e6 == Approx(s / 1.2e6).epsilon(1e-15)); // mode "same"
  }
  const double n = static_cast<double>(m1.size());
  CHECK(same_seed_same);
  CHECK(other_seed_differs);
  CHECK(lo >= 1.2e6 * 0.9);
  CHECK(hi <= 1.2e6 * 1.1);
  CHECK(lo < 1.2e6 * 0.905); // 1740 draws fill the range
  CHECK(hi > 1.2e6 * 1.095);
  // Mean within 4 standard errors (σ = a/√3/√n of the mean).
  CHECK(std::abs(sum / n / 1.2e6 - 1.0) < 4 * 0.1 / std::sqrt(3.0 * n));
  // Fracture energy is kept: the plastic range scales with 1/σ^max.
  CHECK(m1.law(0).du_n_plastic * m1.law(0).sigma_n_max == Approx(2 * 59.4).epsilon(1e-12));
  cfg.interface.scatter_mode = ScatterMode::independent;
  InterfaceBondModel mi(mesh, cfg, 2024);
  CHECK(mi.law(0).sigma_n_max != mi.law(0).sigma_t_max);
  // The portable mapping to [0, 1).
  CHECK(unit_interval(0) == 0.0);
  CHECK(unit_interval(~std::uint64_t{0}) == 1.0 - 0x1.0p-53);
}

namespace {
// Drives a 6 × 4 mesh through a seeded random walk far into softening.
void random_walk(InterfaceBondModel& model, Poses& pose, std::uint64_t seed, int steps,
                 std::vector<BondForce>& out) {
  std::mt19937_64 rng(seed);
  for (int step = 0; step < steps; ++step) {
    for (std::size_t p = 0; p < pose.x.size(); ++p) {
      pose.x[p] += (unit_interval(rng()) - 0.4) * 1e-6 * static_cast<double>(p % 4);
      pose.y[p] += (unit_interval(rng()) - 0.5) * 1e-6;
      pose.theta[p] += (unit_interval(rng()) - 0.5) * 1e-4;
    }
    model.update(pose.view(), out);
  }
}
} // namespace

TEST_CASE("a yielded interface that unloads rests in closed form with the point path's result", "[bonds][interface]") {
  // Pull a pair open past its tensile strength (softening, κ < 1), unload,
  // reload below the softened strength, then past it. The resting path
  // (closed_form_elastic: true) must give the point-by-point forces and
  // energies (closed_form_elastic: false) to round-off, rest while the pair
  // unloads and leave the rest as soon as a point yields again.
  const ParticleMesh mesh = square_grid(2, 1, a);
  BondConfig fast_cfg = paper_bonds(8), slow_cfg = paper_bonds(8);
  slow_cfg.interface.closed_form_elastic = false;
  InterfaceBondModel fast(mesh, fast_cfg, 1), slow(mesh, slow_cfg, 1);
  Poses pf(mesh), ps(mesh);
  const double x0 = pf.x[1];
  const InterfaceLaw L = fast.law(0);
  const double u_peak = L.sigma_n_max / L.K_n;
  // Opening path in units of u_peak: up to 1.6 (softening), down to 0.2,
  // up to 1.2 (elastic again: the softened strength is not reached), up to 2.
  std::vector<double> path;
  for (int i = 0; i <= 160; ++i) path.push_back(i / 100.0);
  for (int i = 159; i >= 20; --i) path.push_back(i / 100.0);
  for (int i = 21; i <= 200; ++i) path.push_back(i / 100.0);
  std::vector<BondForce> of(1), os(1);
  bool rested_unloading = false;
  double max_err = 0.0, max_energy_err = 0.0;
  std::size_t step = 0;
  for (double u : path) {
    pf.x[1] = ps.x[1] = x0 + u * u_peak;
    pf.theta[1] = ps.theta[1] = 1e-3 * u * u_peak / a; // a small rotation: a linear distribution too
    fast.update(pf.view(), of);
    slow.update(ps.view(), os);
    const double scale = L.sigma_n_max * a;
    max_err = std::max({max_err, norm(of[0].force_on_slave - os[0].force_on_slave) / scale,
                        std::abs(of[0].moment_on_master - os[0].moment_on_master) / (scale * a),
                        std::abs(of[0].moment_on_slave - os[0].moment_on_slave) / (scale * a)});
    max_energy_err = std::max(max_energy_err, std::abs(fast.elastic_energy() - slow.elastic_energy()) /
                                                  (0.5 * L.sigma_n_max * u_peak * a));
    for (std::size_t k = 0; k < 8; ++k) {
      REQUIRE(fast.point(0, k).sigma_n == Approx(slow.point(0, k).sigma_n).margin(1e-9 * L.sigma_n_max));
      REQUIRE(fast.point(0, k).kappa == Approx(slow.point(0, k).kappa).epsilon(1e-9).margin(1e-12));
    }
    if (step > 165 && step < 290) rested_unloading = rested_unloading || fast.resting(0);
    ++step;
  }
  CHECK(fast.mean_kappa(0) > 0.0);
  CHECK(fast.intact(0));
  CHECK(rested_unloading);
  CHECK_FALSE(fast.resting(0)); // softening again at the end
  CHECK(max_err < 1e-9);
  CHECK(max_energy_err < 1e-9);
  CHECK(fast.dissipated_energy() == Approx(slow.dissipated_energy()).epsilon(1e-9));
  // The point path never rests.
  CHECK(slow.resting_count() == 0);
}

TEST_CASE("the compact yielded path follows advance_point at every point", "[bonds][interface]") {
  // One interface, n_ip = 5 (two SIMD pairs and a lone point; the generic
  // update) and n_ip = 8 (the update compiled for 8 points), pulled open,
  // slid and rotated back and forth into softening. A reference PointState
  // per point goes through advance_point with the point's increments
  // (u_k = u^p_k + σ_k/K from point(), i.e. from the bond's ū and Δ); σ and
  // κ must agree to round-off, the dissipation too (relative 1e-6: the
  // reference sums per point, the model per bond).
  const ParticleMesh mesh = square_grid(2, 1, a);
  const long long n_ip = GENERATE(5, 8);
  InterfaceBondModel model(mesh, paper_bonds(n_ip), 1);
  const InterfaceLaw L = model.law(0);
  const std::size_t n = model.points_per_bond();
  Poses pose(mesh);
  std::vector<BondForce> out(1);
  std::vector<PointState> ref(n);
  std::vector<double> u_n(n, 0.0), u_t(n, 0.0);
  double ref_dissipated = 0.0;
  double max_sigma_error = 0.0, max_kappa_error = 0.0, max_kappa = 0.0;
  std::mt19937_64 rng(3);
  const double x0 = pose.x[1], y0 = pose.y[1];
  for (int step = 1; step <= 3000 && model.intact(0); ++step) {
    const double t = step / 3000.0;
    pose.x[1] = x0 + 120e-6 * t * (1.0 + 0.3 * std::sin(40.0 * t)) + 1e-7 * (unit_interval(rng()) - 0.5);
    pose.y[1] = y0 + 300e-6 * t * std::sin(25.0 * t);
    pose.theta[1] = 4e-3 * t * std::cos(30.0 * t);
    model.update(pose.view(), out);
    if (!model.intact(0)) break;
    for (std::size_t k = 0; k < n; ++k) {
      const PointState p = model.point(0, k);
      const double un = p.up_n + p.sigma_n / L.K_n, ut = p.up_t + p.sigma_t / L.K_t;
      ref_dissipated += a / static_cast<double>(n) * advance_point(L, ref[k], un - u_n[k], ut - u_t[k]);
      u_n[k] = un;
      u_t[k] = ut;
      max_sigma_error = std::max({max_sigma_error, std::abs(p.sigma_n - ref[k].sigma_n) / L.sigma_n_max,
                                  std::abs(p.sigma_t - ref[k].sigma_t) / L.sigma_t_max});
      max_kappa_error = std::max(max_kappa_error, std::abs(p.kappa - ref[k].kappa));
      max_kappa = std::max(max_kappa, p.kappa);
    }
  }
  INFO("max kappa " << max_kappa << ", sigma error " << max_sigma_error << ", kappa error " << max_kappa_error);
  CHECK(max_kappa > 0.5); // the walk went well into softening
  CHECK(max_sigma_error < 1e-10); // round-off of u = u^p + σ/K (measured 1e-14)
  CHECK(max_kappa_error < 1e-10);
  CHECK(model.dissipated_energy() == Approx(ref_dissipated).epsilon(1e-6));
}

TEST_CASE("results do not depend on the thread count", "[bonds][determinism]") {
  // 3120 bonds: above the size from which update() runs in parallel.
  const ParticleMesh mesh = square_grid(40, 40, a);
  BondConfig cfg = paper_bonds(4);
  cfg.interface.scatter = 0.1;
  std::string state[2];
  std::vector<BondForce> out[2];
  double energy[2][2];
  const int threads_before = omp_get_max_threads();
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    InterfaceBondModel m(mesh, cfg, 8);
    Poses pose(mesh);
    out[t].resize(m.size());
    random_walk(m, pose, 3, 100, out[t]);
    state[t] = dem::test::state_bytes(m);
    energy[t][0] = m.elastic_energy();
    energy[t][1] = m.dissipated_energy();
  }
  omp_set_num_threads(threads_before);
  CHECK(energy[0][0] == energy[1][0]);
  CHECK(energy[0][1] == energy[1][1]);
  CHECK(energy[0][1] > 0.0);
  CHECK(state[0] == state[1]);
  CHECK(std::memcmp(out[0].data(), out[1].data(), out[0].size() * sizeof(BondForce)) == 0);
}

TEST_CASE("energy balance of a loaded pair: work = stored + dissipated", "[bonds][energy]") {
  // Opening and sliding together, then unloading: the external work done on
  // the slave (trapezoidal) equals elastic + dissipated energy.
  const ParticleMesh mesh = square_grid(2, 1, a);
  InterfaceBondModel model(mesh, paper_bonds(8), 1);
  Poses pose(mesh);
  const double x0 = pose.x[1], y0 = pose.y[1];
  std::vector<BondForce> out(1);
  double work = 0.0;
  Vec2 f_prev{0, 0}, u_prev{0, 0};
  const int steps = 4000;
  for (int i = 1; i <= steps; ++i) {
    const double s = i <= steps / 2 ? 2.0 * i / steps : 2.0 - 2.0 * i / steps; // load, then unload
    const Vec2 u{2e-5 * s, 1e-5 * s};
    pose.x[1] = x0 + u.x;
    pose.y[1] = y0 + u.y;
    model.update(pose.view(), out);
    const Vec2 f = out[0].force_on_slave; // force on the slave from the bond
    work -= dot(0.5 * (f + f_prev), u - u_prev); // work done by the loading on the slave
    f_prev = f;
    u_prev = u;
  }
  INFO("work " << work << " elastic " << model.elastic_energy() << " dissipated " << model.dissipated_energy());
  CHECK(model.dissipated_energy() > 0.05 * work); // the path did go plastic
  CHECK(work == Approx(model.elastic_energy() + model.dissipated_energy()).epsilon(2e-3));
}

TEST_CASE("stiffness for the critical time step: K·h and the rotational lever, none once broken", "[bonds][interface]") {
  const ParticleMesh mesh = square_grid(2, 1, a);
  InterfaceBondModel model(mesh, paper_bonds(8), 1);
  std::vector<double> kt(2, 0.0), kr(2, 0.0);
  model.add_stiffness(kt, kr);
  // Whole-bond reading: the interface's normal stiffness is k_n itself.
  CHECK(kt[0] == Approx(1.2e10).epsilon(1e-12));
  CHECK(kt[1] == Approx(1.2e10).epsilon(1e-12));
  // Σ_k (k_n/n_ip)|x_k − c|² with the edge midpoint a/2 from each centre.
  const double expected = 1.2e10 * (a * a / 4 + (1.0 - 1.0 / 64) / 3 * a * a / 4);
  CHECK(kr[0] == Approx(expected).epsilon(1e-12));
  CHECK(kr[1] == Approx(expected).epsilon(1e-12));
  // Pull it apart: a broken bond adds nothing.
  Poses pose(mesh);
  std::vector<BondForce> out(1);
  for (int i = 0; i < 200 && model.intact(0); ++i) {
    pose.x[1] += 1e-6;
    model.update(pose.view(), out);
  }
  REQUIRE(!model.intact(0));
  CHECK(model.census().broken == 1);
  std::fill(kt.begin(), kt.end(), 0.0);
  std::fill(kr.begin(), kr.end(), 0.0);
  model.add_stiffness(kt, kr);
  CHECK(kt[0] == 0.0);
  CHECK(kr[1] == 0.0);
}

TEST_CASE("export for crack maps: state, mode, mean kappa and the reference edge", "[bonds][interface]") {
  const ParticleMesh mesh = square_grid(3, 1, a); // bonds 0-1 and 1-2
  InterfaceBondModel model(mesh, paper_bonds(4), 1);
  REQUIRE(model.size() == 2);
  Poses pose(mesh);
  std::vector<BondForce> out(2);
  // Open the first interface in pure tension until it breaks, shear the second a little past its peak.
  for (int i = 0; i < 200 && model.intact(0); ++i) {
    for (std::size_t p : {std::size_t{1}, std::size_t{2}}) pose.x[p] += 1e-6;
    pose.y[2] += i < 5 ? 1e-6 : 0.0;
    model.update(pose.view(), out);
  }
  BondExport e;
  model.export_bonds(e);
  REQUIRE(e.master.size() == 2);
  CHECK(e.state[0] == 2);
  CHECK(e.mode[0] == 1);
  CHECK(e.mean_kappa[0] == 1.0);
  CHECK(e.state[1] == 1);
  CHECK(e.mode[1] == 2);
  CHECK(e.mean_kappa[1] > 0.0);
  CHECK(e.mean_kappa[1] < 1.0);
  // Reference edge of bond 0: x = a, y from 0 to a, relative to the master's centre (a/2, a/2).
  CHECK(e.edge[0] == Approx(a / 2));
  CHECK(e.edge[1] == Approx(-a / 2));
  CHECK(e.edge[2] == Approx(a / 2));
  CHECK(e.edge[3] == Approx(a / 2));
}

TEST_CASE("two bonds evaluated side by side (SIMD lanes) give the bits of one at a time", "[bonds][determinism]") {
  // A row of three squares has two bonds, which update() evaluates as one
  // pair of lanes; each two-square sub-row has one bond, which takes the
  // scalar route. Same points, same poses: the forces must be the same bits,
  // in the elastic range and after yielding.
  const ParticleMesh row = square_grid(3, 1, a);
  // Cells c and c + 1 of the row, on the row's very points.
  const auto sub_row = [&](std::size_t c) {
    ParticleMesh m;
    m.points = row.points;
    for (std::size_t k = c; k < c + 2; ++k) {
      for (std::int64_t v : row.cell(k)) m.vertices.push_back(v);
      m.offsets.push_back(static_cast<std::int64_t>(m.vertices.size()));
      m.particle_id.push_back(static_cast<std::int32_t>(k - c));
      m.phase.push_back(0);
      m.aggregate_id.push_back(-1);
    }
    return m;
  };
  const ParticleMesh left = sub_row(0), right = sub_row(1);
  BondConfig cfg = paper_bonds(4);
  InterfaceBondModel m3(row, cfg, 1), mL(left, cfg, 1), mR(right, cfg, 1);
  REQUIRE(m3.size() == 2);
  Poses p3(row), pL(left), pR(right);
  std::vector<BondForce> o3(2), oL(1), oR(1);
  std::mt19937_64 rng(4);
  for (int s = 0; s < 200; ++s) {
    for (std::size_t k = 0; k < 3; ++k) {
      const double dx = 2e-9 * static_cast<double>(k) * s + 1e-8 * (unit_interval(rng()) - 0.5);
      const double dy = 1e-8 * (unit_interval(rng()) - 0.5), dth = 4e-6 * (unit_interval(rng()) - 0.5);
      p3.x[k] += dx;
      p3.y[k] += dy;
      p3.theta[k] += dth;
    }
    for (std::size_t k = 0; k < 2; ++k) {
      pL.x[k] = p3.x[k], pL.y[k] = p3.y[k], pL.theta[k] = p3.theta[k];
      pR.x[k] = p3.x[k + 1], pR.y[k] = p3.y[k + 1], pR.theta[k] = p3.theta[k + 1];
    }
    m3.update(p3.view(), o3);
    mL.update(pL.view(), oL);
    mR.update(pR.view(), oR);
    REQUIRE(std::memcmp(&o3[0], &oL[0], sizeof(BondForce)) == 0);
    REQUIRE(std::memcmp(&o3[1], &oR[0], sizeof(BondForce)) == 0);
  }
  CHECK(m3.census().yielding + m3.census().broken > 0); // the walk left the elastic range
}

TEST_CASE("the n_ip = 8 update gives the same bits on the baseline, AVX2 and AVX-512 paths", "[bonds][determinism]") {
  // The yielded update for n_ip = 8 exists three times (two-lane baseline,
  // four-lane AVX2, eight-lane AVX-512 with the trial state in registers),
  // chosen by the CPU. The same poses through one model per path, with a
  // random walk that loads, holds (resting bonds), reloads and breaks
  // bonds: forces, energies and the saved state must be the same bytes.
  const ParticleMesh mesh = square_grid(6, 5, a);
  BondConfig cfg = paper_bonds(8);
  cfg.interface.scatter = 0.2;
  const SimdLevel levels[3] = {SimdLevel::baseline, SimdLevel::avx2, SimdLevel::avx512};
  std::vector<InterfaceBondModel> models;
  for (int k = 0; k < 3; ++k) models.emplace_back(mesh, cfg, 11);
  std::vector<std::vector<BondForce>> out(3, std::vector<BondForce>(models[0].size()));
  Poses pose(mesh);
  std::mt19937_64 rng(12);
  const SimdLevel before = simd_level();
  std::size_t max_resting = 0;
  for (int step = 0; step < 600; ++step) {
    const bool hold = step >= 200 && step < 300; // small jitter only: yielded bonds rest
    const double amp = hold ? 0.02 : step < 200 ? 1.0 : 4.0; // then tear it apart
    for (std::size_t p = 0; p < pose.x.size(); ++p) {
      pose.x[p] += amp * (unit_interval(rng()) - 0.4) * 1e-6 * static_cast<double>(p % 4);
      pose.y[p] += amp * (unit_interval(rng()) - 0.5) * 1e-6;
      pose.theta[p] += amp * (unit_interval(rng()) - 0.5) * 1e-4;
    }
    for (int k = 0; k < 3; ++k) {
      set_simd_limit(levels[k]);
      models[k].update(pose.view(), out[k]);
    }
    for (int k = 1; k < 3; ++k) {
      INFO("step " << step << ", path " << simd_level_name(levels[k]));
      REQUIRE(std::memcmp(out[0].data(), out[k].data(), out[0].size() * sizeof(BondForce)) == 0);
      REQUIRE(models[k].elastic_energy() == models[0].elastic_energy());
      REQUIRE(models[k].dissipated_energy() == models[0].dissipated_energy());
    }
    max_resting = std::max(max_resting, models[0].resting_count());
  }
  set_simd_limit(levels[2]);
  const bool wide = simd_level() == SimdLevel::avx512;
  set_simd_limit(before);
  std::string s[3];
  for (int k = 0; k < 3; ++k) s[k] = dem::test::state_bytes(models[k]);
  CHECK(s[1] == s[0]);
  CHECK(s[2] == s[0]);
  // The walk reached every branch: yielding, resting and detached bonds.
  const BondCensus c = models[0].census();
  CHECK(c.yielding > 0);
  CHECK(c.broken > 0);
  CHECK(max_resting > 0);
  if (!wide) WARN("no AVX-512F/DQ on this CPU: only the baseline and AVX2 paths were compared");
}

TEST_CASE("the resultants are work-conjugate at large rotations: the work on an interface is its energy",
          "[bonds][energy]") {
  // A pair whose slave turns by 1.2 rad about the lower end of the common
  // edge (a hinge) while sliding off it, the whole pair turning and moving:
  // the work the particles do on the interface, ∫ −(F·dx + M dθ) over both
  // (trapezoidal, 4000 steps), must equal its stored energy. Elastic (huge
  // strengths), through the closed-form path and through the point path.
  // With both forces at the master's edge midpoint and the small-rotation
  // couple −h Σ w ½ξ σ_n the interface did work on the pair (it spun up a
  // particle of the §5 compression by 7,800 rad/s).
  for (const bool closed_form : {true, false}) {
    INFO("closed-form path " << closed_form);
    const ParticleMesh mesh = square_grid(2, 1, a);
    BondConfig cfg = paper_bonds(8);
    cfg.interface.sigma_n_max = cfg.interface.sigma_t_max = 1e15;
    cfg.interface.G_fn = cfg.interface.G_ft = 1e30;
    cfg.interface.closed_form_elastic = closed_form;
    InterfaceBondModel model(mesh, cfg, 1);
    REQUIRE(model.size() == 1);
    Poses pose(mesh);
    const Vec2 cm0{pose.x[0], pose.y[0]}, cs0{pose.x[1], pose.y[1]};
    const Vec2 hinge{a, 0.0};
    const auto place = [&](double s) {
      const double alpha = 0.6 * s, beta = 1.2 * s;
      const Vec2 rel = hinge + rotate(cs0 - hinge, std::cos(beta), std::sin(beta)) + Vec2{2e-4 * s, 1e-4 * s};
      const Vec2 cm = cm0 + Vec2{1e-3 * s, -5e-4 * s};
      const Vec2 cs = cm + rotate(rel - cm0, std::cos(alpha), std::sin(alpha));
      pose.x[0] = cm.x, pose.y[0] = cm.y, pose.theta[0] = alpha;
      pose.x[1] = cs.x, pose.y[1] = cs.y, pose.theta[1] = alpha + beta;
    };
    std::vector<BondForce> out(1);
    place(0.0);
    model.update(pose.view(), out);
    BondForce last = out[0];
    double work = 0.0, scale = 0.0;
    constexpr int steps = 4000;
    for (int i = 1; i <= steps; ++i) {
      const Poses before = pose;
      place(static_cast<double>(i) / steps);
      model.update(pose.view(), out);
      const BondForce& f = out[0];
      const Vec2 Fs = 0.5 * (last.force_on_slave + f.force_on_slave);
      const double Ms = 0.5 * (last.moment_on_slave + f.moment_on_slave);
      const double Mm = 0.5 * (last.moment_on_master + f.moment_on_master);
      const double dW = -(Fs.x * (pose.x[1] - before.x[1]) + Fs.y * (pose.y[1] - before.y[1]) +
                          Ms * (pose.theta[1] - before.theta[1]) - Fs.x * (pose.x[0] - before.x[0]) -
                          Fs.y * (pose.y[0] - before.y[0]) + Mm * (pose.theta[0] - before.theta[0]));
      work += dW;
      scale += std::abs(dW);
      last = f;
    }
    REQUIRE(model.census().broken == 0);
    const double energy = model.elastic_energy() + model.dissipated_energy();
    CHECK(energy > 0.0);
    CHECK(std::abs(work - energy) <= 1e-6 * scale);
  }
}
