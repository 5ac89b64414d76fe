#include "libdem/core/hash.hpp"

#include <catch2/catch.hpp>

// The project's one hash (core/hash.hpp) against the published FNV-1a 64
// test vectors (Fowler, Noll, Vo: the offset basis for the empty input).
TEST_CASE("fnv1a64 gives the published FNV-1a 64 values", "[hash]") {
  CHECK(dem::fnv1a64("") == 0xcbf29ce484222325ULL);
  CHECK(dem::fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
  CHECK(dem::fnv1a64("foobar") == 0x85944171f73967e8ULL);
  // Chaining: hashing "foo" then "bar" from its result is hashing "foobar".
  CHECK(dem::fnv1a64("bar", dem::fnv1a64("foo")) == dem::fnv1a64("foobar"));
}
