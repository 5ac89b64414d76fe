#include "libdem/scene/demo_meshes.hpp"

#include "libdem/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace dem {
namespace {

// Uniform number in [0, 1) from the 53 high bits (same on every platform,
// unlike std::uniform_real_distribution).
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

void update_bounds(ParticleMesh& m) {
  double b[4] = {INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const Vec2& p : m.points) {
    b[0] = std::min(b[0], p.x), b[1] = std::min(b[1], p.y);
    b[2] = std::max(b[2], p.x), b[3] = std::max(b[3], p.y);
  }
  std::copy(b, b + 4, m.bounds);
}

std::vector<Vec2> rectangle(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

} // namespace

void add_particle(ParticleMesh& m, const std::vector<Vec2>& poly, std::int32_t phase) {
  for (const Vec2& p : poly) {
    m.vertices.push_back(static_cast<std::int64_t>(m.points.size()));
    m.points.push_back(p);
  }
  m.offsets.push_back(static_cast<std::int64_t>(m.vertices.size()));
  m.particle_id.push_back(static_cast<std::int32_t>(m.particle_id.size()));
  m.phase.push_back(phase);
  m.aggregate_id.push_back(-1);
  update_bounds(m);
}

ParticleMesh square_grid_mesh(std::size_t nx, std::size_t ny, double size, double gap) {
  ParticleMesh m;
  m.provenance.tool = "square_grid_mesh";
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const double x = static_cast<double>(i) * (size + gap), y = static_cast<double>(j) * (size + gap);
      add_particle(m, rectangle(x, y, x + size, y + size));
    }
  return m;
}

ParticleMesh bonded_grid_mesh(std::size_t nx, std::size_t ny, double size) {
  ParticleMesh m;
  const auto point = [nx](std::size_t i, std::size_t j) { return static_cast<std::int64_t>(j * (nx + 1) + i); };
  for (std::size_t j = 0; j <= ny; ++j)
    for (std::size_t i = 0; i <= nx; ++i) m.points.push_back({static_cast<double>(i) * size, static_cast<double>(j) * size});
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      for (auto p : {point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)}) m.vertices.push_back(p);
      m.offsets.push_back(static_cast<std::int64_t>(m.vertices.size()));
      m.particle_id.push_back(static_cast<std::int32_t>(m.particle_id.size()));
      m.phase.push_back(0);
      m.aggregate_id.push_back(-1);
    }
  m.bounds[2] = static_cast<double>(nx) * size;
  m.bounds[3] = static_cast<double>(ny) * size;
  return m;
}

ParticleMesh settle_box_mesh(std::size_t nx, std::size_t ny, double size, std::uint64_t seed) {
  ParticleMesh m;
  m.provenance.tool = "settle_box_mesh";
  m.provenance.seed = std::to_string(seed);
  std::mt19937_64 rng(seed);
  const double pitch = 1.3 * size, t = size;
  const double w = static_cast<double>(nx) * pitch, h = (static_cast<double>(ny) + 1.0) * pitch;
  add_particle(m, rectangle(0.0, -t, w, 0.0), 0);     // floor
  add_particle(m, rectangle(-t, -t, 0.0, h), 0);      // left wall
  add_particle(m, rectangle(w, -t, w + t, h), 0);     // right wall
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const Vec2 c{(static_cast<double>(i) + 0.5) * pitch, (static_cast<double>(j) + 0.5) * pitch + 0.05 * size};
      const int sides = 4 + static_cast<int>(uniform(rng) * 4.0);
      const double r = 0.5 * size * (0.8 + 0.2 * uniform(rng));
      const double phase = 2.0 * std::numbers::pi * uniform(rng);
      std::vector<Vec2> poly;
      for (int k = 0; k < sides; ++k) {
        // Angles jittered by at most a quarter of the sector keep it convex.
        const double a = phase + 2.0 * std::numbers::pi * (k + 0.25 * (uniform(rng) - 0.5)) / sides;
        poly.push_back(c + Vec2{std::cos(a), std::sin(a)} * r);
      }
      add_particle(m, poly, 1);
    }
  return m;
}

ParticleMesh dense_sample_mesh(std::size_t nx, std::size_t ny, double size, double jitter, double gap, bool platens,
                               std::uint64_t seed) {
  ParticleMesh m;
  m.provenance.tool = "dense_sample_mesh";
  m.provenance.seed = std::to_string(seed);
  std::mt19937_64 rng(seed);
  std::vector<Vec2> grid((nx + 1) * (ny + 1));
  for (std::size_t j = 0; j <= ny; ++j)
    for (std::size_t i = 0; i <= nx; ++i) {
      Vec2 p{static_cast<double>(i) * size, static_cast<double>(j) * size};
      const double jx = (2.0 * uniform(rng) - 1.0) * jitter * size, jy = (2.0 * uniform(rng) - 1.0) * jitter * size;
      if (i > 0 && i < nx) p.x += jx; // the boundary stays straight
      if (j > 0 && j < ny) p.y += jy;
      grid[j * (nx + 1) + i] = p;
    }
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      std::vector<Vec2> q{grid[j * (nx + 1) + i], grid[j * (nx + 1) + i + 1], grid[(j + 1) * (nx + 1) + i + 1],
                          grid[(j + 1) * (nx + 1) + i]};
      const Vec2 c = polygon_moments(q).centroid;
      for (Vec2& p : q) p = c + (p - c) * (1.0 - gap);
      add_particle(m, q, 0);
    }
  if (platens) {
    // Inner faces where the shrunk boundary cells' outer edges are (about
    // half the gap of a cell inside the grid's outline).
    const double w = static_cast<double>(nx) * size, h = static_cast<double>(ny) * size, t = 2.0 * size;
    const double g = -0.5 * gap * size;
    add_particle(m, rectangle(0.01 * w, -g - t, 0.99 * w, -g), 1);      // bottom
    add_particle(m, rectangle(0.01 * w, h + g, 0.99 * w, h + g + t), 1); // top
    add_particle(m, rectangle(-g - t, 0.01 * h, -g, 0.99 * h), 1);      // left
    add_particle(m, rectangle(w + g, 0.01 * h, w + g + t, 0.99 * h), 1); // right
  }
  return m;
}

ParticleMesh voronoi_sample_mesh(std::size_t nx, std::size_t ny, double size, double gap, bool platens,
                                 std::uint64_t seed) {
  ParticleMesh m;
  m.provenance.tool = "voronoi_sample_mesh";
  m.provenance.seed = std::to_string(seed);
  std::mt19937_64 rng(seed);
  const double w = static_cast<double>(nx) * size, h = static_cast<double>(ny) * size;
  std::vector<Vec2> seeds(nx * ny);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const double jx = 0.8 * (uniform(rng) - 0.5), jy = 0.8 * (uniform(rng) - 0.5);
      seeds[j * nx + i] = {(static_cast<double>(i) + 0.5 + jx) * size, (static_cast<double>(j) + 0.5 + jy) * size};
    }
  std::vector<Vec2> cell, out, scratch;
  const double far = 4.0 * size; // half-planes as big squares beyond any cell
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const Vec2 si = seeds[j * nx + i];
      cell = rectangle(0.0, 0.0, w, h);
      // Seeds more than two grid cells away cannot bound this cell (jitter < 0.5).
      for (std::size_t jj = (j > 2 ? j - 2 : 0); jj < std::min(ny, j + 3); ++jj)
        for (std::size_t ii = (i > 2 ? i - 2 : 0); ii < std::min(nx, i + 3); ++ii) {
          if (ii == i && jj == j) continue;
          const Vec2 sj = seeds[jj * nx + ii];
          const Vec2 mid = (si + sj) * 0.5, d = (sj - si) / norm(sj - si), t = perp(d);
          // Keep {p : (p − mid)·d ≤ 0}: a square on the seed's side of the bisector.
          std::vector<Vec2> ccw{mid + t * far, mid - t * far, mid - t * far - d * (2.0 * far), mid + t * far - d * (2.0 * far)};
          if (signed_area(ccw) < 0.0) std::reverse(ccw.begin(), ccw.end());
          clip_convex(cell, ccw, out, scratch);
          cell.swap(out);
        }
      const Vec2 c = polygon_moments(cell).centroid;
      for (Vec2& p : cell) p = c + (p - c) * (1.0 - gap);
      add_particle(m, cell, 0);
    }
  if (platens) {
    const double t = 2.0 * size, clear = 0.5 * size;
    add_particle(m, rectangle(clear, -t, w - clear, 0.0), 1);   // bottom
    add_particle(m, rectangle(clear, h, w - clear, h + t), 1);  // top
    add_particle(m, rectangle(-t, -2.0 * t, 0.0, h + 2.0 * t), 1); // left
    add_particle(m, rectangle(w, -2.0 * t, w + t, h + 2.0 * t), 1); // right
  }
  return m;
}

} // namespace dem
