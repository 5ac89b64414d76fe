// A whole strain-driven test, timed in segments (issue 9 §5): the scene of a
// uniaxial config is stepped exactly as dem-solve steps it (same solver, same
// monitor, same stop conditions; no files written), and the wall and CPU time
// of each block of `history_every` steps is recorded with the monitor's
// stress. Printed as CSV rows
//   config,threads,segment,steps,wall_s,cpu_s,steps_per_s_wall
// for the segments
//   start      the first 300 steps (all bonds virgin: the closed-form path),
//   pre_peak   from step 0 to the block of the peak stress,
//   post_peak  from there to the stop, split into
//   drop       the peak to the first block below half the peak stress and
//   softened   from there to the stop,
//   whole      everything (the step loop; the set-up is the row setup),
// plus the peak stress and strain, so that a run is identified by its result.
//
//   bench_whole CONFIG [THREADS] [key=value ...]
//   bench_whole bench/accuracy/compression_75x75.yaml 1 uniaxial.strain_rate=0.05 uniaxial.stop_strain=-2.85e-3
#include "libdem/core/config.hpp"
#include "libdem/scene/scene_config.hpp"
#include "libdem/scene/scene_run.hpp"
#include "libdem/scene/uniaxial_test.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <memory>
#include <omp.h>
#include <string>
#include <vector>

using namespace dem;

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Block {
  std::size_t step = 0; // at the end of the block
  double wall = 0.0, cpu = 0.0, stress = 0.0, strain = 0.0;
};

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_whole CONFIG [THREADS] [key=value ...]\n");
    return 2;
  }
  const std::string file = argv[1];
  const int threads = argc > 2 ? std::atoi(argv[2]) : 1;
  std::vector<std::string> overrides;
  for (int a = 3; a < argc; ++a) overrides.emplace_back(argv[a]);
  try {
    const double wall0 = wall_seconds(), cpu0 = cpu_seconds();
    SceneConfig cfg;
    config::Schema schema;
    declare_scene_config(schema, cfg);
    overrides.push_back("run.threads=" + std::to_string(threads));
    omp_set_num_threads(threads); // as dem-solve does for run.threads
    schema.load_file(file, overrides);
    validate_scene_config(schema, cfg);
    if (!cfg.uniaxial.enabled) {
      std::fprintf(stderr, "bench_whole: %s: uniaxial.enabled must be true\n", file.c_str());
      return 2;
    }
    ParticleMesh mesh;
    std::unique_ptr<Solver> s = make_scene_solver(cfg, schema, &mesh);
    UniaxialMonitor monitor(cfg.uniaxial, *s, schema);
    (void)monitor.row(*s);
    const double setup_wall = wall_seconds() - wall0, setup_cpu = cpu_seconds() - cpu0;
    const auto every = static_cast<std::size_t>(cfg.history_every);
    const auto total_steps = static_cast<std::size_t>(std::ceil(cfg.end_time / s->time_step() - 1e-9));
    std::vector<Block> blocks;
    blocks.reserve(total_steps / every + 2);
    blocks.push_back({0, wall_seconds(), cpu_seconds(), 0.0, 0.0});
    double start_wall = 0.0, start_cpu = 0.0;
    while (s->step_count() < total_steps) {
      const StepResult r = s->step();
      if (!r.ok) {
        std::fprintf(stderr, "bench_whole: %s\n", r.message.c_str());
        return 1;
      }
      const std::size_t step = s->step_count();
      if (step == 300) {
        start_wall = wall_seconds() - blocks.front().wall;
        start_cpu = cpu_seconds() - blocks.front().cpu;
      }
      if (step % every == 0 || step == total_steps) {
        (void)monitor.row(*s);
        blocks.push_back({step, wall_seconds(), cpu_seconds(), monitor.stress(), monitor.strain()});
        if (!monitor.stop_reason().empty()) break;
      }
    }
    // The peak: the block of the largest |stress| (compression is negative).
    std::size_t peak = 0;
    for (std::size_t k = 1; k < blocks.size(); ++k)
      if (std::abs(blocks[k].stress) > std::abs(blocks[peak].stress)) peak = k;
    // The softened tail: from the first block after the peak below half the peak stress.
    std::size_t half = blocks.size() - 1;
    for (std::size_t k = peak; k < blocks.size(); ++k)
      if (std::abs(blocks[k].stress) < 0.5 * std::abs(blocks[peak].stress)) {
        half = k;
        break;
      }
    const Block& first = blocks.front();
    const Block& top = blocks[peak];
    const Block& last = blocks.back();
    auto row = [&](const char* segment, std::size_t steps, double wall, double cpu) {
      std::printf("%s,%d,%s,%zu,%.3f,%.3f,%.1f\n", file.c_str(), threads, segment, steps, wall, cpu,
                  wall > 0.0 ? static_cast<double>(steps) / wall : 0.0);
    };
    std::printf("config,threads,segment,steps,wall_s,cpu_s,steps_per_s_wall\n");
    row("setup", 0, setup_wall, setup_cpu);
    row("start", 300, start_wall, start_cpu);
    row("pre_peak", top.step, top.wall - first.wall, top.cpu - first.cpu);
    row("post_peak", last.step - top.step, last.wall - top.wall, last.cpu - top.cpu);
    row("drop", blocks[half].step - top.step, blocks[half].wall - top.wall, blocks[half].cpu - top.cpu);
    row("softened", last.step - blocks[half].step, last.wall - blocks[half].wall, last.cpu - blocks[half].cpu);
    row("whole", last.step, last.wall - first.wall, last.cpu - first.cpu);
    std::printf("# peak stress %.6g Pa at step %zu (strain %.6g); stopped at step %zu: %s\n", top.stress, top.step,
                top.strain, last.step,
                monitor.stop_reason().empty() ? "time.end" : monitor.stop_reason().c_str());
    std::fflush(stdout);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_whole: %s\n", e.what());
    return 1;
  }
  return 0;
}
