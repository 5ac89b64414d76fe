// `bonds.model: beam` through the scene's bond config and factory.
#include "grid_mesh.hpp"
#include "libdem/bonds/beam_bonds.hpp"
#include "libdem/bonds/bond_config.hpp"
#include "libdem/bonds/interface_bonds.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace dem;

TEST_CASE("bonds.model: beam builds the beam model with the bonds.beam keys", "[beams]") {
  config::Schema s;
  BondConfig cfg;
  declare_bond_config(s, cfg);
  s.load_text("bonds:\n  model: beam\n  beam:\n    E: 2.0e10\n    width_factor: 0.5\n", "scene.yaml");
  validate_bond_config(s, cfg);
  const ParticleMesh mesh = testing::perturbed_grid(4, 3, 0.01, 0.1, 1);
  auto model = make_bond_model(mesh, cfg, 5);
  REQUIRE(model);
  CHECK(model->name() == "beam");
  CHECK(model->size() == 3u * 3u + 4u * 2u); // (nx−1)·ny + nx·(ny−1) shared edges
  const auto& beams = dynamic_cast<const BeamBondModel&>(*model);
  // Axial stiffness E·b/l0 with b = 0.5·(edge length), for every beam.
  const auto edges = find_shared_edges(mesh);
  REQUIRE(edges.size() == beams.size());
  for (std::size_t b = 0; b < beams.size(); ++b) {
    const double h = norm(mesh.points[static_cast<std::size_t>(edges[b].point_b)] -
                          mesh.points[static_cast<std::size_t>(edges[b].point_a)]);
    CHECK(beams.axial_stiffness(b) == Approx(2.0e10 * 0.5 * h / beams.rest_length(b)).epsilon(1e-14));
  }
  CHECK(cfg.beam.E == 2.0e10);
  CHECK(cfg.beam.width_factor == 0.5);
}

TEST_CASE("the beam and interface models see the same bonds", "[beams]") {
  config::Schema s;
  BondConfig cfg;
  declare_bond_config(s, cfg);
  const ParticleMesh mesh = testing::perturbed_grid(6, 5, 0.01, 0.1, 3);
  cfg.model = BondModelKind::beam;
  auto beams = make_bond_model(mesh, cfg, 1);
  cfg.model = BondModelKind::interface;
  cfg.interface.allow_snap_back = true;
  auto interfaces = make_bond_model(mesh, cfg, 1);
  REQUIRE(beams->size() == interfaces->size());
  for (std::size_t b = 0; b < beams->size(); ++b) {
    CHECK(beams->master(b) == interfaces->master(b));
    CHECK(beams->slave(b) == interfaces->slave(b));
  }
}

TEST_CASE("an unknown bonds.beam key is rejected with a suggestion", "[beams]") {
  config::Schema s;
  BondConfig cfg;
  declare_bond_config(s, cfg);
  try {
    s.load_text("bonds:\n  model: beam\n  beam:\n    theta_thr: 0.01\n", "scene.yaml");
    FAIL("accepted an unknown key");
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    CHECK(what.find("scene.yaml:4") != std::string::npos);
    CHECK(what.find("theta_th") != std::string::npos);
  }
}
