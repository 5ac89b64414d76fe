#pragma once
// Hand-built particle meshes shared by the tests, the benchmarks and the
// example scenes (until dem-mesh provides real ones): each is a ParticleMesh
// in the dem-mesh file layout, so it goes through the same reader.
#include "libdem/io/particle_mesh.hpp"

#include <cstdint>
#include <vector>

namespace dem {

// An nx × ny grid of squares of side `size` with gaps `gap` between them,
// lower-left corner at the origin (pitch size + gap).
ParticleMesh square_grid_mesh(std::size_t nx, std::size_t ny, double size, double gap);

// An nx × ny grid of squares of side `size` sharing their corner points, so
// that every interior edge is a bond (one per shared edge); lower-left corner
// at the origin. Points row by row, particles row by row.
ParticleMesh bonded_grid_mesh(std::size_t nx, std::size_t ny, double size);

// Appends a convex polygon (counter-clockwise) as a new particle.
void add_particle(ParticleMesh& m, const std::vector<Vec2>& poly, std::int32_t phase = 0);

// Settling scene: three fixed walls (particles 0 floor, 1 left, 2 right) and
// nx × ny random convex polygons (4 to 7 sides, diameter ≈ size) on a grid
// above the floor, inside a box of inner width nx·1.3·size.
ParticleMesh settle_box_mesh(std::size_t nx, std::size_t ny, double size, std::uint64_t seed);

// Dense sample: an nx × ny grid of jittered quadrilaterals of pitch `size`
// (interior grid points moved by up to jitter·size), each shrunk by the
// fraction `gap` about its centroid; optionally four platens as the last
// particles (bottom, top, left, right), each 2·size thick, touching the sample.
ParticleMesh dense_sample_mesh(std::size_t nx, std::size_t ny, double size, double jitter, double gap, bool platens,
                               std::uint64_t seed);

// Dense random sample: the Voronoi cells of an nx × ny jittered grid of seeds
// (pitch `size`, seeds moved by up to 0.4·size) clipped to the nx·size ×
// ny·size box, each shrunk by `gap` about its centroid. Optional platens as
// the last four particles: bottom and top, 2·size thick, half a particle
// narrower than the sample on each side; left and right, 2·size thick and
// tall enough to flank the top and bottom platens, so no corner is open.
ParticleMesh voronoi_sample_mesh(std::size_t nx, std::size_t ny, double size, double gap, bool platens,
                                 std::uint64_t seed);

} // namespace dem
