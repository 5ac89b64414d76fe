// dem-solve: the standard DEM solver (paper §2) with cohesive bonds.
//
// Sample runs:
//   dem-demo-mesh --config configs/scenes/settle_box.mesh.yaml
//   dem-solve --config configs/scenes/settle_box.yaml
//   dem-solve --config configs/scenes/biaxial.yaml --set time.end=0.01 --force
//   dem-solve --print-default-config
//   dem-solve --restart out/runs/biaxial      (after SIGINT/SIGTERM, exit code 7)
//
// 1. Declare the scene schema, 2. parse the command line and load the config,
// 3. cross-check it, 4. run the scene into its run directory. With --restart
// RUN_DIR, 2–3 use the run's own config.yaml and 4 continues from its checkpoint.
#include "libdem/core/cli.hpp"
#include "libdem/scene/scene_config.hpp"
#include "libdem/scene/scene_run.hpp"

int main(int argc, char** argv) {
  return dem::run_tool("dem-solve", [&] {
    dem::SceneConfig cfg;
    dem::config::Schema schema;
    dem::declare_scene_config(schema, cfg);
    const dem::ToolInfo info{"dem-solve",
                             "Runs a DEM scene (rigid convex polygons, overlap-area contacts, bonds) into a run directory.",
                             "  --restart RUN_DIR      continue an interrupted run from RUN_DIR/checkpoint.dsnap with\n"
                             "                         the run's own config.yaml (no --config, --set or --force)\n"};
    dem::CommandLine cl;
    if (!dem::parse_command_line(argc, argv, info, schema, cl, {"--restart"})) return 0;
    if (!cl.extra.empty()) {
      // cl.extra = {"--restart", RUN_DIR}: the run continues with its own config.
      const std::string run_dir = cl.extra.back();
      if (!cl.config_file.empty() || !cl.overrides.empty() || cl.force || cl.extra.size() != 2)
        throw dem::Error(dem::ExitCode::usage,
                         "--restart RUN_DIR takes the run's own config: no --config, --set or --force");
      dem::load_restart_config(schema, run_dir);
      dem::validate_scene_config(schema, cfg, /*resolved=*/true);
      dem::run_scene(cfg, schema, false, "dem-solve", run_dir);
      return 0;
    }
    schema.load_file(cl.config_file, cl.overrides);
    dem::validate_scene_config(schema, cfg);
    dem::run_scene(cfg, schema, cl.force, "dem-solve");
    return 0;
  });
}
