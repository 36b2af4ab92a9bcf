// Euclidean clustering's sparse layout over a direct column table (see euclidean.cpp for the layouts).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "cluster/euclidean_columns.h"
#include "common/simd.h"

namespace cc::detail {

// The column layout over a direct table of columns: a counting sort by column (selection order kept within a
// column, then z order), no hashing or radix passes. Columns of side a hair over tol, so points within tol lie in
// the same or adjacent columns despite rounding; z windows are widened the same way. The table has a spare
// column on each side so neighbours never wrap. Returns an empty vector when the table would be too large for
// the selection (a wide extent at a small tolerance); otherwise the union-find root of every selection position.
std::vector<uint32_t> rootsByColumnTable(const Map& map, const Indices& idx, double tol, const Eigen::Vector3f& lo,
                                         const Eigen::Vector3f& hi, Progress& progress) {
  const size_t n = idx.size();
  const double side = tol * (1 + 1e-6), wtol = tol * (1 + 1e-6), tol2 = tol * tol;
  const double ex = double(hi.x()) - lo.x(), ey = double(hi.y()) - lo.y();
  if ((ex / side + 2) * (ey / side + 3) > 4.0 * double(n) + 65536) return {};
  const uint64_t nx = uint64_t(ex / side) + 1, ny = uint64_t(ey / side) + 1;
  const uint64_t rowLen = ny + 2;
  const size_t ncol = size_t((nx + 1) * rowLen);
  std::vector<uint32_t> colOf = clusterScratch<uint32_t>(n), start = clusterScratch<uint32_t>(ncol + 2, 0);
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f& p = map.points[idx[k]];
    const uint64_t ix = std::min(uint64_t((double(p.x()) - lo.x()) / side), nx - 1);
    const uint64_t iy = std::min(uint64_t((double(p.y()) - lo.y()) / side), ny - 1);
    const uint32_t col = uint32_t(ix * rowLen + iy + 1);
    colOf[k] = col;
    ++start[col + 2];
  }
  for (size_t c = 2; c < ncol + 2; ++c) start[c] += start[c - 1];
  // Sorted coordinates as separate arrays for four-wide tests (three spare slots: a test may read past the end)
  // and the selection position of each.
  std::vector<float> xs = clusterScratch<float>(n + 3), ys = clusterScratch<float>(n + 3), zs = clusterScratch<float>(n + 3);
  std::vector<uint32_t> pos = clusterScratch<uint32_t>(n);
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f& p = map.points[idx[k]];
    const uint32_t q = start[colOf[k] + 1]++;
    xs[q] = p.x(), ys[q] = p.y(), zs[q] = p.z(), pos[q] = uint32_t(k);
  }
  // Now start[c] .. start[c + 1] is column c; each column goes in z order.
  std::vector<uint32_t> perm, posTmp;
  std::vector<float> tmp;
  for (size_t c = 0; c < ncol; ++c) {
    const uint32_t b = start[c], e = start[c + 1];
    if (e - b > 24) {
      perm.resize(e - b);
      std::iota(perm.begin(), perm.end(), b);
      std::sort(perm.begin(), perm.end(), [&](uint32_t i, uint32_t j) { return zs[i] < zs[j]; });
      for (std::vector<float>* v : {&xs, &ys, &zs}) {
        tmp.resize(e - b);
        for (uint32_t i = 0; i < e - b; ++i) tmp[i] = (*v)[perm[i]];
        std::copy(tmp.begin(), tmp.end(), v->begin() + b);
      }
      posTmp.resize(e - b);
      for (uint32_t i = 0; i < e - b; ++i) posTmp[i] = pos[perm[i]];
      std::copy(posTmp.begin(), posTmp.end(), pos.begin() + b);
    } else {
      for (uint32_t i = b + 1; i < e; ++i) {
        const float tx = xs[i], ty = ys[i], tz = zs[i];
        const uint32_t tp = pos[i];
        uint32_t j = i;
        for (; j > b && tz < zs[j - 1]; --j) xs[j] = xs[j - 1], ys[j] = ys[j - 1], zs[j] = zs[j - 1], pos[j] = pos[j - 1];
        xs[j] = tx, ys[j] = ty, zs[j] = tz, pos[j] = tp;
      }
    }
  }
  progress.check(0.3, "clustering: linking");

  std::vector<uint32_t> parent = clusterScratch<uint32_t>(n);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  // ra is the root of a and stays so: the smaller root wins.
  auto unite = [&](uint32_t& ra, uint32_t b) {
    b = find(b);
    if (ra < b) parent[b] = ra;
    else if (b < ra) parent[ra] = b, ra = b;
  };
  // Pairs are linked when their distance in double is within tol, as everywhere else. Four pairs at a time in
  // float decide all but the pairs within a relative 4e-6 of tol (float rounding stays below 3e-7 of the squared
  // distance), which the double test settles; below 10 um of tolerance every pair takes the double test.
  // Without SSE2 the same four lanes are tested one by one, in the same float arithmetic and order.
  const bool floatTest = tol >= 1e-5;
#if CC_SSE2
  using Splat = __m128;
  auto splat = [](float v) { return _mm_set1_ps(v); };
#else
  using Splat = float;
  auto splat = [](float v) { return v; };
#endif
  const Splat sure4 = splat(floatTest ? float(tol2 * (1 - 4e-6)) : -1.f);
  const Splat maybe4 = splat(floatTest ? float(tol2 * (1 + 4e-6)) : INFINITY);
  auto exact = [&](uint32_t a, uint32_t b) {
    const double dx = double(xs[a]) - xs[b], dy = double(ys[a]) - ys[b], dz = double(zs[a]) - zs[b];
    return dx * dx + dy * dy + dz * dz <= tol2;
  };
  // Point a (at ax, ay, az, root ra) against b, b + 1, ... up to end, while the first of each four is at most
  // zhi high.
  auto window = [&](uint32_t a, Splat ax, Splat ay, Splat az, uint32_t& ra, uint32_t b, uint32_t end,
                    double zhi) {
    for (; b < end && double(zs[b]) <= zhi; b += 4) {
#if !CC_SSE2
      int sure = 0, maybe = 0;
      for (uint32_t l = 0; l < 4 && b + l < end; ++l) {
        const float dx = xs[b + l] - ax, dy = ys[b + l] - ay, dz = zs[b + l] - az;
        const float d2 = (dx * dx + dy * dy) + dz * dz;
        if (d2 <= sure4) sure |= 1 << l;
        else if (d2 <= maybe4) maybe |= 1 << l;
      }
#else
      const __m128 dx = _mm_sub_ps(_mm_loadu_ps(&xs[b]), ax), dy = _mm_sub_ps(_mm_loadu_ps(&ys[b]), ay);
      const __m128 dz = _mm_sub_ps(_mm_loadu_ps(&zs[b]), az);
      const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
      const int valid = end - b >= 4 ? 15 : (1 << (end - b)) - 1;
      int sure = _mm_movemask_ps(_mm_cmple_ps(d2, sure4)) & valid;
      int maybe = _mm_movemask_ps(_mm_cmple_ps(d2, maybe4)) & valid & ~sure;
#endif
      for (; sure; sure &= sure - 1) unite(ra, b + uint32_t(__builtin_ctz(unsigned(sure))));
      for (; maybe; maybe &= maybe - 1) {
        const uint32_t q = b + uint32_t(__builtin_ctz(unsigned(maybe)));
        if (exact(a, q)) unite(ra, q);
      }
    }
  };
  const uint32_t fwdOffset[4] = {1, uint32_t(rowLen - 1), uint32_t(rowLen), uint32_t(rowLen + 1)};
  for (size_t c = 0; c + rowLen + 1 < ncol; ++c) {
    if ((c & 0xffff) == 0) progress.check(0.3 + 0.6 * double(c) / double(ncol), "clustering: linking");
    const uint32_t a0 = start[c], a1 = start[c + 1];
    if (a0 == a1) continue;
    // Each forward column is swept once: its window start only rises with z.
    uint32_t j[4], e[4];
    for (int o = 0; o < 4; ++o) j[o] = start[c + fwdOffset[o]], e[o] = start[c + fwdOffset[o] + 1];
    for (uint32_t a = a0; a < a1; ++a) {
      const double za = zs[a], zlo = za - wtol, zhi = za + wtol;
      const Splat ax = splat(xs[a]), ay = splat(ys[a]), az = splat(zs[a]);
      uint32_t ra = find(a);
      window(a, ax, ay, az, ra, a + 1, a1, zhi);
      for (int o = 0; o < 4; ++o) {
        while (j[o] < e[o] && double(zs[j[o]]) < zlo) ++j[o];
        window(a, ax, ay, az, ra, j[o], e[o], zhi);
      }
    }
  }
  // colOf is free again: it takes the roots.
  for (size_t q = 0; q < n; ++q) colOf[pos[q]] = find(uint32_t(q));
  return colOf;
}

}  // namespace cc::detail
