// Interface bonds: which edges two particles share (interface_bonds.hpp, "Topology").
#include "libdem/bonds/interface_bonds.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <tuple>

namespace dem {

std::vector<SharedEdge> find_shared_edges(const ParticleMesh& mesh) {
  // Every directed edge (p, q) of every cell, keyed by the unordered pair;
  // sorting brings the two cells of a shared edge next to each other.
  struct Directed {
    std::int64_t lo, hi, from, to;
    std::int32_t cell;
  };
  std::vector<Directed> edges;
  edges.reserve(mesh.vertices.size());
  for (std::size_t c = 0; c < mesh.size(); ++c) {
    const auto v = mesh.cell(c);
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::int64_t p = v[i], q = v[(i + 1) % v.size()];
      edges.push_back({std::min(p, q), std::max(p, q), p, q, static_cast<std::int32_t>(c)});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Directed& a, const Directed& b) {
    return std::tie(a.lo, a.hi, a.cell) < std::tie(b.lo, b.hi, b.cell);
  });
  std::vector<SharedEdge> shared;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const Directed& e = edges[i];
    const Directed& f = edges[i + 1];
    if (e.lo != f.lo || e.hi != f.hi) continue;
    if (i + 2 < edges.size() && edges[i + 2].lo == e.lo && edges[i + 2].hi == e.hi)
      throw FileFormatError("particle mesh", "edge between points " + std::to_string(e.lo) + " and " +
                                                 std::to_string(e.hi) + " belongs to more than two particles");
    if (e.cell == f.cell) continue;
    const bool e_master = mesh.particle_id[static_cast<std::size_t>(e.cell)] <
                          mesh.particle_id[static_cast<std::size_t>(f.cell)];
    const Directed& m = e_master ? e : f;
    const Directed& s = e_master ? f : e;
    shared.push_back({m.cell, s.cell, m.from, m.to});
    ++i;
  }
  std::sort(shared.begin(), shared.end(), [](const SharedEdge& a, const SharedEdge& b) {
    return std::tie(a.master, a.slave, a.point_a) < std::tie(b.master, b.slave, b.point_a);
  });
  return shared;
}

double unit_interval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

} // namespace dem
