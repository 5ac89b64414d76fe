// CPU time of the bond stage on a real scene (issue 9 §5), insensitive to
// the load of a shared machine: bench_perf's stage profile is wall time.
//
//   bench_bonds_replay CONFIG [STEPS [REPS [SNAPSHOT]]]
//   bench_bonds_replay bench/perf/compression_75x75.yaml 200 7 run/snapshots/step_0000040000.dsnap
//
// Runs the scene's solver STEPS steps (from SNAPSHOT if given) and records
// the particle poses after every step; then replays those poses REPS times
// through a second bond model of the same set-up, restored each time to the
// state at the start (save_state/load_state), timing only
// BondModel::update with the process CPU clock. Prints one CSV row:
//   scene,bonds,steps,reps,cpu_us_min,cpu_us_median,ns_per_bond_min,yielded,broken
// (µs per step; yielded and broken: census at the start). The poses are the
// corrected ones at the end of each step, not the predicted ones the solver
// feeds its bond stage: the same kind of motion, a different sequence.
#include "libdem/bonds/bond_config.hpp"
#include "libdem/core/config.hpp"
#include "libdem/core/output.hpp"
#include "libdem/scene/scene_config.hpp"
#include "libdem/scene/scene_run.hpp"
#include "libdem/io/snapshot.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

using namespace dem;

namespace {
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_bonds_replay CONFIG [STEPS [REPS [SNAPSHOT]]]\n");
    return 2;
  }
  const std::string file = argv[1];
  const int steps = argc > 2 ? std::atoi(argv[2]) : 200;
  const int reps = argc > 3 ? std::atoi(argv[3]) : 5;
  omp_set_num_threads(1);
  try {
    SceneConfig cfg;
    config::Schema schema;
    declare_scene_config(schema, cfg);
    schema.load_file(file, {});
    validate_scene_config(schema, cfg);
    ParticleMesh mesh;
    std::unique_ptr<Solver> s = make_scene_solver(cfg, schema, &mesh);
    if (argc > 4) s->load_state(Snapshot::decode(read_file(argv[4]), argv[4]));
    if (!s->bonds()) throw Error(ExitCode::bad_config, "bench_bonds_replay: the scene has no bonds");
    Snapshot start;
    s->bonds()->save_state(start);
    const BondCensus census = s->bonds()->census();
    const std::size_t n = s->particle_count();
    std::vector<double> poses;
    poses.reserve(3 * n * static_cast<std::size_t>(steps));
    for (int k = 0; k < steps; ++k) {
      if (!s->step().ok) throw Error(ExitCode::internal, "bench_bonds_replay: unstable step");
      const auto x = s->position();
      poses.insert(poses.end(), x.begin(), x.end());
    }
    std::unique_ptr<BondModel> model = make_bond_model(mesh, cfg.bonds, static_cast<std::uint64_t>(cfg.seed));
    std::vector<BondForce> out(model->size());
    std::vector<double> per_step;
    double sink = 0.0;
    for (int r = 0; r < reps; ++r) {
      model->load_state(start);
      const double t0 = cpu_seconds();
      for (int k = 0; k < steps; ++k) {
        const double* p = poses.data() + 3 * n * static_cast<std::size_t>(k);
        model->update(PoseView{p, p + n, p + 2 * n, n}, out);
        sink += model->elastic_energy() + model->dissipated_energy(); // the solver asks every step
      }
      per_step.push_back((cpu_seconds() - t0) / steps);
    }
    std::sort(per_step.begin(), per_step.end());
    std::printf("# energy checksum %.17g\n", sink);
    std::printf("scene,bonds,steps,reps,cpu_us_min,cpu_us_median,ns_per_bond_min,yielded,broken\n");
    std::printf("%s,%zu,%d,%d,%.1f,%.1f,%.2f,%zu,%zu\n", file.c_str(), model->size(), steps, reps, 1e6 * per_step[0],
                1e6 * per_step[per_step.size() / 2], 1e9 * per_step[0] / static_cast<double>(model->size()),
                census.yielding, census.broken);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_bonds_replay: %s\n", e.what());
    return 1;
  }
  return 0;
}
