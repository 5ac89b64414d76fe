// The paper's two samples on Voronoi meshes from libmesh's generator (the
// mesh dem-mesh writes): 75 × 75 cm², 5501 particles, seven seeds.
#include "libmesh/microstructure.hpp"
#include "libmesh/microstructure_random.hpp"
#include "libmesh/voronoi.hpp"

#include <catch2/catch.hpp>

using namespace dem;
using namespace dem::micro;

namespace {

ParticleMesh voronoi_sample(std::uint64_t seed) {
  const mesh::Domain d = mesh::Domain::rectangle(0, 0, 0.75, 0.75);
  Rng rng(seed, "test-fine-seeds");
  std::vector<Vec2> s(5501);
  for (Vec2& p : s) p = {rng.uniform(0, 0.75), rng.uniform(0, 0.75)};
  mesh::Tessellation t = mesh::clipped_voronoi(s, d);
  s = mesh::seed_centroids(t, s); // one Lloyd step against slivers
  return mesh::to_particle_mesh(mesh::clipped_voronoi(s, d), d);
}

} // namespace

TEST_CASE("paper samples on Voronoi meshes: fractions within 0.01 for seven seeds", "[microstructure]") {
  for (std::uint64_t seed = 1; seed <= 7; ++seed) {
    INFO("seed " << seed);
    const ParticleMesh m = voronoi_sample(seed);
    const FineParticles fine(m);
    const std::vector<SharedEdge> edges = shared_edges(m);
    struct Sample {
      std::size_t macros;
      double target;
    };
    for (Sample smp : {Sample{46, 0.525}, Sample{220, 0.384}}) {
      OverlayParams p;
      p.target_fraction = smp.target;
      p.seed = seed;
      const OverlayResult r = overlay_macro_particles(fine, macro_tessellation(m.bounds, smp.macros, 2, seed), p);
      CHECK(std::abs(r.assignment.fraction - smp.target) <= 0.01);
      CHECK(r.assignment.aggregate_count == smp.macros);
      // Particle counts near the paper's (2896 / 2605 and 2145 / 3354): equal
      // particles, so the count fraction follows the area fraction to a few %.
      std::size_t n_agg = 0;
      for (std::int32_t ph : r.assignment.phase) n_agg += ph == 1 ? 1u : 0u;
      CHECK(static_cast<double>(n_agg) / 5501.0 == Approx(smp.target).margin(0.03));
      // Issue 6 census: (a) + (m) + (i) = all interfaces, and "every (i)
      // interface lies on an edge between an aggregate and a matrix particle".
      // The sentence holds literally with aggregate_pairs: aggregate. With the
      // default (two different aggregates touching -> (i), reason in
      // docs/microstructure.md) the (i) edges are the aggregate-matrix edges
      // plus the between-aggregate ones, which the summary reports; these are
      // rare with the paper's overlay (s ~ 0.74 leaves matrix between most
      // cells): measured 0.6-1.1 % of the edges, bound 2 %.
      const auto& ph = r.assignment.phase;
      const auto& id = r.assignment.aggregate_id;
      std::size_t agg_matrix = 0, different = 0;
      for (const SharedEdge& e : edges) {
        const auto i = static_cast<std::size_t>(e.i), j = static_cast<std::size_t>(e.j);
        if (ph[i] != ph[j]) ++agg_matrix;
        else if (ph[i] == 1 && id[i] != id[j]) ++different;
      }
      constexpr auto kI = static_cast<std::size_t>(InterfaceClass::interface_layer);
      const InterfaceCensus lit =
          interface_census(edges, r.assignment.phase, r.assignment.aggregate_id, AggregatePairPolicy::as_aggregate);
      CHECK(lit.per_class[0] + lit.per_class[1] + lit.per_class[2] == edges.size());
      CHECK(lit.per_class[kI] == agg_matrix);
      const InterfaceCensus def =
          interface_census(edges, r.assignment.phase, r.assignment.aggregate_id, AggregatePairPolicy::as_interface_layer);
      CHECK(def.per_class[0] + def.per_class[1] + def.per_class[2] == edges.size());
      CHECK(def.per_class[kI] == agg_matrix + different);
      CHECK(def.between_aggregates == different);
      CHECK(static_cast<double>(different) <= 0.02 * static_cast<double>(edges.size()));
    }
  }
}
