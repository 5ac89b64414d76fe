// Every dem-mesh config in the repository (configs/mesh/, the default job's
// mesh) loads through dem-mesh's schema, and names files that exist; the
// meshing itself is run by the smoke tests (dem-mesh:smoke:*) and the
// pipeline. The test names say dem-mesh so that the sanitizer step leaves
// them out with the rest of libmesh.
#include "libmesh/mesh_config.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

using namespace dem;
using namespace dem::mesh;
namespace fs = std::filesystem;

namespace {

const fs::path kRoot = DEM_SOURCE_DIR;

std::vector<fs::path> mesh_configs() {
  std::vector<fs::path> out{kRoot / "configs/default/mesh.yaml"};
  for (const auto& e : fs::directory_iterator(kRoot / "configs/mesh"))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

} // namespace

TEST_CASE("every shipped dem-mesh config loads, and its gmsh geometry exists", "[mesh][config]") {
  const std::vector<fs::path> files = mesh_configs();
  REQUIRE(files.size() >= 10);
  std::set<std::string> outputs;
  for (const fs::path& f : files) {
    INFO(f.string());
    MeshConfig cfg;
    config::Schema schema;
    declare_mesh_config(schema, cfg);
    REQUIRE_NOTHROW(schema.load_file(f.string(), {}));
    if (cfg.shape == DomainShape::gmsh) CHECK(fs::is_regular_file(cfg.geo_file));
    else CHECK(cfg.geo_file.empty());
    CHECK(schema.was_set("output.file")); // not the default path: every config writes its own file
    CHECK(outputs.insert(fs::weakly_canonical(cfg.output_file).string()).second);
  }
}
