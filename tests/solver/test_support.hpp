#pragma once
// Helpers shared by the solver tests: a minimal real bond model (a linear
// spring between centres of mass that breaks at a given stretch) and small
// hand-built scenes.
#include "libdem/solver/bond_model.hpp"
#include "libdem/scene/demo_meshes.hpp"
#include "libdem/solver/solver.hpp"

#include <cmath>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

namespace dem::test {

// Central linear spring f = k·(|r| − L0) along r = x_slave − x_master,
// detached for good once |r| − L0 exceeds `break_stretch`.
class LinearSpringBonds : public BondModel {
public:
  LinearSpringBonds(std::vector<std::pair<int, int>> pairs, const std::vector<double>& position, std::size_t n,
                    double k, double break_stretch)
      : pairs_(std::move(pairs)), k_(k), break_(break_stretch) {
    for (auto [i, j] : pairs_) {
      rest_.push_back(std::hypot(position[j] - position[i], position[n + j] - position[n + i]));
      intact_.push_back(1);
      stretch_.push_back(0.0);
    }
  }
  std::string_view name() const override { return "test-linear-spring"; }
  std::size_t size() const override { return pairs_.size(); }
  std::int32_t master(std::size_t b) const override { return pairs_[b].first; }
  std::int32_t slave(std::size_t b) const override { return pairs_[b].second; }
  bool intact(std::size_t b) const override { return intact_[b] != 0; }
  std::size_t update(const PoseView& p, std::span<BondForce> out) override {
    std::size_t detached = 0;
    for (std::size_t b = 0; b < pairs_.size(); ++b) {
      out[b] = {};
      if (!intact_[b]) continue;
      const auto i = static_cast<std::size_t>(pairs_[b].first), j = static_cast<std::size_t>(pairs_[b].second);
      const Vec2 r{p.x[j] - p.x[i], p.y[j] - p.y[i]};
      const double len = norm(r);
      stretch_[b] = len - rest_[b];
      if (stretch_[b] > break_) {
        intact_[b] = 0;
        stretch_[b] = 0.0;
        ++detached;
        continue;
      }
      out[b].force_on_slave = r * (-k_ * stretch_[b] / len);
    }
    return detached;
  }
  double elastic_energy() const override {
    double e = 0.0;
    for (double s : stretch_) e += 0.5 * k_ * s * s;
    return e;
  }
  double dissipated_energy() const override { return 0.0; }
  BondCensus census() const override {
    BondCensus c;
    for (auto f : intact_) (f ? c.intact_elastic : c.broken)++;
    return c;
  }
  void add_stiffness(std::span<double> kt, std::span<double>) const override {
    for (std::size_t b = 0; b < pairs_.size(); ++b)
      if (intact_[b]) kt[static_cast<std::size_t>(pairs_[b].first)] += k_, kt[static_cast<std::size_t>(pairs_[b].second)] += k_;
  }
  void save_state(Snapshot& s) const override {
    s.put("test-linear-spring_intact", std::vector<std::int32_t>(intact_.begin(), intact_.end()));
    s.put("test-linear-spring_stretch", stretch_);
  }
  void load_state(const Snapshot& s) override {
    const auto& intact = s.i32("test-linear-spring_intact", intact_.size());
    for (std::size_t b = 0; b < intact_.size(); ++b) intact_[b] = intact[b] != 0 ? 1 : 0;
    stretch_ = s.f64("test-linear-spring_stretch", stretch_.size());
  }

private:
  std::vector<std::pair<int, int>> pairs_;
  std::vector<double> rest_, stretch_;
  std::vector<std::uint8_t> intact_;
  double k_, break_;
};

// Builds a solver from a mesh (density 2500 unless given).
inline std::unique_ptr<Solver> make_solver(const ParticleMesh& mesh, SolverSettings s, std::vector<GroupConfig> groups = {},
                                           double density = 2500.0) {
  std::vector<double> pos;
  Particles p = make_particles(mesh, density, pos);
  std::vector<Group> gs;
  for (std::size_t g = 0; g < groups.size(); ++g) gs.push_back(resolve_group(groups[g], "g", p, pos));
  return std::make_unique<Solver>(std::move(p), std::move(pos), s, std::move(gs), nullptr);
}

inline GroupConfig fixed_ids(std::vector<double> ids) {
  GroupConfig g;
  g.name = "fixed";
  g.select = GroupSelect::ids;
  g.ids = std::move(ids);
  g.x.mode = g.y.mode = g.rotation.mode = DofMode::fixed;
  return g;
}

} // namespace dem::test
