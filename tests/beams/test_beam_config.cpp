// The `bonds.beam.*` keys and the example material file.
#include "libdem/bonds/beam_config.hpp"
#include "libdem/bonds/bond_config.hpp"
#include "libdem/core/error.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace dem;

TEST_CASE("bonds.beam keys load with their defaults and reject bad values", "[beams]") {
  {
    config::Schema s;
    BeamConfig c;
    declare_beam_config(s, c);
    s.load_text("bonds:\n  beam:\n    E: 3.0e10\n    theta_th: 0.01\n", "t.yaml");
    CHECK(c.E == 3.0e10);
    CHECK(c.theta_th == 0.01);
    CHECK(c.eps_th == 1.0e-4);
    CHECK(c.threshold_distribution == ThresholdDistribution::fixed);
  }
  for (const char* bad : {"bonds:\n  beam:\n    E: -1\n", "bonds:\n  beam:\n    eps_th: 0\n",
                          "bonds:\n  beam:\n    nu: 0.7\n", "bonds:\n  beam:\n    threshold_distribution: normal\n",
                          "bonds:\n  beam:\n    eps_thr: 1e-4\n"}) {
    config::Schema s;
    BeamConfig c;
    declare_beam_config(s, c);
    CHECK_THROWS_AS(s.load_text(bad, "t.yaml"), ConfigError);
  }
}

TEST_CASE("configs/materials/beam-default.yaml loads and states the defaults", "[beams]") {
  config::Schema s;
  BeamConfig c;
  declare_beam_config(s, c);
  // The file also holds `bonds.model`, declared by the scene schema; declare it here too.
  BondModelKind model = BondModelKind::none;
  s.choice("bonds.model", &model,
           {{"none", BondModelKind::none}, {"interface", BondModelKind::interface}, {"beam", BondModelKind::beam}},
           "bond model");
  s.load_file(std::string(DEM_SOURCE_DIR) + "/configs/materials/beam-default.yaml", {});
  const BeamConfig def;
  CHECK(model == BondModelKind::beam);
  CHECK(c.E == def.E);
  CHECK(c.eps_th == def.eps_th);
  CHECK(c.theta_th == def.theta_th);
}
