// Stage profile of the solver step on a scene config (issue 9 §1, §5).
// Prints CSV rows:
//   scene,particles,bonds,threads,steps,stage,us_per_step
// with, per stage, the minimum over `reps` blocks of `steps` steps of the
// time per step (the machine is shared: the minimum is the least disturbed
// block), then the rows `total` (sum of the stage minima), `steps_per_s`
// (of the fastest block) and `peak_rss_MB`.
//
// Sample runs:
//   bench_perf bench/perf/compression_75x75.yaml            # 1 thread, 5 × 400 steps
//   bench_perf bench/perf/compression_75x75.yaml 2 10 400   # 2 threads, 10 blocks of 400 steps
//   bench_perf CONFIG THREADS REPS STEPS [key=value ...]     # --set overrides of the scene config
//   bench_perf scaling [MAX_SIDE]   # bonded jittered-quad lattices, 32² … MAX_SIDE² particles
//                                   # (default 316: 1e3 … 1e5): µs per step per particle
//   BENCH_PERF_SNAPSHOT=run/snapshots/step_0000100000.dsnap bench_perf CONFIG ...
//                                   # profile from a saved state (e.g. after the peak; a Gear
//                                   # snapshot is accepted by a Verlet config: first 3 derivatives;
//                                   # the snapshot's time step is used, a note says so if it
//                                   # differs from the config's; give the run's own overrides)
//   BENCH_PERF_CPU=1 bench_perf CONFIG 1 ...
//                                   # stages timed in the thread's CPU time, not wall
//                                   # time (one thread on a loaded machine)
#include "libdem/core/config.hpp"
#include "libdem/core/output.hpp"
#include "libdem/bonds/bond_config.hpp"
#include "libdem/scene/scene_config.hpp"
#include "libdem/scene/scene_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <omp.h>
#include <string>
#include <vector>

using namespace dem;

namespace {

double peak_rss_mb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  return 0.0;
}

struct StageTimes {
  double v[7];
};

StageTimes times_of(const StageProfile& p) {
  return {{p.predict, p.broad, p.narrow, p.bonds, p.boundary, p.correct, p.energy}};
}

// An nx × nx grid of quadrilaterals of pitch a sharing their corner points
// (so every inner edge is an interface), interior points jittered by up to
// 0.2·a with a fixed pseudo-random sequence.
ParticleMesh shared_quad_mesh(int nx, double a) {
  ParticleMesh m;
  const auto pid = [nx](int i, int j) { return static_cast<std::int64_t>(j * (nx + 1) + i); };
  for (int j = 0; j <= nx; ++j)
    for (int i = 0; i <= nx; ++i) {
      const bool inner = i > 0 && j > 0 && i < nx && j < nx;
      const double jx = inner ? 0.2 * a * std::sin(12.9898 * i + 78.233 * j) : 0.0;
      const double jy = inner ? 0.2 * a * std::cos(39.346 * i + 11.135 * j) : 0.0;
      m.points.push_back({i * a + jx, j * a + jy});
    }
  m.offsets = {0};
  for (int j = 0; j < nx; ++j)
    for (int i = 0; i < nx; ++i) {
      for (auto q : {pid(i, j), pid(i + 1, j), pid(i + 1, j + 1), pid(i, j + 1)}) m.vertices.push_back(q);
      m.offsets.push_back(static_cast<std::int64_t>(m.vertices.size()));
      m.particle_id.push_back(static_cast<std::int32_t>(m.particle_id.size()));
      m.phase.push_back(0);
      m.aggregate_id.push_back(-1);
    }
  m.bounds[2] = m.bounds[3] = nx * a;
  return m;
}

// Cost per step against the particle count (issue 9 §5: linear from 1e3 to
// 1e6): nx × nx jittered quadrilaterals sharing their edges, all joined by
// interfaces (§4 parameters, no scatter), shaken by one step of random
// velocities; minimum over 3 blocks of steps taking ≥ 0.2 s each.
int scaling(int max_side) {
  std::printf("benchmark,particles,bonds,threads,steps,us_per_step,ns_per_particle_step,peak_rss_MB\n");
  for (int side = 32; side <= max_side; side = static_cast<int>(side * 1.7783)) { // ×√10 in particles
    const ParticleMesh mesh = shared_quad_mesh(side, 0.01);
    std::vector<double> pos;
    Particles p = make_particles(mesh, 2500.0, pos);
    BondConfig bc;
    bc.model = BondModelKind::interface;
    bc.interface.scatter = 0.0;
    SolverSettings st;
    st.contact.stiffness = 1e9;
    Solver s(std::move(p), std::move(pos), st, {}, make_bond_model(mesh, bc, 1));
    for (std::size_t i = 0; i < s.particle_count(); ++i)
      s.set_initial_velocity(i, {1e-3 * std::sin(1.3 * static_cast<double>(i)), 1e-3 * std::cos(0.7 * static_cast<double>(i))}, 0.0);
    s.set_time_step(0.5 * s.critical_time_step());
    std::size_t steps = 10;
    double best = 1e300;
    for (int r = 0; r < 3; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      for (std::size_t k = 0; k < steps; ++k)
        if (!s.step().ok) return 1;
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      best = std::min(best, dt / static_cast<double>(steps));
      if (dt < 0.2) steps = static_cast<std::size_t>(static_cast<double>(steps) * 0.3 / std::max(dt, 1e-4)) + 1;
    }
    std::printf("scaling,%zu,%zu,%d,%zu,%.5g,%.5g,%.1f\n", s.particle_count(), s.bonds()->size(), omp_get_max_threads(),
                steps, 1e6 * best, 1e9 * best / static_cast<double>(s.particle_count()), peak_rss_mb());
    std::fflush(stdout);
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "scaling") {
    omp_set_num_threads(1);
    return scaling(argc > 2 ? std::atoi(argv[2]) : 316);
  }
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_perf CONFIG [THREADS [REPS [STEPS [key=value ...]]]]\n");
    return 2;
  }
  const std::string file = argv[1];
  const int threads = argc > 2 ? std::atoi(argv[2]) : 1;
  const int reps = argc > 3 ? std::atoi(argv[3]) : 5;
  const int steps = argc > 4 ? std::atoi(argv[4]) : 400;
  std::vector<std::string> overrides;
  for (int a = 5; a < argc; ++a) overrides.emplace_back(argv[a]);
  omp_set_num_threads(std::max(1, threads));
  try {
    SceneConfig cfg;
    config::Schema schema;
    declare_scene_config(schema, cfg);
    schema.load_file(file, overrides);
    validate_scene_config(schema, cfg);
    std::unique_ptr<Solver> s = make_scene_solver(cfg, schema, nullptr);
    if (const char* snap = std::getenv("BENCH_PERF_SNAPSHOT")) {
      Snapshot state = Snapshot::decode(read_file(snap), snap);
      // A Gear snapshot profiled with the Verlet path: derivatives 0–2 are the
      // physical position, velocity and acceleration whatever the scheme
      // (integrator.hpp), so they are a valid Verlet state (benchmark only; a
      // run refuses the mismatch).
      if (cfg.integrator == Scheme::verlet && state.text("integrator") != "verlet")
        state.put_text("integrator", "verlet");
      const double dt_config = s->time_step();
      s->load_state(state);
      // A snapshot carries its run's time step (a restart must continue with
      // it), so time.dt / time.dt_fraction overrides do not apply here.
      if (s->time_step() != dt_config)
        std::fprintf(stderr, "bench_perf: %s: the snapshot's time step %.6g s replaces the config's %.6g s\n", snap,
                     s->time_step(), dt_config);
    }
    const char* cpu_env = std::getenv("BENCH_PERF_CPU");
    const bool cpu_clock = cpu_env && std::string(cpu_env) == "1";
    s->set_profile_cpu_time(cpu_clock);
    for (int k = 0; k < 50; ++k) s->step(); // warm-up: caches, first broad phase
    const char* names[7] = {"predict", "broad", "narrow", "bonds", "boundary", "correct", "energy"};
    double best[7];
    std::fill(best, best + 7, std::numeric_limits<double>::infinity());
    double best_block = std::numeric_limits<double>::infinity();
    for (int r = 0; r < reps; ++r) {
      const StageTimes before = times_of(s->profile());
      for (int k = 0; k < steps; ++k)
        if (const StepResult res = s->step(); !res.ok) {
          std::fprintf(stderr, "bench_perf: unstable at step %zu: %s\n", s->step_count(), res.message.c_str());
          return 1;
        }
      const StageTimes after = times_of(s->profile());
      double block = 0.0;
      for (int q = 0; q < 7; ++q) {
        const double dt = (after.v[q] - before.v[q]) / steps;
        best[q] = std::min(best[q], dt);
        block += dt;
      }
      best_block = std::min(best_block, block);
    }
    const std::size_t bonds = s->bonds() ? s->bonds()->size() : 0;
    auto row = [&](const char* stage, double value) {
      std::printf("%s,%zu,%zu,%d,%d,%s,%.4g\n", file.c_str(), s->particle_count(), bonds, threads, steps, stage, value);
    };
    double total = 0.0;
    for (int q = 0; q < 7; ++q) {
      row(names[q], 1e6 * best[q]);
      total += best[q];
    }
    row("total", 1e6 * total);
    row("steps_per_s", 1.0 / best_block);
    row("clock_is_thread_cpu", cpu_clock ? 1.0 : 0.0);
    const StageProfile& pr = s->profile();
    const double nsteps = static_cast<double>(pr.steps);
    row("pair_tests_per_step", static_cast<double>(pr.pair_tests) / nsteps);
    row("overlap_tests_per_step", static_cast<double>(pr.overlap_tests) / nsteps);
    row("vertex_updates_per_step", static_cast<double>(pr.rotations) / nsteps);
    row("rebuilds", static_cast<double>(pr.rebuilds));
    row("contacts", static_cast<double>(s->contact_count()));
    row("candidates", static_cast<double>(s->candidate_count()));
    row("peak_rss_MB", peak_rss_mb());
    std::fflush(stdout);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_perf: %s\n", e.what());
    return 1;
  }
  return 0;
}
