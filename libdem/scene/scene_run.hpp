#pragma once
// The body of dem-solve: from a loaded scene config to a finished run
// directory (docs/solver.md, "Run directory"). Sources: scene_solver.cpp
// (the solver of a scene), scene_run.cpp (the loop), run_directory.cpp,
// history_writer.cpp, run_snapshots.cpp, run_checks.cpp (what the loop uses).
#include "libdem/core/config.hpp"
#include "libdem/scene/run_checks.hpp"
#include "libdem/scene/scene_config.hpp"
#include "libdem/solver/solver.hpp"

#include <memory>
#include <string>

namespace dem {

// Builds the solver of a scene: reads the mesh, makes particles, groups and
// the bond model, and sets Δt. Throws on any bad input before anything is
// written.
std::unique_ptr<Solver> make_scene_solver(const SceneConfig& cfg, const config::Schema& schema, ParticleMesh* mesh_out);

// Runs the scene and writes the run directory. Every failure is an Error
// with its exit code (ExitCode::unstable after writing the last good state).
// With `restart_dir`, continues that run from its checkpoint instead
// (docs/robustness.md): the config must have been loaded from its
// config.yaml (load_restart_config); nothing but the outputs still to come is
// written. Exits with ExitCode::interrupted after SIGINT/SIGTERM.
void run_scene(const SceneConfig& cfg, const config::Schema& schema, bool force, const std::string& tool_name,
               const std::string& restart_dir = "");

// Loads RUN_DIR/config.yaml (the resolved config of the run) into `schema`.
void load_restart_config(config::Schema& schema, const std::string& run_dir);

} // namespace dem
