// Greedy k-means++ (as scikit-learn): each step draws 2 + ln k candidates by D^2 sampling on a deterministic
// sample and keeps the one that lowers the potential most. Better seeds mean far fewer Lloyd iterations on fields
// of similar plots. The candidates of one step are independent of each other once their random draws are made, so
// their D^2 scans and their potentials run side by side, two per SSE2 register: every candidate still sums in the
// sample's order, so picks and potentials are exactly those of one candidate after the other, at a fraction of
// the time (the sums are chains of dependent additions that otherwise wait on each other). Without SSE2 the
// candidates take turns within each sample, lane by lane, which gives the same numbers.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "cluster/kmeans_detail.h"
#include "cropcloud/error.h"

namespace cc::detail {

namespace {

double uniform01(std::mt19937_64& rng) { return double(rng() >> 11) * (1.0 / 9007199254740992.0); }

constexpr int kLanes = 8;  // candidates handled together: four registers of two

// For each r[t], the first sample s where r[t] - d2[0] - ... - d2[s] (subtracted one by one) drops below zero on
// a point with d2[s] > 0; m - 1 when none does.
void drawPicks(const std::vector<double>& d2, const double* r, int count, size_t* pick) {
  const size_t m = d2.size();
  alignas(16) double rv[kLanes];
  for (int t = 0; t < kLanes; ++t) rv[t] = t < count ? r[t] : HUGE_VAL;
#if !CC_SSE2
  for (int t = 0; t < count; ++t) pick[t] = m - 1;
  int open = count;
  for (size_t s = 0; s < m && open > 0; ++s) {
    bool neg = false;
    for (int t = 0; t < count; ++t) rv[t] -= d2[s], neg |= rv[t] < 0;
    if (!neg || !(d2[s] > 0)) continue;
    for (int t = 0; t < count; ++t)
      if (rv[t] < 0) pick[t] = s, rv[t] = HUGE_VAL, --open;
  }
#else
  __m128d r0 = _mm_load_pd(rv), r1 = _mm_load_pd(rv + 2), r2 = _mm_load_pd(rv + 4), r3 = _mm_load_pd(rv + 6);
  for (int t = 0; t < count; ++t) pick[t] = m - 1;
  int open = count;
  const __m128d zero = _mm_setzero_pd();
  for (size_t s = 0; s < m && open > 0; ++s) {
    const __m128d d = _mm_set1_pd(d2[s]);
    r0 = _mm_sub_pd(r0, d), r1 = _mm_sub_pd(r1, d), r2 = _mm_sub_pd(r2, d), r3 = _mm_sub_pd(r3, d);
    const __m128d neg = _mm_or_pd(_mm_or_pd(_mm_cmplt_pd(r0, zero), _mm_cmplt_pd(r1, zero)),
                                  _mm_or_pd(_mm_cmplt_pd(r2, zero), _mm_cmplt_pd(r3, zero)));
    if (!_mm_movemask_pd(neg) || !(d2[s] > 0)) continue;
    _mm_store_pd(rv, r0), _mm_store_pd(rv + 2, r1), _mm_store_pd(rv + 4, r2), _mm_store_pd(rv + 6, r3);
    // A candidate that has picked rests at +inf, which no subtraction brings below zero again.
    for (int t = 0; t < count; ++t)
      if (rv[t] < 0) pick[t] = s, rv[t] = HUGE_VAL, --open;
    r0 = _mm_load_pd(rv), r1 = _mm_load_pd(rv + 2), r2 = _mm_load_pd(rv + 4), r3 = _mm_load_pd(rv + 6);
  }
#endif
}

// pot[t] = sum over the sample, in order, of min(d2[s], |x_s - c_t|^2) for the count candidate centres c.
template <int D>
void potentials(const std::vector<double>& sx, const std::vector<double>& d2, const double* c, int count,
                double* pot) {
  alignas(16) double cv[D][kLanes];
  for (int d = 0; d < D; ++d)
    for (int t = 0; t < kLanes; ++t) cv[d][t] = c[size_t(t < count ? t : 0) * D + d];
#if !CC_SSE2
  double acc[kLanes] = {};
  for (size_t s = 0; s < d2.size(); ++s)
    for (int t = 0; t < count; ++t) {
      const double e0 = sx[s * D] - cv[0][t], e1 = sx[s * D + 1] - cv[1][t];
      double q = e0 * e0 + e1 * e1;
      if constexpr (D == 3) {
        const double e2 = sx[s * D + 2] - cv[2][t];
        q += e2 * e2;
      }
      acc[t] += q < d2[s] ? q : d2[s];
    }
  for (int t = 0; t < count; ++t) pot[t] = acc[t];
#else
  __m128d acc[kLanes / 2];
  for (auto& v : acc) v = _mm_setzero_pd();
  const int pairs = (count + 1) / 2;
  const size_t m = d2.size();
  for (size_t s = 0; s < m; ++s) {
    const __m128d ds = _mm_set1_pd(d2[s]);
    __m128d xs[D];
    for (int d = 0; d < D; ++d) xs[d] = _mm_set1_pd(sx[s * D + d]);
    for (int q = 0; q < pairs; ++q) {
      const __m128d e0 = _mm_sub_pd(xs[0], _mm_load_pd(cv[0] + 2 * q));
      const __m128d e1 = _mm_sub_pd(xs[1], _mm_load_pd(cv[1] + 2 * q));
      __m128d t = _mm_add_pd(_mm_mul_pd(e0, e0), _mm_mul_pd(e1, e1));
      if constexpr (D == 3) {
        const __m128d e2 = _mm_sub_pd(xs[2], _mm_load_pd(cv[2] + 2 * q));
        t = _mm_add_pd(t, _mm_mul_pd(e2, e2));
      }
      // min_pd(t, d) is t < d ? t : d, the value std::min(d, t) gives.
      acc[q] = _mm_add_pd(acc[q], _mm_min_pd(t, ds));
    }
  }
  alignas(16) double out[kLanes];
  for (int q = 0; q < kLanes / 2; ++q) _mm_store_pd(out + 2 * q, acc[q]);
  for (int t = 0; t < count; ++t) pot[t] = out[t];
#endif
}

}  // namespace

template <int D>
std::vector<double> kMeansPlusPlus(const std::vector<float>& x, size_t n, const KMeansParams& p, Progress& progress) {
  const int k = p.k;
  std::vector<double> centres(size_t(k) * D);
  const size_t m = std::min(n, std::max(p.seedingSample, size_t(4) * size_t(k)));
  // The sample's coordinates copied together: the scans read them many times per centre, and strided reads from
  // the whole selection missed the cache every time.
  std::vector<double> sx(m * D);
  for (size_t s = 0; s < m; ++s) {
    const size_t i = size_t((unsigned __int128)s * n / m);
    for (int d = 0; d < D; ++d) sx[s * D + d] = x[i * D + d];
  }
  auto sampleDist2 = [&](size_t s, const double* c) {
    double t = 0;
    for (int d = 0; d < D; ++d) {
      const double e = sx[s * D + d] - c[d];
      t += e * e;
    }
    return t;
  };
  std::mt19937_64 rng(p.seed);
  const int trials = 2 + int(std::log(double(k)));
  std::vector<double> d2(m), r(trials), cand(size_t(trials) * D), pot(trials);
  std::vector<size_t> pick(trials);
  const size_t first = std::min(m - 1, size_t(uniform01(rng) * double(m)));
  for (int d = 0; d < D; ++d) centres[d] = sx[first * D + d];
  double total = 0;
  for (size_t s = 0; s < m; ++s) total += (d2[s] = sampleDist2(s, centres.data()));
  for (int j = 1; j < k; ++j) {
    if (!(total > 0))
      throwUsage("k", "the selection has fewer than k = " + std::to_string(k) + " distinct points", "lower k");
    for (int t = 0; t < trials; ++t) r[t] = uniform01(rng) * total;
    for (int t0 = 0; t0 < trials; t0 += kLanes) drawPicks(d2, &r[t0], std::min(kLanes, trials - t0), &pick[t0]);
    for (int t = 0; t < trials; ++t) {
      while (d2[pick[t]] == 0 && pick[t] > 0) --pick[t];
      for (int d = 0; d < D; ++d) cand[size_t(t) * D + d] = sx[pick[t] * D + d];
    }
    for (int t0 = 0; t0 < trials; t0 += kLanes)
      potentials<D>(sx, d2, &cand[size_t(t0) * D], std::min(kLanes, trials - t0), &pot[t0]);
    double bestPot = HUGE_VAL;
    int best = 0;
    for (int t = 0; t < trials; ++t)
      if (pot[t] < bestPot) bestPot = pot[t], best = t;
    const double* c = &cand[size_t(best) * D];
    for (int d = 0; d < D; ++d) centres[size_t(j) * D + d] = c[d];
    for (size_t s = 0; s < m; ++s) d2[s] = std::min(d2[s], sampleDist2(s, c));
    total = bestPot;
    progress.check(0.1 * double(j) / double(k), "k-means: seeding");
  }
  return centres;
}

template std::vector<double> kMeansPlusPlus<2>(const std::vector<float>&, size_t, const KMeansParams&, Progress&);
template std::vector<double> kMeansPlusPlus<3>(const std::vector<float>&, size_t, const KMeansParams&, Progress&);

}  // namespace cc::detail
