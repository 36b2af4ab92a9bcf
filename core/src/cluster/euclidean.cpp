// Euclidean clustering without a kd-tree, union-find over a grid, by one of two layouts chosen by density:
// - dense selections (a potted plant at 1 cm): cubic cells of side tol / sqrt(3), so the points of one cell are
//   all within tol of each other and join as a whole. Two cells can only hold linked points when at most two
//   cells apart on every axis, so a cell is compared with the 62 "forward" cells of its 5 x 5 x 5 block, point
//   pairs only while the two cells' components are still apart (the first pair within tol ends it) and only
//   when the cells' bounding boxes do not settle the question;
// - sparse selections (a field canopy at 7.5 cm, about one point per such cell): XY columns of side tol, points
//   of a column sorted by z; a point is compared with later points of its column and with the z-window
//   [z - tol, z + tol] of the four "forward" neighbour columns, four points at a time. Columns come from a
//   direct table and a counting sort; only when that table would dwarf the selection (a wide extent at a small
//   tolerance) do occupied columns come from a radix sort instead.
// The partition is unique, so both give the same clusters.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "cluster/euclidean_columns.h"
#include "cropcloud/cluster.h"
#include "cropcloud/error.h"
#include "filters/knn_grid.h"
#include "filters/radix_sort.h"

namespace cc {

namespace {

using detail::clusterScratch;

struct UnionFind {
  std::vector<uint32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t a) {
    while (parent[a] != a) {
      parent[a] = parent[parent[a]];
      a = parent[a];
    }
    return a;
  }
  // The smaller root wins so the structure, not the visiting order, decides the representative.
  void unite(uint32_t a, uint32_t b) {
    a = find(a);
    b = find(b);
    if (a < b) parent[b] = a; else if (b < a) parent[a] = b;
  }
};

struct Cells {
  uint64_t nx = 1, ny = 1, nz = 1;
  std::vector<float> x, y, z;       // points sorted by cell, selection order within a cell
  std::vector<uint32_t> pos;        // selection position of each sorted point
  std::vector<uint64_t> key;        // per occupied cell, ascending: (iy * nx + ix) * nz + iz
  std::vector<uint32_t> start;      // per occupied cell + 1: first sorted point
  std::vector<float> box;           // per occupied cell: min x, y, z, max x, y, z of its points
  std::vector<uint64_t> colKey;     // occupied columns (iy * nx + ix), ascending
  std::vector<uint32_t> colStart;   // per occupied column + 1: first cell
};

Cells buildCells(const Map& map, const Indices& idx, double side) {
  Cells g;
  const size_t n = idx.size();
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = Eigen::Vector3f::Constant(-INFINITY);
  for (uint32_t i : idx) {
    if (i >= map.size()) throwUsage("selection", "index " + std::to_string(i) + " is past the map's end");
    if (!map.points[i].allFinite()) throwInput(map.sourcePath, "a point has a NaN or infinite coordinate");
    lo = lo.cwiseMin(map.points[i]);
    hi = hi.cwiseMax(map.points[i]);
  }
  const Eigen::Vector3d ext = (hi - lo).cast<double>();
  g.nx = uint64_t(ext.x() / side) + 1, g.ny = uint64_t(ext.y() / side) + 1, g.nz = uint64_t(ext.z() / side) + 1;
  if (double(g.nx) * double(g.ny) * double(g.nz) > 9e18)
    throwUsage("tolerance", "the cluster tolerance is too small for the selection's extent");
  std::vector<uint64_t> keys = clusterScratch<uint64_t>(n);
  std::vector<uint32_t> order = clusterScratch<uint32_t>(n);
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f& p = map.points[idx[k]];
    const uint64_t ix = std::min(uint64_t((double(p.x()) - lo.x()) / side), g.nx - 1);
    const uint64_t iy = std::min(uint64_t((double(p.y()) - lo.y()) / side), g.ny - 1);
    const uint64_t iz = std::min(uint64_t((double(p.z()) - lo.z()) / side), g.nz - 1);
    keys[k] = (iy * g.nx + ix) * g.nz + iz;
    order[k] = uint32_t(k);
  }
  detail::radixSortPairs(keys, order, detail::bitsFor(g.nx * g.ny * g.nz - 1));
  g.x = clusterScratch<float>(n), g.y = clusterScratch<float>(n), g.z = clusterScratch<float>(n);
  for (size_t q = 0; q < n; ++q) {
    const Eigen::Vector3f& p = map.points[idx[order[q]]];
    g.x[q] = p.x(), g.y[q] = p.y(), g.z[q] = p.z();
    if (q == 0 || keys[q] != keys[q - 1]) {
      g.key.push_back(keys[q]);
      g.start.push_back(uint32_t(q));
      g.box.insert(g.box.end(), {p.x(), p.y(), p.z(), p.x(), p.y(), p.z()});
      const uint64_t col = keys[q] / g.nz;
      if (g.colKey.empty() || g.colKey.back() != col) {
        g.colKey.push_back(col);
        g.colStart.push_back(uint32_t(g.key.size() - 1));
      }
    } else {
      float* b = g.box.data() + 6 * (g.key.size() - 1);
      b[0] = std::min(b[0], p.x()), b[1] = std::min(b[1], p.y()), b[2] = std::min(b[2], p.z());
      b[3] = std::max(b[3], p.x()), b[4] = std::max(b[4], p.y()), b[5] = std::max(b[5], p.z());
    }
  }
  g.start.push_back(uint32_t(n));
  g.colStart.push_back(uint32_t(g.key.size()));
  g.pos = std::move(order);
  return g;
}


// The column layout; returns the union-find root of every selection position.
struct Item {
  uint64_t key;  // column: (ix << 32) | iy, both >= 1 so that iy - 1 never underflows
  float x, y, z;
  uint32_t pos;  // position in the selection
};

std::vector<uint32_t> rootsByColumns(const Map& map, const Indices& idx, double tol, Progress& progress) {
  const size_t n = idx.size();
  double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
  for (uint32_t i : idx) {
    x0 = std::min(x0, double(map.points[i].x())), x1 = std::max(x1, double(map.points[i].x()));
    y0 = std::min(y0, double(map.points[i].y())), y1 = std::max(y1, double(map.points[i].y()));
  }
  // Sorted by (column, z) with one radix sort of (compact column << 32 | z as an ordered integer).
  const uint64_t ny = uint64_t(std::floor((y1 - y0) / tol)) + 3;
  std::vector<Item> items(n);
  std::vector<uint64_t> keys(n);
  std::vector<uint32_t> order(n);
  for (size_t k = 0; k < n; ++k) {
    const auto& p = map.points[idx[k]];
    const uint64_t ix = uint64_t(std::floor((p.x() - x0) / tol)) + 1;
    const uint64_t iy = uint64_t(std::floor((p.y() - y0) / tol)) + 1;
    items[k] = {(ix << 32) | iy, p.x(), p.y(), p.z(), uint32_t(k)};
    uint32_t zb;
    std::memcpy(&zb, &items[k].z, 4);
    zb = (zb & 0x80000000u) ? ~zb : (zb | 0x80000000u);
    keys[k] = ((ix * ny + iy) << 32) | zb;
    order[k] = uint32_t(k);
  }
  const int bits = 32 + detail::bitsFor((uint64_t(std::floor((x1 - x0) / tol)) + 2) * ny);
  if (bits <= 64) {
    detail::radixSortPairs(keys, order, bits);
    std::vector<Item> sorted(n);
    for (size_t q = 0; q < n; ++q) sorted[q] = items[order[q]];
    items.swap(sorted);
  } else {
    std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
      return a.key != b.key ? a.key < b.key : (a.z != b.z ? a.z < b.z : a.pos < b.pos);
    });
  }
  keys = {};
  order = {};
  progress.check(0.3, "clustering: linking");
  // Column ranges in sorted order.
  std::vector<uint64_t> colKey;
  std::vector<uint32_t> colStart;
  for (size_t k = 0; k < n; ++k)
    if (k == 0 || items[k].key != items[k - 1].key) {
      colKey.push_back(items[k].key);
      colStart.push_back(uint32_t(k));
    }
  colStart.push_back(uint32_t(n));
  const size_t ncol = colKey.size();

  UnionFind uf(n);  // over sorted positions
  const float tolf = float(tol);
  const double tol2 = tol * tol;
  auto near = [tol2](const Item& a, const Item& b) {
    const double dx = double(a.x) - b.x, dy = double(a.y) - b.y, dz = double(a.z) - b.z;
    return dx * dx + dy * dy + dz * dz <= tol2;
  };
  auto linkWindow = [&](size_t a, size_t c) {
    // Point a against the points of column c with z in [z_a - tol, z_a + tol].
    const float za = items[a].z;
    const uint32_t b0 = colStart[c], b1 = colStart[c + 1];
    const Item* first = std::lower_bound(items.data() + b0, items.data() + b1, za - tolf,
                                         [](const Item& it, float z) { return it.z < z; });
    for (const Item* it = first; it != items.data() + b1 && it->z <= za + tolf; ++it)
      if (near(items[a], *it)) uf.unite(uint32_t(a), uint32_t(it - items.data()));
  };

  size_t q = 0;  // first column with key >= (ix + 1, iy - 1), advances monotonically
  for (size_t c = 0; c < ncol; ++c) {
    if ((c & 0x3fff) == 0) progress.check(0.3 + 0.6 * double(c) / double(ncol), "clustering: linking");
    const uint64_t key = colKey[c];
    const uint64_t ix = key >> 32, iy = key & 0xffffffffu;
    size_t forward[4];
    int nf = 0;
    if (c + 1 < ncol && colKey[c + 1] == ((ix << 32) | (iy + 1))) forward[nf++] = c + 1;
    const uint64_t lowKey = ((ix + 1) << 32) | (iy - 1);
    while (q < ncol && colKey[q] < lowKey) ++q;
    for (size_t r = q; r < ncol && colKey[r] <= (((ix + 1) << 32) | (iy + 1)); ++r) forward[nf++] = r;
    const uint32_t a0 = colStart[c], a1 = colStart[c + 1];
    for (uint32_t a = a0; a < a1; ++a) {
      for (uint32_t b = a + 1; b < a1 && items[b].z <= items[a].z + tolf; ++b)
        if (near(items[a], items[b])) uf.unite(a, b);
      for (int f = 0; f < nf; ++f) linkWindow(a, forward[f]);
    }
  }
  std::vector<uint32_t> rootOfPos(n);
  for (size_t q = 0; q < n; ++q) rootOfPos[items[q].pos] = uf.find(uint32_t(q));
  return rootOfPos;
}

// The cell layout; returns the union-find root of every selection position.
std::vector<uint32_t> rootsByCells(const Map& map, const Indices& idx, double tol, Progress& progress) {
  const size_t n = idx.size();
  // Slightly under tol / sqrt(3): two points of one cell are then within tol even after rounding.
  const double side = tol / std::sqrt(3.0) * (1 - 1e-9);
  const Cells g = buildCells(map, idx, side);
  progress.check(0.3, "clustering: linking");

  const double tol2 = tol * tol;
  auto near = [&](uint32_t a, uint32_t b) {
    const double dx = double(g.x[a]) - g.x[b], dy = double(g.y[a]) - g.y[b], dz = double(g.z[a]) - g.z[b];
    return dx * dx + dy * dy + dz * dz <= tol2;
  };
  // 0: no pair can be within tol, 2: every pair is, 1: the points decide.
  auto boxes = [&](size_t a, size_t b) {
    const float* p = g.box.data() + 6 * a;
    const float* q = g.box.data() + 6 * b;
    double gap2 = 0, span2 = 0;
    for (int d = 0; d < 3; ++d) {
      const double gap = std::max({0.0, double(q[d]) - p[d + 3], double(p[d]) - q[d + 3]});
      const double span = std::max(double(q[d + 3]) - p[d], double(p[d + 3]) - q[d]);
      gap2 += gap * gap;
      span2 += span * span;
    }
    return gap2 > tol2 ? 0 : (span2 <= tol2 ? 2 : 1);
  };
  auto linked = [&](size_t a, size_t b) {
    const int bx = boxes(a, b);
    if (bx != 1) return bx == 2;
    for (uint32_t i = g.start[a]; i < g.start[a + 1]; ++i)
      for (uint32_t j = g.start[b]; j < g.start[b + 1]; ++j)
        if (near(i, j)) return true;
    return false;
  };
  const size_t cells = g.key.size();
  UnionFind uf(cells);
  // Occupied column of an (x, y) column: a direct table when it is small enough, else a binary search.
  std::vector<uint32_t> colTable;
  if (double(g.nx) * double(g.ny) <= 4.0 * double(n) + 1024) {
    colTable.assign(g.nx * g.ny, UINT32_MAX);
    for (size_t k = 0; k < g.colKey.size(); ++k) colTable[g.colKey[k]] = uint32_t(k);
  }
  auto column = [&](uint64_t col, size_t& c0, size_t& c1) {
    size_t k;
    if (!colTable.empty()) {
      if (colTable[col] == UINT32_MAX) return false;
      k = colTable[col];
    } else {
      const auto it = std::lower_bound(g.colKey.begin(), g.colKey.end(), col);
      if (it == g.colKey.end() || *it != col) return false;
      k = size_t(it - g.colKey.begin());
    }
    c0 = g.colStart[k], c1 = g.colStart[k + 1];
    return true;
  };
  for (size_t ci = 0; ci < g.colKey.size(); ++ci) {
    if ((ci & 0x3fff) == 0) progress.check(0.3 + 0.6 * double(ci) / double(g.colKey.size()), "clustering: linking");
    const uint64_t col = g.colKey[ci];
    const int64_t ix = int64_t(col % g.nx), iy = int64_t(col / g.nx);
    // Forward columns: the rest of this row up to two cells on, and the next two rows five columns wide. Their
    // cell ranges are looked up once per column, not once per cell.
    size_t fwd[12][2];
    int nf = 0;
    for (int64_t dy = 0; dy <= 2; ++dy)
      for (int64_t dx = dy == 0 ? 1 : -2; dx <= 2; ++dx) {
        const int64_t jx = ix + dx, jy = iy + dy;
        if (jx < 0 || jx >= int64_t(g.nx) || jy >= int64_t(g.ny)) continue;
        if (column(uint64_t(jy) * g.nx + uint64_t(jx), fwd[nf][0], fwd[nf][1])) ++nf;
      }
    for (size_t a = g.colStart[ci]; a < g.colStart[ci + 1]; ++a) {
      const int64_t iz = int64_t(g.key[a] % g.nz);
      auto tryLink = [&](size_t b) {
        const uint32_t ra = uf.find(uint32_t(a)), rb = uf.find(uint32_t(b));
        if (ra != rb && linked(a, b)) uf.unite(ra, rb);
      };
      // The same column: the next cells up to two above.
      for (size_t b = a + 1; b < g.colStart[ci + 1] && int64_t(g.key[b] % g.nz) <= iz + 2; ++b) tryLink(b);
      for (int f = 0; f < nf; ++f) {
        const uint64_t base = g.key[fwd[f][0]] - g.key[fwd[f][0]] % g.nz;
        const uint64_t zlo = uint64_t(std::max<int64_t>(0, iz - 2));
        size_t b = size_t(std::lower_bound(g.key.begin() + fwd[f][0], g.key.begin() + fwd[f][1], base + zlo) -
                          g.key.begin());
        for (; b < fwd[f][1] && int64_t(g.key[b] - base) <= iz + 2; ++b) tryLink(b);
      }
    }
  }
  std::vector<uint32_t> rootOfPos = clusterScratch<uint32_t>(n);
  for (size_t c = 0; c < cells; ++c) {
    const uint32_t r = uf.find(uint32_t(c));
    for (uint32_t q = g.start[c]; q < g.start[c + 1]; ++q) rootOfPos[g.pos[q]] = r;
  }
  return rootOfPos;
}

}  // namespace

ClusterSet euclideanClusters(const Map& map, const Indices& idx, const EuclideanClusterParams& params,
                             Progress& progress) {
  const double tol = params.toleranceM;
  if (!(tol > 0) || !std::isfinite(tol)) throwUsage("tolerance", "the cluster tolerance must be > 0 metres");
  if (idx.empty()) throwUsage("selection", "no points to cluster", "the selection is empty");
  if (params.maxPoints != 0 && params.maxPoints < params.minPoints)
    throwUsage("max-points", "the maximum cluster size is below the minimum");
  const size_t n = idx.size();
  if (n > size_t(UINT32_MAX)) throwUsage("selection", "too many points for one clustering run");
  progress.check(0.0, "clustering: grid");
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = Eigen::Vector3f::Constant(-INFINITY);
  for (uint32_t i : idx) {
    if (i >= map.size()) throwUsage("selection", "index " + std::to_string(i) + " is past the map's end");
    const Eigen::Vector3f& p = map.points[i];
    if (!p.allFinite()) throwInput(map.sourcePath, "a point has a NaN or infinite coordinate");
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  // Whole cells pay off once a typical point shares its tol / sqrt(3) cell with a few others.
  const bool dense = detail::sampledOccupancy(map, idx, tol / std::sqrt(3.0)) >= 3;
  std::vector<uint32_t> rootOfPos;
  if (dense) rootOfPos = rootsByCells(map, idx, tol, progress);
  else rootOfPos = detail::rootsByColumnTable(map, idx, tol, lo, hi, progress);
  if (rootOfPos.empty()) rootOfPos = rootsByColumns(map, idx, tol, progress);
  progress.check(0.9, "clustering: labelling");
  // Label by root, then order clusters by their first member in selection order (deterministic).
  std::vector<uint32_t> label = clusterScratch<uint32_t>(n, UINT32_MAX);
  std::vector<size_t> sizes;
  std::vector<uint32_t>& labelOfPos = rootOfPos;  // each root is read once, before its slot takes the label
  for (size_t k = 0; k < n; ++k) {
    uint32_t& l = label[rootOfPos[k]];
    if (l == UINT32_MAX) {
      l = uint32_t(sizes.size());
      sizes.push_back(0);
    }
    ++sizes[l];
    labelOfPos[k] = l;
  }
  ClusterSet out;
  std::vector<int64_t> slot(sizes.size(), -1);
  for (size_t l = 0; l < sizes.size(); ++l) {
    if (sizes[l] < params.minPoints) {
      ++out.droppedSmall;
      out.droppedPoints += sizes[l];
    } else if (params.maxPoints != 0 && sizes[l] > params.maxPoints) {
      ++out.droppedLarge;
      out.droppedPoints += sizes[l];
    } else {
      slot[l] = int64_t(out.clusters.size());
      out.clusters.emplace_back();
      out.clusters.back().reserve(sizes[l]);
    }
  }
  for (size_t k = 0; k < n; ++k)
    if (slot[labelOfPos[k]] >= 0) out.clusters[size_t(slot[labelOfPos[k]])].push_back(idx[k]);
  progress.check(1.0, "clustering");
  return out;
}

std::vector<Eigen::Vector3d> clusterCentroids(const Map& map, const std::vector<Indices>& clusters) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(clusters.size());
  for (const Indices& c : clusters) {
    if (c.empty()) throwUsage("cluster", "an empty cluster has no centroid");
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for (uint32_t i : c) s += map.points[i].cast<double>();
    out.push_back(s / double(c.size()) + map.offset);
  }
  return out;
}

}  // namespace cc
