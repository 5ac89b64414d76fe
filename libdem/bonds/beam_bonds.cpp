#include "libdem/bonds/beam_bonds.hpp"

#include "libdem/bonds/interface_bonds.hpp" // find_shared_edges, unit_interval: the shared bond topology
#include "libdem/core/error.hpp"
#include "libdem/core/hash.hpp"
#include "libdem/geometry/polygon.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>
#include <utility>

namespace dem {

namespace {

// SplitMix64 of (seed, stream): a portable draw that depends only on the beam
// and threshold index, so the thresholds do not depend on evaluation order.
std::uint64_t mix(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// One beam's threshold drawn from the configured distribution around `mean`.
double draw_threshold(const BeamConfig& c, double mean, std::uint64_t bits) {
  if (c.threshold_distribution == ThresholdDistribution::uniform)
    return mean * (1.0 + c.scatter * (2.0 * unit_interval(bits) - 1.0));
  if (c.threshold_distribution == ThresholdDistribution::weibull) {
    // Inverse of F(t) = 1 − exp(−(t/mean)^m); u is kept off 0 so t > 0.
    const double u = unit_interval(bits) + 0x1p-54;
    return mean * std::pow(-std::log1p(-u), 1.0 / c.weibull_modulus);
  }
  return mean;
}

// The angle in (−π, π]; the common case (already inside) costs one compare.
inline double wrap_angle(double a) {
  constexpr double pi = std::numbers::pi;
  return (a > pi || a <= -pi) ? std::remainder(a, 2.0 * pi) : a;
}

// The state records (docs/solver.md, "Bond model records").
constexpr const char* kSetup = "beam_setup";           // i64[2]: beams, set-up fingerprint
constexpr const char* kBroken = "beam_broken";         // i32[B]: 0 intact, 1 broken
constexpr const char* kBreakMode = "beam_break_mode";  // i32[B]: 0 intact, 1 strain term, 2 rotation term
constexpr const char* kEnergy = "beam_energy";         // f64[B], J/m stored at the last update
constexpr const char* kDissipated = "beam_dissipated"; // f64[B], J/m released at breaking

// The blob of the version before the records: "dem-beam-bonds-state 1\n",
// u64 count, u8 broken[B], u8 mode[B], f64 energy[B], f64 dissipated[B].
constexpr std::string_view kLegacyMagic = "dem-beam-bonds-state 1\n";

template <class T> void get_legacy_array(std::string_view in, std::size_t& at, std::vector<T>& v,
                                         const std::string& file) {
  const std::size_t bytes = v.size() * sizeof(T);
  if (in.size() - at < bytes) throw FileFormatError(file, "beam bond state: record is truncated");
  if (bytes > 0) std::memcpy(v.data(), in.data() + at, bytes);
  at += bytes;
}

} // namespace

// ---------------------------------------------------------------- set-up

BeamBondModel::BeamBondModel(const ParticleMesh& mesh, const BeamConfig& cfg, std::uint64_t seed)
    : particle_count_(mesh.size()), break_in_compression_(cfg.break_in_compression) {
  const double G = cfg.G > 0.0 ? cfg.G : cfg.E / (2.0 * (1.0 + cfg.nu));
  if (!(cfg.E > 0.0) || !(G > 0.0) || !(cfg.shear_factor > 0.0) || !(cfg.width_factor > 0.0))
    throw Error(ExitCode::bad_config, "bonds.beam: E, G (or nu), shear_factor and width_factor must be positive");
  if (!(cfg.eps_th > 0.0) || !(cfg.theta_th > 0.0))
    throw Error(ExitCode::bad_config, "bonds.beam: eps_th and theta_th must be positive");

  const std::vector<Vec2> centroid = particle_centroids(mesh);

  const auto edges = find_shared_edges(mesh);
  const std::size_t nb = edges.size();
  for (auto* v : {&e0x_, &e0y_, &l0_, &k_axial_, &k_bend_, &phi_, &eps_th_, &theta_th_, &energy_, &dissipated_,
                  &p_})
    v->assign(nb, 0.0);
  master_.resize(nb);
  slave_.resize(nb);
  broken_.assign(nb, 0);
  break_mode_.assign(nb, 0);
  edge_.assign(4 * nb, 0.0);

  for (std::size_t b = 0; b < nb; ++b) {
    const SharedEdge& e = edges[b];
    master_[b] = e.master;
    slave_[b] = e.slave;
    const Vec2 d = centroid[static_cast<std::size_t>(e.slave)] - centroid[static_cast<std::size_t>(e.master)];
    const double l0 = norm(d);
    const Vec2 pa = mesh.points[static_cast<std::size_t>(e.point_a)];
    const Vec2 pb = mesh.points[static_cast<std::size_t>(e.point_b)];
    const double h = norm(pb - pa);
    if (!(l0 > 0.0) || !(h > 0.0)) {
      const auto id = [&](std::int32_t c) { return std::to_string(mesh.particle_id[static_cast<std::size_t>(c)]); };
      throw FileFormatError("particle mesh", "particles " + id(e.master) + " and " + id(e.slave) +
                                                 ": coincident centroids or a shared edge of zero length");
    }
    const Vec2 cm = centroid[static_cast<std::size_t>(e.master)];
    const Vec2 a_rel = pa - cm;
    const Vec2 b_rel = pb - cm;
    edge_[4 * b + 0] = a_rel.x;
    edge_[4 * b + 1] = a_rel.y;
    edge_[4 * b + 2] = b_rel.x;
    edge_[4 * b + 3] = b_rel.y;
    e0x_[b] = d.x / l0;
    e0y_[b] = d.y / l0;
    l0_[b] = l0;

    // Cross-section per unit thickness: width b_w, A = b_w·1, I = b_w³/12.
    const double bw = cfg.width_factor * h;
    const double A = bw;
    const double I = bw * bw * bw / 12.0;
    const double Phi = 12.0 * cfg.E * I / (cfg.shear_factor * G * A * l0 * l0);
    k_axial_[b] = cfg.E * A / l0;
    k_bend_[b] = cfg.E * I / (l0 * (1.0 + Phi));
    phi_[b] = Phi;

    eps_th_[b] = draw_threshold(cfg, cfg.eps_th, mix(seed, 2 * b));
    theta_th_[b] = draw_threshold(cfg, cfg.theta_th, mix(seed, 2 * b + 1));
  }
}

// ---------------------------------------------------------------- the step

std::size_t BeamBondModel::update(const PoseView& pose, std::span<BondForce> out) {
  if (pose.count < particle_count_ || out.size() < size())
    throw Error(ExitCode::internal, "beam bonds: pose or output arrays smaller than the model");
  const auto nb = static_cast<std::ptrdiff_t>(size());
  std::size_t detached = 0;

  // Small bond sets run serially: a parallel region costs more than it saves.
#pragma omp parallel for schedule(static) reduction(+ : detached) if (nb > 4096)
  for (std::ptrdiff_t bi = 0; bi < nb; ++bi) {
    const auto b = static_cast<std::size_t>(bi);
    if (broken_[b] != 0) {
      out[b] = BondForce{};
      continue;
    }
    const auto m = static_cast<std::size_t>(master_[b]);
    const auto s = static_cast<std::size_t>(slave_[b]);
    const Vec2 d{pose.x[s] - pose.x[m], pose.y[s] - pose.y[m]};
    const double l = norm(d);
    if (!(l > 1e-9 * l0_[b])) {
      // Centres (nearly) coincide: the chord has no direction. No beam
      // survives such a collapse; release what it last held.
      broken_[b] = 1;
      break_mode_[b] = 1;
      dissipated_[b] += energy_[b];
      energy_[b] = 0.0;
      p_[b] = 0.0;
      out[b] = BondForce{};
      ++detached;
      continue;
    }
    const Vec2 e = d / l;
    const Vec2 n = perp(e);
    const Vec2 e0{e0x_[b], e0y_[b]};
    // Chord rotation since t = 0 and end rotations relative to the chord,
    // wrapped to (−π, π] so that a rigid turn of the pair leaves them zero.
    const double alpha = std::atan2(cross(e0, e), dot(e0, e));
    const double th_m = wrap_angle(pose.theta[m] - alpha);
    const double th_s = wrap_angle(pose.theta[s] - alpha);

    const double dl = l - l0_[b];
    const double eps = dl / l0_[b];
    const double Phi = phi_[b];
    const double N = k_axial_[b] * dl;
    const double M_m = k_bend_[b] * ((4.0 + Phi) * th_m + (2.0 - Phi) * th_s);
    const double M_s = k_bend_[b] * ((2.0 - Phi) * th_m + (4.0 + Phi) * th_s);
    const double V = (M_m + M_s) / l;
    const double energy = 0.5 * (N * dl + M_m * th_m + M_s * th_s);

    // Breaking rule of Kun & Herrmann (1996) and D'Addetta, Kun & Ramm (2002).
    const double eps_rule = break_in_compression_ ? eps : std::max(eps, 0.0);
    const double ratio = eps_rule / eps_th_[b];
    const double strain_term = ratio * ratio;
    const double rotation_term = std::max(std::abs(th_m), std::abs(th_s)) / theta_th_[b];
    const double p = strain_term + rotation_term;
    if (p >= 1.0) {
      broken_[b] = 1;
      break_mode_[b] = strain_term >= rotation_term ? 1 : 2;
      dissipated_[b] += energy;
      energy_[b] = 0.0;
      p_[b] = 0.0;
      out[b] = BondForce{};
      ++detached;
      continue;
    }
    p_[b] = p;
    energy_[b] = energy;
    out[b].force_on_slave = n * V - e * N;
    out[b].moment_on_master = -M_m;
    out[b].moment_on_slave = -M_s;
  }
  return detached;
}

// ---------------------------------------------------------------- queries

double BeamBondModel::elastic_energy() const {
  double sum = 0.0;
  for (double w : energy_) sum += w;
  return sum;
}

double BeamBondModel::dissipated_energy() const {
  double sum = 0.0;
  for (double w : dissipated_) sum += w;
  return sum;
}

BondCensus BeamBondModel::census() const {
  BondCensus c;
  for (std::uint8_t f : broken_) (f != 0 ? c.broken : c.intact_elastic) += 1;
  return c;
}

void BeamBondModel::add_stiffness(std::span<double> k_translation, std::span<double> k_rotation) const {
  if (k_translation.size() < particle_count_ || k_rotation.size() < particle_count_)
    throw Error(ExitCode::internal, "beam bonds: stiffness arrays smaller than the particle count");
  for (std::size_t b = 0; b < size(); ++b) {
    if (broken_[b] != 0) continue;
    // Translational: the stiffer of axial EA/l0 and transverse 12EI/(l0³(1+Φ))
    // = 12 k_b/l0²; rotational: the diagonal end-rotation entry (4+Φ) k_b.
    const double kt = std::max(k_axial_[b], 12.0 * k_bend_[b] / (l0_[b] * l0_[b]));
    const double kr = (4.0 + phi_[b]) * k_bend_[b];
    for (const auto p : {static_cast<std::size_t>(master_[b]), static_cast<std::size_t>(slave_[b])}) {
      k_translation[p] += kt;
      k_rotation[p] += kr;
    }
  }
}

void BeamBondModel::export_bonds(BondExport& out) const {
  const std::size_t n = size();
  out = BondExport{};
  out.master = master_;
  out.slave = slave_;
  out.state.resize(n);
  out.mode.resize(n);
  out.mean_kappa.resize(n);
  for (std::size_t b = 0; b < n; ++b) {
    out.state[b] = broken_[b] != 0 ? 2 : 0;
    out.mode[b] = break_mode_[b];
    out.mean_kappa[b] = broken_[b] != 0 ? 1.0 : p_[b];
  }
  out.edge = edge_;
}

// ---------------------------------------------------------------- checkpoint

std::uint64_t BeamBondModel::setup_fingerprint() const {
  std::uint64_t h = fnv1a64_bytes(master_.data(), master_.size() * sizeof(std::int32_t));
  h = fnv1a64_bytes(slave_.data(), slave_.size() * sizeof(std::int32_t), h);
  for (const std::vector<double>* v : {&e0x_, &e0y_, &l0_, &k_axial_, &k_bend_, &phi_, &eps_th_, &theta_th_, &edge_})
    h = fnv1a64_bytes(v->data(), v->size() * sizeof(double), h);
  const std::uint64_t rule[2] = {particle_count_, break_in_compression_ ? 1u : 0u};
  return fnv1a64_bytes(rule, sizeof rule, h);
}

void BeamBondModel::save_state(Snapshot& s) const {
  s.put(kSetup, std::vector<std::int64_t>{static_cast<std::int64_t>(size()),
                                          std::bit_cast<std::int64_t>(setup_fingerprint())});
  s.put(kBroken, std::vector<std::int32_t>(broken_.begin(), broken_.end()));
  s.put(kBreakMode, std::vector<std::int32_t>(break_mode_.begin(), break_mode_.end()));
  s.put(kEnergy, energy_);
  s.put(kDissipated, dissipated_);
}

void BeamBondModel::load_state(const Snapshot& s) {
  const std::size_t nb = size();
  const std::vector<std::int64_t>& setup = s.i64(kSetup, 2);
  if (setup[0] != static_cast<std::int64_t>(nb))
    s.refuse(kSetup, "holds " + std::to_string(setup[0]) + " beams, the mesh has " + std::to_string(nb));
  if (std::bit_cast<std::uint64_t>(setup[1]) != setup_fingerprint())
    s.refuse(kSetup, "checkpoint belongs to another set-up (mesh, seed or beam parameters differ)");
  const std::vector<std::int32_t>& broken = s.i32(kBroken, nb);
  const std::vector<std::int32_t>& mode = s.i32(kBreakMode, nb);
  const std::vector<double>& energy = s.f64(kEnergy, nb);
  const std::vector<double>& dissipated = s.f64(kDissipated, nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const std::string beam = "beam " + std::to_string(b);
    if (broken[b] != 0 && broken[b] != 1)
      s.refuse(kBroken, beam + " has " + std::to_string(broken[b]) + " (0 intact, 1 broken)");
    if (mode[b] < 0 || mode[b] > 2 || (broken[b] == 0) != (mode[b] == 0))
      s.refuse(kBreakMode,
             beam + " has " + std::to_string(mode[b]) + (broken[b] == 0 ? " but is intact (0)" : " but is broken (1 or 2)"));
    if (!std::isfinite(energy[b]) || (broken[b] != 0 && energy[b] != 0.0))
      s.refuse(kEnergy, beam + ": " + std::to_string(energy[b]) + " J/m is not finite, or stored by a broken beam");
    if (!std::isfinite(dissipated[b])) s.refuse(kDissipated, beam + " is not finite");
  }
  std::copy(broken.begin(), broken.end(), broken_.begin());
  std::copy(mode.begin(), mode.end(), break_mode_.begin());
  energy_ = energy;
  dissipated_ = dissipated;
  std::fill(p_.begin(), p_.end(), 0.0);
}

void BeamBondModel::load_legacy_blob(std::string_view in, const std::string& file) {
  if (in.substr(0, kLegacyMagic.size()) != kLegacyMagic)
    throw FileFormatError(file, "beam bond state: not a dem-beam-bonds-state 1 record");
  std::size_t at = kLegacyMagic.size();
  std::uint64_t count = 0;
  if (in.size() - at < sizeof count) throw FileFormatError(file, "beam bond state: record is truncated");
  std::memcpy(&count, in.data() + at, sizeof count);
  at += sizeof count;
  if (count != size())
    throw FileFormatError(file, "beam bond state: holds " + std::to_string(count) + " beams, the mesh has " +
                                    std::to_string(size()));
  std::vector<std::uint8_t> broken(size()), mode(size());
  std::vector<double> energy(size()), dissipated(size());
  get_legacy_array(in, at, broken, file);
  get_legacy_array(in, at, mode, file);
  get_legacy_array(in, at, energy, file);
  get_legacy_array(in, at, dissipated, file);
  if (at != in.size()) throw FileFormatError(file, "beam bond state: trailing bytes after the record");
  // The blob had no fingerprint: it is taken to be of this set-up (the run's
  // config hash, checked by the restart, pins mesh, seed and parameters).
  Snapshot s;
  s.put(kSetup, std::vector<std::int64_t>{static_cast<std::int64_t>(size()),
                                          std::bit_cast<std::int64_t>(setup_fingerprint())});
  s.put(kBroken, std::vector<std::int32_t>(broken.begin(), broken.end()));
  s.put(kBreakMode, std::vector<std::int32_t>(mode.begin(), mode.end()));
  s.put(kEnergy, std::move(energy));
  s.put(kDissipated, std::move(dissipated));
  s.set_file(file + " (bond state blob of the previous version)");
  load_state(s);
}

} // namespace dem
