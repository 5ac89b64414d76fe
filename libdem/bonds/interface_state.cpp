// Interface bonds: the bond state as named snapshot records (checkpoints and
// snapshots; docs/solver.md, "Bond model records"), the reader of the blob
// the version before them wrote (formats 2 and 3), and the fingerprint of the
// set-up a state belongs to.
#include "libdem/bonds/interface_bonds.hpp"
#include "libdem/core/error.hpp"
#include "libdem/core/hash.hpp"

#include <bit>
#include <cmath>
#include <cstring>

namespace dem {

namespace {

// The records, in the order they are written.
constexpr const char* kSetup = "interface_setup";                    // i64[3]: bonds, n_ip, fingerprint
constexpr const char* kState = "interface_state";                    // i32[B]: 0 … 3
constexpr const char* kLast[4] = {"interface_last_un", "interface_last_ut", "interface_last_dn",
                                  "interface_last_dt"};              // f64[B] each, m
constexpr const char* kDissipated = "interface_dissipated";          // f64[B], J/m
constexpr const char* kHistory = "interface_point_history";          // f64[3 n_ip B]
constexpr const char* kKappaSum[2] = {"interface_kappa_n_sum", "interface_kappa_t_sum"}; // f64[B], 1
constexpr const char* kBlockDissipated = "interface_block_dissipated"; // f64[⌈B/512⌉], J/m
constexpr const char* kRestingBonds = "interface_resting_bonds";     // i64[R]: ascending bond indices
constexpr const char* kRestingValues = "interface_resting";          // f64[12 R]
// The fields of one resting bond in interface_resting, in this order.
constexpr std::size_t kRestingFields = 12;

// The f64 record `name` of length n, every value finite.
const std::vector<double>& finite_f64(const Snapshot& s, const char* name, std::size_t n) {
  const std::vector<double>& v = s.f64(name, n);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) s.refuse(name, "entry " + std::to_string(i) + " is not finite");
  return v;
}

// The legacy blob (format 2 and 3): "dem-interface-bonds-state N\n", then
// u64 bonds, u64 n_ip, u64 fingerprint, u8 state[B], f64 ū_n[B], ū_t[B],
// Δ_n[B], Δ_t[B], dissipated[B], history[3 n_ip B], Σκ_n[B], Σκ_t[B],
// block_dissipated[⌈B/512⌉]; format 3 adds u64 R and R records of the 12
// doubles of a resting bond, in bond order. Host byte order (little-endian).
constexpr std::string_view kLegacyMagic3 = "dem-interface-bonds-state 3\n";
constexpr std::string_view kLegacyMagic2 = "dem-interface-bonds-state 2\n";
constexpr std::string_view kLegacyPrefix = "dem-interface-bonds-state ";

[[noreturn]] void refuse_legacy(const std::string& file, const std::string& what) {
  throw FileFormatError(file, "interface bond state: " + what);
}

struct LegacyReader {
  std::string_view in;
  const std::string& file;
  std::size_t pos = 0;
  void need(std::size_t n) const {
    if (in.size() - pos < n) refuse_legacy(file, "truncated checkpoint");
  }
  std::uint64_t count() {
    need(sizeof(std::uint64_t));
    std::uint64_t n = 0;
    std::memcpy(&n, in.data() + pos, sizeof n);
    pos += sizeof n;
    return n;
  }
  std::vector<double> doubles(std::size_t n) {
    need(n * sizeof(double));
    std::vector<double> v(n);
    if (n > 0) std::memcpy(v.data(), in.data() + pos, n * sizeof(double));
    pos += n * sizeof(double);
    return v;
  }
};

} // namespace

std::uint64_t InterfaceBondModel::compute_setup_fingerprint() const {
  static_assert(sizeof(BondHot) == 96, "BondHot must have no padding (it is hashed as bytes)");
  std::uint64_t h = fnv1a64_bytes(hot_.data(), hot_.size() * sizeof(BondHot));
  for (std::size_t b = 0; b < size(); ++b) {
    const InterfaceLaw L = law(b);
    const double v[] = {L.K_n, L.K_t, L.sigma_n_max, L.sigma_t_max, L.tan_gamma, L.tan_phi, L.tan_psi,
                        L.du_n_plastic, L.du_t_plastic};
    h = fnv1a64_bytes(v, sizeof v, h);
  }
  return fnv1a64_bytes(&n_ip_, sizeof n_ip_, h);
}

void InterfaceBondModel::save_state(Snapshot& s) const {
  static_assert(sizeof(Resting) == kRestingFields * sizeof(double), "interface_resting writes every field of Resting");
  const std::size_t nb = size();
  s.put(kSetup, std::vector<std::int64_t>{static_cast<std::int64_t>(nb), static_cast<std::int64_t>(n_ip_),
                                          std::bit_cast<std::int64_t>(setup_fingerprint())});
  s.put(kState, std::vector<std::int32_t>(state_.begin(), state_.end()));
  std::vector<double> field(nb);
  const double VirginState::*last[4] = {&VirginState::un, &VirginState::ut, &VirginState::dn, &VirginState::dt};
  for (int f = 0; f < 4; ++f) {
    for (std::size_t b = 0; b < nb; ++b) field[b] = virgin_[b].*last[f];
    s.put(kLast[f], field);
  }
  s.put(kDissipated, dissipated_);
  s.put(kHistory, std::vector<double>(history(0), history(0) + history_doubles()));
  const double KappaShares::*share[2] = {&KappaShares::n, &KappaShares::t};
  for (int f = 0; f < 2; ++f) {
    for (std::size_t b = 0; b < nb; ++b) field[b] = shares_[b].*share[f];
    s.put(kKappaSum[f], field);
  }
  s.put(kBlockDissipated, block_dissipated_);
  std::vector<std::int64_t> ids;
  std::vector<double> rest;
  for (std::size_t b = 0; b < nb; ++b) {
    if (state_[b] != kResting) continue;
    const Resting& r = resting_[b];
    ids.push_back(static_cast<std::int64_t>(b));
    rest.insert(rest.end(), {r.un, r.ut, r.dn, r.dt, r.S_n, r.S_t, r.X_n, r.X_t, r.Q_n, r.Q_t, r.m1, r.m2});
  }
  s.put(kRestingBonds, std::move(ids));
  s.put(kRestingValues, std::move(rest));
}

void InterfaceBondModel::load_state(const Snapshot& s) {
  const std::size_t nb = size();
  // Everything is checked before the model is touched.
  const std::vector<std::int64_t>& setup = s.i64(kSetup, 3);
  if (setup[0] != static_cast<std::int64_t>(nb) || setup[1] != static_cast<std::int64_t>(n_ip_))
    s.refuse(kSetup,
           "checkpoint has " + std::to_string(setup[0]) + " bonds with " + std::to_string(setup[1]) +
               " points, the model " + std::to_string(nb) + " with " + std::to_string(n_ip_));
  if (std::bit_cast<std::uint64_t>(setup[2]) != setup_fingerprint())
    s.refuse(kSetup, "checkpoint belongs to another set-up (mesh, seed or bond parameters differ)");
  const std::vector<std::int32_t>& state = s.i32(kState, nb);
  for (std::size_t b = 0; b < nb; ++b)
    if (state[b] < kVirgin || state[b] > kResting)
      s.refuse(kState,
             "bond " + std::to_string(b) + " has state " + std::to_string(state[b]) +
                 " (0 virgin, 1 yielded, 2 broken, 3 resting)");
  const std::vector<double>* last[4];
  for (int f = 0; f < 4; ++f) last[f] = &finite_f64(s, kLast[f], nb);
  const std::vector<double>& dissipated = finite_f64(s, kDissipated, nb);
  const std::vector<double>& hist = finite_f64(s, kHistory, history_doubles());
  for (std::size_t b = 0; b < nb; ++b)
    for (std::size_t k = 0; k < n_ip_; ++k) {
      const double ka = hist[3 * n_ip_ * b + 2 * n_ip_ + k];
      if (!(ka >= 0.0 && ka <= 1.0))
        s.refuse(kHistory,
               "kappa of bond " + std::to_string(b) + ", point " + std::to_string(k) + " is " +
                   std::to_string(ka) + ", outside [0, 1]");
    }
  const std::vector<double>* sums[2];
  for (int f = 0; f < 2; ++f) sums[f] = &finite_f64(s, kKappaSum[f], nb);
  const std::vector<double>& blocks = finite_f64(s, kBlockDissipated, block_dissipated_.size());
  const std::vector<std::int64_t>& ids = s.i64(kRestingBonds);
  std::size_t next = 0; // the resting bonds are exactly the bonds in state 3, ascending
  for (std::size_t b = 0; b < nb; ++b) {
    if (state[b] != kResting) continue;
    if (next >= ids.size() || ids[next] != static_cast<std::int64_t>(b))
      s.refuse(kRestingBonds,
             "does not list the resting bonds (state 3) in ascending order: bond " + std::to_string(b) +
                 (next < ids.size() ? " expected at entry " + std::to_string(next) + ", found " +
                                          std::to_string(ids[next])
                                    : " missing"));
    ++next;
  }
  if (next != ids.size())
    s.refuse(kRestingBonds,
           "lists " + std::to_string(ids.size()) + " bonds, " + std::to_string(next) + " are resting (state 3)");
  const std::vector<double>& rest = finite_f64(s, kRestingValues, kRestingFields * ids.size());

  for (std::size_t b = 0; b < nb; ++b) {
    state_[b] = static_cast<std::uint8_t>(state[b]);
    virgin_[b] = VirginState{(*last[0])[b], (*last[1])[b], (*last[2])[b], (*last[3])[b]};
    shares_[b] = KappaShares{(*sums[0])[b], (*sums[1])[b]};
    resting_[b] = Resting{};
  }
  dissipated_ = dissipated;
  if (!hist.empty()) std::memcpy(history(0), hist.data(), hist.size() * sizeof(double));
  block_dissipated_ = blocks;
  for (std::size_t r = 0; r < ids.size(); ++r) {
    const double* v = rest.data() + kRestingFields * r;
    resting_[static_cast<std::size_t>(ids[r])] =
        Resting{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11]};
  }
  recompute_elastic_total();
}

void InterfaceBondModel::load_legacy_blob(std::string_view in, const std::string& file) {
  // Format 3: format 2 (compact point history) plus the records of the
  // resting bonds (state 3), appended in bond order. A format-2 blob has no
  // resting bonds and is read as such. Format 1 stored seven per-point arrays
  // and the points' last displacements; it cannot be converted exactly (the
  // last ū, Δ of a yielded bond were not kept), so it is refused.
  const bool format2 = in.substr(0, kLegacyMagic2.size()) == kLegacyMagic2;
  if (!format2 && in.substr(0, kLegacyMagic3.size()) != kLegacyMagic3) {
    if (in.substr(0, kLegacyPrefix.size()) == kLegacyPrefix) {
      const std::string_view rest = in.substr(kLegacyPrefix.size());
      const std::string version(rest.substr(0, std::min(rest.find('\n'), std::size_t{16})));
      refuse_legacy(file, "checkpoint has format dem-interface-bonds-state " + version +
                      ", this dem reads formats 2 and 3 (the point history layout changed); "
                      "restart the run from the beginning with this version");
    }
    refuse_legacy(file, "not a dem-interface-bonds-state 3 record");
  }
  LegacyReader r{in, file, kLegacyMagic3.size()};
  const std::uint64_t nb = r.count(), nip = r.count();
  if (nb != size() || nip != n_ip_)
    refuse_legacy(file, "checkpoint has " + std::to_string(nb) +
                                              " bonds with " + std::to_string(nip) + " points, the model " +
                                              std::to_string(size()) + " with " + std::to_string(n_ip_));
  const std::uint64_t fingerprint = r.count();
  if (fingerprint != setup_fingerprint())
    refuse_legacy(file, "checkpoint belongs to another set-up (mesh, seed or bond parameters differ)");
  const std::size_t nblocks = block_dissipated_.size();
  const std::size_t fixed = kLegacyMagic3.size() + 3 * sizeof(std::uint64_t) + size() +
                            sizeof(double) * (7 * size() + history_doubles() + nblocks);
  std::uint64_t resting = 0; // records of resting bonds after the fixed part (format 3)
  if (!format2 && in.size() >= fixed + sizeof resting) std::memcpy(&resting, in.data() + fixed, sizeof resting);
  if (resting > size()) refuse_legacy(file, "more resting bonds than bonds");
  const std::size_t expected =
      format2 ? fixed : fixed + sizeof resting + resting * kRestingFields * sizeof(double);
  if (in.size() != expected)
    refuse_legacy(file, "checkpoint has " + std::to_string(in.size()) +
                                              " bytes, expected " + std::to_string(expected));
  // The blob as the named records, then the one checked path of load_state.
  Snapshot s;
  s.put(kSetup, std::vector<std::int64_t>{static_cast<std::int64_t>(nb), static_cast<std::int64_t>(nip),
                                          std::bit_cast<std::int64_t>(fingerprint)});
  r.need(size());
  std::vector<std::int32_t> state(size());
  std::vector<std::int64_t> ids;
  for (std::size_t b = 0; b < size(); ++b) {
    state[b] = static_cast<unsigned char>(in[r.pos + b]);
    if (state[b] > kResting || (format2 && state[b] == kResting))
      refuse_legacy(file, "invalid bond state");
    if (state[b] == kResting) ids.push_back(static_cast<std::int64_t>(b));
  }
  r.pos += size();
  if (ids.size() != resting)
    refuse_legacy(file, "resting records do not match the bond states");
  s.put(kState, std::move(state));
  for (const char* name : kLast) s.put(name, r.doubles(size()));
  s.put(kDissipated, r.doubles(size()));
  s.put(kHistory, r.doubles(history_doubles()));
  for (const char* name : kKappaSum) s.put(name, r.doubles(size()));
  s.put(kBlockDissipated, r.doubles(nblocks));
  if (!format2) r.count();
  s.put(kRestingValues, r.doubles(kRestingFields * ids.size()));
  s.put(kRestingBonds, std::move(ids));
  if (r.pos != in.size()) refuse_legacy(file, "trailing bytes");
  // (A value load_state refuses is reported at the record it went to.)
  s.set_file(file + " (bond state blob of the previous version)");
  load_state(s);
}

} // namespace dem
