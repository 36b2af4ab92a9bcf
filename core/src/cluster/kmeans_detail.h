// Internals shared by k-means' seeding and its Lloyd iterations: points as the map's floats (n * D, widened to
// double where used, so values are those of a double copy), squared distances and sums in SSE2 with the same
// operation order as the scalar loops ((dx^2 + dy^2) + dz^2), hence bit for bit the same numbers; without SSE2
// (common/simd.h) those scalar loops run.
#pragma once
#include <cstdint>
#include <vector>

#include "common/simd.h"
#include "cropcloud/cluster.h"
#include "cropcloud/progress.h"

namespace cc::detail {

#if CC_SSE2
// Two floats from p as two doubles (the low lanes).
inline __m128d loadXY(const float* p) {
  return _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p))));
}
#endif

// Squared distance between point p (floats) and centre c (doubles) in D = 2 or 3 dimensions.
template <int D>
inline double dist2(const float* p, const double* c) {
#if CC_SSE2
  __m128d e = _mm_sub_pd(loadXY(p), _mm_loadu_pd(c));
  e = _mm_mul_pd(e, e);
  double s = _mm_cvtsd_f64(_mm_add_sd(e, _mm_unpackhi_pd(e, e)));
#else
  const double ex = double(p[0]) - c[0], ey = double(p[1]) - c[1];
  double s = ex * ex + ey * ey;
#endif
  if constexpr (D == 3) {
    const double ez = double(p[2]) - c[2];
    s += ez * ez;
  }
  return s;
}

// sum[0..D) += p, lane by lane.
template <int D>
inline void addPoint(double* sum, const float* p) {
#if CC_SSE2
  _mm_storeu_pd(sum, _mm_add_pd(_mm_loadu_pd(sum), loadXY(p)));
#else
  sum[0] += double(p[0]), sum[1] += double(p[1]);
#endif
  if constexpr (D == 3) sum[2] += double(p[2]);
}

// Greedy k-means++ seeding of p.k centres (k * D doubles) on a deterministic sample of the n points.
template <int D>
std::vector<double> kMeansPlusPlus(const std::vector<float>& x, size_t n, const KMeansParams& p, Progress& progress);

}  // namespace cc::detail
