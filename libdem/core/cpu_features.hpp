#pragma once
// Run-time CPU feature tests for the code paths compiled more than once
// (baseline x86-64, the "avx2" target: gear.cpp, verlet.cpp,
// interface_bonds.cpp; the "avx512f,avx512dq" target: the n_ip = 8 yielded
// interface update). Every path gives the same bits (no FMA contraction
// anywhere: -ffp-contract=off in CMakeLists.txt), so the choice changes
// only the speed.
//
// The CPU is asked once per process. The level can be capped, for A/B
// measurements and for the tests that compare the paths: by the environment
// variable DEM_SIMD (baseline | avx2 | avx512, read at the first call) or by
// set_simd_limit(). Change it only between steps, never while a step runs.
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define DEM_HAVE_CPU_FEATURES 1
#include <cstdlib>
#include <cstring>

namespace dem {

enum class SimdLevel : int { baseline = 0, avx2 = 1, avx512 = 2 };

namespace detail {
inline SimdLevel detected_simd_level() {
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq")) return SimdLevel::avx512;
  if (__builtin_cpu_supports("avx2")) return SimdLevel::avx2;
  return SimdLevel::baseline;
}
inline SimdLevel limit_from_environment() {
  const char* v = std::getenv("DEM_SIMD");
  if (v == nullptr || *v == '\0') return SimdLevel::avx512;
  if (std::strcmp(v, "baseline") == 0) return SimdLevel::baseline;
  if (std::strcmp(v, "avx2") == 0) return SimdLevel::avx2;
  return SimdLevel::avx512; // "avx512" or anything else: no cap
}
inline SimdLevel& simd_level_in_use() {
  static SimdLevel level = [] {
    const SimdLevel cpu = detected_simd_level(), cap = limit_from_environment();
    return static_cast<int>(cap) < static_cast<int>(cpu) ? cap : cpu;
  }();
  return level;
}
} // namespace detail

// The widest path this process takes.
inline SimdLevel simd_level() { return detail::simd_level_in_use(); }
// Caps the level at `cap` (never above what the CPU has); returns the level before.
inline SimdLevel set_simd_limit(SimdLevel cap) {
  SimdLevel& level = detail::simd_level_in_use();
  const SimdLevel before = level, cpu = detail::detected_simd_level();
  level = static_cast<int>(cap) < static_cast<int>(cpu) ? cap : cpu;
  return before;
}
inline bool cpu_has_avx2() { return static_cast<int>(simd_level()) >= static_cast<int>(SimdLevel::avx2); }
inline bool cpu_has_avx512() { return simd_level() == SimdLevel::avx512; }
inline const char* simd_level_name(SimdLevel l) {
  return l == SimdLevel::avx512 ? "avx512" : l == SimdLevel::avx2 ? "avx2" : "baseline";
}

} // namespace dem
#endif
