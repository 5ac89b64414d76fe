#pragma once
// Run-time CPU feature tests for the code paths compiled twice (baseline
// x86-64 and the "avx2" target: gear.cpp, verlet.cpp, interface_bonds.cpp).
// Asked once per process, so every thread and every step takes the same path.
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define DEM_HAVE_CPU_FEATURES 1
namespace dem {
inline bool cpu_has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2") != 0;
  return yes;
}
} // namespace dem
#endif
