// The beam state as named snapshot records (beam_setup, beam_broken,
// beam_break_mode, beam_energy, beam_dissipated; docs/solver.md, "Bond model
// records") and the reader of the previous version's blob
// ("dem-beam-bonds-state 1", tests/bonds/data/legacy_beam_state_v1.bin,
// written by LegacyBeamCase of tests/bonds/legacy_state_fixture.hpp).
#include "libdem/bonds/beam_bonds.hpp"
#include "libdem/core/error.hpp"
#include "libdem/core/output.hpp"

#include "tests/bonds/legacy_state_fixture.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <vector>

using namespace dem;
using dem::test::LegacyBeamCase;
using dem::test::legacy_refusal;
using dem::test::records;
using dem::test::refusal;
using dem::test::state_bytes;

namespace {

constexpr const char* kFile = dem::test::kStateFile;

// The previous version's blob for this state.
std::string legacy_blob(const Snapshot& s) {
  std::string out = "dem-beam-bonds-state 1\n";
  const std::uint64_t count = static_cast<std::uint64_t>(s.i64("beam_setup")[0]);
  out.append(reinterpret_cast<const char*>(&count), sizeof count);
  for (const char* name : {"beam_broken", "beam_break_mode"})
    for (std::int32_t v : s.i32(name)) out.push_back(static_cast<char>(v));
  for (const char* name : {"beam_energy", "beam_dissipated"}) {
    const std::vector<double>& v = s.f64(name);
    out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }
  return out;
}

std::vector<BondForce> one_update(BeamBondModel& m, double stretch) {
  const LegacyBeamCase c;
  dem::test::Poses pose(c.mesh);
  for (std::size_t i = 0; i < pose.x.size(); ++i) pose.x[i] *= 1.0 + stretch;
  std::vector<BondForce> out(m.size());
  m.update(pose.view(), out);
  return out;
}

} // namespace

TEST_CASE("beam state: the named records round-trip bit for bit and the run continues identically", "[beams][state]") {
  const LegacyBeamCase c;
  BeamBondModel a(c.mesh, c.cfg, c.seed), b(c.mesh, c.cfg, c.seed);
  c.drive(a);
  const Snapshot s = records(a);
  const std::size_t n = a.size();
  CHECK(s.i64("beam_setup", 2)[0] == static_cast<std::int64_t>(n));
  const std::vector<std::int32_t>& broken = s.i32("beam_broken", n);
  std::size_t count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    CHECK(broken[k] == (a.intact(k) ? 0 : 1));
    count += broken[k] != 0 ? 1 : 0;
  }
  REQUIRE(count > 0);
  REQUIRE(count < n);
  CHECK(s.i32("beam_break_mode", n).size() == n);
  CHECK(s.f64("beam_energy", n).size() == n);
  CHECK(s.f64("beam_dissipated", n).size() == n);

  b.load_state(s);
  CHECK(state_bytes(b) == state_bytes(a));
  CHECK(b.census().broken == count);
  CHECK(b.elastic_energy() == a.elastic_energy());
  CHECK(b.dissipated_energy() == a.dissipated_energy());
  const std::vector<BondForce> fa = one_update(a, 7e-5), fb = one_update(b, 7e-5);
  CHECK(std::memcmp(fa.data(), fb.data(), fa.size() * sizeof(BondForce)) == 0);
  CHECK(state_bytes(b) == state_bytes(a));
}

TEST_CASE("beam state: the previous version's blob loads to the state today's code reaches", "[beams][state][legacy]") {
  const std::string blob = read_file(std::string(DEM_SOURCE_DIR) + "/tests/bonds/data/legacy_beam_state_v1.bin");
  REQUIRE(blob.rfind("dem-beam-bonds-state 1\n", 0) == 0);
  const LegacyBeamCase c;
  BeamBondModel today(c.mesh, c.cfg, c.seed), restored(c.mesh, c.cfg, c.seed);
  c.drive(today);
  restored.load_legacy_blob(blob, kFile);
  CHECK(state_bytes(restored) == state_bytes(today));
  CHECK(legacy_blob(records(restored)) == blob);

  // Truncated, extended, another magic or another mesh: refused, naming the file.
  for (std::size_t len : {std::size_t{0}, std::size_t{20}, std::size_t{30}, blob.size() / 2, blob.size() - 1})
    CHECK_THAT(legacy_refusal(restored, std::string_view(blob).substr(0, len)),
               Catch::Contains(kFile) && Catch::Contains("beam bond state"));
  CHECK_THAT(legacy_refusal(restored, blob + "x"), Catch::Contains("trailing bytes"));
  CHECK_THAT(legacy_refusal(restored, "dem-interface-bonds-state 1\n"), Catch::Contains("not a dem-beam-bonds-state 1"));
  BeamBondModel small(testing::rectangle_pair(0.01, 0.01), c.cfg, 1);
  CHECK_THAT(legacy_refusal(small, blob), Catch::Contains("holds 82 beams, the mesh has 1"));
  // A broken flag of 2 is refused at the record the value went to.
  std::string bad = blob;
  bad[23 + 8 + 3] = 2;
  CHECK_THAT(legacy_refusal(restored, bad), Catch::Contains("'beam_broken'") && Catch::Contains("previous version"));
}

TEST_CASE("beam state: a missing record, a wrong length, another set-up or an invalid value is refused",
          "[beams][state]") {
  const LegacyBeamCase c;
  BeamBondModel a(c.mesh, c.cfg, c.seed), fresh(c.mesh, c.cfg, c.seed);
  c.drive(a);
  const Snapshot s = records(a);
  std::size_t broken_beam = 0, intact_beam = 0;
  for (std::size_t k = 0; k < a.size(); ++k) (a.intact(k) ? intact_beam : broken_beam) = k;
  REQUIRE(!a.intact(broken_beam));
  REQUIRE(a.intact(intact_beam));
  auto edited = [&](const std::string& name, auto v) {
    Snapshot e = s;
    e.put(name, std::move(v));
    return e;
  };
  SECTION("missing or of the wrong length or type") {
    Snapshot no_energy;
    no_energy.put("beam_setup", s.i64("beam_setup"));
    no_energy.put("beam_broken", s.i32("beam_broken"));
    no_energy.put("beam_break_mode", s.i32("beam_break_mode"));
    no_energy.put("beam_dissipated", s.f64("beam_dissipated"));
    no_energy = Snapshot::decode(no_energy.encode(), kFile);
    CHECK_THAT(refusal(fresh, no_energy), Catch::Contains(kFile) && Catch::Contains("'beam_energy' is missing"));
    std::vector<std::int32_t> mode = s.i32("beam_break_mode");
    mode.pop_back();
    CHECK_THAT(refusal(fresh, edited("beam_break_mode", mode)),
               Catch::Contains(kFile) && Catch::Contains("'beam_break_mode' has 81 entries, expected 82"));
    CHECK_THAT(refusal(fresh, edited("beam_dissipated", std::vector<std::int64_t>(82, 0))),
               Catch::Contains("'beam_dissipated' is i64, expected f64"));
  }
  SECTION("another mesh or seed") {
    BeamBondModel small(testing::rectangle_pair(0.01, 0.01), c.cfg, 1);
    CHECK_THAT(refusal(small, s), Catch::Contains("'beam_setup'") && Catch::Contains("holds 82 beams, the mesh has 1"));
    BeamBondModel other_seed(c.mesh, c.cfg, c.seed + 1); // other thresholds
    CHECK_THAT(refusal(other_seed, s), Catch::Contains(kFile) && Catch::Contains("'beam_setup'") &&
                                          Catch::Contains("another set-up"));
    BeamConfig tension_only = c.cfg;
    tension_only.break_in_compression = false;
    BeamBondModel other_rule(c.mesh, tension_only, c.seed);
    CHECK_THAT(refusal(other_rule, s), Catch::Contains("another set-up"));
  }
  SECTION("invalid values") {
    std::vector<std::int32_t> broken = s.i32("beam_broken");
    broken[intact_beam] = 3;
    CHECK_THAT(refusal(fresh, edited("beam_broken", broken)), Catch::Contains("'beam_broken'"));
    std::vector<std::int32_t> mode = s.i32("beam_break_mode");
    mode[intact_beam] = 1; // an intact beam with a break mode
    CHECK_THAT(refusal(fresh, edited("beam_break_mode", mode)), Catch::Contains("'beam_break_mode'"));
    mode = s.i32("beam_break_mode");
    mode[broken_beam] = 0; // a broken beam without one
    CHECK_THAT(refusal(fresh, edited("beam_break_mode", mode)), Catch::Contains("'beam_break_mode'"));
    mode[broken_beam] = 3;
    CHECK_THAT(refusal(fresh, edited("beam_break_mode", mode)), Catch::Contains("'beam_break_mode'"));
    std::vector<double> energy = s.f64("beam_energy");
    energy[broken_beam] = 1e-3; // a broken beam stores nothing
    CHECK_THAT(refusal(fresh, edited("beam_energy", energy)), Catch::Contains("'beam_energy'"));
    energy = s.f64("beam_energy");
    energy[intact_beam] = std::nan("");
    CHECK_THAT(refusal(fresh, edited("beam_energy", energy)), Catch::Contains("'beam_energy'"));
    std::vector<double> dissipated = s.f64("beam_dissipated");
    dissipated[0] = INFINITY;
    CHECK_THAT(refusal(fresh, edited("beam_dissipated", dissipated)), Catch::Contains("'beam_dissipated'"));
  }
  CHECK(refusal(fresh, s).empty());
  CHECK(state_bytes(fresh) == state_bytes(a));
}
