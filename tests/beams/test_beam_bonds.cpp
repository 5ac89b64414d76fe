// Beam-enhanced bonds (libdem/bonds/beam_bonds.hpp) driven with prescribed
// poses: closed-form Timoshenko stiffness, the Kun–Herrmann breaking rule at
// its thresholds, balance of forces and moments, determinism (the state
// records and checkpoints: test_beam_state.cpp).
#include "grid_mesh.hpp"
#include "libdem/bonds/beam_bonds.hpp"
#include "libdem/core/error.hpp"
#include "libdem/geometry/polygon.hpp"

#include "tests/bonds/bond_fixtures.hpp"

#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

using namespace dem;

namespace {

// Poses of all particles: centroids at t = 0 plus prescribed motions.
using dem::test::Poses;

BeamConfig material() {
  BeamConfig c;
  c.E = 1.2e10;
  c.nu = 0.2;
  c.eps_th = 1e-4;
  c.theta_th = 1e-3;
  return c;
}

double shear_modulus(const BeamConfig& c) { return c.G > 0 ? c.G : c.E / (2 * (1 + c.nu)); }

// One update of a model, returning the single beam's resultant.
BondForce evaluate(BeamBondModel& model, const Poses& p) {
  std::vector<BondForce> out(model.size());
  model.update(p.view(), out);
  return out[0];
}

} // namespace

TEST_CASE("a rectangle pair gives one beam with the section of its shared edge", "[beams]") {
  const double w = 0.01, h = 0.02;
  const BeamConfig c = material();
  BeamBondModel model(testing::rectangle_pair(w, h), c, 1);
  REQUIRE(model.size() == 1);
  CHECK(model.master(0) == 0);
  CHECK(model.slave(0) == 1);
  CHECK(model.rest_length(0) == Approx(w).epsilon(1e-14));
  CHECK(model.axial_stiffness(0) == Approx(c.E * h / w).epsilon(1e-14));
  const double I = h * h * h / 12;
  const double Phi = 12 * c.E * I / (c.shear_factor * shear_modulus(c) * h * w * w);
  CHECK(model.shear_parameter(0) == Approx(Phi).epsilon(1e-14));
  CHECK(model.bending_factor(0) == Approx(c.E * I / (w * (1 + Phi))).epsilon(1e-14));
}

TEST_CASE("pure tension and compression: N = EA/l0 * dl along the chord, energy 1/2 k dl^2", "[beams]") {
  const double w = 0.01, h = 0.01;
  const BeamConfig c = material();
  BeamBondModel model(testing::rectangle_pair(w, h), c, 1);
  for (double strain : {5e-5, -5e-5}) {
    Poses p(testing::rectangle_pair(w, h));
    const double dl = strain * w;
    p.x[1] += dl;
    const BondForce f = evaluate(model, p);
    const double k = c.E * h / w;
    CHECK(f.force_on_slave.x == Approx(-k * dl).epsilon(1e-9));
    CHECK(std::abs(f.force_on_slave.y) <= 1e-12 * k * std::abs(dl));
    CHECK(std::abs(f.moment_on_master) <= 1e-12 * k * std::abs(dl) * w);
    CHECK(std::abs(f.moment_on_slave) <= 1e-12 * k * std::abs(dl) * w);
    CHECK(model.elastic_energy() == Approx(0.5 * k * dl * dl).epsilon(1e-9));
    CHECK(model.intact(0));
  }
}

TEST_CASE("pure shear with the ends held: transverse stiffness 12EI/(l^3(1+Phi))", "[beams]") {
  for (double aspect : {1.0, 5.0}) { // stubby (shear matters) and slender beams
    const double h = 0.01, w = aspect * h;
    const BeamConfig c = material();
    BeamBondModel model(testing::rectangle_pair(w, h), c, 1);
    Poses p(testing::rectangle_pair(w, h));
    const double delta = 1e-7 * w;
    p.y[1] += delta;
    const BondForce f = evaluate(model, p);
    const double EI = c.E * h * h * h / 12;
    const double Phi = 12 * EI / (c.shear_factor * shear_modulus(c) * h * w * w);
    const double k_shear = 12 * EI / (w * w * w * (1 + Phi));
    CHECK(f.force_on_slave.y == Approx(-k_shear * delta).epsilon(1e-6));
    // Both held ends carry the moment 6EI·delta/(l²(1+Phi)), counter-clockwise.
    CHECK(f.moment_on_master == Approx(6 * EI * delta / (w * w * (1 + Phi))).epsilon(1e-6));
    CHECK(f.moment_on_slave == Approx(6 * EI * delta / (w * w * (1 + Phi))).epsilon(1e-6));
  }
}

TEST_CASE("cantilever with a tip load: deflection PL^3/(3EI) + PL/(kappa G A)", "[beams]") {
  // Master clamped, slave displaced by delta and rotated freely (its moment
  // zero): the tip force must equal the closed-form Timoshenko cantilever
  // stiffness, with bending and shear compliances in series.
  for (double aspect : {1.0, 3.0, 10.0}) {
    const double h = 0.01, w = aspect * h;
    const BeamConfig c = material();
    BeamBondModel model(testing::rectangle_pair(w, h), c, 1);
    Poses p(testing::rectangle_pair(w, h));
    const Poses rest(testing::rectangle_pair(w, h));
    const double delta = 1e-6 * w;
    p.y[1] += delta;
    // Chord rotation from the actual centroids (their round-off would otherwise show at this δ).
    const double alpha =
        std::atan2(p.y[1] - p.y[0], p.x[1] - p.x[0]) - std::atan2(rest.y[1] - rest.y[0], rest.x[1] - rest.x[0]);
    const double Phi = model.shear_parameter(0);
    p.theta[1] = 6 * alpha / (4 + Phi); // zero end moment on the slave: (2−Φ)(−α) + (4+Φ)(φ−α) = 0
    const BondForce f = evaluate(model, p);
    const double EI = c.E * h * h * h / 12;
    const double kGA = c.shear_factor * shear_modulus(c) * h;
    const double compliance = w * w * w / (3 * EI) + w / kGA;
    CHECK(std::abs(f.moment_on_slave) <= 1e-9 * std::abs(f.force_on_slave.y) * w);
    CHECK(-f.force_on_slave.y == Approx(delta / compliance).epsilon(1e-6));
    // Clamping moment = tip force × lever.
    CHECK(f.moment_on_master == Approx(-f.force_on_slave.y * w).epsilon(1e-6));
    // Stored energy = work of the tip load, ½ P δ.
    CHECK(model.elastic_energy() == Approx(0.5 * (delta / compliance) * delta).epsilon(1e-6));
  }
}

TEST_CASE("pure bending by opposite end rotations: M = 2EI theta/l, no shear force", "[beams]") {
  const double h = 0.01, w = 0.02;
  const BeamConfig c = material();
  BeamBondModel model(testing::rectangle_pair(w, h), c, 1);
  Poses p(testing::rectangle_pair(w, h));
  const double th = 1e-5;
  p.theta[0] = -th;
  p.theta[1] = th;
  const BondForce f = evaluate(model, p);
  const double EI = c.E * h * h * h / 12;
  CHECK(f.moment_on_slave == Approx(-2 * EI * th / w).epsilon(1e-12));
  CHECK(f.moment_on_master == Approx(2 * EI * th / w).epsilon(1e-12));
  CHECK(norm(f.force_on_slave) <= 1e-12 * 2 * EI * th / (w * w));
  // Constant moment over the beam: energy M²l/(2EI) = 2EI θ²/l.
  CHECK(model.elastic_energy() == Approx(2 * EI * th * th / w).epsilon(1e-12));
}

TEST_CASE("rigid motions of the pair load the beam with nothing", "[beams]") {
  const double h = 0.01, w = 0.013;
  BeamBondModel model(testing::rectangle_pair(w, h), material(), 1);
  for (double turn : {0.3, 2.5, -3.0, 7.0}) {
    Poses p(testing::rectangle_pair(w, h));
    // Rotate both centroids by `turn` about (0.1, -0.2), translate, and turn both particles.
    const Vec2 o{0.1, -0.2};
    for (std::size_t i = 0; i < 2; ++i) {
      const Vec2 r = rotate(Vec2{p.x[i], p.y[i]} - o, std::cos(turn), std::sin(turn)) + o + Vec2{0.05, 0.03};
      p.x[i] = r.x;
      p.y[i] = r.y;
      p.theta[i] = turn;
    }
    const BondForce f = evaluate(model, p);
    const double k = model.axial_stiffness(0);
    CHECK(norm(f.force_on_slave) <= 1e-12 * k * w);
    CHECK(std::abs(f.moment_on_slave) <= 1e-12 * k * w * w);
    CHECK(model.elastic_energy() <= 1e-20 * k * w * w);
    CHECK(model.intact(0));
  }
}

TEST_CASE("forces are equal and opposite and the total moment about the origin vanishes", "[beams]") {
  const ParticleMesh mesh = testing::perturbed_grid(12, 9, 0.01, 0.15, 7);
  BeamConfig c = material();
  c.eps_th = c.theta_th = 1.0; // no breaking here
  BeamBondModel model(mesh, c, 3);
  Poses p(mesh);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    p.x[i] += 2e-5 * u(rng) + 0.3; // a shift, so that "about the origin" is a real check
    p.y[i] += 2e-5 * u(rng) - 0.1;
    p.theta[i] = 1e-3 * u(rng);
  }
  std::vector<BondForce> out(model.size());
  model.update(p.view(), out);
  std::vector<double> fx(p.x.size()), fy(p.x.size()), mz(p.x.size());
  double scale = 0.0;
  for (std::size_t b = 0; b < model.size(); ++b) {
    const auto m = static_cast<std::size_t>(model.master(b)), s = static_cast<std::size_t>(model.slave(b));
    fx[s] += out[b].force_on_slave.x;
    fy[s] += out[b].force_on_slave.y;
    fx[m] -= out[b].force_on_slave.x;
    fy[m] -= out[b].force_on_slave.y;
    mz[m] += out[b].moment_on_master;
    mz[s] += out[b].moment_on_slave;
    // Total moment of this pair's resultants about the origin.
    const double pair = cross(Vec2{p.x[s], p.y[s]} - Vec2{p.x[m], p.y[m]}, out[b].force_on_slave) +
                        out[b].moment_on_master + out[b].moment_on_slave;
    const double mag = norm(out[b].force_on_slave) * 0.5 + std::abs(out[b].moment_on_master);
    CHECK(std::abs(pair) <= 1e-11 * mag);
    scale = std::max(scale, mag);
  }
  double Fx = 0, Fy = 0, Mo = 0;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    Fx += fx[i];
    Fy += fy[i];
    Mo += mz[i] + cross({p.x[i], p.y[i]}, {fx[i], fy[i]});
  }
  REQUIRE(scale > 0);
  CHECK(std::abs(Fx) <= 1e-12 * scale);
  CHECK(std::abs(Fy) <= 1e-12 * scale);
  CHECK(std::abs(Mo) <= 1e-10 * scale);
}

TEST_CASE("breaking rule (eps/eps_th)^2 + max|theta|/theta_th >= 1 at its thresholds", "[beams]") {
  const double w = 0.01, h = 0.01;
  const ParticleMesh mesh = testing::rectangle_pair(w, h);
  const BeamConfig c = material();
  const double below = 1 - 1e-8, above = 1 + 1e-8;
  struct Case {
    const char* name;
    double strain, theta_s;
  };
  // theta_m = 0 throughout; the chord stays along x, so theta_s = the slave's rotation.
  const double eps_half = c.eps_th / std::sqrt(2.0); // strain term 1/2
  for (const Case& k : {Case{"tension", c.eps_th, 0.0}, Case{"compression", -c.eps_th, 0.0},
                        Case{"rotation", 0.0, c.theta_th}, Case{"rotation, negative", 0.0, -c.theta_th},
                        Case{"combined", eps_half, 0.5 * c.theta_th}}) {
    SECTION(k.name) {
      for (const double factor : {below, above}) {
        BeamBondModel model(mesh, c, 1);
        Poses p(mesh);
        // Scale the strain term by factor² ... use factor on the rotation term where present.
        const double strain = k.theta_s != 0.0 ? k.strain : k.strain * factor;
        const double th = k.theta_s * factor;
        p.x[1] += strain * w;
        p.theta[1] = th;
        const BondForce f = evaluate(model, p);
        if (factor < 1) {
          CHECK(model.intact(0));
          CHECK(model.breaking_measure(0) < 1.0);
          CHECK(model.breaking_measure(0) > 1.0 - 1e-7);
          CHECK((norm(f.force_on_slave) > 0 || f.moment_on_slave != 0));
        } else {
          CHECK_FALSE(model.intact(0));
          CHECK(norm(f.force_on_slave) == 0.0);
          CHECK(f.moment_on_master == 0.0);
          CHECK(f.moment_on_slave == 0.0);
          CHECK(model.census().broken == 1);
        }
      }
    }
  }
}

TEST_CASE("break_in_compression: false keeps compressed beams from breaking on their strain", "[beams]") {
  const double w = 0.01, h = 0.01;
  const ParticleMesh mesh = testing::rectangle_pair(w, h);
  BeamConfig c = material();
  c.break_in_compression = false;
  BeamBondModel model(mesh, c, 1);
  Poses p(mesh);
  p.x[1] -= 3 * c.eps_th * w; // three times the threshold, in compression
  const BondForce f = evaluate(model, p);
  CHECK(model.intact(0));
  CHECK(f.force_on_slave.x == Approx(model.axial_stiffness(0) * 3 * c.eps_th * w).epsilon(1e-9));
  p.x[1] += 6 * c.eps_th * w; // the same strain in tension breaks it
  evaluate(model, p);
  CHECK_FALSE(model.intact(0));
}

TEST_CASE("a broken beam gives zero force forever and its energy is booked as dissipated", "[beams]") {
  const double w = 0.01, h = 0.01;
  const ParticleMesh mesh = testing::rectangle_pair(w, h);
  const BeamConfig c = material();
  BeamBondModel model(mesh, c, 1);
  Poses p(mesh);
  const double dl_below = 0.999 * c.eps_th * w;
  p.x[1] = Poses(mesh).x[1] + dl_below;
  evaluate(model, p);
  const double k = model.axial_stiffness(0);
  const double stored = model.elastic_energy();
  CHECK(stored == Approx(0.5 * k * dl_below * dl_below).epsilon(1e-9));
  CHECK(model.dissipated_energy() == 0.0);

  const double dl = 1.001 * c.eps_th * w;
  p.x[1] = Poses(mesh).x[1] + dl;
  std::vector<BondForce> out(1);
  CHECK(model.update(p.view(), out) == 1);
  CHECK_FALSE(model.intact(0));
  CHECK(model.elastic_energy() == 0.0);
  CHECK(model.dissipated_energy() == Approx(0.5 * k * dl * dl).epsilon(1e-9));

  // Back to rest, into overlap, sheared, rotated: nothing, ever again (the
  // solver now treats the pair as an ordinary contact candidate).
  for (double shift : {0.0, -0.5 * w, 0.3 * w}) {
    Poses q(mesh);
    q.x[1] += shift;
    q.y[1] += 0.1 * shift;
    q.theta[0] = shift;
    CHECK(model.update(q.view(), out) == 0);
    CHECK(norm(out[0].force_on_slave) == 0.0);
    CHECK(out[0].moment_on_master == 0.0);
    CHECK(out[0].moment_on_slave == 0.0);
    CHECK_FALSE(model.intact(0));
  }
  std::vector<double> kt(2, 0.0), kr(2, 0.0);
  model.add_stiffness(kt, kr);
  CHECK(kt[0] == 0.0);
  CHECK(kr[1] == 0.0);
  CHECK(model.dissipated_energy() == Approx(0.5 * k * dl * dl).epsilon(1e-9));
}

TEST_CASE("add_stiffness adds the stiffer translational and the end-rotation stiffness to both particles", "[beams]") {
  const double w = 0.01, h = 0.01;
  BeamBondModel model(testing::rectangle_pair(w, h), material(), 1);
  std::vector<double> kt(2, 1.0), kr(2, 0.0);
  model.add_stiffness(kt, kr);
  const double k_trans = std::max(model.axial_stiffness(0), 12 * model.bending_factor(0) / (w * w));
  CHECK(kt[0] == Approx(1.0 + k_trans));
  CHECK(kt[1] == Approx(1.0 + k_trans));
  CHECK(kr[0] == Approx((4 + model.shear_parameter(0)) * model.bending_factor(0)));
}

namespace {

// A grid mesh loaded so that some of its beams break.
struct LoadedGrid {
  ParticleMesh mesh = testing::perturbed_grid(60, 50, 0.01, 0.15, 5); // 5890 beams: above the serial cut-off
  BeamConfig cfg = [] {
    BeamConfig c = material();
    c.threshold_distribution = ThresholdDistribution::weibull;
    c.weibull_modulus = 3.0;
    return c;
  }();
  Poses pose{mesh};
  LoadedGrid() {
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < pose.x.size(); ++i) {
      pose.x[i] *= 1.0 + 5e-5; // a uniform stretch plus noise
      pose.x[i] += 1e-6 * u(rng);
      pose.y[i] += 1e-6 * u(rng);
      pose.theta[i] = 4e-4 * u(rng);
    }
  }
};

} // namespace

TEST_CASE("update() gives the same bytes with 1 and 2 OpenMP threads", "[beams]") {
  LoadedGrid g;
  std::vector<std::vector<BondForce>> out;
  std::vector<std::string> states;
  std::vector<std::size_t> broke;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    BeamBondModel model(g.mesh, g.cfg, 99);
    out.emplace_back(model.size());
    broke.push_back(model.update(g.pose.view(), out.back()));
    states.push_back(dem::test::state_bytes(model));
  }
  omp_set_num_threads(omp_get_num_procs());
  CHECK(broke[0] == broke[1]);
  CHECK(states[0] == states[1]);
  CHECK(std::memcmp(out[0].data(), out[1].data(), out[0].size() * sizeof(BondForce)) == 0);
}

TEST_CASE("threshold distributions: fixed, uniform within its bounds, Weibull with F(scale) = 1 - 1/e", "[beams]") {
  const ParticleMesh mesh = testing::perturbed_grid(40, 40, 0.01, 0.1, 2);
  BeamConfig c = material();
  {
    BeamBondModel fixed(mesh, c, 4);
    for (std::size_t b = 0; b < fixed.size(); ++b) REQUIRE(fixed.eps_threshold(b) == c.eps_th);
  }
  c.threshold_distribution = ThresholdDistribution::uniform;
  c.scatter = 0.2;
  BeamBondModel uni(mesh, c, 4);
  double mean = 0;
  for (std::size_t b = 0; b < uni.size(); ++b) {
    REQUIRE(uni.theta_threshold(b) >= 0.8 * c.theta_th);
    REQUIRE(uni.theta_threshold(b) < 1.2 * c.theta_th);
    mean += uni.theta_threshold(b) / static_cast<double>(uni.size());
  }
  // 3120 draws of a uniform with sd 0.2/√3: the mean's sd is 0.0021·θ_th.
  CHECK(mean == Approx(c.theta_th).epsilon(0.01));

  c.threshold_distribution = ThresholdDistribution::weibull;
  c.weibull_modulus = 4.0;
  BeamBondModel wb(mesh, c, 4);
  std::size_t below_scale = 0;
  for (std::size_t b = 0; b < wb.size(); ++b) below_scale += wb.eps_threshold(b) < c.eps_th ? 1 : 0;
  const double fraction = static_cast<double>(below_scale) / static_cast<double>(wb.size());
  // Binomial sd √(0.632·0.368/3120) = 0.0086: five of them.
  CHECK(fraction == Approx(1 - std::exp(-1.0)).margin(0.043));
  // Independent streams: eps and theta thresholds of one beam are not the same draw.
  CHECK(wb.eps_threshold(0) / c.eps_th != Approx(wb.theta_threshold(0) / c.theta_th));
}

TEST_CASE("the forces are the exact gradient of the stored energy (conservative beam)", "[beams]") {
  // With V = (M_m + M_s)/l the resultants are −∂U/∂(x, y, φ) of
  // U = ½N(l − l0) + ½(M_m θ_m + M_s θ_s); central differences must agree.
  const double w = 0.012, h = 0.009;
  const ParticleMesh mesh = testing::rectangle_pair(w, h);
  BeamConfig c = material();
  c.eps_th = c.theta_th = 1.0;
  BeamBondModel model(mesh, c, 1);
  Poses p(mesh);
  p.x[1] += 3e-6;
  p.y[1] -= 2e-6;
  p.x[0] += 1e-6;
  p.theta[0] = 2e-4;
  p.theta[1] = -5e-4;
  const BondForce f = evaluate(model, p);
  auto energy_at = [&](std::size_t particle, int dof, double delta) {
    Poses q = p;
    (dof == 0 ? q.x : dof == 1 ? q.y : q.theta)[particle] += delta;
    evaluate(model, q);
    return model.elastic_energy();
  };
  const double dx = 1e-9, dth = 1e-8;
  auto grad = [&](std::size_t particle, int dof) {
    const double step = dof == 2 ? dth : dx;
    return (energy_at(particle, dof, step) - energy_at(particle, dof, -step)) / (2 * step);
  };
  const double fscale = norm(f.force_on_slave), mscale = std::abs(f.moment_on_slave) + std::abs(f.moment_on_master);
  CHECK(-grad(1, 0) == Approx(f.force_on_slave.x).margin(1e-6 * fscale));
  CHECK(-grad(1, 1) == Approx(f.force_on_slave.y).margin(1e-6 * fscale));
  CHECK(-grad(0, 0) == Approx(-f.force_on_slave.x).margin(1e-6 * fscale));
  CHECK(-grad(0, 1) == Approx(-f.force_on_slave.y).margin(1e-6 * fscale));
  CHECK(-grad(0, 2) == Approx(f.moment_on_master).margin(1e-6 * mscale));
  CHECK(-grad(1, 2) == Approx(f.moment_on_slave).margin(1e-6 * mscale));
}

TEST_CASE("coinciding centres break the beam instead of producing NaN", "[beams]") {
  const ParticleMesh mesh = testing::rectangle_pair(0.01, 0.01);
  BeamConfig c = material();
  c.break_in_compression = false; // so that the strain term alone would not break it
  BeamBondModel model(mesh, c, 1);
  Poses p(mesh);
  p.x[1] = p.x[0];
  p.y[1] = p.y[0];
  const BondForce f = evaluate(model, p);
  CHECK_FALSE(model.intact(0));
  CHECK(f.force_on_slave.x == 0.0);
  CHECK(std::isfinite(model.dissipated_energy()));
}

TEST_CASE("export_bonds: state, break mode, breaking measure and the shared edge", "[beams]") {
  const double w = 0.01, h = 0.02;
  const ParticleMesh mesh = testing::rectangle_pair(w, h);
  const BeamConfig c = material();
  BondExport ex;
  {
    BeamBondModel model(mesh, c, 1);
    Poses p(mesh);
    p.theta[1] = 0.5 * c.theta_th;
    evaluate(model, p);
    model.export_bonds(ex);
    REQUIRE(ex.state.size() == 1);
    CHECK(ex.state[0] == 0);
    CHECK(ex.mode[0] == 0);
    CHECK(ex.mean_kappa[0] == Approx(0.5).epsilon(1e-9));
    // The shared edge x = w, from (w, 0) to (w, h), relative to the master's centroid (w/2, h/2).
    REQUIRE(ex.edge.size() == 4);
    CHECK(ex.edge[0] == Approx(0.5 * w));
    CHECK(ex.edge[1] == Approx(-0.5 * h));
    CHECK(ex.edge[2] == Approx(0.5 * w));
    CHECK(ex.edge[3] == Approx(0.5 * h));
  }
  for (int mode : {1, 2}) {
    BeamBondModel model(mesh, c, 1);
    Poses p(mesh);
    if (mode == 1) p.x[1] += 1.1 * c.eps_th * w; // stretching breaks it
    else p.theta[1] = 1.1 * c.theta_th;          // the end rotation does
    evaluate(model, p);
    model.export_bonds(ex);
    CHECK(ex.state[0] == 2);
    CHECK(ex.mode[0] == mode);
    CHECK(ex.mean_kappa[0] == 1.0);
  }
}
