// Which vector instructions core's hand-vectorised loops use (internal to core). SSE2 wherever the compiler
// targets it (every x86-64); AVX2 only in functions compiled for it and chosen at run time on x86-64. On other
// CPUs, or when the build asks for them (cmake -DCROPCLOUD_NO_SIMD=ON defines CC_NO_SIMD), the scalar twins run:
// each does the same float or double operations in the same order as its vector loop, so the numbers are
// identical either way.
#pragma once

#if defined(__SSE2__) && !defined(CC_NO_SIMD)
#define CC_SSE2 1
#include <emmintrin.h>
#else
#define CC_SSE2 0
#endif

#if CC_SSE2 && defined(__x86_64__) && defined(__GNUC__)
#define CC_AVX2_DISPATCH 1
#include <immintrin.h>
#else
#define CC_AVX2_DISPATCH 0
#endif

namespace cc::detail {

// A hint to fetch the cache line at p for reading (prefetcht0 on x86); nothing where the compiler has no builtin.
inline void prefetchRead(const void* p) {
#if defined(__GNUC__)
  __builtin_prefetch(p, 0, 3);
#else
  (void)p;
#endif
}

}  // namespace cc::detail
