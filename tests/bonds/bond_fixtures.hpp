#pragma once
// Small meshes and a pose driver shared by the bond tests.
#include "libdem/bonds/bond_config.hpp"
#include "libdem/bonds/interface_bonds.hpp"
#include "libdem/geometry/polygon.hpp"
#include "libdem/io/particle_mesh.hpp"
#include "libdem/core/error.hpp"
#include "libdem/scene/demo_meshes.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace dem::test {

// nx × ny square particles of side `a`, sharing their corner points.
inline ParticleMesh square_grid(int nx, int ny, double a) {
  return bonded_grid_mesh(static_cast<std::size_t>(nx), static_cast<std::size_t>(ny), a);
}

// The paper's §4 set without scatter.
inline BondConfig paper_bonds(long long n_ip) {
  BondConfig c;
  c.model = BondModelKind::interface;
  c.n_ip = n_ip;
  c.interface.scatter = 0.0;
  return c;
}

// Poses of all particles of a mesh, starting at the centroids.
struct Poses {
  std::vector<double> x, y, theta;
  explicit Poses(const ParticleMesh& m) {
    for (const Vec2 g : particle_centroids(m)) {
      x.push_back(g.x);
      y.push_back(g.y);
      theta.push_back(0.0);
    }
  }
  PoseView view() const { return {x.data(), y.data(), theta.data(), x.size()}; }
};

// A model's state records (save_state) encoded as a snapshot: equal bytes,
// equal state.
inline std::string state_bytes(const BondModel& model) {
  Snapshot s;
  model.save_state(s);
  return s.encode();
}

// The file the state tests name in their snapshots.
inline constexpr const char* kStateFile = "run/checkpoint.dsnap";

// The model's records as a reader sees them (through the container, with a file name).
inline Snapshot records(const BondModel& m) {
  Snapshot s;
  m.save_state(s);
  return Snapshot::decode(s.encode(), kStateFile);
}

// Runs `load` on `m`; returns the message of the refusal ("" if accepted) and
// checks that a refused load left the model as it was.
template <class Load>
std::string refusal_of(BondModel& m, Load load) {
  const std::string before = state_bytes(m);
  try {
    load();
  } catch (const FileFormatError& e) {
    CHECK(state_bytes(m) == before);
    return e.what();
  }
  return "";
}
inline std::string refusal(BondModel& m, const Snapshot& s) {
  return refusal_of(m, [&] { m.load_state(s); });
}
inline std::string legacy_refusal(BondModel& m, std::string_view blob) {
  return refusal_of(m, [&] { m.load_legacy_blob(blob, kStateFile); });
}

} // namespace dem::test
