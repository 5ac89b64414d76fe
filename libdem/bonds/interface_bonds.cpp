#include "libdem/bonds/interface_bonds.hpp"

#include "libdem/core/cpu_features.hpp"
#include "libdem/core/error.hpp"
#include "libdem/geometry/polygon.hpp"

#include <algorithm>
#include <limits>
#include <bit>
#include <cmath>
#include <cstring>
#include <iostream>
#include <numbers>
#include <random>
#include <tuple>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dem {

// ---------------------------------------------------------------- topology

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

// ---------------------------------------------------------------- set-up

InterfaceBondModel::InterfaceBondModel(const ParticleMesh& mesh, const BondConfig& cfg, std::uint64_t seed)
    : n_ip_(static_cast<std::size_t>(cfg.n_ip)), closed_form_(cfg.interface.closed_form_elastic),
      particle_count_(mesh.size()) {
  if (cfg.n_ip < 1) throw Error(ExitCode::bad_config, "bonds.n_ip: must be at least 1");
  const InterfaceConfig& c = cfg.interface;
  xi_.resize(n_ip_);
  for (std::size_t k = 0; k < n_ip_; ++k) {
    xi_[k] = -1.0 + static_cast<double>(2 * k + 1) / static_cast<double>(n_ip_);
    xi2_mean_ += xi_[k] * xi_[k];
  }
  xi2_mean_ /= static_cast<double>(n_ip_);
  xi_half_.resize(n_ip_);
  for (std::size_t k = 0; k < n_ip_; ++k) xi_half_[k] = 0.5 * xi_[k]; // exact (a power of two)

  const std::vector<Vec2> centroid = particle_centroids(mesh);

  const auto edges = find_shared_edges(mesh);
  const std::size_t nb = edges.size();
  hot_.resize(nb);
  class_.assign(nb, static_cast<std::uint8_t>(InterfaceClass::matrix));
  brittle_.assign(nb, 0);
  inv_du_.assign(nb, InverseDu{});

  // Parameters per class (Eq. 21) or, without classes, bonds.interface.* for
  // every bond (then all bonds are (m) and the result is that of the
  // single-set model, bit for bit: the same expressions on the same values).
  const bool has_phases = mesh.phase.size() == mesh.size() && mesh.aggregate_id.size() == mesh.size();
  const bool any_aggregate =
      has_phases && std::any_of(mesh.phase.begin(), mesh.phase.end(), [](std::int32_t ph) { return ph == 1; });
  const ClassesConfig& cc = cfg.classes;
  classes_in_use_ = cc.mode == "on" || (cc.mode == "auto" && any_aggregate);
  aggregate_pairs_ = cc.aggregate_pairs;
  const AggregatePairPolicy policy =
      cc.aggregate_pairs == "aggregate" ? AggregatePairPolicy::as_aggregate : AggregatePairPolicy::as_interface_layer;
  std::array<InterfaceParameters, kInterfaceClassCount> table{};
  for (std::size_t k = 0; k < kInterfaceClassCount; ++k)
    table[k] = classes_in_use_ ? class_parameters(static_cast<InterfaceClass>(k), cc.phases)
                               : InterfaceParameters{c.k_n, c.k_t, c.sigma_n_max, c.sigma_t_max, c.G_fn, c.G_ft};
  for (std::size_t k = 0; k < kInterfaceClassCount; ++k) {
    G_fn_[k] = table[k].G_fn;
    G_ft_[k] = table[k].G_ft;
  }
  const double deg = std::numbers::pi / 180.0;
  tan_gamma_ = std::tan(c.gamma_deg * deg);
  tan_phi_ = std::tan(c.phi_deg * deg);
  tan_psi_ = std::tan(c.psi_deg * deg);

  std::array<std::size_t, kInterfaceClassCount> snap_per_class{};
  std::mt19937_64 rng(seed);
  for (std::size_t b = 0; b < nb; ++b) {
    const SharedEdge& e = edges[b];
    const Vec2 A = mesh.points[static_cast<std::size_t>(e.point_a)];
    const Vec2 B = mesh.points[static_cast<std::size_t>(e.point_b)];
    const Vec2 cm = centroid[static_cast<std::size_t>(e.master)];
    const Vec2 cs = centroid[static_cast<std::size_t>(e.slave)];
    BondHot& g = hot_[b];
    g.master = e.master;
    g.slave = e.slave;
    g.h = norm(B - A);
    if (!(g.h > 0.0)) throw FileFormatError("particle mesh", "shared edge of zero length");
    g.t0 = (B - A) / g.h;
    const Vec2 p0 = perp(g.t0), mid = 0.5 * (A + B);
    const auto local = [&](Vec2 v) { return Vec2{dot(v, g.t0), dot(v, p0)}; };
    g.mid_master = local(mid - cm);
    g.mid_slave = local(mid - cs);

    if (classes_in_use_ && has_phases) {
      const auto i = static_cast<std::size_t>(e.master), j = static_cast<std::size_t>(e.slave);
      const InterfaceClass cls =
          classify_interface(mesh.phase[i], mesh.aggregate_id[i], mesh.phase[j], mesh.aggregate_id[j], policy);
      class_[b] = static_cast<std::uint8_t>(cls);
      if (mesh.phase[i] == 1 && mesh.phase[j] == 1 && mesh.aggregate_id[i] != mesh.aggregate_id[j])
        ++between_aggregates_;
    }
    const InterfaceParameters& P = table[class_[b]];
    ++class_count_[class_[b]];

    // Per-interface strength scatter on top of the class's mean, uniform on
    // mean·[1 − a, 1 + a]; one stream in bond order, whatever the classes.
    const double u_n = unit_interval(rng());
    const double u_t = c.scatter_mode == "independent" ? unit_interval(rng()) : u_n;
    // Eqs. (18)-(19): whole_bond gives each point k/n_ip over h/n_ip, i.e. traction k·u/h.
    const double to_traction = c.stiffness_reading == "per_length" ? 1.0 : 1.0 / g.h;
    g.K_n = P.k_n * to_traction;
    g.K_t = P.k_t * to_traction;
    g.sigma_n_max = P.sigma_n_max * (1.0 + c.scatter * (2.0 * u_n - 1.0));
    g.sigma_t_max = P.sigma_t_max * (1.0 + c.scatter * (2.0 * u_t - 1.0));
    const InterfaceLaw L = law(b);
    inv_du_[b] = InverseDu{L.inv_du_n_plastic, L.inv_du_t_plastic};
    if (snaps_back(L)) {
      ++snap_back_count_;
      ++snap_per_class[class_[b]];
      brittle_[b] = 1;
    }
  }
  if (snap_back_count_ > 0) {
    std::string msg = std::to_string(snap_back_count_) + " of " + std::to_string(nb) +
                      " interfaces have G_f <= 1/2*sigma_max*u* (the softening branch would snap back)";
    if (classes_in_use_)
      msg += " [a " + std::to_string(snap_per_class[0]) + ", m " + std::to_string(snap_per_class[1]) + ", i " +
             std::to_string(snap_per_class[2]) + "]";
    const std::string fix = classes_in_use_ ? "raise bonds.phases.*G_f*, lower the strength ratios or stiffen k"
                                            : "raise G_fn/G_ft, lower the strengths or stiffen k_n/k_t";
    if (!c.allow_snap_back)
      throw Error(ExitCode::bad_config,
                  "bonds.interface.allow_snap_back: " + msg + "; " + fix + ", or set allow_snap_back: true");
    std::cerr << "warning: bonds.interface: " << msg << "; they fail at their peak (allow_snap_back: true)\n";
  }

  state_.assign(nb, kVirgin);
  virgin_.assign(nb, VirginState{});
  dissipated_.assign(nb, 0.0);
  block_elastic_.assign((nb + kBlock - 1) / kBlock, 0.0);
  block_dissipated_.assign(block_elastic_.size(), 0.0);
  shares_.assign(nb, KappaShares{});
  resting_.assign(nb, Resting{});
  resting_path_ = closed_form_ && tan_gamma_ >= 0.0 && tan_phi_ >= 0.0;
  for (std::size_t k = 0; k < n_ip_; ++k) {
    sum_xi_half_ += xi_half_[k];
    sum_xi_half2_ += xi_half_[k] * xi_half_[k];
    xi_half_max_ = std::max(xi_half_max_, xi_half_[k]);
  }
  // 3 n_ip doubles per bond and up to 7 more so that the block of bond 0
  // (and, for even n_ip, every fourth bond's) starts on a cache line.
  history_.assign(3 * n_ip_ * nb + 8, 0.0);
  const auto misalign = reinterpret_cast<std::uintptr_t>(history_.data()) % 64;
  history_offset_ = misalign == 0 ? 0 : (64 - misalign) / sizeof(double);
  frame_.assign(particle_count_, ParticleFrame{});
  // Everything the fingerprint covers is set above and never changes after
  // construction, so it is hashed once here (each save_state used to re-hash
  // 1.5 MB of BondHot plus every law: 2 % of a real run, which saves the
  // last good state at every history row).
  setup_fingerprint_ = compute_setup_fingerprint();
}

// ---------------------------------------------------------------- step

// The closed-form path is a handful of small functions; inlined into the
// bond loop they keep the kinematics in registers (measured: see
// docs/bonds.md, Benchmark).
#if defined(__GNUC__)
#define DEM_HOT_INLINE [[gnu::always_inline]] inline
#else
#define DEM_HOT_INLINE inline
#endif

namespace {
// cos θ and sin θ. Rotations of bonded particles are small, and the
// library calls cost more than the whole closed-form bond update, so for
// |θ| < 1/8 the Taylor series is summed to θ^12 and θ^13: the first omitted
// terms are below θ^14/14! < 1e-22, far under one ulp of the result.
// Deterministic: the same θ always gives the same bits, also when two
// particles are evaluated together (T = Lanes below: the same operations
// per lane; measured 5 % off the whole bond stage).
constexpr double kSeriesLimit = 0.125;
template <class T>
inline void cos_sin_series(T t, T& c, T& s) {
  const T t2 = t * t;
  c = 1.0 + t2 * (-1.0 / 2 + t2 * (1.0 / 24 + t2 * (-1.0 / 720 + t2 * (1.0 / 40320 + t2 * (-1.0 / 3628800 +
                                                                                   t2 * (1.0 / 479001600))))));
  s = t * (1.0 + t2 * (-1.0 / 6 + t2 * (1.0 / 120 + t2 * (-1.0 / 5040 + t2 * (1.0 / 362880 + t2 * (-1.0 / 39916800 +
                                                                                   t2 * (1.0 / 6227020800.0)))))));
}
inline void cos_sin(double t, double& c, double& s) {
  if (std::abs(t) >= kSeriesLimit) {
    c = std::cos(t);
    s = std::sin(t);
    return;
  }
  cos_sin_series(t, c, s);
}
} // namespace

// ---- The closed-form step, written once for one bond (T = double) and for
// two bonds side by side in one SSE2 register (T = Lanes, the GCC/Clang
// vector extension). Every lane performs exactly the scalar sequence of
// IEEE operations (no FMA contraction on the x86-64 baseline), so a bond
// gets the same bits whichever way it is evaluated: pairing is an
// implementation detail, not a change of results.
namespace {

typedef double Lanes __attribute__((vector_size(16))); // two doubles in one SSE2 register

inline double lane_max(double a, double b) { return std::max(a, b); }
inline Lanes lane_max(Lanes a, Lanes b) { return a < b ? b : a; } // std::max's rule
inline double lane_abs(double a) { return std::abs(a); }
// Only the sign of a zero may differ from std::abs, which cannot change the
// elastic decision below (it compares sums with strict signs against 0).
inline Lanes lane_abs(Lanes a) { return a < Lanes{0.0, 0.0} ? -a : a; }

// What the closed-form step reads: a bond's fixed geometry and parameters
// (BondHot) and its two particles' frames.
template <class T>
struct EdgeInput {
  T t0x, t0y, mmx, mmy, msx, msy, h, K_n, K_t, sigma_n_max, sigma_t_max;
  T xM, yM, cM, sM, xS, yS, cS, sS;
};

// The interface in the current pose, in the edge frame (t, p = perp(t)).
template <class T>
struct EdgeState {
  T tx, ty, px, py; // current frame (global components)
  T un, ut, dn, dt; // ū (opening positive) and u_B − u_A
  T amx, amy;       // master arm: edge midpoint − master centre, local
  T asx, asy;       // slave arm: edge midpoint − slave centre, local
  T c, s;           // cos, sin of the relative rotation Δθ = θs − θm
};

template <class T>
DEM_HOT_INLINE EdgeState<T> edge_state(const EdgeInput<T>& g) {
  // In the master's edge frame (local components along t, p) the slave's
  // material point of the edge midpoint sits at R(−θm)(c_s − c_m) +
  // R(θs − θm)·mid_slave, the master's at mid_master, and the end points are
  // ∓(h/2)·(1, 0) from the midpoint on the master and ∓(h/2)·R(θs − θm)(1, 0)
  // on the slave (2D rotations commute with the change of frame). So
  //   ū = R(−θm)(c_s − c_m) + R(Δθ) mid_slave − mid_master,
  //   u_B − u_A = h (cos Δθ − 1, sin Δθ),
  // which needs one rotation of the frame and one of mid_slave per bond.
  const T cD = g.cS * g.cM + g.sS * g.sM, sD = g.sS * g.cM - g.cS * g.sM; // relative rotation θs − θm
  EdgeState<T> e;
  e.tx = g.cM * g.t0x - g.sM * g.t0y;
  e.ty = g.sM * g.t0x + g.cM * g.t0y;
  e.px = -e.ty;
  e.py = e.tx;
  const T dcx = g.xS - g.xM, dcy = g.yS - g.yM;
  const T dlx = dcx * e.tx + dcy * e.ty, dly = dcx * e.px + dcy * e.py;
  const T rx = cD * g.msx - sD * g.msy, ry = sD * g.msx + cD * g.msy;
  e.ut = dlx + rx - g.mmx;
  e.un = -(dly + ry - g.mmy); // p points into the master: opening is −p
  e.dt = g.h * (cD - 1.0);
  e.dn = -g.h * sD;
  // Both forces act at the slave's material midpoint (master arm mid_master +
  // ū, slave arm R(Δθ)·mid_slave): with ū measured in the rotating master
  // frame this makes the resultant work-conjugate to ū (else a bond held at
  // a large ū or Δθ does work that its σ·u̇ does not book).
  e.amx = g.mmx + e.ut;
  e.amy = g.mmy - e.un;
  e.asx = rx;
  e.asy = ry;
  e.c = cD;
  e.s = sD;
  return e;
}

// κ = 0 and σ = K u: f1, f2 (Eq. 12) at the two end points; since both are
// convex in ξ along the linear distribution, max(f1, f2) ≤ 0 there means
// every point is elastic. Returns max(f1, f2) at the ends.
template <class T>
DEM_HOT_INLINE T end_point_yield(const EdgeInput<T>& g, const EdgeState<T>& e, double tan_gamma, double tan_phi) {
  const T sn_a = g.K_n * (e.un - 0.5 * e.dn), sn_b = g.K_n * (e.un + 0.5 * e.dn);
  const T tau_a = lane_abs(g.K_t * (e.ut - 0.5 * e.dt)), tau_b = lane_abs(g.K_t * (e.ut + 0.5 * e.dt));
  const T f1 = lane_max(sn_a + tau_a * tan_gamma, sn_b + tau_b * tan_gamma) - g.sigma_n_max;
  const T f2 = lane_max(sn_a * tan_phi + tau_a, sn_b * tan_phi + tau_b) - g.sigma_t_max;
  return lane_max(f1, f2);
}

template <class T>
struct Resultant {
  T fx, fy;     // force on the slave (global)
  T mm, ms;     // moments on master and slave
};

// (f_t, f_p): force of the interface on the master, local; couple: Σ (x_k −
// mid) × F_k. Master: ΣF and arm × ΣF + couple; slave: the opposite force at
// the same points, so −(arm_slave × ΣF + couple).
template <class T>
DEM_HOT_INLINE Resultant<T> resultant_of(const EdgeState<T>& e, T f_t, T f_p, T couple) {
  Resultant<T> r;
  r.fx = -(f_t * e.tx + f_p * e.px);
  r.fy = -(f_t * e.ty + f_p * e.py);
  r.mm = e.amx * f_p - e.amy * f_t + couple;
  r.ms = -(e.asx * f_p - e.asy * f_t + couple);
  return r;
}

// The couple conjugate to Δ = h (cos Δθ − 1, −sin Δθ) (finite rotation):
// d/dΔθ of Σ w ½ξ_k (σ_n,k Δ_n + σ_t,k Δ_t) gives −h (X_n cos Δθ + X_t sin Δθ),
// X = Σ w ½ξ_k σ_k; couple_n = −h X_n, couple_t = −h X_t.
template <class T>
DEM_HOT_INLINE T conjugate_couple(const EdgeState<T>& e, T couple_n, T couple_t) {
  return e.c * couple_n + e.s * couple_t;
}

// σ(ξ) = K (ū + ξ Δ/2), Δ = u_B − u_A. Summed over the points with weight
// h/n_ip: ΣF = h K ū (Σ ξ_k = 0) and Σ ξ_k F_k = h ⟨ξ²⟩ K Δ/2; the lever of
// point k about the midpoint is ξ_k (h/2) t, so the couple is
// (h/2) (Σ ξ_k F_k)_p with F_p = −h σ_n.
template <class T>
DEM_HOT_INLINE Resultant<T> closed_form_resultant(const EdgeInput<T>& g, const EdgeState<T>& e, double xi2_mean) {
  const T couple_n = -0.25 * g.h * g.h * g.K_n * e.dn * xi2_mean;
  const T couple_t = -0.25 * g.h * g.h * g.K_t * e.dt * xi2_mean;
  return resultant_of(e, g.h * g.K_t * e.ut, -g.h * g.K_n * e.un, conjugate_couple(e, couple_n, couple_t));
}

// Elastic energy of a never-yielded interface (J/m) from its mean relative
// displacement and end-point difference: (1/n_ip) Σ (ū + ξ_k Δ/2)² = ū² + ⟨ξ²⟩ Δ²/4.
template <class T>
DEM_HOT_INLINE T virgin_energy(T h, T K_n, T K_t, T un, T dn, T ut, T dt, double xi2_mean) {
  return 0.5 * h * (K_n * (un * un + 0.25 * xi2_mean * dn * dn) + K_t * (ut * ut + 0.25 * xi2_mean * dt * dt));
}

// A resting bond (see resting_step) in the edge frame: its reference ū, Δ,
// the history's sums there and its elastic margins, one bond or two lanes.
template <class T>
struct RestingRef {
  T un, ut, dn, dt, S_n, S_t, X_n, X_t, Q_n, Q_t, m1, m2;
};
template <class T>
struct RestingSumsOf {
  T sn, st, xsn, xst, sn2, st2;
};
// Σσ_n,k etc. at σ_k = σ_k,ref + K (D + x_k E), x_k = ½ξ_k, from the sums at
// the reference: Σσ = S + K (n D + Σx E), Σxσ = X + K (Σx D + Σx² E),
// Σσ² = Q + 2K (D S + E X) + K² (n D² + 2 D E Σx + E² Σx²).
template <class T>
DEM_HOT_INLINE RestingSumsOf<T> resting_sums_of(const RestingRef<T>& r, T K_n, T K_t, T Dn, T Dt, T En, T Et, double n,
                                                double sx, double sxx) {
  RestingSumsOf<T> s;
  s.sn = r.S_n + K_n * (n * Dn + sx * En);
  s.st = r.S_t + K_t * (n * Dt + sx * Et);
  s.xsn = r.X_n + K_n * (sx * Dn + sxx * En);
  s.xst = r.X_t + K_t * (sx * Dt + sxx * Et);
  s.sn2 = r.Q_n + 2.0 * K_n * (Dn * r.S_n + En * r.X_n) + K_n * K_n * (n * Dn * Dn + 2.0 * Dn * En * sx + En * En * sxx);
  s.st2 = r.Q_t + 2.0 * K_t * (Dt * r.S_t + Et * r.X_t) + K_t * K_t * (n * Dt * Dt + 2.0 * Dt * Et * sx + Et * Et * sxx);
  return s;
}
// Elastic bound of a resting bond (see resting_step): the two left-hand
// sides, to be compared with the margins m1, m2.
template <class T>
DEM_HOT_INLINE void resting_bound(T K_n, T K_t, T Dn, T Dt, T En, T Et, double x_max, double tan_gamma, double tan_phi,
                                  T& rise1, T& rise2) {
  const T a = K_n * (Dn + x_max * lane_abs(En));
  const T bt = K_t * (lane_abs(Dt) + x_max * lane_abs(Et));
  rise1 = a + bt * tan_gamma;
  rise2 = a * tan_phi + bt;
}

} // namespace

template <class Frame, class Hot>
DEM_HOT_INLINE static EdgeInput<double> edge_input(const Hot& g, const Frame& M, const Frame& S) {
  return {g.t0.x, g.t0.y, g.mid_master.x, g.mid_master.y, g.mid_slave.x, g.mid_slave.y, g.h, g.K_n, g.K_t,
          g.sigma_n_max, g.sigma_t_max, M.x, M.y, M.c, M.s, S.x, S.y, S.c, S.s};
}

DEM_HOT_INLINE InterfaceBondModel::EdgeKinematics InterfaceBondModel::kinematics(std::size_t b) const {
  const BondHot& g = hot_[b];
  const EdgeState<double> s = edge_state(
      edge_input(g, frame_[static_cast<std::size_t>(g.master)], frame_[static_cast<std::size_t>(g.slave)]));
  EdgeKinematics e;
  e.t = {s.tx, s.ty};
  e.p = {s.px, s.py};
  e.un = s.un;
  e.ut = s.ut;
  e.dn = s.dn;
  e.dt = s.dt;
  e.arm_master = {s.amx, s.amy};
  e.arm_slave = {s.asx, s.asy};
  e.c = s.c;
  e.s = s.s;
  return e;
}

BondForce InterfaceBondModel::resultant(const EdgeKinematics& e, double f_t, double f_p, double couple_n,
                                       double couple_t) const {
  const EdgeState<double> s{e.t.x, e.t.y, e.p.x, e.p.y, e.un, e.ut, e.dn, e.dt,
                            e.arm_master.x, e.arm_master.y, e.arm_slave.x, e.arm_slave.y, e.c, e.s};
  const Resultant<double> r = resultant_of(s, f_t, f_p, conjugate_couple(s, couple_n, couple_t));
  BondForce out;
  out.force_on_slave = {r.fx, r.fy};
  out.moment_on_master = r.mm;
  out.moment_on_slave = r.ms;
  return out;
}

DEM_HOT_INLINE bool InterfaceBondModel::closed_form_step(std::size_t b, BondForce& out, double& elastic) {
  const BondHot& g = hot_[b];
  const EdgeInput<double> in =
      edge_input(g, frame_[static_cast<std::size_t>(g.master)], frame_[static_cast<std::size_t>(g.slave)]);
  const EdgeState<double> e = edge_state(in);
  if (!(end_point_yield(in, e, tan_gamma_, tan_phi_) <= 0.0)) return false;
  const Resultant<double> r = closed_form_resultant(in, e, xi2_mean_);
  out.force_on_slave = {r.fx, r.fy};
  out.moment_on_master = r.mm;
  out.moment_on_slave = r.ms;
  virgin_[b] = VirginState{e.un, e.ut, e.dn, e.dt};
  elastic += virgin_energy(g.h, g.K_n, g.K_t, e.un, e.dn, e.ut, e.dt, xi2_mean_);
  return true;
}

// The lanes of a pair that completed (bit k of ok): resultant, last ū, Δ
// and energy of bond k.
template <class Last>
DEM_HOT_INLINE static void store_pair(unsigned ok, const Resultant<Lanes>& r, const EdgeState<Lanes>& e, Lanes w,
                                      std::span<BondForce> out, Last* last, double energy[2]) {
  for (unsigned k = 0; k < 2; ++k) {
    if (!(ok & (1u << k))) continue;
    BondForce& o = out[k];
    o.force_on_slave = {r.fx[k], r.fy[k]};
    o.moment_on_master = r.mm[k];
    o.moment_on_slave = r.ms[k];
    last[k] = Last{e.un[k], e.ut[k], e.dn[k], e.dt[k]};
    energy[k] = w[k];
  }
}

// Bonds b and b + 1 and their particles' frames in two lanes.
template <class Hot, class Frame>
DEM_HOT_INLINE static EdgeInput<Lanes> pair_input(const std::vector<Hot>& hot, const std::vector<Frame>& frame,
                                                  std::size_t b) {
  const Hot& g0 = hot[b];
  const Hot& g1 = hot[b + 1];
  const Frame& M0 = frame[static_cast<std::size_t>(g0.master)];
  const Frame& S0 = frame[static_cast<std::size_t>(g0.slave)];
  const Frame& M1 = frame[static_cast<std::size_t>(g1.master)];
  const Frame& S1 = frame[static_cast<std::size_t>(g1.slave)];
  const EdgeInput<Lanes> in{{g0.t0.x, g1.t0.x},
                            {g0.t0.y, g1.t0.y},
                            {g0.mid_master.x, g1.mid_master.x},
                            {g0.mid_master.y, g1.mid_master.y},
                            {g0.mid_slave.x, g1.mid_slave.x},
                            {g0.mid_slave.y, g1.mid_slave.y},
                            {g0.h, g1.h},
                            {g0.K_n, g1.K_n},
                            {g0.K_t, g1.K_t},
                            {g0.sigma_n_max, g1.sigma_n_max},
                            {g0.sigma_t_max, g1.sigma_t_max},
                            {M0.x, M1.x},
                            {M0.y, M1.y},
                            {M0.c, M1.c},
                            {M0.s, M1.s},
                            {S0.x, S1.x},
                            {S0.y, S1.y},
                            {S0.c, S1.c},
                            {S0.s, S1.s}};
  return in;
}

DEM_HOT_INLINE unsigned InterfaceBondModel::closed_form_pair(std::size_t b, std::span<BondForce> out, double energy[2]) {
  // Bonds b and b + 1 in the two lanes; lane k's results are written only if
  // that bond stayed elastic (bit k of the returned mask).
  const EdgeInput<Lanes> in = pair_input(hot_, frame_, b);
  const EdgeState<Lanes> e = edge_state(in);
  const Lanes f = end_point_yield(in, e, tan_gamma_, tan_phi_);
  const unsigned ok = (f[0] <= 0.0 ? 1u : 0u) | (f[1] <= 0.0 ? 2u : 0u);
  if (ok == 0) return 0;
  const Resultant<Lanes> r = closed_form_resultant(in, e, xi2_mean_);
  const Lanes w = virgin_energy(in.h, in.K_n, in.K_t, e.un, e.dn, e.ut, e.dt, xi2_mean_);
  store_pair(ok, r, e, w, out.subspan(b, 2), &virgin_[b], energy);
  return ok;
}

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

void InterfaceBondModel::fill_point_history(std::size_t b) {
  // σ = K u at every point (never yielded), u from the last ū and Δ.
  const BondHot& L = hot_[b];
  const VirginState& v = virgin_[b];
  double* sn = history(b);
  double* st = sn + n_ip_;
  double* ka = st + n_ip_;
  for (std::size_t k = 0; k < n_ip_; ++k) {
    sn[k] = L.K_n * (v.un + xi_half_[k] * v.dn);
    st[k] = L.K_t * (v.ut + xi_half_[k] * v.dt);
    ka[k] = 0.0;
  }
  shares_[b] = KappaShares{};
}

namespace {
// Unaligned loads and stores of two doubles (movupd).
inline Lanes load2(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store2(double* p, Lanes v) { std::memcpy(p, &v, sizeof v); }

// Bit j set if lane j violates f1 > 0 or f2 > 0, i.e. fails f1 ≤ 0 ∧ f2 ≤ 0
// (NaN counts as violating, as in return_map).
// With the intrinsics the two compares, their and and the sign-bit mask
// stay in the vector unit (the generic vector code went through four
// scalar moves per pair, measured in perf annotate).
inline std::uint32_t violating_lanes(Lanes f1, Lanes f2) {
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd();
  const __m128d elastic = _mm_and_pd(_mm_cmple_pd(f1, zero), _mm_cmple_pd(f2, zero));
  return static_cast<std::uint32_t>(~_mm_movemask_pd(elastic) & 3);
#else
  return (f1[0] <= 0.0 && f2[0] <= 0.0 ? 0u : 1u) | (f1[1] <= 0.0 && f2[1] <= 0.0 ? 0u : 2u);
#endif
}

// Σ σ_n² and Σ σ_t² over a yielded bond's points, in the order the update
// sums them (points 2j in lane 0, 2j + 1 in lane 1, an odd last point
// alone), so that the energy after a restart is the same bits as in the run.
void square_sums(const double* sn, const double* st, std::size_t n, double& sn2, double& st2) {
  double a0 = 0.0, a1 = 0.0, b0 = 0.0, b1 = 0.0, ar = 0.0, br = 0.0;
  std::size_t k = 0;
  for (; k + 1 < n; k += 2) {
    a0 += sn[k] * sn[k];
    a1 += sn[k + 1] * sn[k + 1];
    b0 += st[k] * st[k];
    b1 += st[k + 1] * st[k + 1];
  }
  if (k < n) {
    ar = sn[k] * sn[k];
    br = st[k] * st[k];
  }
  sn2 = a0 + a1 + ar;
  st2 = b0 + b1 + br;
}

// Elastic energy of a yielded bond (J/m): Σ_k ½ w (σ_n²/K_n + σ_t²/K_t).
double yielded_energy(double w, double K_n, double K_t, double sn2, double st2) {
  return 0.5 * w * (sn2 / K_n + st2 / K_t);
}
} // namespace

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

// ---------------------------------------------------------------- resting bonds

// A resting record in the form resting_sums_of and resting_lanes take.
template <class Rec>
static RestingRef<double> resting_ref(const Rec& r) {
  return {r.un, r.ut, r.dn, r.dt, r.S_n, r.S_t, r.X_n, r.X_t, r.Q_n, r.Q_t, r.m1, r.m2};
}

// The one expression for the step and the energy after a restart.
InterfaceBondModel::RestingSums InterfaceBondModel::resting_sums(std::size_t b, double Dn, double Dt, double En,
                                                                 double Et) const {
  const BondHot& g = hot_[b];
  const RestingSumsOf<double> q =
      resting_sums_of(resting_ref(resting_[b]), g.K_n, g.K_t, Dn, Dt, En, Et, static_cast<double>(n_ip_), sum_xi_half_, sum_xi_half2_);
  return RestingSums{q.sn, q.st, q.xsn, q.sn2, q.st2};
}

// Called after a step in which no point of yielded bond b violated f1 or f2:
// the history is σ at the last ū, Δ, which become the reference.
void InterfaceBondModel::enter_resting(std::size_t b) {
  const BondHot& g = hot_[b];
  const VirginState& v = virgin_[b];
  Resting& r = resting_[b];
  r = Resting{v.un, v.ut, v.dn, v.dt};
  const double* sn = history(b);
  const double* st = sn + n_ip_;
  const double* ka = st + n_ip_;
  double m1 = std::numeric_limits<double>::infinity(), m2 = m1;
  for (std::size_t k = 0; k < n_ip_; ++k) {
    const double x = xi_half_[k], tau = std::abs(st[k]), soft = 1.0 - ka[k];
    r.S_n += sn[k];
    r.S_t += st[k];
    r.X_n += x * sn[k];
    r.X_t += x * st[k];
    r.Q_n += sn[k] * sn[k];
    r.Q_t += st[k] * st[k];
    m1 = std::min(m1, -(sn[k] + tau * tan_gamma_ - soft * g.sigma_n_max)); // −f1, Eq. (12)
    m2 = std::min(m2, -(sn[k] * tan_phi_ + tau - soft * g.sigma_t_max));   // −f2
  }
  r.m1 = m1;
  r.m2 = m2;
  state_[b] = kResting;
}

// Elastic bound: since the reference every point's σ_n changed by
// K_n (D_n + x_k E_n) ≤ a = K_n (D_n + x_max |E_n|) and |σ_t| by at most
// b = K_t (|D_t| + x_max |E_t|), so f1 rose by at most a + b tan γ and f2 by
// at most a tan φ + b (tan γ, tan φ ≥ 0). Below the margins every point is
// still elastic and the sums give the exact resultant. A NaN fails the test
// (the point path then reports it). Written once for one bond (T = double)
// and for two in SSE2 lanes, with the same bits.
template <class T>
DEM_HOT_INLINE static void resting_lanes(const EdgeInput<T>& in, const EdgeState<T>& e, const RestingRef<T>& r, double n,
                                      double sx, double sxx, double x_max, double tan_gamma, double tan_phi,
                                      Resultant<T>& res, T& energy, T& rise1, T& rise2) {
  const T Dn = e.un - r.un, Dt = e.ut - r.ut, En = e.dn - r.dn, Et = e.dt - r.dt;
  resting_bound(in.K_n, in.K_t, Dn, Dt, En, Et, x_max, tan_gamma, tan_phi, rise1, rise2);
  const RestingSumsOf<T> q = resting_sums_of(r, in.K_n, in.K_t, Dn, Dt, En, Et, n, sx, sxx);
  const T w = in.h / n; // tributary length, Eq. (19)
  energy = 0.5 * w * (q.sn2 / in.K_n + q.st2 / in.K_t); // yielded_energy's expression
  res = resultant_of(e, w * q.st, -w * q.sn, conjugate_couple(e, -in.h * w * q.xsn, -in.h * w * q.xst));
}

DEM_HOT_INLINE bool InterfaceBondModel::resting_step(std::size_t b, BondForce& out, double& elastic) {
  const BondHot& g = hot_[b];
  const EdgeInput<double> in =
      edge_input(g, frame_[static_cast<std::size_t>(g.master)], frame_[static_cast<std::size_t>(g.slave)]);
  const EdgeState<double> e = edge_state(in);
  const RestingRef<double> r = resting_ref(resting_[b]);
  Resultant<double> res;
  double energy = 0.0, rise1 = 0.0, rise2 = 0.0;
  resting_lanes(in, e, r, static_cast<double>(n_ip_), sum_xi_half_, sum_xi_half2_, xi_half_max_, tan_gamma_, tan_phi_,
                res, energy, rise1, rise2);
  if (!(rise1 < r.m1 && rise2 < r.m2)) return false;
  out.force_on_slave = {res.fx, res.fy};
  out.moment_on_master = res.mm;
  out.moment_on_slave = res.ms;
  virgin_[b] = VirginState{e.un, e.ut, e.dn, e.dt};
  elastic += energy;
  return true;
}

DEM_HOT_INLINE unsigned InterfaceBondModel::resting_pair(std::size_t b, std::span<BondForce> out, double energy[2]) {
  const EdgeInput<Lanes> in = pair_input(hot_, frame_, b);
  const EdgeState<Lanes> e = edge_state(in);
  const Resting& a = resting_[b];
  const Resting& c = resting_[b + 1];
  const RestingRef<Lanes> r{{a.un, c.un},   {a.ut, c.ut},   {a.dn, c.dn},   {a.dt, c.dt},
                            {a.S_n, c.S_n}, {a.S_t, c.S_t}, {a.X_n, c.X_n}, {a.X_t, c.X_t},
                            {a.Q_n, c.Q_n}, {a.Q_t, c.Q_t}, {a.m1, c.m1},   {a.m2, c.m2}};
  Resultant<Lanes> res;
  Lanes en, rise1, rise2;
  resting_lanes(in, e, r, static_cast<double>(n_ip_), sum_xi_half_, sum_xi_half2_, xi_half_max_, tan_gamma_, tan_phi_,
                res, en, rise1, rise2);
  const unsigned ok = (rise1[0] < a.m1 && rise2[0] < a.m2 ? 1u : 0u) | (rise1[1] < c.m1 && rise2[1] < c.m2 ? 2u : 0u);
  store_pair(ok, res, e, en, out.subspan(b, 2), &virgin_[b], energy);
  return ok;
}

StressPoint InterfaceBondModel::resting_change(std::size_t b, std::size_t k) const {
  const Resting& r = resting_[b];
  const BondHot& g = hot_[b];
  const VirginState& v = virgin_[b];
  return {g.K_n * ((v.un - r.un) + xi_half_[k] * (v.dn - r.dn)), g.K_t * ((v.ut - r.ut) + xi_half_[k] * (v.dt - r.dt))};
}

void InterfaceBondModel::leave_resting(std::size_t b) {
  double* sn = history(b);
  double* st = sn + n_ip_;
  for (std::size_t k = 0; k < n_ip_; ++k) {
    const StressPoint d = resting_change(b, k);
    sn[k] += d.sigma_n;
    st[k] += d.sigma_t;
  }
  state_[b] = kYielded;
}

DEM_HOT_INLINE void InterfaceBondModel::step_bond(std::size_t b, BondForce& out, double& elastic, double& dissipated,
                                                  std::size_t& detached) {
  if (state_[b] == kVirgin && closed_form_ && closed_form_step(b, out, elastic)) return;
  if (state_[b] == kBroken) {
    out = BondForce{};
    return;
  }
  if (state_[b] == kResting) {
    if (resting_step(b, out, elastic)) return;
    leave_resting(b); // a point may yield: back to the point history
  }
  // n_ip = 8 (the §5 samples) with the point count known to the compiler:
  // the point loops unroll, the chunk and odd-point bookkeeping folds away
  // (the same operations in the same order, so the same bits).
  elastic += n_ip_ == 8 ? update_yielding<8>(b, out, dissipated, detached)
                        : update_yielding<0>(b, out, dissipated, detached);
}

InterfaceLaw InterfaceBondModel::hot_law(std::size_t b) const {
  const BondHot& g = hot_[b];
  InterfaceLaw L;
  L.K_n = g.K_n;
  L.K_t = g.K_t;
  L.sigma_n_max = g.sigma_n_max;
  L.sigma_t_max = g.sigma_t_max;
  L.tan_gamma = tan_gamma_;
  L.tan_phi = tan_phi_;
  L.tan_psi = tan_psi_;
  L.inv_du_n_plastic = inv_du_[b].n; // the values law(b).finish() gives
  L.inv_du_t_plastic = inv_du_[b].t;
  L.brittle = brittle_[b] != 0;
  return L;
}

DEM_HOT_INLINE double InterfaceBondModel::yield_point(const InterfaceLaw& L, double* sn, double* st, double* ka,
                                                         double sn0, double st0, KappaShares& shares,
                                                         bool& softened) {
  const PointReturn r = return_map(L, sn0, st0, *ka, *sn, *st);
  softened = softened || (r.kappa >= 1.0 && *ka < 1.0);
  *sn = r.sigma_n;
  *st = r.sigma_t;
  *ka = r.kappa;
  shares.n += r.dk_n;
  shares.t += r.dk_t;
  return r.dissipated;
}

// The lanes a vector return handed on (bit j of r.fallback: κ0 = 1, κ
// reaching 1 or no admissible set), by the general return_map. R is the
// pair's, quad's or oct's result, V its vector type (taken by reference:
// this helper is inlined into the AVX copies and has no target of its own).
template <class R, class V>
DEM_HOT_INLINE static void hand_on(const InterfaceLaw& L, R& r, unsigned lanes, const V& sn0, const V& st0,
                                   const V& kappa0, const V& snt, const V& stt) {
  for (unsigned j = 0; j < lanes; ++j) {
    if (((r.fallback >> j) & 1u) == 0) continue;
    const PointReturn q = return_map(L, sn0[j], st0[j], kappa0[j], snt[j], stt[j]);
    r.sigma_n[j] = q.sigma_n;
    r.sigma_t[j] = q.sigma_t;
    r.kappa[j] = q.kappa;
    r.dk_n[j] = q.dk_n;
    r.dk_t[j] = q.dk_t;
    r.dissipated[j] = q.dissipated;
  }
}

// Pass 2 of update_yielding for a law that softens (not brittle): the
// points c0 … c1 − 1 whose bit is set in `violating` (bit k − c0) take the
// return mapping, two at a time through return_map_pair (the moduli once per
// bond and chunk, the three candidate sets without branches: ≈ 99 % of the
// returns before the peak); a lane it hands on, and an odd last point, go
// through return_map. A pair with one violating point is returned whole:
// the elastic lane gives its trial state and exact zeros. The shares of Δκ
// and the plastic work are added point after point, as yield_point does, in
// registers (the pair's results are not reloaded from memory), so every
// point and every sum has return_map's bits.
DEM_HOT_INLINE double InterfaceBondModel::return_points(const InterfaceLaw& L, double* sn, double* st, double* ka,
                                                        const double* sn_start, const double* st_start,
                                                        std::size_t c0, std::size_t c1, std::uint32_t violating,
                                                        KappaShares& shares, bool& softened) {
  const SofteningReturn P = softening_return(L);
  const Lanes one{1.0, 1.0};
  KappaShares sh = shares; // a local: the history stores could alias the member
  double work = 0.0;
  detail::Mask2 reached_one = detail::mask_all(false); // lanes with κ0 < 1 and κ = 1 after the return
  std::size_t k = c0;
  for (; k + 1 < c1; k += 2) {
    if (((violating >> (k - c0)) & 3u) == 0) continue;
    const Lanes snt = load2(sn + k), stt = load2(st + k), kappa0 = load2(ka + k);
    const Lanes sn0 = load2(sn_start + (k - c0)), st0 = load2(st_start + (k - c0));
    PairReturn r = return_map_pair(P, sn0, st0, kappa0, snt, stt);
    if (r.fallback != 0) hand_on(L, r, 2, sn0, st0, kappa0, snt, stt);
    store2(sn + k, r.sigma_n);
    store2(st + k, r.sigma_t);
    store2(ka + k, r.kappa);
    sh.n += r.dk_n[0];
    sh.t += r.dk_t[0];
    work += r.dissipated[0];
    sh.n += r.dk_n[1];
    sh.t += r.dk_t[1];
    work += r.dissipated[1];
    reached_one = detail::mask_or(reached_one,
                                  detail::mask_and(detail::lanes_le(one, r.kappa), detail::lanes_lt(kappa0, one)));
  }
  if (k < c1 && ((violating >> (k - c0)) & 1u) != 0)
    work += yield_point(L, sn + k, st + k, ka + k, sn_start[k - c0], st_start[k - c0], sh, softened);
  shares = sh;
  softened = softened || detail::mask_bits(reached_one) != 0;
  return work;
}

#if defined(DEM_LAW_QUAD)
namespace {
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d load4_halves(const double* p) {
  return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p)), _mm_loadu_pd(p + 2), 1);
}
} // namespace

// return_points with four points per AVX register (return_map_quad), for a
// chunk of a multiple of four points (n_ip = 8), called from the AVX2 copy of
// the update: the same returns, the same hand-ons and the same order of the
// sums, so the same bits as return_points.
[[gnu::target("avx2"), gnu::noinline]] double InterfaceBondModel::return_points_quad(
    const InterfaceLaw& L, double* sn, double* st, double* ka, const double* sn_start, const double* st_start,
    std::size_t c0, std::size_t c1, std::uint32_t violating, KappaShares& shares, bool& softened) {
  const SofteningReturn P = softening_return(L);
  const __m256d one = _mm256_set1_pd(1.0);
  KappaShares sh = shares;
  double work = 0.0;
  __m256d reached_one = _mm256_setzero_pd();
  for (std::size_t k = c0; k + 3 < c1; k += 4) {
    if (((violating >> (k - c0)) & 15u) == 0) continue;
    // The trial pass stored these in 16-byte halves; one 32-byte load of two
    // such stores cannot be forwarded from them (it waits until they have
    // retired), two 16-byte loads can.
    const __m256d snt = load4_halves(sn + k), stt = load4_halves(st + k), kappa0 = _mm256_loadu_pd(ka + k);
    const __m256d sn0 = load4_halves(sn_start + (k - c0)), st0 = load4_halves(st_start + (k - c0));
    QuadReturn r = return_map_quad(P, sn0, st0, kappa0, snt, stt);
    if (r.fallback != 0) hand_on(L, r, 4, sn0, st0, kappa0, snt, stt);
    _mm256_storeu_pd(sn + k, r.sigma_n);
    _mm256_storeu_pd(st + k, r.sigma_t);
    _mm256_storeu_pd(ka + k, r.kappa);
    for (unsigned j = 0; j < 4; ++j) {
      sh.n += r.dk_n[j];
      sh.t += r.dk_t[j];
      work += r.dissipated[j];
    }
    reached_one = _mm256_or_pd(reached_one, _mm256_and_pd(_mm256_cmp_pd(one, r.kappa, _CMP_LE_OQ),
                                                          _mm256_cmp_pd(kappa0, one, _CMP_LT_OQ)));
  }
  shares = sh;
  softened = softened || _mm256_movemask_pd(reached_one) != 0;
  return work;
}
#endif

template <std::size_t N, bool Wide>
DEM_HOT_INLINE double InterfaceBondModel::yielding_step(std::size_t b, BondForce& out, double& dissipated,
                                                       std::size_t& detached) {
  const EdgeKinematics e = kinematics(b); // the same bits as the hot path's
  if (state_[b] == kVirgin) {
    fill_point_history(b); // from the previous end-point displacements
    state_[b] = kYielded;
  }
  // Point k's increment is δū + ½ξ_k δΔ (u is linear along the edge), so
  // the trial stress (Eq. 7) is σ_k + K (δū + ½ξ_k δΔ).
  VirginState& last = virgin_[b];
  const double dun = e.un - last.un, dut = e.ut - last.ut, ddn = e.dn - last.dn, ddt = e.dt - last.dt;
  last = VirginState{e.un, e.ut, e.dn, e.dt};
  const BondHot& g = hot_[b];
  const std::size_t n = N != 0 ? N : n_ip_;
  double* sn = history(b);
  double* st = sn + n;
  double* ka = st + n;
  const Lanes Kn{g.K_n, g.K_n}, Kt{g.K_t, g.K_t}, smn{g.sigma_n_max, g.sigma_n_max},
      smt{g.sigma_t_max, g.sigma_t_max}, zero{0.0, 0.0};
  const Lanes vdun{dun, dun}, vdut{dut, dut}, vddn{ddn, ddn}, vddt{ddt, ddt};
  Lanes s_sn = zero, s_st = zero, s_xsn = zero, s_xst = zero, s_sn2 = zero, s_st2 = zero;
  double r_sn = 0.0, r_st = 0.0, r_xsn = 0.0, r_xst = 0.0, r_sn2 = 0.0, r_st2 = 0.0; // odd n_ip: the last point
  double plastic_work = 0.0; // Σ over points, J/m² (times w below)
  // A bond detaches in the step in which its last point reaches κ = 1
  // (before, one point had κ < 1): only then are the κ scanned.
  bool softened = false;
  // Locals, not members: the history stores could alias the members, which
  // would then be reloaded in every iteration.
  const double tan_gamma = tan_gamma_, tan_phi = tan_phi_;
  const double* xi_half = xi_half_.data();
  // Chunks of kChunk points, three passes each, so that the elastic check
  // keeps its registers (no call inside it): (1) trial state and check
  // (Eq. 12) two points per register, the trial stress stored, the start
  // stress kept aside; (2) the return mapping of the points that violate f1
  // or f2; (3) the sums for the resultant and the energy.
  constexpr std::size_t kChunk = 32;
  double sn_start[kChunk], st_start[kChunk];
  bool any_returned = false; // some point took the return mapping in this step
  for (std::size_t c0 = 0; c0 < n; c0 += kChunk) {
    const std::size_t c1 = std::min(n, c0 + kChunk);
    std::uint32_t violating = 0; // bit k − c0
    // Pass 1 also sums the trial stresses into copies of the sums (the same
    // operations in the same order as pass 3): if no point of the chunk
    // violates f1 or f2 the trial state is the final one and pass 3 is
    // skipped, with the same bits.
    Lanes q_sn = s_sn, q_st = s_st, q_xsn = s_xsn, q_xst = s_xst, q_sn2 = s_sn2, q_st2 = s_st2;
    std::size_t k = c0;
    for (; k + 1 < c1; k += 2) {
      const Lanes x = load2(xi_half + k);
      const Lanes sn0 = load2(sn + k), st0 = load2(st + k), kappa = load2(ka + k);
      const Lanes snt = sn0 + Kn * (vdun + x * vddn);
      const Lanes stt = st0 + Kt * (vdut + x * vddt);
      const Lanes tau = lane_abs(stt), soft = 1.0 - kappa;
      const Lanes f1 = snt + tau * tan_gamma - soft * smn; // yield_tension
      const Lanes f2 = snt * tan_phi + tau - soft * smt;   // yield_shear
      store2(sn + k, snt);
      store2(st + k, stt);
      store2(sn_start + (k - c0), sn0);
      store2(st_start + (k - c0), st0);
      violating |= violating_lanes(f1, f2) << (k - c0);
      q_sn += snt;
      q_st += stt;
      q_xsn += x * snt;
      q_xst += x * stt;
      q_sn2 += snt * snt;
      q_st2 += stt * stt;
    }
    if (k < c1) { // the odd last point, the same operations in one lane
      const double x = xi_half[k];
      const double sn0 = sn[k], st0 = st[k];
      const double snt = sn0 + g.K_n * (dun + x * ddn);
      const double stt = st0 + g.K_t * (dut + x * ddt);
      const double tau = std::abs(stt), soft = 1.0 - ka[k];
      const double f1 = snt + tau * tan_gamma - soft * g.sigma_n_max;
      const double f2 = snt * tan_phi + tau - soft * g.sigma_t_max;
      sn[k] = snt;
      st[k] = stt;
      sn_start[k - c0] = sn0;
      st_start[k - c0] = st0;
      if (!(f1 <= 0.0 && f2 <= 0.0)) violating |= std::uint32_t{1} << (k - c0);
    }
    if (violating == 0) {
      s_sn = q_sn;
      s_st = q_st;
      s_xsn = q_xsn;
      s_xst = q_xst;
      s_sn2 = q_sn2;
      s_st2 = q_st2;
      if (k < c1) {
        r_sn = sn[k];
        r_st = st[k];
        r_xsn = xi_half[k] * sn[k];
        r_xst = xi_half[k] * st[k];
        r_sn2 = sn[k] * sn[k];
        r_st2 = st[k] * st[k];
      }
      continue;
    }
    any_returned = true;
    // The law once per bond and chunk, not per returning point.
    const InterfaceLaw L = hot_law(b);
    if (L.brittle) {
      while (violating != 0) {
        const auto j = static_cast<std::size_t>(std::countr_zero(violating));
        violating &= violating - 1;
        plastic_work += yield_point(L, sn + c0 + j, st + c0 + j, ka + c0 + j, sn_start[j], st_start[j],
                                    shares_[b], softened);
      }
    } else {
#if defined(DEM_LAW_QUAD)
      if constexpr (Wide) {
        plastic_work +=
            return_points_quad(L, sn, st, ka, sn_start, st_start, c0, c1, violating, shares_[b], softened);
      } else
#endif
        plastic_work += return_points(L, sn, st, ka, sn_start, st_start, c0, c1, violating, shares_[b], softened);
    }
    for (k = c0; k + 1 < c1; k += 2) {
      const Lanes x = load2(xi_half + k);
      const Lanes snk = load2(sn + k), stk = load2(st + k);
      s_sn += snk;
      s_st += stk;
      s_xsn += x * snk;
      s_xst += x * stk;
      s_sn2 += snk * snk;
      s_st2 += stk * stk;
    }
    if (k < c1) {
      r_sn = sn[k];
      r_st = st[k];
      r_xsn = xi_half[k] * sn[k];
      r_xst = xi_half[k] * st[k];
      r_sn2 = sn[k] * sn[k];
      r_st2 = st[k] * st[k];
    }
  }
  const double sum_sn = s_sn[0] + s_sn[1] + r_sn, sum_st = s_st[0] + s_st[1] + r_st;
  const double sum_xsn = s_xsn[0] + s_xsn[1] + r_xsn, sum_xst = s_xst[0] + s_xst[1] + r_xst;
  const double w = g.h / static_cast<double>(n); // tributary length, Eq. (19)
  const double elastic = yielded_energy(w, g.K_n, g.K_t, s_sn2[0] + s_sn2[1] + r_sn2, s_st2[0] + s_st2[1] + r_st2);
  const double dissipated_now = w * plastic_work;
  dissipated_[b] += dissipated_now;
  dissipated += dissipated_now;
  if (softened && std::all_of(ka, ka + n, [](double kappa) { return kappa >= 1.0; })) {
    // Detachment (Eq. 20): every point fully softened. What elastic energy
    // the points still hold (compressive or frictional stress on the
    // residual surface) is released: it is booked as dissipated so that the
    // energy balance closes, and from now on the pair meets by contact only.
    dissipated_[b] += elastic;
    dissipated += elastic;
    for (std::size_t i = 0; i < n; ++i) sn[i] = st[i] = 0.0;
    state_[b] = kBroken;
    out = BondForce{};
    ++detached;
    return 0.0;
  }
  // F on the master = w Σ(σ_n n + σ_t t) with n = −p; the couple conjugate to
  // the relative rotation from −h w Σ ½ξ_k σ_n,k and −h w Σ ½ξ_k σ_t,k
  // (conjugate_couple; at small rotations the first alone).
  out = resultant(e, w * sum_st, -w * sum_sn, -g.h * w * sum_xsn, -g.h * w * sum_xst);
  if (!any_returned && resting_path_) enter_resting(b);
  return elastic;
}

#if defined(__GNUC__) && defined(__x86_64__)
// The update for n_ip = 8 compiled for AVX2, chosen at run time: the
// trial and sum passes are the same SSE2-width operations in VEX form (three
// operands, no register copies), the returns go four points at a time
// (return_points_quad). No FMA in the "avx2" target, so nothing is
// contracted: the same bits as the SSE2 update (measured: history.csv of the
// §5 compression identical, docs/bonds.md).
[[gnu::target("avx2"), gnu::noinline]] double InterfaceBondModel::update_yielding_avx2(std::size_t b, BondForce& out,
                                                                                      double& dissipated,
                                                                                      std::size_t& detached) {
  return yielding_step<8, true>(b, out, dissipated, detached);
}
#endif

#if defined(DEM_LAW_OCT)
namespace {
// Σ of the eight lanes in the order of the two-lane loops of yielding_step:
// lane 0 of the pair sums points 0, 2, 4, 6 and lane 1 points 1, 3, 5, 7,
// each starting from +0.0, then lane 0 + lane 1, then the (absent) odd
// point's +0.0. Chunk i of the register is the pair (2i, 2i + 1).
[[gnu::target("avx512f,avx512dq"), gnu::always_inline]] inline double pairwise_sum(__m512d v) {
  __m128d acc = _mm_add_pd(_mm_setzero_pd(), _mm512_extractf64x2_pd(v, 0));
  acc = _mm_add_pd(acc, _mm512_extractf64x2_pd(v, 1));
  acc = _mm_add_pd(acc, _mm512_extractf64x2_pd(v, 2));
  acc = _mm_add_pd(acc, _mm512_extractf64x2_pd(v, 3));
  const double odd_point = 0.0;
  return acc[0] + acc[1] + odd_point;
}
} // namespace

// The update of a yielded n_ip = 8 interface with all eight points in one
// AVX-512 register: trial state (Eq. 7) and check (Eq. 12), the return of
// the violating points (return_map_oct; return_map for the lanes it hands
// on) and the sums of the resultant stay in registers — the AVX2 update
// stores the trial state, reads it back for the return and again for the
// sums. Every value is computed by yielding_step<8>'s operations in its
// order (the shares and the plastic work point by point, over the groups
// of four points that have a violating point, as return_points_quad adds
// them), so the bits are the same; test_interface_bond.cpp compares the
// three paths. A brittle law takes the AVX2 update (rare, scalar returns).
[[gnu::target("avx512f,avx512dq"), gnu::noinline]] double InterfaceBondModel::update_yielding_avx512(
    std::size_t b, BondForce& out, double& dissipated, std::size_t& detached) {
  if (brittle_[b] != 0) return update_yielding_avx2(b, out, dissipated, detached);
  const EdgeKinematics e = kinematics(b);
  if (state_[b] == kVirgin) {
    fill_point_history(b);
    state_[b] = kYielded;
  }
  VirginState& last = virgin_[b];
  const double dun = e.un - last.un, dut = e.ut - last.ut, ddn = e.dn - last.dn, ddt = e.dt - last.dt;
  last = VirginState{e.un, e.ut, e.dn, e.dt};
  const BondHot& g = hot_[b];
  double* sn = history(b);
  double* st = sn + 8;
  double* ka = st + 8;
  const __m512d x = _mm512_loadu_pd(xi_half_.data());
  const __m512d sn0 = _mm512_loadu_pd(sn), st0 = _mm512_loadu_pd(st), kappa0 = _mm512_loadu_pd(ka);
  const __m512d one = _mm512_set1_pd(1.0), zero = _mm512_setzero_pd();
  // σ^tr = σ + K (δū + ½ξ_k δΔ), Eq. (7); f1, f2 of Eq. (12).
  const __m512d snt = _mm512_add_pd(
      sn0, _mm512_mul_pd(_mm512_set1_pd(g.K_n), _mm512_add_pd(_mm512_set1_pd(dun), _mm512_mul_pd(x, _mm512_set1_pd(ddn)))));
  const __m512d stt = _mm512_add_pd(
      st0, _mm512_mul_pd(_mm512_set1_pd(g.K_t), _mm512_add_pd(_mm512_set1_pd(dut), _mm512_mul_pd(x, _mm512_set1_pd(ddt)))));
  const __m512d tau = _mm512_abs_pd(stt), soft = _mm512_sub_pd(one, kappa0);
  const __m512d f1 = _mm512_sub_pd(_mm512_add_pd(snt, _mm512_mul_pd(tau, _mm512_set1_pd(tan_gamma_))),
                                   _mm512_mul_pd(soft, _mm512_set1_pd(g.sigma_n_max)));
  const __m512d f2 = _mm512_sub_pd(_mm512_add_pd(_mm512_mul_pd(snt, _mm512_set1_pd(tan_phi_)), tau),
                                   _mm512_mul_pd(soft, _mm512_set1_pd(g.sigma_t_max)));
  const unsigned violating =
      static_cast<unsigned>(detail::not8(detail::le(f1, zero) & detail::le(f2, zero))); // NaN violates
  __m512d s_n = snt, s_t = stt;
  double plastic_work = 0.0;
  bool softened = false;
  if (violating != 0) {
    const InterfaceLaw L = hot_law(b);
    OctReturn r = return_map_oct(softening_return(L), sn0, st0, kappa0, snt, stt);
    if (r.fallback != 0) hand_on(L, r, 8, sn0, st0, kappa0, snt, stt);
    s_n = r.sigma_n;
    s_t = r.sigma_t;
    _mm512_storeu_pd(ka, r.kappa);
    KappaShares sh = shares_[b];
    double work = 0.0;
    for (unsigned q = 0; q < 2; ++q) {
      if (((violating >> (4 * q)) & 15u) == 0) continue;
      for (unsigned j = 4 * q; j < 4 * q + 4; ++j) {
        sh.n += r.dk_n[j];
        sh.t += r.dk_t[j];
        work += r.dissipated[j];
      }
    }
    shares_[b] = sh;
    plastic_work += work;
    softened = (detail::le(one, r.kappa) & detail::lt(kappa0, one)) != 0;
  }
  _mm512_storeu_pd(sn, s_n);
  _mm512_storeu_pd(st, s_t);
  const double sum_sn = pairwise_sum(s_n), sum_st = pairwise_sum(s_t), sum_xsn = pairwise_sum(_mm512_mul_pd(x, s_n));
  const double w = g.h / 8.0; // tributary length, Eq. (19)
  const double elastic = yielded_energy(w, g.K_n, g.K_t, pairwise_sum(_mm512_mul_pd(s_n, s_n)),
                                        pairwise_sum(_mm512_mul_pd(s_t, s_t)));
  const double dissipated_now = w * plastic_work;
  dissipated_[b] += dissipated_now;
  dissipated += dissipated_now;
  if (softened && std::all_of(ka, ka + 8, [](double kappa) { return kappa >= 1.0; })) {
    // Detachment (Eq. 20), as in yielding_step.
    dissipated_[b] += elastic;
    dissipated += elastic;
    for (std::size_t i = 0; i < 8; ++i) sn[i] = st[i] = 0.0;
    state_[b] = kBroken;
    out = BondForce{};
    ++detached;
    return 0.0;
  }
  const double sum_xst = pairwise_sum(_mm512_mul_pd(x, s_t));
  out = resultant(e, w * sum_st, -w * sum_sn, -g.h * w * sum_xsn, -g.h * w * sum_xst);
  if (violating == 0 && resting_path_) enter_resting(b);
  return elastic;
}
#endif

template <std::size_t N>
[[gnu::noinline]] double InterfaceBondModel::update_yielding(std::size_t b, BondForce& out, double& dissipated,
                                                             std::size_t& detached) {
#if defined(__GNUC__) && defined(__x86_64__)
  if constexpr (N == 8) {
#if defined(DEM_LAW_OCT)
    if (cpu_has_avx512()) return update_yielding_avx512(b, out, dissipated, detached);
#endif
    if (cpu_has_avx2()) return update_yielding_avx2(b, out, dissipated, detached);
  }
#endif
  return yielding_step<N, false>(b, out, dissipated, detached);
}

std::size_t InterfaceBondModel::update(const PoseView& pose, std::span<BondForce> out) {
  if (pose.count < particle_count_ || out.size() < size())
    throw Error(ExitCode::internal, "InterfaceBondModel::update: pose or output arrays too short");
  const auto np = static_cast<std::ptrdiff_t>(particle_count_);
  // Small scenes stay on one thread: forking costs more than the work.
  constexpr std::ptrdiff_t kParallelMin = 2048;
  // Particles in pairs: two SIMD lanes of the series when both angles are
  // small (the same bits as one at a time).
  const std::ptrdiff_t npairs = np / 2;
#pragma omp parallel for schedule(static) if (np > kParallelMin)
  for (std::ptrdiff_t p = 0; p < npairs; ++p) {
    const auto q = 2 * static_cast<std::size_t>(p);
    ParticleFrame& f0 = frame_[q];
    ParticleFrame& f1 = frame_[q + 1];
    f0.x = pose.x[q];
    f0.y = pose.y[q];
    f1.x = pose.x[q + 1];
    f1.y = pose.y[q + 1];
    const double t0 = pose.theta[q], t1 = pose.theta[q + 1];
    if (std::abs(t0) < kSeriesLimit && std::abs(t1) < kSeriesLimit) {
      Lanes c, s;
      cos_sin_series(Lanes{t0, t1}, c, s);
      f0.c = c[0];
      f0.s = s[0];
      f1.c = c[1];
      f1.s = s[1];
    } else {
      cos_sin(t0, f0.c, f0.s);
      cos_sin(t1, f1.c, f1.s);
    }
  }
  if (np % 2 != 0) {
    ParticleFrame& f = frame_[static_cast<std::size_t>(np - 1)];
    const auto q = static_cast<std::size_t>(np - 1);
    f.x = pose.x[q];
    f.y = pose.y[q];
    cos_sin(pose.theta[q], f.c, f.s);
  }
  // Bonds in fixed blocks of kBlock: each block sums its bonds' elastic
  // energy and dissipation increment in bond order, and the block totals are
  // summed in block order, so the energies are the same bits for any thread
  // count and cost nothing extra to ask for.
  const auto nblocks = static_cast<std::ptrdiff_t>(block_elastic_.size());
  std::size_t detached = 0;
  // Dynamic schedule: yielding bonds cluster (cracks), and each block writes
  // only its own slots, so the order in which blocks run does not matter.
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : detached) if (static_cast<std::ptrdiff_t>(size()) > kParallelMin)
  for (std::ptrdiff_t bk = 0; bk < nblocks; ++bk) {
    const auto blk = static_cast<std::size_t>(bk);
    const std::size_t end = std::min(size(), (blk + 1) * kBlock);
    double elastic = 0.0, dissipated = 0.0;
    // Pairs of bonds go through the closed-form path together (two SSE2
    // lanes, the same bits as one at a time); a bond that is not virgin or
    // leaves the elastic domain takes the scalar route. Either way the
    // energies are added in bond order.
    std::size_t b = blk * kBlock;
    for (; b + 1 < end; b += 2) {
      unsigned ok = 0;
      double energy[2] = {0.0, 0.0};
      if (closed_form_ && state_[b] == kVirgin && state_[b + 1] == kVirgin) ok = closed_form_pair(b, out, energy);
      else if (state_[b] == kResting && state_[b + 1] == kResting) ok = resting_pair(b, out, energy);
      for (unsigned k = 0; k < 2; ++k) {
        if (ok & (1u << k)) elastic += energy[k];
        else step_bond(b + k, out[b + k], elastic, dissipated, detached);
      }
    }
    if (b < end) step_bond(b, out[b], elastic, dissipated, detached);
    block_elastic_[blk] = elastic;
    block_dissipated_[blk] += dissipated;
  }
  elastic_total_ = 0.0;
  dissipated_total_ = 0.0;
  for (std::size_t blk = 0; blk < block_elastic_.size(); ++blk) {
    elastic_total_ += block_elastic_[blk];
    dissipated_total_ += block_dissipated_[blk];
  }
  return detached;
}

// ---------------------------------------------------------------- observers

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
         (aggregate_pairs_ == "aggregate" ? "a" : "i") + ")";
  return out;
}

// ---------------------------------------------------------------- checkpoint

namespace {
// Format 3: format 2 (compact point history) plus the records of the resting
// bonds (state 3), appended in bond order. A format-2 record has no resting
// bonds and is read as such. Format 1 stored seven per-point arrays and the
// points' last displacements; it cannot be converted exactly (the last ū, Δ
// of a yielded bond were not kept), so it is refused.
constexpr std::string_view kStateMagic = "dem-interface-bonds-state 3\n";
constexpr std::string_view kStateMagic2 = "dem-interface-bonds-state 2\n";
constexpr std::string_view kStatePrefix = "dem-interface-bonds-state ";

// FNV-1a 64 over raw bytes: identifies the set-up (mesh, seed, parameters)
// a checkpoint belongs to.
std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 0xcbf29ce484222325ULL) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

template <class T>
void put(std::string& out, const std::vector<T>& v) {
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}
void put_count(std::string& out, std::uint64_t n) { out.append(reinterpret_cast<const char*>(&n), sizeof n); }

struct Reader {
  std::string_view in;
  std::size_t pos = 0;
  void need(std::size_t n) const {
    if (in.size() - pos < n) throw Error(ExitCode::bad_input_file, "interface bond state: truncated checkpoint");
  }
  std::uint64_t count() {
    need(sizeof(std::uint64_t));
    std::uint64_t n = 0;
    std::memcpy(&n, in.data() + pos, sizeof n);
    pos += sizeof n;
    return n;
  }
  template <class T>
  void get(std::vector<T>& v) {
    need(v.size() * sizeof(T));
    std::memcpy(v.data(), in.data() + pos, v.size() * sizeof(T));
    pos += v.size() * sizeof(T);
  }
};
} // namespace

std::uint64_t InterfaceBondModel::compute_setup_fingerprint() const {
  static_assert(sizeof(BondHot) == 96, "BondHot must have no padding (it is hashed as bytes)");
  std::uint64_t h = fnv1a(hot_.data(), hot_.size() * sizeof(BondHot));
  for (std::size_t b = 0; b < size(); ++b) {
    const InterfaceLaw L = law(b);
    const double v[] = {L.K_n, L.K_t, L.sigma_n_max, L.sigma_t_max, L.tan_gamma, L.tan_phi, L.tan_psi,
                        L.du_n_plastic, L.du_t_plastic};
    h = fnv1a(v, sizeof v, h);
  }
  return fnv1a(&n_ip_, sizeof n_ip_, h);
}

void InterfaceBondModel::save_state(std::string& out) const {
  out.clear();
  out.append(kStateMagic);
  put_count(out, size());
  put_count(out, n_ip_);
  put_count(out, setup_fingerprint());
  put(out, state_);
  // ū_n, ū_t, Δu_n, Δu_t as four arrays (the last kinematics of every bond).
  std::vector<double> field(size());
  for (double VirginState::*m : {&VirginState::un, &VirginState::ut, &VirginState::dn, &VirginState::dt}) {
    for (std::size_t b = 0; b < size(); ++b) field[b] = virgin_[b].*m;
    put(out, field);
  }
  put(out, dissipated_);
  // Point history: per bond σ_n[n_ip], σ_t[n_ip], κ[n_ip]; then Σκ_n, Σκ_t.
  out.append(reinterpret_cast<const char*>(history(0)), history_doubles() * sizeof(double));
  for (double KappaShares::*m : {&KappaShares::n, &KappaShares::t}) {
    for (std::size_t b = 0; b < size(); ++b) field[b] = shares_[b].*m;
    put(out, field);
  }
  put(out, block_dissipated_);
  std::uint64_t resting = 0;
  for (std::uint8_t st : state_) resting += st == kResting ? 1 : 0;
  put_count(out, resting);
  for (std::size_t b = 0; b < size(); ++b)
    if (state_[b] == kResting) out.append(reinterpret_cast<const char*>(&resting_[b]), sizeof(Resting));
}

void InterfaceBondModel::load_state(std::string_view in) {
  const bool format2 = in.substr(0, kStateMagic2.size()) == kStateMagic2;
  if (!format2 && in.substr(0, kStateMagic.size()) != kStateMagic) {
    if (in.substr(0, kStatePrefix.size()) == kStatePrefix) {
      const std::string_view rest = in.substr(kStatePrefix.size());
      const std::string version(rest.substr(0, std::min(rest.find('\n'), std::size_t{16})));
      throw Error(ExitCode::bad_input_file,
                  "interface bond state: checkpoint has format dem-interface-bonds-state " + version +
                      ", this dem reads formats 2 and 3 (the point history layout changed); "
                      "restart the run from the beginning with this version");
    }
    throw Error(ExitCode::bad_input_file, "interface bond state: not a dem-interface-bonds-state 3 record");
  }
  Reader r{in, kStateMagic.size()};
  const std::uint64_t nb = r.count(), nip = r.count();
  if (nb != size() || nip != n_ip_)
    throw Error(ExitCode::bad_input_file, "interface bond state: checkpoint has " + std::to_string(nb) +
                                              " bonds with " + std::to_string(nip) + " points, the model " +
                                              std::to_string(size()) + " with " + std::to_string(n_ip_));
  if (r.count() != setup_fingerprint())
    throw Error(ExitCode::bad_input_file,
                "interface bond state: checkpoint belongs to another set-up (mesh, seed or bond parameters differ)");
  const std::size_t fixed = kStateMagic.size() + 3 * sizeof(std::uint64_t) + state_.size() +
                            sizeof(double) * (7 * size() + history_doubles() + block_dissipated_.size());
  std::uint64_t resting = 0; // records of resting bonds after the fixed part (format 3)
  if (!format2 && in.size() >= fixed + sizeof resting) std::memcpy(&resting, in.data() + fixed, sizeof resting);
  if (resting > size())
    throw Error(ExitCode::bad_input_file, "interface bond state: more resting bonds than bonds");
  const std::size_t expected = format2 ? fixed : fixed + sizeof resting + resting * sizeof(Resting);
  if (in.size() != expected)
    throw Error(ExitCode::bad_input_file, "interface bond state: checkpoint has " + std::to_string(in.size()) +
                                              " bytes, expected " + std::to_string(expected));
  std::vector<std::uint8_t> state(state_.size());
  r.get(state);
  std::uint64_t resting_states = 0;
  for (std::uint8_t s : state) {
    if (s > kResting || (format2 && s == kResting))
      throw Error(ExitCode::bad_input_file, "interface bond state: invalid bond state");
    resting_states += s == kResting ? 1 : 0;
  }
  if (resting_states != resting)
    throw Error(ExitCode::bad_input_file, "interface bond state: resting records do not match the bond states");
  state_ = std::move(state);
  std::vector<double> field(size());
  for (double VirginState::*m : {&VirginState::un, &VirginState::ut, &VirginState::dn, &VirginState::dt}) {
    r.get(field);
    for (std::size_t b = 0; b < size(); ++b) virgin_[b].*m = field[b];
  }
  r.get(dissipated_);
  r.need(history_doubles() * sizeof(double));
  std::memcpy(history(0), in.data() + r.pos, history_doubles() * sizeof(double));
  r.pos += history_doubles() * sizeof(double);
  for (double KappaShares::*m : {&KappaShares::n, &KappaShares::t}) {
    r.get(field);
    for (std::size_t b = 0; b < size(); ++b) shares_[b].*m = field[b];
  }
  r.get(block_dissipated_);
  if (!format2) {
    r.count();
    for (std::size_t b = 0; b < size(); ++b) {
      if (state_[b] != kResting) continue;
      r.need(sizeof(Resting));
      std::memcpy(&resting_[b], in.data() + r.pos, sizeof(Resting));
      r.pos += sizeof(Resting);
    }
  }
  if (r.pos != in.size()) throw Error(ExitCode::bad_input_file, "interface bond state: trailing bytes");
  recompute_elastic_total();
}

} // namespace dem
