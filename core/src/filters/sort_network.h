// Branch-free SSE2 sorting networks for the few dozen squared distances a kNN query keeps (knn_grid.cpp): the
// data-dependent branches of std::sort on such short arrays mispredict about every other comparison, and a scalar
// network spends most of its time on loads and stores; eight registers of four lanes sort 32 floats in ~250 ops.
// Without SSE2 (common/simd.h) the same two entry points sort with the standard library: the sorted values are
// the same.
#pragma once
#include <algorithm>

#include "common/simd.h"

namespace cc::detail {
namespace sortnet {

#if !CC_SSE2
// a[0..n) sorted ascending, for n in [0, 32].
inline void sortUpTo32(float* a, int n) { std::sort(a, a + n); }
// The 32 smallest of a[0..n) sorted ascending into a[0..32), for n in [33, 64].
inline void smallest32Of64(float* a, int n) { std::partial_sort(a, a + 32, a + n); }
#else

inline void ce(__m128& a, __m128& b) {
  const __m128 lo = _mm_min_ps(a, b);
  b = _mm_max_ps(a, b);
  a = lo;
}

inline __m128 reversed(__m128 v) { return _mm_shuffle_ps(v, v, _MM_SHUFFLE(0, 1, 2, 3)); }

// Sorts the four lanes of v, given that v is bitonic (rises then falls, or the reverse).
inline __m128 mergeLanes(__m128 v) {
  __m128 s = _mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 0, 3, 2));
  __m128 lo = _mm_min_ps(v, s), hi = _mm_max_ps(v, s);
  v = _mm_shuffle_ps(lo, hi, _MM_SHUFFLE(3, 2, 1, 0));  // lo0 lo1 hi2 hi3
  s = _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 3, 0, 1));
  lo = _mm_min_ps(v, s), hi = _mm_max_ps(v, s);
  const __m128 t = _mm_shuffle_ps(lo, hi, _MM_SHUFFLE(2, 0, 2, 0));  // lo0 lo2 hi0 hi2
  return _mm_shuffle_ps(t, t, _MM_SHUFFLE(3, 1, 2, 0));               // lo0 hi0 lo2 hi2
}

// Sorts r[0..N) as one sequence of 4N floats, given that it is bitonic.
template <int N>
inline void mergeBitonic(__m128* r) {
  if constexpr (N > 1) {
#pragma GCC unroll 8
    for (int i = 0; i < N / 2; ++i) ce(r[i], r[N / 2 + i]);
    mergeBitonic<N / 2>(r);
    mergeBitonic<N / 2>(r + N / 2);
  } else {
    r[0] = mergeLanes(r[0]);
  }
}

// r[0..N) and r[N..2N) are each sorted ascending: afterwards r[0..2N) is.
template <int N>
inline void mergeSorted(__m128* r) {
#pragma GCC unroll 8
  for (int i = 0; i < N / 2; ++i) {
    const __m128 a = reversed(r[N + i]), b = reversed(r[2 * N - 1 - i]);
    r[N + i] = b, r[2 * N - 1 - i] = a;
  }
#pragma GCC unroll 8
  for (int i = 0; i < N; ++i) ce(r[i], r[N + i]);
  mergeBitonic<N>(r);
  mergeBitonic<N>(r + N);
}

// Sorts 32 floats held in r[0..8).
inline void sort32(__m128* r) {
  // Each lane across the eight registers: the optimal 19-comparator network for 8 inputs.
  ce(r[0], r[2]), ce(r[1], r[3]), ce(r[4], r[6]), ce(r[5], r[7]);
  ce(r[0], r[4]), ce(r[1], r[5]), ce(r[2], r[6]), ce(r[3], r[7]);
  ce(r[0], r[1]), ce(r[2], r[3]), ce(r[4], r[5]), ce(r[6], r[7]);
  ce(r[2], r[4]), ce(r[3], r[5]);
  ce(r[1], r[4]), ce(r[3], r[6]);
  ce(r[1], r[2]), ce(r[3], r[4]), ce(r[5], r[6]);
  // Transpose so that lane j's sorted column of eight becomes registers (j, j + 4)... then interleave into runs.
  _MM_TRANSPOSE4_PS(r[0], r[1], r[2], r[3]);
  _MM_TRANSPOSE4_PS(r[4], r[5], r[6], r[7]);
  __m128 s[8] = {r[0], r[4], r[1], r[5], r[2], r[6], r[3], r[7]};  // four sorted runs of eight
  mergeSorted<2>(s);
  mergeSorted<2>(s + 4);
  mergeSorted<4>(s);
#pragma GCC unroll 8
  for (int i = 0; i < 8; ++i) r[i] = s[i];
}

// a[0..n) sorted ascending, for n in [0, 32] (a must hold 36 floats; a[n..32) are overwritten with +inf first).
inline void sortUpTo32(float* a, int n) {
  for (int i = n; i < 32; i += 4) _mm_storeu_ps(a + i, _mm_set1_ps(__builtin_inff()));
  __m128 r[8];
#pragma GCC unroll 8
  for (int i = 0; i < 8; ++i) r[i] = _mm_loadu_ps(a + 4 * i);
  sort32(r);
#pragma GCC unroll 8
  for (int i = 0; i < 8; ++i) _mm_storeu_ps(a + 4 * i, r[i]);
}

// The 32 smallest of a[0..n) sorted ascending into a[0..32), for n in [33, 64] (a must hold 68 floats).
inline void smallest32Of64(float* a, int n) {
  for (int i = n; i < 64; i += 4) _mm_storeu_ps(a + i, _mm_set1_ps(__builtin_inff()));
  __m128 r[8], t[8];
#pragma GCC unroll 8
  for (int i = 0; i < 8; ++i) r[i] = _mm_loadu_ps(a + 4 * i), t[i] = _mm_loadu_ps(a + 32 + 4 * i);
  sort32(r);
  sort32(t);
  // min(x_i, y_(31-i)) over two ascending runs is the 32 smallest as a bitonic sequence.
#pragma GCC unroll 8
  for (int i = 0; i < 8; ++i) r[i] = _mm_min_ps(r[i], reversed(t[7 - i]));
  mergeBitonic<8>(r);
#pragma GCC unroll 8
  for (int i = 0; i < 8; ++i) _mm_storeu_ps(a + 4 * i, r[i]);
}

#endif

}  // namespace sortnet
}  // namespace cc::detail
