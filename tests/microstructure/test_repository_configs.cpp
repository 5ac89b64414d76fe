// Every dem-microstructure config in the repository (configs/micro/, the
// default job's) loads through dem-microstructure's schema, reads the mesh
// that a shipped dem-mesh config writes (or a reseeded one beside it:
// plate_75x75_s2.vtp of configs/mesh/plate_75x75.yaml with another
// seeds.random_seed, as the §5 samples' comments say), and names files that exist; the
// overlays themselves are built by the tests of the paper's samples and the
// pipeline. The test names say dem-microstructure so that the sanitizer step
// leaves them out with the rest of libmesh.
#include "libmesh/mesh_config.hpp"
#include "libmesh/microstructure_tool.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

using namespace dem;
namespace fs = std::filesystem;

namespace {

const fs::path kRoot = DEM_SOURCE_DIR;

std::vector<fs::path> yaml_in(const fs::path& folder) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kRoot / folder))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string canonical(const std::string& p) { return fs::weakly_canonical(p).string(); }

// `mesh` is one of `written`, or a variant <stem>_<...>.vtp beside one.
bool written_by_a_mesh_config(const std::string& mesh, const std::set<std::string>& written) {
  const fs::path m(mesh);
  for (const fs::path w : written)
    if (m == w || (m.parent_path() == w.parent_path() && m.stem().string().rfind(w.stem().string() + "_", 0) == 0))
      return true;
  return false;
}

} // namespace

TEST_CASE("every shipped dem-microstructure config loads and reads a mesh of a dem-mesh config",
          "[microstructure][config]") {
  std::set<std::string> meshes; // what the shipped dem-mesh configs write
  std::vector<fs::path> mesh_files = yaml_in("configs/mesh");
  mesh_files.push_back(kRoot / "configs/default/mesh.yaml");
  for (const fs::path& f : mesh_files) {
    mesh::MeshConfig cfg;
    config::Schema schema;
    mesh::declare_mesh_config(schema, cfg);
    schema.load_file(f.string(), {});
    meshes.insert(canonical(cfg.output_file));
  }
  std::vector<fs::path> files = yaml_in("configs/micro");
  files.push_back(kRoot / "configs/default/micro.yaml");
  REQUIRE(files.size() >= 12);
  std::set<std::string> outputs;
  for (const fs::path& f : files) {
    INFO(f.string());
    micro::MicrostructureConfig cfg;
    config::Schema schema;
    micro::declare_microstructure_config(schema, cfg);
    REQUIRE_NOTHROW(schema.load_file(f.string(), {}));
    CHECK(written_by_a_mesh_config(canonical(cfg.input_mesh), meshes));
    CHECK(outputs.insert(canonical(cfg.output_mesh)).second);
    if (cfg.method == micro::PlacementMethod::image) {
      CHECK(fs::is_regular_file(cfg.image_file));
      CHECK(!cfg.levels.empty());
    }
  }
}
