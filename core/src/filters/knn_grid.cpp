#include "filters/knn_grid.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "common/simd.h"
#include "cropcloud/error.h"
#include "cropcloud/parallel.h"
#include "filters/radix_sort.h"
#include "filters/sort_network.h"

namespace cc::detail {

double sampledOccupancy(const Map& map, const Indices& idx, double cellM, size_t maxSamples) {
  const size_t stride = std::max<size_t>(1, idx.size() / std::max<size_t>(maxSamples, 1));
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

// Cell side for about k points per cell for a typical point: a query's k nearest then nearly always lie inside the
// 3 x 3 x 3 block (searching past it costs binary searches per query), and the block's cells that the query's ball cannot
// reach are skipped, so bigger cells cost less than their volume. Measured on a field and a potted plant: 0.3 k
// scans 40 % more, 1.5 k about the same.
// The occupancy grows as s^e with e = 2 on surfaces and 3 in volumes: e is measured from occupancies at s and 2 s.
double cellSide(const Map& map, const Indices& idx, int k, const Eigen::Vector3d& ext) {
  const double n = double(idx.size()), target = 1.0 * k;
  double s = std::max(std::sqrt(ext.x() * ext.y() * k / n), 1e-6);
  // 16,000 samples pin the occupancy to a few per cent, plenty for a speed-only choice; the sorts of 65,000 took
  // a tenth of a potted plant's whole search.
  for (int it = 0; it < 3; ++it) {
    const double m1 = sampledOccupancy(map, idx, s, 16384), m2 = sampledOccupancy(map, idx, 2 * s, 16384);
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
  return s;
}

// Sorts the selection by cell key (column-major over (iy, ix), then iz) and fills the grid. The points are read
// from the map twice (keys, then the sorted copy) rather than copied first: a copy would cost 12 bytes a point.
template <class Key>
void fillGrid(const Map& map, const Indices& idx, Grid& g) {
  const size_t n = idx.size(), cols = size_t(g.nx) * size_t(g.ny);
  std::vector<Key> keys(n);
  std::vector<uint32_t> order(n);
  for (size_t q = 0; q < n; ++q) {
    const Eigen::Vector3f& p = map.points[idx[q]];
    const Key ix = Key(std::min(int((p.x() - g.x0) / g.s), g.nx - 1));
    const Key iy = Key(std::min(int((p.y() - g.y0) / g.s), g.ny - 1));
    const Key iz = Key(std::min(uint64_t((p.z() - g.z0) / g.s), uint64_t(g.nz - 1)));
    keys[q] = (iy * Key(g.nx) + ix) * Key(g.nz) + iz;
    order[q] = uint32_t(q);
  }
  radixSortPairs(keys, order, bitsFor(uint64_t(cols) * g.nz - 1));
  g.colStart.assign(cols + 1, 0);
  for (size_t q = 0; q < n; ++q)
    if (q == 0 || keys[q] != keys[q - 1]) {
      g.cellZ.push_back(uint32_t(keys[q] % g.nz));
      g.cellStart.push_back(uint32_t(q));
      ++g.colStart[size_t(keys[q] / g.nz) + 1];
    }
  g.cellStart.push_back(uint32_t(n));
  for (size_t c = 0; c < cols; ++c) g.colStart[c + 1] += g.colStart[c];
  std::vector<Key>().swap(keys);
  // Seven spare floats let a scan load four or eight at a time up to the last point.
  g.xs.resize(n + 7), g.ys.resize(n + 7), g.zs.resize(n + 7);
  for (size_t q = 0; q < n; ++q) {
    const Eigen::Vector3f& p = map.points[idx[order[q]]];
    g.xs[q] = p.x(), g.ys[q] = p.y(), g.zs[q] = p.z();
  }
  g.pos = std::move(order);
}

Grid buildGrid(const Map& map, const Indices& idx, int k) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = Eigen::Vector3f::Constant(-INFINITY);
  for (uint32_t i : idx) {
    if (i >= map.size()) throwUsage("selection", "index " + std::to_string(i) + " is past the map's end");
    const Eigen::Vector3f& p = map.points[i];
    if (!p.allFinite()) throwInput(map.sourcePath, "a point has a NaN or infinite coordinate");
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d ext = (hi - lo).cast<double>().cwiseMax(Eigen::Vector3d::Constant(1e-9));
  Grid g;
  g.s = cellSide(map, idx, k, ext);
  g.x0 = lo.x(), g.y0 = lo.y(), g.z0 = lo.z();
  g.nx = int(ext.x() / g.s) + 1, g.ny = int(ext.y() / g.s) + 1;
  g.nz = uint32_t(ext.z() / g.s) + 1;
  if (double(g.nx) * double(g.ny) * double(g.nz) <= 4294967295.0) fillGrid<uint32_t>(map, idx, g);
  else fillGrid<uint64_t>(map, idx, g);
  return g;
}

// The 3 x 3 x 3 cells around one cell, as ranges of the grid's sorted points: the cells of one column are
// contiguous there, so column (b * 3 + a) (cells ix + a - 1, iy + b - 1) holds cell iz + c - 1 in
// [p[col][c], p[col][c + 1]), and any run of its cells is one range. Nothing is copied.
struct Block {
  uint32_t p[9][4];
  uint32_t count;  // points in the block
};

// Sorted-point offsets where the cells >= z0 of column col begin, for z0 ... z0 + count - 1 (cells without
// points are empty ranges). z0 may be -1.
inline void cellBounds(const Grid& g, size_t col, int64_t z0, int count, uint32_t* out) {
  const uint32_t* base = g.cellZ.data();
  const uint32_t* end = base + g.colStart[col + 1];
  const uint32_t* cur = std::lower_bound(base + g.colStart[col], end, uint32_t(std::max<int64_t>(z0, 0)));
  for (int c = 0; c < count; ++c) {
    while (cur != end && int64_t(*cur) < z0 + c) ++cur;
    out[c] = g.cellStart[size_t(cur - base)];
  }
}

void findBlock(const Grid& g, int ix, int iy, uint32_t iz, Block& blk) {
  blk.count = 0;
  for (int b = 0; b < 3; ++b)
    for (int a = 0; a < 3; ++a) {
      const int jx = ix + a - 1, jy = iy + b - 1;
      uint32_t* p = blk.p[b * 3 + a];
      if (jx < 0 || jx >= g.nx || jy < 0 || jy >= g.ny) p[0] = p[1] = p[2] = p[3] = 0;
      else cellBounds(g, size_t(jy) * size_t(g.nx) + size_t(jx), int64_t(iz) - 1, 4, p);
      blk.count += p[3] - p[0];
    }
}

// Appends to sel the squared distances from q to sorted points [j0, j1) that are <= limit2. The distance
// arithmetic is exactly dx*dx + (dy*dy + dz*dz) in single precision, four points at a time (the arrays are padded
// so the last load stays inside; lanes past j1 are masked off). The query point itself is not skipped: its 0 is
// dropped from the sorted result instead, which leaves the same values (a duplicate's 0 is a 0 too).
// Without SSE2 the same sums one point at a time keep the same values in the same order.
struct Query {
  float x, y, z, limit2;
#if CC_SSE2
  __m128 vx, vy, vz, vl;
  Query(float qx, float qy, float qz, float l2)
      : x(qx), y(qy), z(qz), limit2(l2), vx(_mm_set1_ps(qx)), vy(_mm_set1_ps(qy)), vz(_mm_set1_ps(qz)),
        vl(_mm_set1_ps(l2)) {}
#else
  Query(float qx, float qy, float qz, float l2) : x(qx), y(qy), z(qz), limit2(l2) {}
#endif
};

inline size_t scan(const Grid& g, uint32_t j0, uint32_t j1, const Query& q, float* sel, size_t found) {
  const float *xs = g.xs.data(), *ys = g.ys.data(), *zs = g.zs.data();
#if !CC_SSE2
  for (uint32_t j = j0; j < j1; ++j) {
    const float dx = xs[j] - q.x, dy = ys[j] - q.y, dz = zs[j] - q.z;
    const float d = dx * dx + (dy * dy + dz * dz);
    sel[found] = d, found += d <= q.limit2;
  }
  return found;
#else
  const __m128 vx = q.vx, vy = q.vy, vz = q.vz, vl = q.vl;
  for (uint32_t j = j0; j < j1; j += 4) {
    const __m128 dx = _mm_sub_ps(_mm_loadu_ps(xs + j), vx);
    const __m128 dy = _mm_sub_ps(_mm_loadu_ps(ys + j), vy);
    const __m128 dz = _mm_sub_ps(_mm_loadu_ps(zs + j), vz);
    const __m128 d = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_add_ps(_mm_mul_ps(dy, dy), _mm_mul_ps(dz, dz)));
    int mask = _mm_movemask_ps(_mm_cmple_ps(d, vl));
    if (j1 - j < 4) mask &= (1 << (j1 - j)) - 1;
    if (mask == 0) continue;
    // Every lane is stored and only the passing ones kept: no branch on how many pass.
    alignas(16) float t[4];
    _mm_store_ps(t, d);
    sel[found] = t[0], found += mask & 1;
    sel[found] = t[1], found += (mask >> 1) & 1;
    sel[found] = t[2], found += (mask >> 2) & 1;
    sel[found] = t[3], found += (mask >> 3) & 1;
  }
  return found;
#endif
}

// The ranges of sorted points of the block's cells whose box can hold a point within limit2 of q: d2x[a] is a
// lower bound on the squared x distance from q to the points of cell column a (0 for its own), and so on.
int blockRanges(const Block& blk, const float* d2x, const float* d2y, const float* d2z, float limit2,
                uint32_t (&range)[9][2]) {
  int n = 0;
  for (int b = 0; b < 3; ++b) {
    if (d2y[b] > limit2) continue;
    for (int a = 0; a < 3; ++a) {
      const float xy = d2x[a] + d2y[b];
      if (xy > limit2) continue;
      const uint32_t* p = blk.p[b * 3 + a];
      range[n][0] = xy + d2z[0] <= limit2 ? p[0] : p[1];
      range[n][1] = xy + d2z[2] <= limit2 ? p[3] : p[2];
      ++n;
    }
  }
  return n;
}

size_t withinBlock(const Grid& g, const Block& blk, float qx, float qy, float qz, const float* d2x,
                   const float* d2y, const float* d2z, float limit2, float* sel) {
  const Query q(qx, qy, qz, limit2);
  uint32_t range[9][2];
  const int n = blockRanges(blk, d2x, d2y, d2z, limit2, range);
  size_t found = 0;
  for (int r = 0; r < n; ++r) found = scan(g, range[r][0], range[r][1], q, sel, found);
  return found;
}

#if CC_AVX2_DISPATCH
// The same scan eight points at a time where the processor has AVX2 (chosen at run time; the package targets
// every x86-64). Without FMA enabled the compiler cannot fuse the multiply-adds, so every distance is the same
// float as the four-wide scan's and the results are identical.
__attribute__((target("avx2"))) size_t withinBlockAvx2(const Grid& g, const Block& blk, float qx, float qy, float qz,
                                                        const float* d2x, const float* d2y, const float* d2z,
                                                        float limit2, float* sel) {
  const __m256 vx = _mm256_set1_ps(qx), vy = _mm256_set1_ps(qy), vz = _mm256_set1_ps(qz), vl = _mm256_set1_ps(limit2);
  const float *xs = g.xs.data(), *ys = g.ys.data(), *zs = g.zs.data();
  uint32_t range[9][2];
  const int n = blockRanges(blk, d2x, d2y, d2z, limit2, range);
  size_t found = 0;
  for (int r = 0; r < n; ++r)
    for (uint32_t j = range[r][0], j1 = range[r][1]; j < j1; j += 8) {
      const __m256 dx = _mm256_sub_ps(_mm256_loadu_ps(xs + j), vx);
      const __m256 dy = _mm256_sub_ps(_mm256_loadu_ps(ys + j), vy);
      const __m256 dz = _mm256_sub_ps(_mm256_loadu_ps(zs + j), vz);
      const __m256 d = _mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_add_ps(_mm256_mul_ps(dy, dy), _mm256_mul_ps(dz, dz)));
      int mask = _mm256_movemask_ps(_mm256_cmp_ps(d, vl, _CMP_LE_OS));
      if (j1 - j < 8) mask &= (1 << (j1 - j)) - 1;
      if (mask == 0) continue;
      alignas(32) float t[8];
      _mm256_store_ps(t, d);
      for (int b = 0; b < 8; ++b) sel[found] = t[b], found += (mask >> b) & 1;
    }
  return found;
}

#endif

size_t withinBlockBest(const Grid& g, const Block& blk, float qx, float qy, float qz, const float* d2x,
                       const float* d2y, const float* d2z, float limit2, float* sel, bool wide) {
#if CC_AVX2_DISPATCH
  if (wide) return withinBlockAvx2(g, blk, qx, qy, qz, d2x, d2y, d2z, limit2, sel);
#else
  (void)wide;
#endif
  return withinBlock(g, blk, qx, qy, qz, d2x, d2y, d2z, limit2, sel);
}

// Every point within limit2 of q, from the cells [jx0, jx1] x [jy0, jy1] x [z0, z1] (the ball's bounding box).
size_t withinBox(const Grid& g, int jx0, int jx1, int jy0, int jy1, uint32_t z0, uint32_t z1, float qx, float qy,
                 float qz, float limit2, std::vector<float>& sel) {
  const Query q(qx, qy, qz, limit2);
  size_t found = 0;
  for (int jy = jy0; jy <= jy1; ++jy)
    for (int jx = jx0; jx <= jx1; ++jx) {
      uint32_t p[2];
      const size_t col = size_t(jy) * size_t(g.nx) + size_t(jx);
      cellBounds(g, col, z0, 1, p);
      cellBounds(g, col, int64_t(z1) + 1, 1, p + 1);
      if (sel.size() < found + (p[1] - p[0]) + 72) sel.resize(2 * (found + (p[1] - p[0]) + 72));
      found = scan(g, p[0], p[1], q, sel.data(), found);
    }
  return found;
}

// The next radius to try when only `found` of k candidates were within limit2: counts grow with the squared
// radius on surfaces and faster in volumes, so scaling by the shortfall overshoots a little, as it should.
float grown(float limit2, size_t found, size_t k, double cellSide) {
  const double f = found == 0 ? 4.0 : std::clamp(1.3 * double(k) / double(found), 1.3, 4.0);
  return float(std::min(std::max(double(limit2) * f, cellSide * cellSide * 1e-4), double(FLT_MAX)));
}

struct Scratch {
  Block block;
  std::vector<float> sel;
  float guess2 = 0;  // squared radius tried first: a little over the last query's k-th squared distance
};

// The cells the ball of squared radius limit2 around q can touch; false when they are the whole grid.
bool ballCells(const Grid& g, float qx, float qy, float qz, float limit2, int& jx0, int& jx1, int& jy0, int& jy1,
               uint32_t& z0, uint32_t& z1) {
  const double r = std::sqrt(double(limit2)) * (1 + 1e-5) + g.s * 1e-6;
  auto cell = [&](double v, double origin, double n) { return std::clamp(std::floor((v - origin) / g.s), 0.0, n - 1); };
  jx0 = int(cell(qx - r, g.x0, g.nx)), jx1 = int(cell(qx + r, g.x0, g.nx));
  jy0 = int(cell(qy - r, g.y0, g.ny)), jy1 = int(cell(qy + r, g.y0, g.ny));
  z0 = uint32_t(cell(qz - r, g.z0, g.nz)), z1 = uint32_t(cell(qz + r, g.z0, g.nz));
  return !(jx0 == 0 && jy0 == 0 && z0 == 0 && jx1 == g.nx - 1 && jy1 == g.ny - 1 && z1 == g.nz - 1);
}

// The k smallest of sel[0..found) ascending, written to the start of the returned pointer. sel must have room
// for 2 * found + 80 floats. limit2 is the limit the values passed; it only guides a cheaper cut.
const float* smallestSorted(float* sel, size_t found, int k, float limit2) {
  if (k <= 32 && found > 32) {
    // Sorting 64 costs two 32-sorts and a merge: first try keeping only the values below a limit that, for counts
    // growing as the radius to the power 2.5, leaves about 27 (a cheap pass over the few dozen values).
    const float t2 = limit2 * float(std::pow(27.0 / double(found), 0.8));
    float* out = sel + found + 4;
    size_t kept = 0;
#if CC_SSE2
    const __m128 vt = _mm_set1_ps(t2);
    for (size_t j = 0; j < found; j += 4) {
      int mask = _mm_movemask_ps(_mm_cmple_ps(_mm_loadu_ps(sel + j), vt));
      if (found - j < 4) mask &= (1 << (found - j)) - 1;
      for (int b = 0; b < 4; ++b) out[kept] = sel[j + size_t(b)], kept += (mask >> b) & 1;
    }
#else
    for (size_t j = 0; j < found; ++j) out[kept] = sel[j], kept += sel[j] <= t2;
#endif
    if (kept >= size_t(k) && kept <= 64) sel = out, found = kept;
  }
  if (k <= 32 && found <= 32) {
    sortnet::sortUpTo32(sel, int(found));
  } else if (k <= 32 && found <= 64) {
    sortnet::smallest32Of64(sel, int(found));
  } else {
    std::nth_element(sel, sel + (k - 1), sel + found);
    std::sort(sel, sel + (k - 1));
  }
  return sel;
}

// Squared distance lower bounds from coordinate v of a point of the cell [lo, lo + s) to the cells below, its
// own and above, shrunk a little: cell numbers come from rounded divisions, and float distances are rounded too.
void sideBounds(double v, double lo, double s, float* d2) {
  const double below = std::max(0.0, v - lo - s * 1e-6), above = std::max(0.0, lo + s - v - s * 1e-6);
  d2[0] = float(below * below * (1 - 1e-5)), d2[1] = 0, d2[2] = float(above * above * (1 - 1e-5));
}

// Answers every point of one cell; done(sortedIndex, d2) receives the k smallest squared distances ascending.
template <class Done>
void queryCell(const Grid& g, size_t cell, int ix, int iy, int k, bool wide, Scratch& s, Done& done) {
  const uint32_t iz = g.cellZ[cell];
  const uint32_t first = g.cellStart[cell], last = g.cellStart[cell + 1];
  findBlock(g, ix, iy, iz, s.block);
  const size_t selSize = size_t(s.block.count) + 72;
  if (s.sel.size() < selSize) s.sel.resize(2 * selSize);
  const double cx = g.x0 + ix * g.s, cy = g.y0 + iy * g.s, cz = g.z0 + double(iz) * g.s;
  // Distance from a point to the outside of the block, per side; +inf where the block reaches the grid's edge.
  const double bx0 = ix - 1 <= 0 ? -INFINITY : cx - g.s, bx1 = ix + 1 >= g.nx - 1 ? INFINITY : cx + 2 * g.s;
  const double by0 = iy - 1 <= 0 ? -INFINITY : cy - g.s, by1 = iy + 1 >= g.ny - 1 ? INFINITY : cy + 2 * g.s;
  const double bz0 = iz <= 1 ? -INFINITY : cz - g.s, bz1 = iz + 1 >= g.nz - 1 ? INFINITY : cz + 2 * g.s;
  for (uint32_t q = first; q < last; ++q) {
    const float qx = g.xs[q], qy = g.ys[q], qz = g.zs[q];
    const double reach = std::min({qx - bx0, bx1 - qx, qy - by0, by1 - qy, qz - bz0, bz1 - qz});
    // Every point outside the block is farther than reach; the margin covers float rounding of the distances.
    const float blockLimit2 = float(std::min(reach * reach * (1 - 1e-5), double(FLT_MAX)));
    float d2x[3], d2y[3], d2z[3];
    sideBounds(qx, cx, g.s, d2x), sideBounds(qy, cy, g.s, d2y), sideBounds(qz, cz, g.s, d2z);
    float* sel = s.sel.data();
    float limit2 = std::min(s.guess2, blockLimit2);
    size_t found = withinBlockBest(g, s.block, qx, qy, qz, d2x, d2y, d2z, limit2, sel, wide);
    // k + 1 values: the query's own 0 is among them.
    const size_t want = size_t(k) + 1;
    while (found < want && limit2 < blockLimit2) {
      limit2 = std::min(grown(limit2, found, want, g.s), blockLimit2);
      found = withinBlockBest(g, s.block, qx, qy, qz, d2x, d2y, d2z, limit2, sel, wide);
    }
    // Past the block's reach: every cell the grown ball touches, until k points are inside it.
    while (found < want) {
      limit2 = grown(limit2, found, want, g.s);
      int jx0, jx1, jy0, jy1;
      uint32_t z0, z1;
      const bool part = ballCells(g, qx, qy, qz, limit2, jx0, jx1, jy0, jy1, z0, z1);
      found = withinBox(g, jx0, jx1, jy0, jy1, z0, z1, qx, qy, qz, part ? limit2 : INFINITY, s.sel);
      sel = s.sel.data();
    }
    if (s.sel.size() < 2 * found + 80) {
      s.sel.resize(2 * found + 80);
      sel = s.sel.data();
    }
    const float* best = smallestSorted(sel, found, int(want), limit2);
    s.guess2 = best[k] * 1.2f;
    done(q, best + 1);
  }
}

template <class Done>
void knnAll(const Map& map, const Indices& idx, int k, KnnScan scan, Progress& progress, const char* stage,
            Done&& done) {
  if (k < 1 || size_t(k) >= idx.size()) throwUsage("k", "k must be at least 1 and below the point count");
  const bool wide = scan == KnnScan::Widest && knnEightWideScanAvailable();
  const Grid g = buildGrid(map, idx, k);
  progress.check(0.1, stage);
  const size_t cells = g.cellZ.size(), batches = 16;
  for (size_t b = 0; b < batches; ++b) {
    const size_t lo = cells * b / batches, hi = cells * (b + 1) / batches;
    parallelChunks(
        hi - lo, 512,
        [&](size_t a, size_t z, const std::atomic<bool>&) {
          Scratch s;
          // Column of the chunk's first cell, then walk forward with the cells.
          size_t col = size_t(std::upper_bound(g.colStart.begin(), g.colStart.end(), uint32_t(lo + a)) -
                              g.colStart.begin()) - 1;
          auto emit = [&](uint32_t sorted, const float* d2) { done(size_t(g.pos[sorted]), d2); };
          for (size_t c = lo + a; c < lo + z; ++c) {
            while (g.colStart[col + 1] <= c) ++col;
            queryCell(g, c, int(col % size_t(g.nx)), int(col / size_t(g.nx)), k, wide, s, emit);
          }
        });
    progress.check(0.1 + 0.9 * double(b + 1) / batches, stage);
  }
}

}  // namespace

bool knnEightWideScanAvailable() {
#if CC_AVX2_DISPATCH
  static const bool avx2 = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return avx2;
#else
  return false;
#endif
}

void forEachKnn(const Map& map, const Indices& idx, int k, Progress& progress, const char* stage,
                const std::function<void(size_t, const float*)>& done, KnnScan scan) {
  knnAll(map, idx, k, scan, progress, stage, done);
}

std::vector<double> meanKnnDistances(const Map& map, const Indices& idx, int k, Progress& progress,
                                     const char* stage, KnnScan scan) {
  std::vector<double> mean(idx.size());
  knnAll(map, idx, k, scan, progress, stage, [&](size_t position, const float* d2) {
    // Square roots two at a time (the same correctly rounded values as std::sqrt), summed in the same order.
    double sum = 0;
    int q = 0;
#if CC_SSE2
    for (; q + 1 < k; q += 2) {
      const __m128d r = _mm_sqrt_pd(_mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(d2 + q)))));
      sum += _mm_cvtsd_f64(r);
      sum += _mm_cvtsd_f64(_mm_unpackhi_pd(r, r));
    }
#endif
    for (; q < k; ++q) sum += std::sqrt(double(d2[q]));
    mean[position] = sum / k;
  });
  return mean;
}

}  // namespace cc::detail
