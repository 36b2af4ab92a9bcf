// Radius outlier removal (seed 004) with the work per point bounded whatever the density and the radius: cubic
// cells of side just under R / sqrt 3, so the points of one cell are all within R of each other. A cell holding
// more than minNeighbours points keeps all of them without a distance computed (a dense scan at a radius wider
// than its detail: nearly every cell). Otherwise each point looks at the 5 x 5 x 5 cells around its own (none
// farther can be within R): cells whose box lies inside its sphere count whole, cells outside it are skipped, and
// only the cells the sphere cuts are scanned point by point, until minNeighbours are found. The counts are those
// of the all-pairs float test, so the kept set is exactly the brute force's.
#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/filters.h"
#include "cropcloud/parallel.h"
#include "filters/radix_sort.h"

namespace cc {
namespace {

struct Cells {
  double side = 1, x0 = 0, y0 = 0, z0 = 0;
  uint64_t nx = 1, ny = 1, nz = 1;
  std::vector<Eigen::Vector3f> pts;  // sorted by cell, selection order within a cell
  std::vector<uint32_t> pos;         // selection position of each sorted point
  std::vector<uint64_t> key;         // per occupied cell, ascending: (iy * nx + ix) * nz + iz
  std::vector<uint32_t> start;       // per occupied cell + 1
  std::vector<float> box;            // per occupied cell: min x, y, z, max x, y, z of its points
};

Cells buildCells(const Map& map, const Indices& idx, double side) {
  Cells g;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = Eigen::Vector3f::Constant(-INFINITY);
  for (uint32_t i : idx) {
    if (i >= map.size()) throwUsage("selection", "index " + std::to_string(i) + " is past the map's end");
    if (!map.points[i].allFinite()) throwInput(map.sourcePath, "a point has a NaN or infinite coordinate");
    lo = lo.cwiseMin(map.points[i]), hi = hi.cwiseMax(map.points[i]);
  }
  const Eigen::Vector3d ext = (hi - lo).cast<double>();
  g.side = side, g.x0 = lo.x(), g.y0 = lo.y(), g.z0 = lo.z();
  g.nx = uint64_t(ext.x() / side) + 1, g.ny = uint64_t(ext.y() / side) + 1, g.nz = uint64_t(ext.z() / side) + 1;
  if (double(g.nx) * double(g.ny) * double(g.nz) > 9e18)
    throwUsage("--radius", "the radius is too small for the selection's extent (more than 2^63 cells)",
               "crop the map or use a larger radius");
  const size_t n = idx.size();
  std::vector<uint64_t> keys(n);
  std::vector<uint32_t> order(n);
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f& p = map.points[idx[k]];
    const uint64_t ix = std::min(uint64_t((double(p.x()) - g.x0) / side), g.nx - 1);
    const uint64_t iy = std::min(uint64_t((double(p.y()) - g.y0) / side), g.ny - 1);
    const uint64_t iz = std::min(uint64_t((double(p.z()) - g.z0) / side), g.nz - 1);
    keys[k] = (iy * g.nx + ix) * g.nz + iz;
    order[k] = uint32_t(k);
  }
  detail::radixSortPairs(keys, order, detail::bitsFor(g.nx * g.ny * g.nz - 1));
  g.pts.resize(n);
  for (size_t q = 0; q < n; ++q) {
    const Eigen::Vector3f& p = map.points[idx[order[q]]];
    g.pts[q] = p;
    if (q == 0 || keys[q] != keys[q - 1]) {
      g.key.push_back(keys[q]);
      g.start.push_back(uint32_t(q));
      g.box.insert(g.box.end(), {p.x(), p.y(), p.z(), p.x(), p.y(), p.z()});
    } else {
      float* b = g.box.data() + 6 * (g.key.size() - 1);
      for (int a = 0; a < 3; ++a) b[a] = std::min(b[a], p[a]), b[3 + a] = std::max(b[3 + a], p[a]);
    }
  }
  g.start.push_back(uint32_t(n));
  g.pos = std::move(order);
  return g;
}

// The occupied cells of the 5 x 5 x 5 block around cell c, as indices into g.key.
void blockCells(const Cells& g, size_t c, std::vector<uint32_t>& out) {
  out.clear();
  const uint64_t key = g.key[c], iz = key % g.nz, col = key / g.nz, ix = col % g.nx, iy = col / g.nx;
  const uint64_t z0 = iz >= 2 ? iz - 2 : 0, z1 = std::min(iz + 2, g.nz - 1);
  for (uint64_t jy = iy >= 2 ? iy - 2 : 0; jy <= std::min(iy + 2, g.ny - 1); ++jy)
    for (uint64_t jx = ix >= 2 ? ix - 2 : 0; jx <= std::min(ix + 2, g.nx - 1); ++jx) {
      const uint64_t base = (jy * g.nx + jx) * g.nz;
      auto it = std::lower_bound(g.key.begin(), g.key.end(), base + z0);
      for (; it != g.key.end() && *it <= base + z1; ++it) out.push_back(uint32_t(it - g.key.begin()));
    }
}

}  // namespace

Indices radiusOutlierRemoval(const Map& map, const Indices& idx, const RadiusOutlierParams& params,
                             Progress& progress) {
  if (idx.empty()) throwUsage("selection", "the selection is empty; no outliers to remove");
  if (!(params.radiusM > 0) || !std::isfinite(params.radiusM))
    throwUsage("--radius", "the search radius must be a positive number of metres");
  if (params.minNeighbours < 0) throwUsage("--min-neighbours", "the neighbour count must be >= 0");
  const float rf = float(params.radiusM);
  const float r2f = rf * rf;
  const double r2 = double(rf) * double(rf);
  const Cells g = buildCells(map, idx, double(rf) / std::sqrt(3.0) * (1 - 1e-4));
  progress.check(0.1, "radius outlier removal");
  const uint32_t need = uint32_t(params.minNeighbours);
  std::vector<uint8_t> keep(g.pts.size(), 0);
  const size_t cells = g.key.size(), batches = 16;
  for (size_t b = 0; b < batches; ++b) {
    const size_t lo = cells * b / batches, hi = cells * (b + 1) / batches;
    parallelChunks(
        hi - lo, 1024,
        [&](size_t a, size_t z, const std::atomic<bool>&) {
          std::vector<uint32_t> block;
          for (size_t c = lo + a; c < lo + z; ++c) {
            const uint32_t first = g.start[c], last = g.start[c + 1];
            // Every pair of one cell is within R (the cell's diagonal is shorter): enough of them settle it.
            if (last - first > need) {
              std::fill(keep.begin() + first, keep.begin() + last, 1);
              continue;
            }
            blockCells(g, c, block);
            for (uint32_t s = first; s < last; ++s) {
              const Eigen::Vector3f& q = g.pts[s];
              uint32_t count = 0;
              // Whole cells first (no distances), then the cut ones point by point while still short.
              for (int pass = 0; pass < 2 && count < need; ++pass)
                for (size_t e = 0; e < block.size() && count < need; ++e) {
                  const uint32_t cell = block[e];
                  const float* bx = g.box.data() + 6 * size_t(cell);
                  double dmin2 = 0, dmax2 = 0;
                  for (int ax = 0; ax < 3; ++ax) {
                    const double v = q[ax], out = std::max({double(bx[ax]) - v, v - double(bx[3 + ax]), 0.0});
                    const double far = std::max(v - double(bx[ax]), double(bx[3 + ax]) - v);
                    dmin2 += out * out, dmax2 += far * far;
                  }
                  // The margins cover the float rounding of the all-pairs test's distances.
                  if (dmin2 > r2 * (1 + 1e-5)) continue;
                  const bool whole = dmax2 <= r2 * (1 - 1e-5);
                  if (pass == 0 && whole) {
                    count += g.start[cell + 1] - g.start[cell] - (cell == c ? 1 : 0);
                  } else if (pass == 1 && !whole) {
                    for (uint32_t t = g.start[cell]; t < g.start[cell + 1] && count < need; ++t)
                      count += t != s && (g.pts[t] - q).squaredNorm() <= r2f;
                  }
                }
              keep[s] = count >= need;
            }
          }
        });
    progress.check(0.1 + 0.9 * double(b + 1) / batches, "radius outlier removal");
  }
  std::vector<uint8_t> keepPos(idx.size(), 0);
  for (size_t s = 0; s < g.pts.size(); ++s) keepPos[g.pos[s]] = keep[s];
  Indices kept;
  for (size_t k = 0; k < idx.size(); ++k)
    if (keepPos[k]) kept.push_back(idx[k]);
  return kept;
}

}  // namespace cc
