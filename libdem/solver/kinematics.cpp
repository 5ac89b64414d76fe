#include "libdem/solver/kinematics.hpp"

#include "libdem/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

VelocityProfile::VelocityProfile(std::vector<double> t, std::vector<double> v) : t_(std::move(t)), v_(std::move(v)) {}

VelocityProfile VelocityProfile::ramp(double v_final, double ramp_time) {
  if (ramp_time <= 0.0) return VelocityProfile({0.0}, {v_final});
  return VelocityProfile({0.0, ramp_time}, {0.0, v_final});
}

double VelocityProfile::velocity(double time) const {
  if (t_.empty()) return 0.0;
  if (time <= t_.front()) return v_.front();
  if (time >= t_.back()) return v_.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), time) - t_.begin()) - 1;
  const double s = (time - t_[k]) / (t_[k + 1] - t_[k]);
  return v_[k] + s * (v_[k + 1] - v_[k]);
}

double VelocityProfile::acceleration(double time) const {
  if (t_.size() < 2 || time < t_.front() || time >= t_.back()) return 0.0;
  const auto k = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), time) - t_.begin()) - 1;
  return (v_[k + 1] - v_[k]) / (t_[k + 1] - t_[k]);
}

double VelocityProfile::displacement(double time) const {
  if (t_.empty() || time <= 0.0) return 0.0;
  // Integrate the piecewise-linear v from 0 to `time` segment by segment
  // (trapezoids are exact for linear pieces).
  double s = 0.0, t_prev = 0.0, v_prev = velocity(0.0);
  for (std::size_t k = 0; k < t_.size() && t_[k] < time; ++k) {
    if (t_[k] <= t_prev) continue;
    s += 0.5 * (v_prev + v_[k]) * (t_[k] - t_prev);
    t_prev = t_[k];
    v_prev = v_[k];
  }
  s += 0.5 * (v_prev + velocity(time)) * (time - t_prev);
  return s;
}

namespace {

VelocityProfile profile_of(const DofRule& r, const std::string& key) {
  if (r.history.empty()) return VelocityProfile::ramp(r.velocity, r.ramp_time);
  if (r.history.size() % 2 != 0)
    throw Error(ExitCode::bad_config, key + ".history: needs pairs t, v (got " + std::to_string(r.history.size()) + " numbers)");
  std::vector<double> t, v;
  for (std::size_t k = 0; k < r.history.size(); k += 2) {
    if (!t.empty() && !(r.history[k] > t.back()))
      throw Error(ExitCode::bad_config, key + ".history: times must increase");
    t.push_back(r.history[k]);
    v.push_back(r.history[k + 1]);
  }
  return VelocityProfile(std::move(t), std::move(v));
}

} // namespace

Group resolve_group(const GroupConfig& cfg, const std::string& key, const Particles& p,
                    const std::vector<double>& position) {
  Group g;
  g.name = cfg.name;
  const std::size_t n = p.count;
  if (cfg.select == GroupSelect::all) {
    for (std::size_t i = 0; i < n; ++i) g.members.push_back(static_cast<std::uint32_t>(i));
  } else if (cfg.select == GroupSelect::ids) {
    const auto count = static_cast<double>(n);
    for (double d : cfg.ids) {
      // Negative ids count from the end (−1 is the last particle): platens
      // appended after a specimen keep their ids whatever its size.
      const double id = d < 0 ? count + d : d;
      if (d != std::floor(d) || id < 0 || id >= count)
        throw Error(ExitCode::bad_config, key + ".ids: " + std::to_string(d) + " is not a particle id (0 … " +
                                              std::to_string(n - 1) + ", or −1 … −" + std::to_string(n) + " from the end)");
      g.members.push_back(static_cast<std::uint32_t>(id));
    }
    std::sort(g.members.begin(), g.members.end());
    g.members.erase(std::unique(g.members.begin(), g.members.end()), g.members.end());
  } else if (cfg.select == GroupSelect::region) {
    if (cfg.region.size() != 4 || !(cfg.region[2] > cfg.region[0]) || !(cfg.region[3] > cfg.region[1]))
      throw Error(ExitCode::bad_config, key + ".region: needs xmin, ymin, xmax, ymax with xmax > xmin, ymax > ymin");
    for (std::size_t i = 0; i < n; ++i)
      if (position[i] >= cfg.region[0] && position[i] <= cfg.region[2] && position[n + i] >= cfg.region[1] &&
          position[n + i] <= cfg.region[3])
        g.members.push_back(static_cast<std::uint32_t>(i));
  } else { // side: particles with a vertex within side_depth of the specimen's extreme
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (std::size_t i = 0; i < n; ++i) {
      lo[0] = std::min(lo[0], p.box[4 * i]), lo[1] = std::min(lo[1], p.box[4 * i + 1]);
      hi[0] = std::max(hi[0], p.box[4 * i + 2]), hi[1] = std::max(hi[1], p.box[4 * i + 3]);
    }
    const double tol = std::max(cfg.side_depth, 1e-9 * std::max(hi[0] - lo[0], hi[1] - lo[1]));
    for (std::size_t i = 0; i < n; ++i) {
      bool on = false;
      if (cfg.side == SpecimenSide::bottom) on = p.box[4 * i + 1] <= lo[1] + tol;
      else if (cfg.side == SpecimenSide::top) on = p.box[4 * i + 3] >= hi[1] - tol;
      else if (cfg.side == SpecimenSide::left) on = p.box[4 * i] <= lo[0] + tol;
      else on = p.box[4 * i + 2] >= hi[0] - tol;
      if (on) g.members.push_back(static_cast<std::uint32_t>(i));
    }
  }
  if (g.members.empty()) throw Error(ExitCode::bad_config, key + ": group '" + cfg.name + "' selects no particle");
  const DofRule* rules[3] = {&cfg.x, &cfg.y, &cfg.rotation};
  const char* names[3] = {"x", "y", "rotation"};
  for (int c = 0; c < 3; ++c) {
    g.mode[c] = rules[c]->mode;
    if (g.mode[c] == DofMode::velocity) g.profile[c] = profile_of(*rules[c], key + "." + names[c]);
  }
  if (cfg.force.size() != 3) throw Error(ExitCode::bad_config, key + ".force: needs three numbers fx, fy, moment");
  for (int c = 0; c < 3; ++c) g.force[c] = cfg.force[static_cast<std::size_t>(c)];
  g.force_ramp_time = cfg.force_ramp_time;
  if (cfg.platen_friction > 0.0) {
    if (g.mode[0] != DofMode::free || g.mode[1] == DofMode::free)
      throw Error(ExitCode::bad_config, key + ": platen friction needs a free x and a prescribed y");
    if (!(cfg.platen_stiffness > 0.0)) throw Error(ExitCode::bad_config, key + ": platen friction needs a stiffness");
    FrictionPlaten& fp = g.friction_platen.emplace();
    fp.mu = cfg.platen_friction;
    const bool top = cfg.side == SpecimenSide::top;
    for (std::uint32_t i : g.members) {
      fp.stiffness.push_back(cfg.platen_stiffness * p.diameter[i]);
      // The face the platen touches: the particle's lowest (bottom) or
      // highest (top) point, measured from its centre.
      fp.arm.push_back((top ? p.box[4 * i + 3] : p.box[4 * i + 1]) - position[n + i]);
      fp.anchor.push_back(position[i]);
    }
  }
  if (cfg.platen_hinge) {
    // Members free sideways (or held only by platen friction, which needs a
    // free x) would leave a rigid-body rotation of the specimen free: only
    // glued rows may turn.
    if (g.mode[1] == DofMode::free || g.mode[0] != DofMode::fixed || g.mode[2] != DofMode::fixed)
      throw Error(ExitCode::bad_config, key + ": a hinged platen needs a prescribed y and glued members (x and "
                                              "rotation fixed)");
    double m_sum = 0.0, mx_sum = 0.0;
    for (std::uint32_t i : g.members) m_sum += p.mass[i], mx_sum += p.mass[i] * position[i];
    const double xc = mx_sum / m_sum;
    HingedPlaten h;
    for (std::uint32_t i : g.members) {
      h.arm.push_back(position[i] - xc);
      h.inertia += p.mass[i] * (position[i] - xc) * (position[i] - xc);
      h.inertia += p.inertia[i];
    }
    if (!(h.inertia > 0.0))
      throw Error(ExitCode::bad_config, key + ": a hinged platen needs members at two different x positions");
    g.hinged_platen = std::move(h);
  }
  return g;
}

} // namespace dem
