// Every dem-solve config in the repository loads and passes the scene
// checks (keys, ranges, cross-field rules), so that a change of the schema
// or of a default cannot leave a shipped config broken: the scene configs of
// configs/tests/ (and their paper variants), the default job, the example
// scenes and the benchmark scenes. The mesh files are not read (they are
// made by dem-mesh); the settings the tests rely on are spot-checked.
#include "libdem/scene/scene_config.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

using namespace dem;
namespace fs = std::filesystem;

namespace {

const fs::path kRoot = DEM_SOURCE_DIR;

// The dem-solve configs of a folder (the others there are dem-mesh configs).
std::vector<fs::path> scene_configs(const fs::path& folder) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kRoot / folder)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".yaml" || name.find(".mesh.") != std::string::npos) continue;
    out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Loaded {
  SceneConfig cfg;
  config::Schema schema;
};

void load(const fs::path& file, Loaded& l) {
  declare_scene_config(l.schema, l.cfg);
  l.schema.load_file(file.string(), {});
  validate_scene_config(l.schema, l.cfg);
}

} // namespace

TEST_CASE("every shipped dem-solve config loads and validates", "[solver][config]") {
  std::vector<fs::path> files;
  for (const char* folder : {"configs/tests", "configs/tests/paper", "configs/scenes", "bench/accuracy", "bench/perf"})
    for (const fs::path& f : scene_configs(folder)) files.push_back(f);
  files.push_back(kRoot / "configs/default/scene.yaml");
  REQUIRE(files.size() >= 35);
  for (const fs::path& f : files) {
    INFO(f.string());
    Loaded l;
    CHECK_NOTHROW(load(f, l));
  }
}

TEST_CASE("the scene configs' settings: Verlet by default, the paper's Gear 6 in configs/tests/paper",
          "[solver][config]") {
  for (const fs::path& f : scene_configs("configs/tests")) {
    INFO(f.string());
    Loaded plain, paper;
    load(f, plain);
    load(kRoot / "configs/tests/paper" / f.filename(), paper);
    CHECK(plain.cfg.integrator == Scheme::verlet);
    CHECK(plain.cfg.dt == 0.0); // dt_fraction of the estimate
    CHECK(paper.cfg.integrator == Scheme::gear6);
    CHECK(paper.cfg.dt == 5.0e-7);
    CHECK(paper.cfg.rate_control == RateControl::off);
    // Compression runs the adaptive loading rate, tension does not (docs/time-to-solution.md).
    const bool compression = plain.cfg.uniaxial.load == UniaxialLoad::compression;
    CHECK((plain.cfg.rate_control == RateControl::kinetic_share) == compression);
    // The paper variant differs in the integrator and loading only, and writes elsewhere.
    CHECK(paper.cfg.uniaxial.strain_rate == plain.cfg.uniaxial.strain_rate);
    CHECK(paper.cfg.bonds.n_ip == plain.cfg.bonds.n_ip);
    CHECK(paper.cfg.run_dir != plain.cfg.run_dir);
  }
}
