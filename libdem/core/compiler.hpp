#pragma once
// The function attributes of the hot loops, in one place.
//   DEM_ALWAYS_INLINE   inline into every caller (the small pieces of a step:
//                       inlined, they keep their operands in registers)
//   DEM_TARGET_AVX2     compile the function for AVX2 (no FMA: the "avx2"
//                       target does not enable it, and -ffp-contract=off keeps
//                       a·b + c two roundings, so every width gives the same bits)
//   DEM_TARGET_AVX512   the same for AVX-512F/DQ
// A function compiled for a wider target may only be called after
// cpu_features.hpp said the CPU has it, and GCC inlines a function of a wider
// target only into one of the same target, so an always-inline helper of an
// AVX2 function carries DEM_TARGET_AVX2 too.
#if defined(__GNUC__)
#define DEM_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define DEM_ALWAYS_INLINE inline
#endif
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define DEM_HAVE_TARGET_ATTRIBUTES 1
#define DEM_TARGET_AVX2 gnu::target("avx2")
#define DEM_TARGET_AVX512 gnu::target("avx512f,avx512dq")
#define DEM_ALWAYS_INLINE_AVX2 [[DEM_TARGET_AVX2, gnu::always_inline]] inline
#define DEM_ALWAYS_INLINE_AVX512 [[DEM_TARGET_AVX512, gnu::always_inline]] inline
#endif
