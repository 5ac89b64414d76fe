// Solver benchmarks. Prints CSV rows:
//   benchmark,particles,threads,steps,seconds,metric,value
//
// Sample runs:
//   bench_solver narrow    # narrow-phase contacts per second per core, dense 5,000 polygons
//   bench_solver settle    # steps per second of the settling scene (configs/scenes/settle_box.yaml)
//   bench_solver scaling   # cost per step from 1e3 to 1e5 particles (must be linear)
//   bench_solver all
#include "libdem/scene/demo_meshes.hpp"
#include "libdem/solver/solver.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <omp.h>
#include <string>

using namespace dem;

namespace {

// A dense packing: jittered quadrilaterals grown by 1 % so that every pair of
// neighbours overlaps (all candidate pairs are real contacts).
std::unique_ptr<Solver> dense_solver(std::size_t nx, std::size_t ny) {
  const ParticleMesh mesh = dense_sample_mesh(nx, ny, 0.01, 0.2, -0.01, false, 5);
  std::vector<double> pos;
  Particles p = make_particles(mesh, 2500.0, pos);
  SolverSettings s;
  s.contact.stiffness = 1e9;
  s.contact.damping_normal = 1e4;
  s.contact.friction = 0.5;
  auto solver = std::make_unique<Solver>(std::move(p), std::move(pos), s, std::vector<Group>{}, nullptr);
  solver->set_time_step(0.5 * solver->critical_time_step());
  return solver;
}

void row(const char* bench, std::size_t n, int threads, std::size_t steps, double seconds, const char* metric,
         double value) {
  std::printf("%s,%zu,%d,%zu,%.4f,%s,%.6g\n", bench, n, threads, steps, seconds, metric, value);
  std::fflush(stdout);
}

double run_steps(Solver& s, std::size_t steps) {
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < steps; ++k)
    if (!s.step().ok) {
      std::fprintf(stderr, "unstable\n");
      std::exit(1);
    }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void bench_narrow() {
  omp_set_num_threads(1);
  auto s = dense_solver(100, 50); // 5,000 polygons
  run_steps(*s, 5);
  const double narrow0 = s->profile().narrow;
  const std::size_t steps = 200;
  std::size_t contacts = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < steps; ++k) {
    s->step();
    contacts += s->contact_count();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double narrow = s->profile().narrow - narrow0;
  row("narrow_phase", s->particle_count(), 1, steps, narrow, "contacts_per_second_per_core", static_cast<double>(contacts) / narrow);
  row("narrow_phase", s->particle_count(), 1, steps, wall, "contacts_per_step", static_cast<double>(contacts) / steps);
}

void bench_settle() {
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    const ParticleMesh mesh = settle_box_mesh(10, 10, 0.01, 7);
    std::vector<double> pos;
    Particles p = make_particles(mesh, 2500.0, pos);
    SolverSettings s;
    s.contact.stiffness = 1e8;
    s.contact.damping_normal = 2e4;
    s.contact.damping_tangential = 2e4;
    s.contact.friction = 0.5;
    s.contact.tangential = TangentialModel::spring;
    s.contact.tangential_stiffness = 5e7;
    s.contact.rotation_in_relative_velocity = true;
    s.gravity = {0.0, -9.81};
    GroupConfig walls;
    walls.name = "walls";
    walls.select = GroupSelect::ids;
    walls.ids = {0, 1, 2};
    walls.x.mode = walls.y.mode = walls.rotation.mode = DofMode::fixed;
    std::vector<Group> groups{resolve_group(walls, "walls", p, pos)};
    Solver solver(std::move(p), std::move(pos), s, std::move(groups), nullptr);
    solver.set_time_step(0.5 * solver.critical_time_step());
    const std::size_t steps = 100000; // ≈ 0.2 s of settling, through the impacts
    const double t = run_steps(solver, steps);
    row("settle_box", solver.particle_count(), threads, steps, t, "steps_per_second", static_cast<double>(steps) / t);
    std::fprintf(stderr, "%s", solver.profile().report().c_str());
  }
}

void bench_scaling() {
  omp_set_num_threads(1);
  for (std::size_t n : {1000, 3000, 10000, 30000, 100000}) {
    const auto nx = static_cast<std::size_t>(std::round(std::sqrt(static_cast<double>(n) * 2.0)));
    const std::size_t ny = n / nx;
    auto s = dense_solver(nx, ny);
    run_steps(*s, 3);
    const std::size_t steps = std::max<std::size_t>(10, 2000000 / n);
    const double t = run_steps(*s, steps);
    row("scaling", s->particle_count(), 1, steps, t, "microseconds_per_step_per_particle",
        1e6 * t / static_cast<double>(steps) / static_cast<double>(s->particle_count()));
  }
}

} // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "all";
  std::printf("benchmark,particles,threads,steps,seconds,metric,value\n");
  if (what == "narrow" || what == "all") bench_narrow();
  if (what == "settle" || what == "all") bench_settle();
  if (what == "scaling" || what == "all") bench_scaling();
  return 0;
}
