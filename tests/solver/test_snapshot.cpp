// The snapshot format: byte-exact round trip; truncated, corrupted and
// hostile files are rejected with a clear error, never a crash.
#include "libdem/core/hash.hpp"
#include "libdem/core/error.hpp"
#include "libdem/io/snapshot.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cstring>

using namespace dem;

namespace {

std::string sample_bytes() {
  Snapshot s;
  s.put_text("format", "dem2d-snapshot");
  s.put("time", std::vector<double>{1.5, 2e-7});
  s.put("step", std::vector<std::int64_t>{42});
  s.put("phase", std::vector<std::int32_t>{0, 1, 1});
  return s.encode();
}

// Rewrites the trailing checksum so that only the intended defect remains.
std::string reseal(std::string b) {
  const std::uint64_t h = fnv1a64(std::string_view(b).substr(0, b.size() - 8));
  std::memcpy(b.data() + b.size() - 8, &h, 8);
  return b;
}

std::string rejection(const std::string& bytes) {
  try {
    Snapshot::decode(bytes, "bad.dsnap");
  } catch (const FileFormatError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST_CASE("snapshot round trip is byte-exact", "[solver][snapshot]") {
  const std::string b = sample_bytes();
  const Snapshot s = Snapshot::decode(b, "a.dsnap");
  CHECK(s.text("format") == "dem2d-snapshot");
  CHECK(s.f64("time", 2)[1] == 2e-7);
  CHECK(s.i64("step", 1)[0] == 42);
  CHECK(s.i32("phase", 3)[2] == 1);
  CHECK(s.encode() == b);
  CHECK_THROWS_AS(s.f64("step"), FileFormatError); // wrong type
  CHECK_THROWS_AS(s.f64("time", 3), FileFormatError); // wrong length
  CHECK_THROWS_AS(s.text("missing"), FileFormatError);
}

TEST_CASE("snapshot reader rejects truncated, corrupted and hostile files", "[solver][snapshot]") {
  const std::string b = sample_bytes();
  for (std::size_t len = 0; len < b.size(); ++len) CHECK_FALSE(rejection(b.substr(0, len)).empty());
  for (std::size_t at = 0; at < b.size(); ++at) {
    std::string c = b;
    c[at] = static_cast<char>(c[at] ^ 0x5a);
    CHECK_FALSE(rejection(c).empty());
  }
  CHECK(rejection(b.substr(0, b.size() - 1)).find("bad.dsnap: ") == 0);

  std::string v = b;
  v[8] = 2; // version 2
  CHECK(rejection(reseal(v)).find("version 2 is not supported") != std::string::npos);

  // A record claiming 2^60 doubles: refused before any allocation.
  std::string h = b;
  const std::size_t name_at = h.find("time");
  REQUIRE(name_at != std::string::npos);
  const std::uint64_t huge = std::uint64_t{1} << 60;
  std::memcpy(h.data() + name_at + 4 + 1, &huge, 8);
  CHECK(rejection(reseal(h)).find("longer than the file") != std::string::npos);

  CHECK(rejection("DEM2DSNQ" + b.substr(8)).find("bad magic") != std::string::npos);
}

TEST_CASE("a snapshot of another mesh or integrator is refused on load", "[solver][snapshot]") {
  SolverSettings s;
  auto a = test::make_solver(square_grid_mesh(2, 2, 0.01, 0.001), s);
  Snapshot snap;
  a->save_state(snap);
  const Snapshot back = Snapshot::decode(snap.encode(), "a.dsnap");
  auto other_mesh = test::make_solver(square_grid_mesh(2, 2, 0.02, 0.001), s);
  CHECK_THROWS_AS(other_mesh->load_state(back), FileFormatError);
  s.scheme = Scheme::verlet;
  auto other_scheme = test::make_solver(square_grid_mesh(2, 2, 0.01, 0.001), s);
  CHECK_THROWS_AS(other_scheme->load_state(back), FileFormatError);
}
