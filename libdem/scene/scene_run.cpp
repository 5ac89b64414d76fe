#include "libdem/scene/scene_run.hpp"

#include "libdem/core/cli.hpp"
#include "libdem/core/cpu_features.hpp"
#include "libdem/core/error.hpp"
#include "libdem/core/output.hpp"
#include "libdem/scene/checkpoint.hpp"
#include "libdem/scene/load_rate_controller.hpp"

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <omp.h>
#include <unistd.h>

namespace dem {
namespace {

SolverSettings settings_of(const SceneConfig& c) {
  SolverSettings s;
  s.contact.stiffness = c.contact_stiffness;
  s.contact.damping_normal = c.damping_normal;
  s.contact.damping_tangential = c.damping_tangential;
  s.contact.friction = c.friction;
  s.contact.tangential = c.tangential_model;
  s.contact.tangential_stiffness = c.tangential_stiffness;
  s.contact.rotation_in_relative_velocity = c.rotation_in_relative_velocity;
  s.contact.tension_cutoff = c.tension_cutoff;
  s.scheme = c.integrator;
  s.gravity = {c.gravity[0], c.gravity[1]};
  s.skin = c.skin;
  s.skip_intact_bonded = c.skip_intact_bonded;
  s.assumed_contacts = c.assumed_contacts;
  s.energy_factor = c.energy_factor;
  s.damping.local = c.damping_local;
  s.damping.viscous = c.damping_viscous;
  return s;
}

// The run directory as given on the command line, without the trailing '/'.
std::string restart_dir_hint(const std::string& dir) { return dir.substr(0, dir.size() - 1); }

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10e", v);
  return b;
}

// history.csv: one row per output step; units in the header.
struct History {
  std::string text;
  UniaxialMonitor* uniaxial = nullptr; // extra columns of the uniaxial test
  void header(const Solver& s) {
    text = uniaxial ? uniaxial->header_comments() : std::string();
    text += "step [1],time [s],kinetic [J/m],contact_elastic [J/m],contact_dissipated [J/m],bond_elastic [J/m],"
           "bond_dissipated [J/m],gravity_work [J/m],prescribed_work [J/m],external_work [J/m],";
    // The particle damping's work only in scenes that have it (the other
    // scenes' files keep their bytes).
    if (s.settings().damping.enabled()) text += "damping_dissipated [J/m],";
    text += "energy_error [J/m],contacts [1],bonds_intact [1],bonds_yielding [1],bonds_broken [1]";
    for (const Group& g : s.groups())
      for (const char* col : {"_reaction_x [N/m]", "_reaction_y [N/m]", "_moment [N]", "_displacement_x [m]",
                              "_displacement_y [m]", "_rotation [rad]"})
        text.append(",").append(g.name).append(col);
    // The load clock's columns only with a rate controller (load_rate_controller.hpp).
    if (s.load_clock().active) text += ",load_rate_factor [1],load_time [s],kinetic_share [1]";
    if (uniaxial) text += uniaxial->columns();
    text += "\n";
  }
  void row(const Solver& s) {
    const EnergyLedger& e = s.energy();
    BondCensus census;
    if (s.bonds()) census = s.bonds()->census();
    text += std::to_string(s.step_count()) + "," + fmt(s.time()) + "," + fmt(e.kinetic) + "," + fmt(e.contact_elastic) +
            "," + fmt(e.contact_dissipated) + "," + fmt(e.bond_elastic) + "," + fmt(e.bond_dissipated) + "," +
            fmt(e.gravity_work) + "," + fmt(e.prescribed_work) + "," + fmt(e.external_work) + "," +
            (s.settings().damping.enabled() ? fmt(e.damping_dissipated) + "," : std::string()) +
            fmt(e.balance_error()) + "," + std::to_string(s.contact_count()) + "," +
            std::to_string(census.intact_elastic) + "," + std::to_string(census.yielding) + "," +
            std::to_string(census.broken);
    for (std::size_t g = 0; g < s.groups().size(); ++g) {
      const auto r = s.reaction(g);
      const auto d = s.mean_displacement(g);
      for (double v : {r[0], r[1], r[2], d[0], d[1], d[2]}) text.append(",").append(fmt(v));
    }
    if (s.load_clock().active) {
      const LoadClock& c = s.load_clock();
      text.append(",").append(fmt(c.rate_at(s.time()))).append(",").append(fmt(c.load_time(s.time())));
      text.append(",").append(fmt(kinetic_share(s)));
    }
    if (uniaxial) text += uniaxial->row(s);
    text += "\n";
  }
};

} // namespace

namespace {
// Files NAME.tmp.DIGITS in a run directory and its snapshots/ folder:
// temporaries of write_file_atomically whose process died before the rename.
void remove_stale_temporaries(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const fs::path& folder : {fs::path(dir), fs::path(dir) / "snapshots"}) {
    if (!fs::is_directory(folder, ec)) continue;
    for (const auto& e : fs::directory_iterator(folder, ec)) {
      const std::string name = e.path().filename().string();
      const auto at = name.rfind(".tmp.");
      if (at == std::string::npos || at + 5 >= name.size() || !e.is_regular_file(ec)) continue;
      if (name.find_first_not_of("0123456789", at + 5) != std::string::npos) continue;
      fs::remove(e.path(), ec);
    }
  }
}
} // namespace

double energy_balance_relative(double error, double scale) {
  return scale > 0.0 ? std::abs(error) / scale : (error != 0.0 ? INFINITY : 0.0); // NaN stays NaN
}

std::string energy_balance_warning(double error, double scale, double tolerance) {
  if (!(tolerance > 0.0)) return {};
  const double relative = energy_balance_relative(error, scale);
  if (relative <= tolerance) return {}; // a NaN error fails this test and is flagged
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "warning: the energy balance is off by %.3g %% of the energy put in and taken out (%.3e of %.3e J/m; "
                "stability.energy_tolerance = %.3g %%): do not trust this run; a smaller time step, or a boundary "
                "condition that leaves a rigid-body motion free, is the usual cause\n",
                100.0 * relative, error, scale, 100.0 * tolerance);
  return buf;
}

std::unique_ptr<Solver> make_scene_solver(const SceneConfig& cfg, const config::Schema& schema, ParticleMesh* mesh_out) {
  ParticleMesh mesh;
  try {
    mesh = read_particle_mesh(cfg.mesh_file);
  } catch (const FileFormatError& e) {
    // `config:line: mesh.file: <file>: what` (docs/exit-codes.md), still exit code 4.
    throw FileFormatError(schema.where("mesh.file").str() + ": mesh.file", e.what());
  }
  std::vector<double> position;
  Particles p = make_particles(mesh, cfg.density, position);
  std::vector<Group> groups;
  for (std::size_t g = 0; g < cfg.groups.size(); ++g) {
    try {
      groups.push_back(resolve_group(cfg.groups[g], "groups[" + std::to_string(g) + "]", p, position));
    } catch (const Error& e) {
      schema.fail("groups", e.what());
    }
  }
  if (cfg.uniaxial.enabled) { // the boundary rows of the uniaxial test (uniaxial_test.hpp)
    for (const GroupConfig& g : uniaxial_groups(cfg.uniaxial, specimen_box(p).height())) {
      try {
        groups.push_back(resolve_group(g, "uniaxial " + g.name + " row", p, position));
      } catch (const Error& e) {
        schema.fail("uniaxial.row_depth", e.what());
      }
    }
  }
  std::unique_ptr<BondModel> bonds = make_bond_model(mesh, cfg.bonds, static_cast<std::uint64_t>(cfg.seed));
  std::unique_ptr<Solver> solver;
  try {
    solver = std::make_unique<Solver>(std::move(p), std::move(position), settings_of(cfg), std::move(groups),
                                      std::move(bonds));
  } catch (const Error& e) {
    if (e.code() == ExitCode::bad_config) schema.fail("groups", e.what());
    throw;
  }
  const double dt_crit = solver->critical_time_step();
  double dt = cfg.dt;
  if (!(dt > 0.0)) {
    if (!std::isfinite(dt_crit))
      schema.fail("time.dt_fraction", "no stiffness in the scene to estimate a critical time step from; give time.dt");
    dt = cfg.dt_fraction * dt_crit;
  }
  if (cfg.damping_viscous * dt >= 1.0) {
    char b[200];
    std::snprintf(b, sizeof b, "c dt = %.3g with dt = %.4g s: the explicit velocity update is stable only for c dt < 1",
                  cfg.damping_viscous * dt, dt);
    schema.fail("damping.viscous", b);
  }
  solver->set_time_step(dt);
  if (mesh_out) *mesh_out = std::move(mesh);
  return solver;
}

void load_restart_config(config::Schema& schema, const std::string& run_dir) {
  // load_text, not load_file: the stored paths are already resolved and must
  // not be resolved again against the run directory.
  const std::string file = run_dir + "/config.yaml";
  schema.load_text(read_file(file), file, {});
}

int run_scene(const SceneConfig& cfg, const config::Schema& schema, bool force, const std::string& tool_name,
              const std::string& restart_dir) {
  const bool restart = !restart_dir.empty();
  install_stop_signal_handlers();
  if (cfg.threads > 0) omp_set_num_threads(static_cast<int>(cfg.threads));
  if (cfg.threads != 1 && omp_get_max_threads() > 1 && std::getenv("OMP_WAIT_POLICY") == nullptr)
    std::cerr << tool_name << ": note: " << omp_get_max_threads()
              << " threads with OpenMP's default busy waiting; on a machine shared with other jobs set "
                 "OMP_WAIT_POLICY=passive (docs/performance.md, Threads)\n";
  ParticleMesh mesh;
  std::unique_ptr<Solver> solver = make_scene_solver(cfg, schema, &mesh);
  Solver& s = *solver;
  // Built before the first step (its reference positions) and before anything
  // is written (it validates the gauges).
  std::unique_ptr<UniaxialMonitor> uniaxial;
  if (cfg.uniaxial.enabled) uniaxial = std::make_unique<UniaxialMonitor>(cfg.uniaxial, s, schema);

  // Everything is validated; now the run directory.
  namespace fs = std::filesystem;
  const std::string config_text = schema.resolved_yaml();
  const std::string config_hash = config::hash_hex(config_text);
  const std::string seed = std::to_string(cfg.seed);
  const std::string dir = (restart ? restart_dir : cfg.run_dir) + "/";
  if (restart) {
    // The run's own files stay as they are; only the checkpoint is read (below).
    // A run killed while it wrote a file leaves write_file_atomically's
    // temporary (NAME.tmp.PID) behind; it is never the only copy of anything
    // (the rename had not happened), so it is removed.
    remove_stale_temporaries(dir);
    if (read_file(dir + "config.yaml") != config_text)
      throw FileFormatError(dir + "config.yaml", "does not re-resolve to itself (edited by hand, or the relative "
                                                 "paths need the original working directory)");
    if (!fs::exists(dir + kCheckpointFile))
      throw FileFormatError(dir + kCheckpointFile, fs::exists(dir + "final.dsnap")
                                                       ? "no checkpoint: the run has already finished"
                                                       : "no checkpoint: the run stopped before writing one");
  } else {
    prepare_output_path(cfg.run_dir, force);
    std::error_code ec;
    // With --force over an earlier run: remove what dem-solve writes there
    // (and only that), so no stale snapshot of the old run mixes with the new.
    for (const char* f : {"history.csv", "status.txt", "config.yaml", "provenance.yaml", "final.dsnap",
                          "snapshot_last_good.dsnap", "profile.csv", kCheckpointFile})
      fs::remove(fs::path(cfg.run_dir) / f, ec);
    remove_stale_temporaries(cfg.run_dir);
    if (fs::is_directory(fs::path(cfg.run_dir) / "snapshots", ec))
      for (const auto& e : fs::directory_iterator(fs::path(cfg.run_dir) / "snapshots", ec))
        if (e.path().extension() == ".dsnap" && e.path().filename().string().rfind("step_", 0) == 0)
          fs::remove(e.path(), ec);
    fs::create_directories(fs::path(cfg.run_dir) / "snapshots", ec);
    if (ec) throw Error(ExitCode::io_failure, cfg.run_dir + ": cannot create: " + ec.message());
    write_file_atomically(dir + "config.yaml", config_text);
  }
  const std::string provenance = "tool: " + tool_name + "\ntool_version: " + tool_version() + "\nconfig_hash: " +
                                 config_hash + "\nseed: " + seed + "\nmesh_file: " + cfg.mesh_file +
                                 "\nmesh_config_hash: " + mesh.provenance.config_hash + "\n";
  if (!restart) write_file_atomically(dir + "provenance.yaml", provenance);

  auto snapshot_of = [&]() {
    Snapshot snap;
    snap.put_text("format", "dem2d-snapshot");
    snap.put_text("tool", tool_name);
    snap.put_text("tool_version", tool_version());
    snap.put_text("config_hash", config_hash);
    snap.put_text("seed", seed);
    snap.put_text("source", mesh.provenance.config_hash);
    s.save_state(snap);
    return snap;
  };
  // Snapshots for output also carry the derived bond and contact records
  // (dem-post); the checkpoint's own state (write_checkpoint) does not.
  auto snapshot_bytes = [&]() {
    Snapshot snap = snapshot_of();
    s.save_output_records(snap);
    return snap.encode();
  };
  auto snapshot_name = [&](std::size_t step) {
    char b[64];
    std::snprintf(b, sizeof b, "snapshots/step_%010zu.dsnap", step);
    return dir + b;
  };

  const double dt_crit = s.critical_time_step();
#if defined(DEM_HAVE_CPU_FEATURES)
  const char* simd = simd_level_name(simd_level()); // the same bytes on every level; DEM_SIMD caps it
#else
  const char* simd = "portable";
#endif
  const std::string integrator = scheme_name(cfg.integrator);
  std::printf("%s: %zu particles, %zu bonds, integrator %s, SIMD %s\n", tool_name.c_str(), s.particle_count(),
              s.bonds() ? s.bonds()->size() : std::size_t{0}, integrator.c_str(), simd);
  std::printf("%s: estimated critical time step of %s %.4g s (2/omega_max = %.4g s); dt = %.4g s; dt/dt_crit = %.4g\n",
              tool_name.c_str(), integrator.c_str(), dt_crit, s.oscillator_time_step(), s.time_step(),
              s.time_step() / dt_crit);
  {
    // What limits Δt (docs/time-to-solution.md): the particles whose ω_i is
    // within 10 % of ω_max, by phase.
    const std::vector<double> w2 = s.oscillator_frequencies_squared();
    const double top = w2.empty() ? 0.0 : *std::max_element(w2.begin(), w2.end());
    std::size_t near[3] = {0, 0, 0};
    for (std::size_t i = 0; i < w2.size(); ++i)
      if (top > 0.0 && w2[i] >= 0.81 * top) ++near[std::clamp(s.particles().phase[i], 0, 2)];
    std::printf("%s: omega_max set by %zu particles within 10 %% of it (matrix %zu, aggregate %zu, other %zu)\n",
                tool_name.c_str(), near[0] + near[1] + near[2], near[0], near[1], near[2]);
  }
  std::fflush(stdout);

  const bool rate_control = cfg.rate_control != RateControl::off;
  if (rate_control) s.activate_load_clock();
  const bool quasi_static = scene_is_quasi_static(cfg);
  // The quasi-static check starts after the loading ramp (while the boundary
  // accelerates, the kinetic share of the first rows is large by design).
  const double check_from = cfg.uniaxial.enabled ? cfg.uniaxial.ramp_time : 0.0;
  std::string regime_warning; // status.txt's line once the check has spoken
  // Where the check applies: the uniaxial test up to its peak (while the
  // stress is within 5 % of its running peak; the breakdown after it is
  // dynamic whatever the rate: the §5 reference reaches a kinetic share of
  // 0.64 there), other scenes while the stored elastic energy is at least half
  // the work put in (loaded, not yet breaking).
  auto loaded_quasi_statically = [&]() {
    if (uniaxial) return std::abs(uniaxial->stress()) >= 0.95 * std::abs(uniaxial->peak_stress());
    const EnergyLedger& e = s.energy();
    return e.bond_elastic + e.contact_elastic >= 0.5 * std::abs(e.prescribed_work + e.external_work);
  };
  // profile.csv (output.profile): cumulative stage seconds per history row.
  std::string profile_text;
  auto profile_row = [&]() {
    if (!cfg.profile) return;
    if (profile_text.empty())
      profile_text = "# dem2d-profile 1: cumulative wall seconds per step stage (Solver::StageProfile); not reproducible\n"
                     "step [1],predict [s],broad [s],narrow [s],bonds [s],boundary [s],correct [s],energy [s],"
                     "rebuilds [1],contact_evaluations [1]\n";
    const StageProfile& p = s.profile();
    char b[320];
    std::snprintf(b, sizeof b, "%zu,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%zu,%zu\n", s.step_count(), p.predict, p.broad,
                  p.narrow, p.bonds, p.boundary, p.correct, p.energy, p.rebuilds, p.contact_evaluations);
    profile_text += b;
  };
  History history;
  history.uniaxial = uniaxial.get();
  history.header(s);
  history.row(s);
  // The last good state is taken at every history row, but encoded (a copy
  // of ≈ 6 MB and its checksum on the §5 sample: 11 % of a whole test when
  // done at every row) only when it is written: on instability or into a
  // checkpoint. The file is the same bytes either way.
  struct LastGood {
    Snapshot snap;
    std::string bytes;
    bool encoded = false;
  } last_good;
  auto take_last_good = [&]() {
    last_good.snap = snapshot_of();
    s.save_output_records(last_good.snap);
    last_good.encoded = false;
  };
  auto last_good_bytes = [&]() -> const std::string& {
    if (!last_good.encoded) {
      last_good.bytes = last_good.snap.encode();
      last_good.encoded = true;
    }
    return last_good.bytes;
  };
  take_last_good();
  if (restart) {
    RunProgress resumed = read_checkpoint(dir + kCheckpointFile, config_hash, s);
    // The uniaxial monitor's running peak and fit sums (uniaxial_test.hpp).
    if (uniaxial)
      uniaxial->load_state(Snapshot::decode(read_file(dir + kCheckpointFile), dir + kCheckpointFile),
                           dir + kCheckpointFile);
    history.text = std::move(resumed.history_csv);
    // The quasi-static check spoke before the checkpoint: its line is in the history.
    if (const auto at = history.text.find("\n# warning: step "); at != std::string::npos)
      regime_warning = history.text.substr(at + 3, history.text.find('\n', at + 1) - at - 2);
    last_good.bytes = std::move(resumed.last_good_snapshot);
    last_good.encoded = true;
    std::printf("%s: restarting %s at step %zu, t = %.6g s\n", tool_name.c_str(), dir.c_str(), s.step_count(), s.time());
    std::fflush(stdout);
  }
  // Checkpoint: the state, the history so far and the last good snapshot, so
  // that the continued run writes exactly the files of an uninterrupted one.
  auto write_checkpoint = [&]() {
    Snapshot snap = snapshot_of();
    put_checkpoint_records(snap, config_hash, RunProgress{history.text, last_good_bytes()});
    if (uniaxial) uniaxial->save_state(snap);
    write_file_atomically(dir + kCheckpointFile, snap.encode());
  };
  const std::size_t first_step = s.step_count();
  auto last_checkpoint = std::chrono::steady_clock::now();
  const auto total_steps = static_cast<std::size_t>(std::ceil(cfg.end_time / s.time_step() - 1e-9));
  const bool progress = cfg.progress && ::isatty(2);
  const auto wall0 = std::chrono::steady_clock::now();
  auto last_print = wall0;
  std::string status = "completed: reached time.end";
  bool ledger_warned = false; // the running ledger check has spoken
  int code = 0;
  // An unstable run (the solver's blow-up test, or the ledger check with
  // stability.energy_action = stop) keeps the state of the last history row
  // before it, says why in status.txt and history.csv, and exits 6.
  auto stop_unstable = [&](const std::string& message) {
    write_file_atomically(dir + "snapshot_last_good.dsnap", last_good_bytes());
    history.text += "# unstable: " + message + "\n";
    write_file_atomically(dir + "history.csv", history.text);
    write_file_atomically(dir + "status.txt", "unstable: " + message + "\n");
    if (progress) std::fprintf(stderr, "\n");
    throw Error(ExitCode::unstable, message + " (last good state: " + dir + "snapshot_last_good.dsnap)");
  };
  while (s.step_count() < total_steps) {
    const StepResult r = s.step();
    if (!r.ok) stop_unstable(r.message);
    const std::size_t step = s.step_count();
    const bool last = step == total_steps;
    if (rate_control && step % static_cast<std::size_t>(cfg.load_rate.interval) == 0)
      control_load_rate(cfg.load_rate, s);
    bool stop = false;
    if (cfg.stop_kinetic_energy > 0.0 && s.time() >= cfg.stop_min_time && s.energy().kinetic < cfg.stop_kinetic_energy) {
      stop = true;
      status = "completed: kinetic energy fell below stop.kinetic_energy_below";
    }
    if (step % static_cast<std::size_t>(cfg.history_every) == 0 || last || stop) {
      history.row(s);
      profile_row();
      // The ledger check of the end (below) at every row as well: a slow
      // growth (Gear 6 beyond its limit) shows long before the run ends.
      // Reported once on stderr, or the run stops here (energy_action =
      // stop) with the previous row's state as the last good one.
      if (!ledger_warned) {
        const double error = s.energy().balance_error(), scale = s.energy_scale();
        const std::string w = energy_balance_warning(error, scale, cfg.energy_tolerance);
        if (!w.empty() && cfg.energy_action == LimitAction::stop) {
          char why[256];
          std::snprintf(why, sizeof why,
                        "step %zu (t = %.6g s): energy balance off by %.3g %% of the energy put in and taken out "
                        "(stability.energy_tolerance = %.3g %%, energy_action = stop)",
                        step, s.time(), 100.0 * energy_balance_relative(error, scale), 100.0 * cfg.energy_tolerance);
          stop_unstable(why);
        }
        if (!w.empty() && !last && !stop) {
          ledger_warned = true;
          if (progress) std::fprintf(stderr, "\n");
          std::fprintf(stderr, "%s: step %zu: %s", tool_name.c_str(), step, w.c_str());
        }
      }
      // The quasi-static check (docs/time-to-solution.md): once past the ramp,
      // a kinetic share above quasi_static.kinetic_limit means the run has
      // left its regime: said once on stderr and in status.txt, or the run
      // stops there as unstable (quasi_static.action = stop).
      if (quasi_static && cfg.quasi_static_kinetic_limit > 0.0 && regime_warning.empty() && s.time() > check_from &&
          loaded_quasi_statically()) {
        const double share = kinetic_share(s);
        if (share > cfg.quasi_static_kinetic_limit) {
          char why[320];
          std::snprintf(why, sizeof why,
                        "step %zu (t = %.6g s): left the quasi-static regime: fluctuating kinetic energy %.3g of the "
                        "stored elastic energy (quasi_static.kinetic_limit = %.3g); load more slowly or damp more",
                        step, s.time(), share, cfg.quasi_static_kinetic_limit);
          if (cfg.quasi_static_action == LimitAction::stop) stop_unstable(why);
          regime_warning = std::string("warning: ") + why + "\n";
          history.text += "# " + regime_warning; // also says it in the file, and survives a restart
          if (progress) std::fprintf(stderr, "\n");
          std::fprintf(stderr, "%s: %s", tool_name.c_str(), regime_warning.c_str());
        }
      }
      take_last_good();
      if (uniaxial && !uniaxial->stop_reason().empty() && !stop) {
        stop = true;
        status = uniaxial->stop_reason();
      }
    }
    if (cfg.snapshot_every > 0 && step % static_cast<std::size_t>(cfg.snapshot_every) == 0) {
      write_file_atomically(snapshot_name(step), snapshot_bytes());
      write_file_atomically(dir + "history.csv", history.text);
    }
    if (progress) {
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last_print).count() > 0.5) {
        last_print = now;
        const double elapsed = std::chrono::duration<double>(now - wall0).count();
        const double eta =
            elapsed / static_cast<double>(step - first_step) * static_cast<double>(total_steps - step);
        std::fprintf(stderr, "\r%s: step %zu/%zu t = %.4g s, %zu contacts, ETA %.0f s   ", tool_name.c_str(), step,
                     total_steps, s.time(), s.contact_count(), eta);
      }
    }
    if (!last && !stop) {
      if (const int sig = stop_signal(); sig != 0) {
        // Reached from the signal handler's flag at a step boundary.
        write_checkpoint();
        const std::string why = "interrupted by signal " + std::to_string(sig) + " at step " + std::to_string(step) +
                                "; continue with: " + tool_name + " --restart " + restart_dir_hint(dir);
        write_file_atomically(dir + "history.csv", history.text + "# " + why + "\n");
        write_file_atomically(dir + "status.txt", why + "\n");
        if (progress) std::fprintf(stderr, "\n");
        throw Error(ExitCode::interrupted, why);
      }
      const auto now = std::chrono::steady_clock::now();
      const bool by_steps = cfg.checkpoint_every > 0 && step % static_cast<std::size_t>(cfg.checkpoint_every) == 0;
      const bool by_wall = cfg.checkpoint_interval > 0.0 &&
                           std::chrono::duration<double>(now - last_checkpoint).count() >= cfg.checkpoint_interval;
      if (by_steps || by_wall) {
        write_checkpoint();
        last_checkpoint = now;
      }
    }
    if (stop) break;
  }
  if (progress) std::fprintf(stderr, "\n");
  write_file_atomically(dir + "final.dsnap", snapshot_bytes());
  write_file_atomically(dir + "history.csv", history.text);
  if (cfg.profile) write_file_atomically(dir + "profile.csv", profile_text);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s at step %zu, t = %.6g s; energy balance error %.3e J/m\n", status.c_str(),
                s.step_count(), s.time(), s.energy().balance_error());
  const std::string warning = energy_balance_warning(s.energy().balance_error(), s.energy_scale(), cfg.energy_tolerance);
  write_file_atomically(dir + "status.txt", buf + warning + regime_warning);
  if (!warning.empty()) std::fprintf(stderr, "%s: %s", tool_name.c_str(), warning.c_str());
  // The checkpoint's step depends on wall time: a finished run must not keep it.
  std::error_code removed;
  std::filesystem::remove(dir + kCheckpointFile, removed);
  std::printf("%s: %s", tool_name.c_str(), buf);
  std::printf("%s", s.profile().report().c_str());
  return code;
}

} // namespace dem
