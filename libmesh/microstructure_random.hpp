#pragma once
// The microstructure's random numbers: a SplitMix64 stream with its own
// uniform mapping, so that the same seed gives the same arrangement on every
// platform and standard library (std::uniform_real_distribution is
// implementation-defined). Independent purposes (macro seeds, angles, scale
// scatter, aggregate shapes, positions) draw from separate streams, so adding
// a draw to one does not shift the others.
#include "libdem/core/hash.hpp"

#include <cstdint>
#include <string_view>

namespace dem::micro {

class Rng {
public:
  // `purpose` names the stream: Rng(seed, "macro-seeds").
  Rng(std::uint64_t seed, std::string_view purpose) : state_(fnv1a64(purpose, seed)) { next(); }
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform on [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  // Uniform integer in [a, b].
  long long integer(long long a, long long b) {
    return a + static_cast<long long>(next() % static_cast<std::uint64_t>(b - a + 1));
  }

private:
  std::uint64_t state_;
};

} // namespace dem::micro
