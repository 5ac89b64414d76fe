// Every dem-post config in the repository (the default job's, the one of the
// robustness tests) loads and passes dem-post's config checks, and the default
// job's post-processing reads the run its scene writes. The test names say
// dem-post so that the sanitizer step leaves them out with the rest of dem-post.
#include "libdem/scene/scene_config.hpp"
#include "tools/dem-post/post_config.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

using namespace dem;
namespace fs = std::filesystem;

namespace {
const fs::path kRoot = DEM_SOURCE_DIR;
} // namespace

TEST_CASE("every shipped dem-post config loads and validates", "[post][config]") {
  for (const char* file : {"configs/default/post.yaml", "tests/robustness/post.yaml"}) {
    INFO(file);
    post::PostConfig cfg;
    config::Schema schema;
    post::declare_post_config(schema, cfg);
    CHECK_NOTHROW(schema.load_file((kRoot / file).string(), {"runs=[run]", "output_dir=post"}));
    CHECK_NOTHROW(post::validate_post_config(schema, cfg));
  }
}

TEST_CASE("the default job's dem-post config reads the run of its dem-solve config", "[post][config]") {
  post::PostConfig post;
  config::Schema post_schema;
  post::declare_post_config(post_schema, post);
  post_schema.load_file((kRoot / "configs/default/post.yaml").string(), {});
  SceneConfig scene;
  config::Schema scene_schema;
  declare_scene_config(scene_schema, scene);
  scene_schema.load_file((kRoot / "configs/default/scene.yaml").string(), {});
  REQUIRE(post.runs.size() == 1);
  CHECK(fs::weakly_canonical(post.runs[0]) == fs::weakly_canonical(scene.run_dir));
}
