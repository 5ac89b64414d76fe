// Interface updates per second per core (issue 4 benchmark).
//
// Sample runs:
//   build/release/bench/bonds/bench_bonds               # 75 × 75 cm², 1 thread
//   build/release/bench/bonds/bench_bonds --threads 2 --steps 400
//   build/release/bench/bonds/bench_bonds --mesh out/mesh/plate_75x75.vtp   # a dem-mesh Voronoi mesh
//
// The specimen is the paper's §5 size, 75 × 75 cm², tiled with running-bond
// bricks of about 1 cm² (every brick has six neighbours, as a dense Voronoi
// mesh does): 5,587 particles and 16,464 interfaces (the paper: 5,501 and
// 16,489). Four cases, each timing BondModel::update over `steps` steps:
//   elastic        intact interfaces, small random motion, closed-form path
//   elastic-full   the same through the return mapping at every point
//   elastic-classes  as elastic, with per-class parameters (aggregate patches)
//   yielding       every interface softening at every point in every step
// Columns: wall and CPU time of update() per interface and step, and the CPU
// time of the two energy sums the solver adds every step ("+energy").
// Target (issue 4): ≤ 10 ns per interface per step for intact bonds, one core.
#include "libdem/bonds/interface_bonds.hpp"
#include "libdem/geometry/polygon.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <utility>

using namespace dem;

namespace {

// Running-bond brick wall of nx bricks per row (odd rows start and end with a
// half brick) and ny rows. All x coordinates are multiples of half a brick, so
// every brick lists the points where its neighbours' sides meet its top and
// bottom edges and the shared edges have the same two points on both sides.
ParticleMesh brick_wall(int nx, int ny, double width, double height) {
  ParticleMesh m;
  const double half = width / nx / 2, dy = height / ny;
  std::map<std::pair<int, int>, std::int64_t> index;
  const auto point = [&](int ix, int iy) {
    auto [it, fresh] = index.try_emplace({ix, iy}, static_cast<std::int64_t>(m.points.size()));
    if (fresh) m.points.push_back({ix * half, iy * dy});
    return it->second;
  };
  for (int j = 0; j < ny; ++j) {
    std::vector<std::pair<int, int>> spans; // in half-brick units
    if (j % 2 == 0) {
      for (int k = 0; k < nx; ++k) spans.push_back({2 * k, 2 * k + 2});
    } else {
      spans.push_back({0, 1});
      for (int k = 1; k < nx; ++k) spans.push_back({2 * k - 1, 2 * k + 1});
      spans.push_back({2 * nx - 1, 2 * nx});
    }
    for (auto [ia, ib] : spans) {
      for (int ix = ia; ix <= ib; ++ix) m.vertices.push_back(point(ix, j));     // bottom, left to right
      for (int ix = ib; ix >= ia; --ix) m.vertices.push_back(point(ix, j + 1)); // top, right to left
      m.offsets.push_back(static_cast<std::int64_t>(m.vertices.size()));
      m.particle_id.push_back(static_cast<std::int32_t>(m.particle_id.size()));
      m.phase.push_back(0);
      m.aggregate_id.push_back(-1);
    }
  }
  m.bounds[2] = width;
  m.bounds[3] = height;
  return m;
}

struct Case {
  const char* name;
  bool closed_form;
  bool classes; // phases on the brick wall: per-class parameters (Eq. 21)
  double strain0, strain1; // uniform stretch at the start and end of the timed steps
  double noise;            // random displacement per step (m)
};

// CPU time of the process (all threads): on a shared machine wall time
// mostly measures the other processes.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Timing {
  double wall = 0, cpu = 0;
  double energy_cpu = 0; // elastic_energy() + dissipated_energy(), which the solver calls every step
};

Timing run(const ParticleMesh& mesh, const Case& c, int steps, int n_ip, std::size_t& bonds, BondCensus& census) {
  BondConfig cfg;
  cfg.model = BondModelKind::interface;
  cfg.n_ip = n_ip;
  cfg.interface.closed_form_elastic = c.closed_form;
  cfg.phases.mode = c.classes ? PhasesMode::on : PhasesMode::off;
  InterfaceBondModel model(mesh, cfg, 1);
  if (c.classes) std::printf("# %s: %s\n", c.name, model.class_summary().c_str());
  bonds = model.size();
  std::vector<double> X(mesh.size()), Y(mesh.size()), x, y, th(mesh.size(), 0.0);
  // Poses start at the centroids, the model's reference.
  std::vector<Vec2> pts;
  for (std::size_t p = 0; p < mesh.size(); ++p) {
    mesh.cell_points(p, pts);
    const Vec2 g = polygon_moments(pts).centroid;
    X[p] = g.x;
    Y[p] = g.y;
  }
  x = X;
  y = Y;
  std::vector<BondForce> out(model.size());
  std::mt19937_64 rng(7);
  const auto set_pose = [&](double strain) {
    for (std::size_t p = 0; p < X.size(); ++p) {
      x[p] = X[p] * (1 + strain) + c.noise * (unit_interval(rng()) - 0.5);
      y[p] = Y[p] * (1 + strain) + c.noise * (unit_interval(rng()) - 0.5);
      th[p] = c.noise * 100 * (unit_interval(rng()) - 0.5);
    }
  };
  const PoseView view{x.data(), y.data(), th.data(), x.size()};
  // Warm-up: ramp to the starting strain (untimed).
  for (int i = 1; i <= 50; ++i) {
    set_pose(c.strain0 * i / 50);
    model.update(view, out);
  }
  Timing t;
  double sink = 0.0;
  for (int i = 1; i <= steps; ++i) {
    set_pose(c.strain0 + (c.strain1 - c.strain0) * i / steps);
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    model.update(view, out);
    const double c1 = cpu_seconds();
    t.cpu += c1 - c0;
    t.wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    sink += model.elastic_energy() + model.dissipated_energy();
    t.energy_cpu += cpu_seconds() - c1;
  }
  census = model.census();
  if (!std::isfinite(sink)) std::printf("non-finite energy\n");
  return t;
}

} // namespace

int main(int argc, char** argv) {
  int threads = 1, steps = 200, n_ip = 8, nx = 74;
  std::string only;      // run one case only
  std::string mesh_path; // a particle-mesh file instead of the brick wall
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--steps")) steps = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--n-ip")) n_ip = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--case")) only = argv[i + 1];
    else if (!std::strcmp(argv[i], "--mesh")) mesh_path = argv[i + 1];
    else if (!std::strcmp(argv[i], "--nx")) nx = std::atoi(argv[i + 1]); // bricks per row (rows: nx + 1)
  }
  omp_set_num_threads(threads);
  ParticleMesh mesh = mesh_path.empty() ? brick_wall(nx, nx + 1, 0.75 * nx / 74, 0.75 * (nx + 1) / 75)
                                        : read_particle_mesh(mesh_path);
  // For "elastic-classes" on the brick wall: square patches of about 5 × 5
  // bricks every other patch are aggregates (one id per patch), so that all
  // three classes occur. A mesh file keeps its own phases.
  if (mesh_path.empty()) {
    std::vector<Vec2> pts;
    for (std::size_t p = 0; p < mesh.size(); ++p) {
      mesh.cell_points(p, pts);
      const Vec2 g = polygon_moments(pts).centroid;
      const int i = static_cast<int>(g.x / 0.05), j = static_cast<int>(g.y / 0.05);
      const bool aggregate = (i + j) % 2 == 0;
      mesh.phase[p] = aggregate ? 1 : 0;
      mesh.aggregate_id[p] = aggregate ? 100 * i + j : -1;
    }
  }
  // Elastic limit of the opening: u* = σ^max h / k_n ≈ 1 µm over ~1 cm, so a
  // strain of 5e-5 stays elastic and 1e-3 … 3e-3 (10–30 µm) softens every point.
  const Case cases[] = {
      {"elastic", true, false, 0.0, 0.0, 1e-8},
      {"elastic-classes", true, true, 0.0, 0.0, 1e-8},
      {"elastic-full", false, false, 0.0, 0.0, 1e-8},
      {"yielding", true, false, 1e-3, 3e-3, 0.0},
  };
  std::printf("# bench_bonds: %zu particles, threads %d, n_ip %d, %d steps\n", mesh.size(), threads, n_ip, steps);
  std::printf("%-14s %8s %14s %14s %14s %14s %9s %9s %9s\n", "case", "bonds", "wall ns/bond", "cpu ns/bond",
              "Mbond/s/core", "+energy ns", "elastic", "yielding", "broken");
  for (const Case& c : cases) {
    if (!only.empty() && only != c.name) continue;
    std::size_t bonds = 0;
    BondCensus census;
    const Timing t = run(mesh, c, steps, n_ip, bonds, census);
    const double updates = static_cast<double>(bonds) * steps;
    // cpu ns per bond: CPU time of all threads per bond update (= per core).
    std::printf("%-14s %8zu %14.2f %14.2f %14.2f %14.2f %9zu %9zu %9zu\n", c.name, bonds, 1e9 * t.wall / updates,
                1e9 * t.cpu / updates, 1e-6 * updates / t.cpu, 1e9 * t.energy_cpu / updates, census.intact_elastic,
                census.yielding, census.broken);
  }
  return 0;
}
