#include "filters/knn_grid.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <emmintrin.h>

#include "cropcloud/error.h"
#include "filters/point_grid.h"
#include "filters/radix_sort.h"
#include "filters/sort_network.h"

namespace cc::detail {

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

// Cell side for about 0.3 k points per cell for a typical point: the ball of one cell's radius then holds about
// k points on a surface (pi * 0.3 k) or in a volume (4.2 * 0.3 k), so most queries finish in the first block.
// The occupancy grows as s^e with e = 2 on surfaces and 3 in volumes: e is measured from occupancies at s and 2 s.
double cellSide(const Map& map, const Indices& idx, int k, const Eigen::Vector3d& ext) {
  const double n = double(idx.size()), target = 0.3 * k;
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
  g.xs.resize(n), g.ys.resize(n), g.zs.resize(n);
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

// Candidate coordinates in contiguous arrays, padded to whole SSE lanes.
struct Candidates {
  std::vector<float> x, y, z;
  size_t m = 0;
  size_t self = SIZE_MAX;  // candidate index of the query point itself
  void clear() { m = 0, self = SIZE_MAX; }
  void append(const Grid& g, uint32_t p0, uint32_t p1, uint32_t query) {
    const size_t need = m + (p1 - p0) + 4;
    if (x.size() < need) x.resize(2 * need), y.resize(2 * need), z.resize(2 * need);
    if (query >= p0 && query < p1) self = m + (query - p0);
    std::memcpy(x.data() + m, g.xs.data() + p0, (p1 - p0) * sizeof(float));
    std::memcpy(y.data() + m, g.ys.data() + p0, (p1 - p0) * sizeof(float));
    std::memcpy(z.data() + m, g.zs.data() + p0, (p1 - p0) * sizeof(float));
    m += p1 - p0;
  }
};

// Gathers the points of the cells [jx0, jx1] x [jy0, jy1] x [z0, z1] (the query's sorted index is `query`).
void gatherBox(const Grid& g, int jx0, int jx1, int jy0, int jy1, uint32_t z0, uint32_t z1, uint32_t query,
               Candidates& c) {
  c.clear();
  for (int jy = jy0; jy <= jy1; ++jy)
    for (int jx = jx0; jx <= jx1; ++jx) {
      const size_t col = size_t(jy) * size_t(g.nx) + size_t(jx);
      const uint32_t* a0 = g.cellZ.data() + g.colStart[col];
      const uint32_t* a1 = g.cellZ.data() + g.colStart[col + 1];
      if (a0 == a1) continue;
      const uint32_t* a = std::lower_bound(a0, a1, z0);
      const uint32_t* b = std::upper_bound(a, a1, z1);
      if (a != b) c.append(g, g.cellStart[size_t(a - g.cellZ.data())], g.cellStart[size_t(b - g.cellZ.data())], query);
    }
}

// Writes to sel the squared distances from q to the candidates that are <= limit2, skipping the query itself, and
// returns their count. The distance arithmetic is exactly dx*dx + (dy*dy + dz*dz) in single precision, four
// candidates at a time; lanes past the last candidate are masked off.
size_t within(const Candidates& c, float qx, float qy, float qz, float limit2, float* sel) {
  const __m128 vx = _mm_set1_ps(qx), vy = _mm_set1_ps(qy), vz = _mm_set1_ps(qz), vl = _mm_set1_ps(limit2);
  size_t found = 0;
  for (size_t j = 0; j < c.m; j += 4) {
    const __m128 dx = _mm_sub_ps(_mm_loadu_ps(c.x.data() + j), vx);
    const __m128 dy = _mm_sub_ps(_mm_loadu_ps(c.y.data() + j), vy);
    const __m128 dz = _mm_sub_ps(_mm_loadu_ps(c.z.data() + j), vz);
    const __m128 d = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_add_ps(_mm_mul_ps(dy, dy), _mm_mul_ps(dz, dz)));
    int mask = _mm_movemask_ps(_mm_cmple_ps(d, vl));
    if (j + 4 > c.m) mask &= (1 << (c.m - j)) - 1;
    if (c.self - j < 4) mask &= ~(1 << (c.self - j));
    if (mask == 0) continue;
    alignas(16) float t[4];
    _mm_store_ps(t, d);
    while (mask) {
      const int bit = __builtin_ctz(unsigned(mask));
      mask &= mask - 1;
      sel[found++] = t[bit];
    }
  }
  return found;
}

// The next radius to try when only `found` of k candidates were within limit2: counts grow with the squared
// radius on surfaces and faster in volumes, so scaling by the shortfall overshoots a little, as it should.
float grown(float limit2, size_t found, int k, double cellSide) {
  const double f = found == 0 ? 4.0 : std::clamp(1.3 * double(k) / double(found), 1.3, 4.0);
  return float(std::min(std::max(double(limit2) * f, cellSide * cellSide * 1e-4), double(FLT_MAX)));
}

struct Scratch {
  Candidates block, ball;
  std::vector<float> sel;
  float guess2 = 0;  // squared radius tried first: a little over the last query's k-th squared distance
};

// The cells the ball of squared radius limit2 around q can touch; false when they are the whole grid.
bool ballCells(const Grid& g, float qx, float qy, float qz, float limit2, int& jx0, int& jx1, int& jy0, int& jy1,
               uint32_t& z0, uint32_t& z1) {
  const double r = std::sqrt(double(limit2)) * (1 + 1e-5);
  auto cell = [&](double v, double origin, double n) { return std::clamp(std::floor((v - origin) / g.s), 0.0, n - 1); };
  jx0 = int(cell(qx - r, g.x0, g.nx)), jx1 = int(cell(qx + r, g.x0, g.nx));
  jy0 = int(cell(qy - r, g.y0, g.ny)), jy1 = int(cell(qy + r, g.y0, g.ny));
  z0 = uint32_t(cell(qz - r, g.z0, g.nz)), z1 = uint32_t(cell(qz + r, g.z0, g.nz));
  return !(jx0 == 0 && jy0 == 0 && z0 == 0 && jx1 == g.nx - 1 && jy1 == g.ny - 1 && z1 == g.nz - 1);
}

// The k smallest of sel[0..found) ascending in sel[0..k).
void smallestSorted(float* sel, size_t found, int k) {
  if (k <= 32 && found <= 32) {
    sortnet::sortUpTo32(sel, int(found));
  } else if (k <= 32 && found <= 64) {
    sortnet::smallest32Of64(sel, int(found));
  } else {
    std::nth_element(sel, sel + (k - 1), sel + found);
    std::sort(sel, sel + (k - 1));
  }
}

// Answers every point of one cell; done(sortedIndex, d2) receives the k smallest squared distances ascending.
template <class Done>
void queryCell(const Grid& g, size_t cell, int ix, int iy, int k, Scratch& s, Done& done) {
  const uint32_t iz = g.cellZ[cell];
  const uint32_t first = g.cellStart[cell], last = g.cellStart[cell + 1];
  gatherBox(g, std::max(ix - 1, 0), std::min(ix + 1, g.nx - 1), std::max(iy - 1, 0), std::min(iy + 1, g.ny - 1),
            iz == 0 ? 0 : iz - 1, std::min(iz + 1, g.nz - 1), first, s.block);
  const size_t self0 = s.block.self;
  const size_t selSize = std::max<size_t>(s.block.m, 64) + 4;
  if (s.sel.size() < selSize) s.sel.resize(2 * selSize);
  // Distance from a point to the outside of the block, per side; +inf where the block reaches the grid's edge.
  const double bx0 = ix - 1 <= 0 ? -INFINITY : g.x0 + (ix - 1) * g.s;
  const double bx1 = ix + 1 >= g.nx - 1 ? INFINITY : g.x0 + (ix + 2) * g.s;
  const double by0 = iy - 1 <= 0 ? -INFINITY : g.y0 + (iy - 1) * g.s;
  const double by1 = iy + 1 >= g.ny - 1 ? INFINITY : g.y0 + (iy + 2) * g.s;
  const double bz0 = iz <= 1 ? -INFINITY : g.z0 + (double(iz) - 1) * g.s;
  const double bz1 = iz + 1 >= g.nz - 1 ? INFINITY : g.z0 + (double(iz) + 2) * g.s;
  for (uint32_t q = first; q < last; ++q) {
    const float qx = g.xs[q], qy = g.ys[q], qz = g.zs[q];
    s.block.self = self0 + (q - first);
    const double reach = std::min({qx - bx0, bx1 - qx, qy - by0, by1 - qy, qz - bz0, bz1 - qz});
    // Every point outside the block is farther than reach; the margin covers float rounding of the distances.
    const float blockLimit2 = float(std::min(reach * reach * (1 - 1e-5), double(FLT_MAX)));
    float* sel = s.sel.data();
    float limit2 = std::min(s.guess2, blockLimit2);
    size_t found = within(s.block, qx, qy, qz, limit2, sel);
    while (found < size_t(k) && limit2 < blockLimit2) {
      limit2 = std::min(grown(limit2, found, k, g.s), blockLimit2);
      found = within(s.block, qx, qy, qz, limit2, sel);
    }
    // Past the block's reach: every cell the grown ball touches, until k points are inside it.
    while (found < size_t(k)) {
      limit2 = grown(limit2, found, k, g.s);
      int jx0, jx1, jy0, jy1;
      uint32_t z0, z1;
      const bool part = ballCells(g, qx, qy, qz, limit2, jx0, jx1, jy0, jy1, z0, z1);
      gatherBox(g, jx0, jx1, jy0, jy1, z0, z1, q, s.ball);
      if (s.sel.size() < s.ball.m + 68) s.sel.resize(2 * (s.ball.m + 68));
      sel = s.sel.data();
      found = within(s.ball, qx, qy, qz, part ? limit2 : INFINITY, sel);
    }
    smallestSorted(sel, found, k);
    s.guess2 = sel[k - 1] * 1.2f;
    done(q, sel);
  }
}

template <class Done>
void knnAll(const Map& map, const Indices& idx, int k, Progress& progress, const char* stage, Done&& done) {
  if (k < 1 || size_t(k) >= idx.size()) throwUsage("k", "k must be at least 1 and below the point count");
  const Grid g = buildGrid(map, idx, k);
  progress.check(0.1, stage);
  const size_t cells = g.cellZ.size(), batches = 16;
  for (size_t b = 0; b < batches; ++b) {
    const size_t lo = cells * b / batches, hi = cells * (b + 1) / batches;
    parallelFor(
        hi - lo,
        [&](size_t a, size_t z) {
          Scratch s;
          // Column of the chunk's first cell, then walk forward with the cells.
          size_t col = size_t(std::upper_bound(g.colStart.begin(), g.colStart.end(), uint32_t(lo + a)) -
                              g.colStart.begin()) - 1;
          auto emit = [&](uint32_t sorted, const float* d2) { done(size_t(g.pos[sorted]), d2); };
          for (size_t c = lo + a; c < lo + z; ++c) {
            while (g.colStart[col + 1] <= c) ++col;
            queryCell(g, c, int(col % size_t(g.nx)), int(col / size_t(g.nx)), k, s, emit);
          }
        },
        512);
    progress.check(0.1 + 0.9 * double(b + 1) / batches, stage);
  }
}

}  // namespace

void forEachKnn(const Map& map, const Indices& idx, int k, Progress& progress, const char* stage,
                const std::function<void(size_t, const float*)>& done) {
  knnAll(map, idx, k, progress, stage, done);
}

std::vector<double> meanKnnDistances(const Map& map, const Indices& idx, int k, Progress& progress,
                                     const char* stage) {
  std::vector<double> mean(idx.size());
  knnAll(map, idx, k, progress, stage, [&](size_t position, const float* d2) {
    double sum = 0;
    for (int q = 0; q < k; ++q) sum += std::sqrt(double(d2[q]));
    mean[position] = sum / k;
  });
  return mean;
}

}  // namespace cc::detail
