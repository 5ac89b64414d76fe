// The tension fast path of return_map (softening, f1 > 0 >= f2, below
// kappa = 1) must give the bits of the general active-set solve it
// short-cuts: checked against detail::solve_active_set followed by the
// flow rule (Eq. 11) written out here, on random trial states that cover
// the fast path, the states it hands on (corner, shear, kappa reaching 1)
// and compression-shear.
#include "bond_fixtures.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <random>

using namespace dem;
using dem::test::paper_bonds;
using dem::test::square_grid;

namespace {
// The general route for a softening, non-brittle point whose return stays
// below kappa = 1 (the only case in which the fast path can answer).
PointReturn general_return(const InterfaceLaw& L, double sn0, double st0, double kappa0, double sn, double st) {
  PointReturn out;
  const double tau = std::abs(st), sign = st >= 0.0 ? 1.0 : -1.0;
  const double f1 = yield_tension(L, sn, st, kappa0), f2 = yield_shear(L, sn, st, kappa0);
  const double tol = 1e-13 * (L.sigma_n_max + L.sigma_t_max);
  const detail::Moduli m = detail::moduli(L, true);
  const detail::Multipliers r = detail::solve_active_set(L, m, f1, f2, tau, tol);
  const double dk_n = m.a * r.l1, dk_t = m.b * r.l2;
  out.dup_n = r.l1 + L.tan_psi * r.l2;
  out.dup_t = sign * r.l2;
  out.sigma_n = sn - L.K_n * out.dup_n;
  out.sigma_t = sign * std::max(tau - L.K_t * r.l2, 0.0);
  out.dissipated = 0.5 * ((sn0 + out.sigma_n) * out.dup_n + (st0 + out.sigma_t) * out.dup_t);
  out.kappa = std::min(kappa0 + dk_n + dk_t, 1.0);
  out.dk_n = dk_n;
  out.dk_t = dk_t;
  out.mode = r.mode;
  return out;
}
} // namespace

TEST_CASE("the tension fast path of the return mapping gives the general solve's bits", "[bonds][point]") {
  const ParticleMesh mesh = square_grid(2, 1, 0.01);
  InterfaceLaw L = InterfaceBondModel(mesh, paper_bonds(1), 1).law(0);
  std::mt19937_64 rng(7);
  std::size_t tension = 0, compared = 0;
  for (double psi_deg : {0.0, 15.0}) {
    L.tan_psi = std::tan(psi_deg * 3.14159265358979323846 / 180.0);
    for (int i = 0; i < 20000; ++i) {
      const double kappa0 = 0.95 * unit_interval(rng());
      const double soft = 1.0 - kappa0;
      // Trial stresses around the current surfaces: up to 1.6 σ^max beyond them.
      const double sn = soft * L.sigma_n_max * (2.6 * unit_interval(rng()) - 1.0);
      const double st = soft * L.sigma_t_max * (3.2 * unit_interval(rng()) - 1.6);
      const double sn0 = std::min(sn, soft * L.sigma_n_max) * unit_interval(rng()), st0 = 0.5 * st;
      if (yield_tension(L, sn, st, kappa0) <= 0.0 && yield_shear(L, sn, st, kappa0) <= 0.0) continue;
      const PointReturn fast = return_map(L, sn0, st0, kappa0, sn, st);
      if (fast.kappa >= 1.0) continue; // handed on to the residual surfaces: not the case compared here
      const PointReturn ref = general_return(L, sn0, st0, kappa0, sn, st);
      ++compared;
      if (fast.mode == ReturnMode::tension) ++tension;
      REQUIRE(fast.mode == ref.mode);
      // Bit-identical, not approximately equal.
      REQUIRE(std::bit_cast<std::uint64_t>(fast.sigma_n) == std::bit_cast<std::uint64_t>(ref.sigma_n));
      REQUIRE(std::bit_cast<std::uint64_t>(fast.sigma_t) == std::bit_cast<std::uint64_t>(ref.sigma_t));
      REQUIRE(std::bit_cast<std::uint64_t>(fast.kappa) == std::bit_cast<std::uint64_t>(ref.kappa));
      REQUIRE(std::bit_cast<std::uint64_t>(fast.dk_n) == std::bit_cast<std::uint64_t>(ref.dk_n));
      REQUIRE(std::bit_cast<std::uint64_t>(fast.dk_t) == std::bit_cast<std::uint64_t>(ref.dk_t));
      REQUIRE(std::bit_cast<std::uint64_t>(fast.dissipated) == std::bit_cast<std::uint64_t>(ref.dissipated));
    }
  }
  // Both the fast path and the cases it hands on were exercised.
  CHECK(tension > 1000);
  CHECK(compared - tension > 1000);
}
