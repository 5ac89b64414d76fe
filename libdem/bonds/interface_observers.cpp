// Interface bonds: what the bond model reports — the law and point state of a
// bond, ⟨κ⟩ (Eq. 20), energies, census, stiffness for the critical step,
// the bond export for snapshots, the class summary.
#include "libdem/bonds/interface_bonds.hpp"
#include "libdem/bonds/detail/interface_kernels.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

using namespace interface_kernels;

InterfaceLaw InterfaceBondModel::law(std::size_t b) const {
  // The hot record's law plus the plastic ranges; finish() derives their
  // inverses (at set-up, before inv_du_ holds them, this is where they come from).
  const BondHot& g = hot_[b];
  InterfaceLaw L = hot_law(b);
  L.du_n_plastic = 2.0 * G_fn_[class_[b]] / g.sigma_n_max; // Eq. (17)
  L.du_t_plastic = 2.0 * G_ft_[class_[b]] / g.sigma_t_max;
  L.finish();
  return L;
}

double InterfaceBondModel::bond_elastic_energy(std::size_t b) const {
  const BondHot& g = hot_[b];
  if (state_[b] == kVirgin)
    return virgin_energy(g.h, g.K_n, g.K_t, virgin_[b].un, virgin_[b].dn, virgin_[b].ut, virgin_[b].dt, xi2_mean_);
  if (state_[b] == kBroken) return 0.0;
  if (state_[b] == kResting) {
    const Resting& r = resting_[b];
    const VirginState& v = virgin_[b];
    const RestingSums s = resting_sums(b, v.un - r.un, v.ut - r.ut, v.dn - r.dn, v.dt - r.dt);
    return yielded_energy(g.h / static_cast<double>(n_ip_), g.K_n, g.K_t, s.sn2, s.st2);
  }
  double sn2 = 0.0, st2 = 0.0;
  square_sums(history(b), history(b) + n_ip_, n_ip_, sn2, st2);
  return yielded_energy(g.h / static_cast<double>(n_ip_), g.K_n, g.K_t, sn2, st2);
}

void InterfaceBondModel::recompute_elastic_total() {
  elastic_total_ = 0.0;
  dissipated_total_ = 0.0;
  for (std::size_t blk = 0; blk < block_elastic_.size(); ++blk) {
    double e = 0.0;
    for (std::size_t b = blk * kBlock; b < std::min(size(), (blk + 1) * kBlock); ++b) e += bond_elastic_energy(b);
    block_elastic_[blk] = e;
    elastic_total_ += e;
    dissipated_total_ += block_dissipated_[blk];
  }
}

PointState InterfaceBondModel::point(std::size_t b, std::size_t k) const {
  PointState p;
  const VirginState& v = virgin_[b];
  const BondHot& g = hot_[b];
  const double un = v.un + xi_half_[k] * v.dn, ut = v.ut + xi_half_[k] * v.dt;
  if (state_[b] == kVirgin) {
    p.sigma_n = g.K_n * un;
    p.sigma_t = g.K_t * ut;
    return p;
  }
  const double* H = history(b);
  p.sigma_n = H[k];
  p.sigma_t = H[n_ip_ + k];
  p.kappa = H[2 * n_ip_ + k];
  if (state_[b] == kResting) { // the history is at the reference
    const StressPoint d = resting_change(b, k);
    p.sigma_n += d.sigma_n;
    p.sigma_t += d.sigma_t;
  }
  // Eq. (7): σ = K (u − u^p). (For a detached bond u is the last one before
  // detachment and σ = 0.)
  p.up_n = un - p.sigma_n / g.K_n;
  p.up_t = ut - p.sigma_t / g.K_t;
  const double total = shares_[b].n + shares_[b].t;
  if (total > 0.0) {
    p.kappa_n = p.kappa * (shares_[b].n / total);
    p.kappa_t = p.kappa * (shares_[b].t / total);
  }
  return p;
}

double InterfaceBondModel::mean_kappa(std::size_t b) const {
  if (state_[b] == kBroken) return 1.0;
  if (state_[b] == kVirgin) return 0.0;
  double sum = 0.0;
  const double* kappa = history(b) + 2 * n_ip_;
  for (std::size_t k = 0; k < n_ip_; ++k) sum += kappa[k];
  return sum / static_cast<double>(n_ip_); // Eq. (20)
}

std::size_t InterfaceBondModel::resting_count() const {
  return static_cast<std::size_t>(std::count(state_.begin(), state_.end(), kResting));
}

double InterfaceBondModel::elastic_energy() const { return elastic_total_; }

double InterfaceBondModel::dissipated_energy() const { return dissipated_total_; }

BondCensus InterfaceBondModel::census() const {
  BondCensus c;
  for (std::size_t b = 0; b < size(); ++b) {
    if (state_[b] == kBroken) {
      ++c.broken;
    } else if (state_[b] == kVirgin) {
      ++c.intact_elastic;
    } else {
      bool softening = false;
      const double* kappa = history(b) + 2 * n_ip_;
      for (std::size_t k = 0; k < n_ip_ && !softening; ++k) softening = kappa[k] > 0.0;
      ++(softening ? c.yielding : c.intact_elastic);
    }
  }
  return c;
}

void InterfaceBondModel::add_stiffness(std::span<double> k_translation, std::span<double> k_rotation) const {
  // Translational: the stiffer of the two directions over the whole edge,
  // K·h. Rotational about each centre: Σ_k K (h/n_ip) |x_k − c|²
  // = K h (|mid − c|² + ⟨ξ²⟩ h²/4), in the reference configuration.
  for (std::size_t b = 0; b < size(); ++b) {
    if (state_[b] == kBroken) continue;
    const BondHot& g = hot_[b];
    const double K = std::max(g.K_n, g.K_t) * g.h;
    const double spread = xi2_mean_ * 0.25 * g.h * g.h;
    const Vec2 mid_m = g.mid_master, mid_s = g.mid_slave;
    const auto m = static_cast<std::size_t>(g.master);
    const auto s = static_cast<std::size_t>(g.slave);
    k_translation[m] += K;
    k_translation[s] += K;
    k_rotation[m] += K * (dot(mid_m, mid_m) + spread);
    k_rotation[s] += K * (dot(mid_s, mid_s) + spread);
  }
}

void InterfaceBondModel::export_bonds(BondExport& out) const {
  const std::size_t n = size();
  out = BondExport{};
  out.master.resize(n);
  out.slave.resize(n);
  out.state.resize(n);
  out.mode.resize(n);
  out.mean_kappa.resize(n);
  out.edge.resize(4 * n);
  for (std::size_t b = 0; b < n; ++b) {
    const BondHot& g = hot_[b];
    out.master[b] = g.master;
    out.slave[b] = g.slave;
    const double kn = state_[b] != kVirgin ? shares_[b].n : 0.0;
    const double kt = state_[b] != kVirgin ? shares_[b].t : 0.0;
    const double total = kn + kt;
    out.state[b] = state_[b] == kBroken ? 2 : (total > 0.0 ? 1 : 0);
    out.mode[b] = total <= 0.0 ? 0 : kn >= 0.9 * total ? 1 : kt >= 0.9 * total ? 2 : 3;
    out.mean_kappa[b] = mean_kappa(b);
    // End points in the master's body frame: midpoint ∓ (h/2) t0.
    const Vec2 p0 = perp(g.t0);
    const Vec2 mid = g.mid_master.x * g.t0 + g.mid_master.y * p0;
    const Vec2 A = mid - 0.5 * g.h * g.t0, B = mid + 0.5 * g.h * g.t0;
    out.edge[4 * b] = A.x;
    out.edge[4 * b + 1] = A.y;
    out.edge[4 * b + 2] = B.x;
    out.edge[4 * b + 3] = B.y;
  }
}

std::string InterfaceBondModel::class_summary() const {
  const auto n = [](std::size_t v) { return std::to_string(v); };
  if (!classes_in_use_) return "interface classes: off (" + n(size()) + " interfaces with bonds.interface.*)";
  std::string out = "interface classes: a " + n(class_count_[0]) + ", m " + n(class_count_[1]) + ", i " +
                    n(class_count_[2]) + " of " + n(size());
  out += " (" + n(between_aggregates_) + " between two aggregates, as " +
         (aggregate_pairs_ == AggregatePairPolicy::as_aggregate ? "a" : "i") + ")";
  return out;
}

} // namespace dem
