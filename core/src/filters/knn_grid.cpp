#include "filters/knn_grid.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <emmintrin.h>

#include "cropcloud/error.h"
#include "filters/point_grid.h"
#include "filters/radix_sort.h"

namespace cc::detail {
namespace {

struct Grid {
  double s = 1, x0 = 0, y0 = 0, z0 = 0;
  int nx = 1, ny = 1;
  uint32_t nz = 1;
  std::vector<float> xs, ys, zs;   // points sorted by (column, iz), selection order within a cell
  std::vector<uint32_t> pos;       // selection position of each sorted point
  std::vector<uint32_t> colStart;  // nx * ny + 1 offsets into the cell arrays
  std::vector<uint32_t> cellZ;     // iz of each occupied cell, ascending within a column
  std::vector<uint32_t> cellStart; // cells + 1 offsets into the sorted points
};

}  // namespace

double sampledOccupancy(const Map& map, const Indices& idx, double cellM) {
  const size_t stride = std::max<size_t>(1, idx.size() / 65536);
  std::vector<uint64_t> keys;
  keys.reserve(idx.size() / stride + 1);
  for (size_t i = 0; i < idx.size(); i += stride) {
    const Eigen::Vector3f& p = map.points[idx[i]];
    const uint64_t ix = uint64_t(int64_t(std::floor(p.x() / cellM))), iy = uint64_t(int64_t(std::floor(p.y() / cellM)));
    const uint64_t iz = uint64_t(int64_t(std::floor(p.z() / cellM)));
    keys.push_back((ix * 0x9E3779B97F4A7C15ull) ^ (iy * 0xC2B2AE3D27D4EB4Full) ^ (iz * 0x165667B19E3779F9ull));
  }
  if (keys.empty()) return 0;
  std::sort(keys.begin(), keys.end());
  double sum2 = 0;
  for (size_t a = 0; a < keys.size();) {
    size_t b = a;
    while (b < keys.size() && keys[b] == keys[a]) ++b;
    sum2 += double(b - a) * double(b - a);
    a = b;
  }
  // For Poisson counts the sampled weighted mean is lambda + 1, hence the correction before scaling back up.
  const double wm = sum2 / double(keys.size());
  return stride == 1 ? wm : std::max(wm - 1, 1.0 / double(stride)) * double(stride);
}

namespace {

Grid buildGrid(const Map& map, const Indices& idx, int k) {
  Grid g;
  std::vector<Eigen::Vector3f> pts(idx.size());
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = Eigen::Vector3f::Constant(-INFINITY);
  for (size_t q = 0; q < idx.size(); ++q) {
    if (idx[q] >= map.size()) throwUsage("selection", "index " + std::to_string(idx[q]) + " is past the map's end");
    pts[q] = map.points[idx[q]];
    if (!pts[q].allFinite()) throwInput(map.sourcePath, "a point has a NaN or infinite coordinate");
    lo = lo.cwiseMin(pts[q]);
    hi = hi.cwiseMax(pts[q]);
  }
  const Eigen::Vector3d lod = lo.cast<double>();
  const Eigen::Vector3d ext = (hi - lo).cast<double>().cwiseMax(Eigen::Vector3d::Constant(1e-9));
  const double n = double(idx.size());
  // About 0.3 k points per cell for a typical point: the ball of one cell's radius then holds about k points on
  // a surface (pi * 0.3 k) or in a volume (4.2 * 0.3 k), so most queries finish in the first block. The
  // occupancy grows as s^e with e = 2 on surfaces and 3 in volumes: e is measured from occupancies at s and 2 s.
  const double target = 0.3 * k;
  double s = std::max(std::sqrt(ext.x() * ext.y() * k / n), 1e-6);
  for (int it = 0; it < 3; ++it) {
    const double m1 = sampledOccupancy(map, idx, s), m2 = sampledOccupancy(map, idx, 2 * s);
    const double e = std::clamp(std::log2(std::max(m2, 1e-9) / std::max(m1, 1e-9)), 1.0, 3.0);
    const double ratio = std::clamp(target / m1, 1.0 / 64, 64.0);
    s = std::max(s * std::pow(ratio, 1 / e), 1e-6);
    if (ratio > 0.8 && ratio < 1.25) break;
  }
  // Too many columns cost memory without speeding queries; keys must fit 64 bits.
  const double maxColumns = 4 * n + 1024;
  while ((ext.x() / s + 1) * (ext.y() / s + 1) > maxColumns ||
         (ext.x() / s + 1) * (ext.y() / s + 1) * (ext.z() / s + 1) > 9e18)
    s *= 1.5;
  g.s = s;
  g.x0 = lod.x(), g.y0 = lod.y(), g.z0 = lod.z();
  g.nx = int(ext.x() / s) + 1, g.ny = int(ext.y() / s) + 1;
  g.nz = uint32_t(ext.z() / s) + 1;
  const size_t cols = size_t(g.nx) * size_t(g.ny);
  std::vector<uint64_t> keys(idx.size());
  std::vector<uint32_t> order(idx.size());
  for (size_t q = 0; q < idx.size(); ++q) {
    const Eigen::Vector3f& p = pts[q];
    const uint64_t ix = uint64_t(std::min(int((p.x() - g.x0) / s), g.nx - 1));
    const uint64_t iy = uint64_t(std::min(int((p.y() - g.y0) / s), g.ny - 1));
    const uint64_t iz = std::min(uint64_t((p.z() - g.z0) / s), uint64_t(g.nz - 1));
    keys[q] = (iy * uint64_t(g.nx) + ix) * g.nz + iz;
    order[q] = uint32_t(q);
  }
  radixSortPairs(keys, order, bitsFor(uint64_t(cols) * g.nz - 1));
  g.xs.resize(idx.size()), g.ys.resize(idx.size()), g.zs.resize(idx.size());
  for (size_t q = 0; q < idx.size(); ++q) {
    const Eigen::Vector3f& p = pts[order[q]];
    g.xs[q] = p.x(), g.ys[q] = p.y(), g.zs[q] = p.z();
  }
  g.pos = std::move(order);
  g.colStart.assign(cols + 1, 0);
  for (size_t q = 0; q < keys.size(); ++q)
    if (q == 0 || keys[q] != keys[q - 1]) {
      g.cellZ.push_back(uint32_t(keys[q] % g.nz));
      g.cellStart.push_back(uint32_t(q));
      ++g.colStart[keys[q] / g.nz + 1];
    }
  g.cellStart.push_back(uint32_t(keys.size()));
  for (size_t c = 0; c < cols; ++c) g.colStart[c + 1] += g.colStart[c];
  return g;
}

struct Scratch {
  std::vector<float> cx, cy, cz, d, sel;
  std::vector<uint32_t> pending, still;
  float guess2 = 0;  // squared limit tried first: 1.2 x the last k-th squared distance
};

// All points of the cells of block radius r around cell (ix, iy, iz), gathered into s.cx/cy/cz. Returns the
// candidate index of sorted point `first` of the own cell (the own cell's points follow it contiguously).
size_t gather(const Grid& g, int ix, int iy, uint32_t iz, int r, uint32_t first, Scratch& s) {
  s.cx.clear(), s.cy.clear(), s.cz.clear();
  size_t self = 0;
  const uint32_t zlo = iz >= uint32_t(r) ? iz - uint32_t(r) : 0, zhi = iz + uint32_t(r);
  for (int jy = std::max(0, iy - r); jy <= std::min(g.ny - 1, iy + r); ++jy)
    for (int jx = std::max(0, ix - r); jx <= std::min(g.nx - 1, ix + r); ++jx) {
      const size_t col = size_t(jy) * g.nx + jx;
      const uint32_t* z0 = g.cellZ.data() + g.colStart[col];
      const uint32_t* z1 = g.cellZ.data() + g.colStart[col + 1];
      if (z0 == z1) continue;
      const uint32_t* a = std::lower_bound(z0, z1, zlo);
      const uint32_t* b = std::upper_bound(a, z1, zhi);
      if (a == b) continue;
      const uint32_t p0 = g.cellStart[size_t(a - g.cellZ.data())], p1 = g.cellStart[size_t(b - g.cellZ.data())];
      if (jx == ix && jy == iy) self = s.cx.size() + (first - p0);
      s.cx.insert(s.cx.end(), g.xs.begin() + p0, g.xs.begin() + p1);
      s.cy.insert(s.cy.end(), g.ys.begin() + p0, g.ys.begin() + p1);
      s.cz.insert(s.cz.end(), g.zs.begin() + p0, g.zs.begin() + p1);
    }
  return self;
}

// Branch-free bitonic sort of N floats (N a power of two): the data-dependent branches of std::sort on a few
// dozen distances mispredict about every other comparison, which costs more than the whole network.
template <int N>
void bitonicSort(float* a) {
  auto ce = [a](int i, int j) {
    const float lo = std::min(a[i], a[j]), hi = std::max(a[i], a[j]);
    a[i] = lo;
    a[j] = hi;
  };
  // The "flip" form: the first merge step compares mirrored pairs, so every exchange puts the minimum first.
  for (int size = 2; size <= N; size <<= 1) {
    for (int base = 0; base < N; base += size)
      for (int t = 0; t < size / 2; ++t) ce(base + t, base + size - 1 - t);
    for (int stride = size / 4; stride > 0; stride >>= 1)
      for (int base = 0; base < N; base += 2 * stride)
        for (int t = 0; t < stride; ++t) ce(base + t, base + t + stride);
  }
}

// Appends to sel the squared distances from q to the candidates that are <= limit2, skipping candidate `self`.
// The distance arithmetic is exactly dx*dx + (dy*dy + dz*dz) in single precision, four candidates at a time.
size_t within(const Scratch& s, size_t m, float qx, float qy, float qz, size_t self, float limit2, float* sel) {
  const __m128 vx = _mm_set1_ps(qx), vy = _mm_set1_ps(qy), vz = _mm_set1_ps(qz), vl = _mm_set1_ps(limit2);
  size_t found = 0;
  for (size_t j = 0; j < m; j += 4) {
    const __m128 dx = _mm_sub_ps(_mm_loadu_ps(s.cx.data() + j), vx);
    const __m128 dy = _mm_sub_ps(_mm_loadu_ps(s.cy.data() + j), vy);
    const __m128 dz = _mm_sub_ps(_mm_loadu_ps(s.cz.data() + j), vz);
    const __m128 d = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_add_ps(_mm_mul_ps(dy, dy), _mm_mul_ps(dz, dz)));
    int mask = _mm_movemask_ps(_mm_cmple_ps(d, vl));
    if (mask == 0) continue;
    alignas(16) float t[4];
    _mm_store_ps(t, d);
    while (mask) {
      const int bit = __builtin_ctz(unsigned(mask));
      mask &= mask - 1;
      if (j + size_t(bit) != self) sel[found++] = t[bit];
    }
  }
  return found;
}

void queryCell(const Grid& g, size_t cell, int ix, int iy, int k, Scratch& s,
               const std::function<void(size_t, const float*)>& done) {
  const uint32_t iz = g.cellZ[cell];
  const uint32_t first = g.cellStart[cell], last = g.cellStart[cell + 1];
  s.pending.clear();
  for (uint32_t q = first; q < last; ++q) s.pending.push_back(q);
  // The block doubles, so an isolated point costs about one scan of the grid, not a sum over every ring.
  for (int r = 1; !s.pending.empty(); r *= 2) {
    const size_t self0 = gather(g, ix, iy, iz, r, first, s);
    const size_t m = s.cx.size();
    const bool all = m == g.xs.size() || (ix - r <= 0 && iy - r <= 0 && ix + r >= g.nx - 1 &&
                                          iy + r >= g.ny - 1 && iz <= uint32_t(r) && iz + uint32_t(r) >= g.nz - 1);
    // Pad to whole SSE lanes with candidates too far to ever pass a limit.
    for (size_t j = m; j % 4 != 0; ++j) s.cx.push_back(INFINITY), s.cy.push_back(INFINITY), s.cz.push_back(INFINITY);
    s.sel.resize(std::max<size_t>(m, 64));
    s.still.clear();
    const double cellX = g.x0 + ix * g.s, cellY = g.y0 + iy * g.s, cellZ = g.z0 + iz * g.s;
    for (uint32_t q : s.pending) {
      const float qx = g.xs[q], qy = g.ys[q], qz = g.zs[q];
      const size_t self = self0 + (q - first);
      // Points outside the block are at least r cells plus the distance to the own cell's nearest face away;
      // the margin covers float rounding of the squared distances.
      float limit2 = FLT_MAX;
      if (!all) {
        const double fx = qx - cellX, fy = qy - cellY, fz = qz - cellZ;
        const double edge = std::max(0.0, std::min({fx, g.s - fx, fy, g.s - fy, fz, g.s - fz}));
        const double reach = r * g.s + edge;
        limit2 = float(reach * reach * (1 - 1e-5));
      }
      // First try a tighter limit guessed from the previous query's k-th distance (neighbours have similar
      // ones): every candidate within the limit is kept, so k of them are still the exact k nearest.
      float* sel = s.sel.data();
      size_t found = 0;
      if (s.guess2 < limit2) found = within(s, m, qx, qy, qz, self, s.guess2, sel);
      if (found < size_t(k)) found = within(s, m, qx, qy, qz, self, limit2, sel);
      if (found < size_t(k)) {
        s.still.push_back(q);
        continue;
      }
      if (found <= 64) {
        const size_t n = found <= 32 ? 32 : 64;
        std::fill(sel + found, sel + n, INFINITY);
        if (n == 32) bitonicSort<32>(sel); else bitonicSort<64>(sel);
      } else {
        std::nth_element(sel, sel + (k - 1), sel + found);
        std::sort(sel, sel + (k - 1));
      }
      s.guess2 = sel[k - 1] * 1.2f;
      done(g.pos[q], sel);
    }
    s.pending.swap(s.still);
  }
}

}  // namespace

void forEachKnn(const Map& map, const Indices& idx, int k, Progress& progress, const char* stage,
                const std::function<void(size_t, const float*)>& done) {
  if (k < 1 || size_t(k) >= idx.size()) throwUsage("k", "k must be at least 1 and below the point count");
  const Grid g = buildGrid(map, idx, k);
  progress.check(0.1, stage);
  // Column of each cell, so cells can be handed out in fixed chunks.
  std::vector<uint32_t> colOf(g.cellZ.size());
  for (size_t c = 0; c + 1 < g.colStart.size(); ++c)
    for (uint32_t q = g.colStart[c]; q < g.colStart[c + 1]; ++q) colOf[q] = uint32_t(c);
  const size_t cells = g.cellZ.size(), batches = 16;
  for (size_t b = 0; b < batches; ++b) {
    const size_t lo = cells * b / batches, hi = cells * (b + 1) / batches;
    parallelFor(
        hi - lo,
        [&](size_t a, size_t z) {
          Scratch s;
          for (size_t c = lo + a; c < lo + z; ++c)
            queryCell(g, c, int(colOf[c] % uint32_t(g.nx)), int(colOf[c] / uint32_t(g.nx)), k, s, done);
        },
        512);
    progress.check(0.1 + 0.9 * double(b + 1) / batches, stage);
  }
}

}  // namespace cc::detail
