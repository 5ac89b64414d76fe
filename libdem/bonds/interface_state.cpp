// Interface bonds: the bond state in checkpoints and snapshots (its own binary
// record format) and the fingerprint of the set-up it belongs to.
#include "libdem/bonds/interface_bonds.hpp"
#include "libdem/core/error.hpp"
#include "libdem/core/hash.hpp"

#include <cstring>

namespace dem {

namespace {
// Format 3: format 2 (compact point history) plus the records of the resting
// bonds (state 3), appended in bond order. A format-2 record has no resting
// bonds and is read as such. Format 1 stored seven per-point arrays and the
// points' last displacements; it cannot be converted exactly (the last ū, Δ
// of a yielded bond were not kept), so it is refused.
constexpr std::string_view kStateMagic = "dem-interface-bonds-state 3\n";
constexpr std::string_view kStateMagic2 = "dem-interface-bonds-state 2\n";
constexpr std::string_view kStatePrefix = "dem-interface-bonds-state ";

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
  std::uint64_t h = fnv1a64_bytes(hot_.data(), hot_.size() * sizeof(BondHot));
  for (std::size_t b = 0; b < size(); ++b) {
    const InterfaceLaw L = law(b);
    const double v[] = {L.K_n, L.K_t, L.sigma_n_max, L.sigma_t_max, L.tan_gamma, L.tan_phi, L.tan_psi,
                        L.du_n_plastic, L.du_t_plastic};
    h = fnv1a64_bytes(v, sizeof v, h);
  }
  return fnv1a64_bytes(&n_ip_, sizeof n_ip_, h);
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
