// Euclidean clustering without a kd-tree: XY columns of side tolerance, the points of a column sorted by z, and
// union-find. A point only needs comparing with later points of its own column and with the z-window
// [z - tol, z + tol] of the four "forward" neighbour columns; the other four neighbours compare with it.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "cropcloud/cluster.h"
#include "cropcloud/error.h"

namespace cc {

namespace {

// The coordinates travel with the item so distance checks read contiguous memory instead of chasing idx.
struct Item {
  uint64_t key;  // column: (ix << 32) | iy, both >= 1 so that iy - 1 never underflows
  float x, y, z;
  uint32_t pos;  // position in the selection
  bool operator<(const Item& o) const { return key != o.key ? key < o.key : (z != o.z ? z < o.z : pos < o.pos); }
};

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
    if (a == b) return;
    if (a < b) parent[b] = a; else parent[a] = b;
  }
};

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

  double x0 = HUGE_VAL, y0 = HUGE_VAL;
  for (uint32_t i : idx) {
    if (i >= map.size()) throwUsage("selection", "index " + std::to_string(i) + " is past the map's end");
    x0 = std::min(x0, double(map.points[i].x()));
    y0 = std::min(y0, double(map.points[i].y()));
  }
  progress.check(0.0, "clustering: grid");
  std::vector<Item> items(n);
  for (size_t k = 0; k < n; ++k) {
    const auto& p = map.points[idx[k]];
    const uint64_t ix = uint64_t(std::floor((p.x() - x0) / tol)) + 1;
    const uint64_t iy = uint64_t(std::floor((p.y() - y0) / tol)) + 1;
    items[k] = {(ix << 32) | iy, p.x(), p.y(), p.z(), uint32_t(k)};
  }
  std::sort(items.begin(), items.end());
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
  progress.check(0.9, "clustering: labelling");

  // Label by root, then order clusters by their first member in selection order (deterministic).
  std::vector<uint32_t> rootOfPos(n);
  for (size_t s = 0; s < n; ++s) rootOfPos[items[s].pos] = uf.find(uint32_t(s));
  std::vector<uint32_t> label(n, UINT32_MAX);
  std::vector<size_t> sizes;
  std::vector<uint32_t> labelOfPos(n);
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
