#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/filters.h"
#include "filters/radix_sort.h"

namespace cc {
namespace {

template <class T>
void pickFirst(const std::vector<T>& src, const std::vector<uint32_t>& first, std::vector<T>& dst) {
  if (src.empty()) return;
  dst.resize(first.size());
  for (size_t v = 0; v < first.size(); ++v) dst[v] = src[first[v]];
}

}  // namespace

Map voxelGrid(const Map& map, const Indices& idx, const VoxelGridParams& params, Progress& progress) {
  if (!(params.leafM > 0) || !std::isfinite(params.leafM))
    throwUsage("--voxel", "the voxel size must be a positive number of metres", "e.g. 0.05");
  if (idx.empty()) throwUsage("selection", "the selection is empty; nothing to down-sample");
  const double inv = 1.0 / params.leafM;
  // Cells are floor(p / leaf), monotone in p, so the cell range follows from the coordinate range.
  Eigen::Array3f lo = Eigen::Array3f::Constant(INFINITY), hi = Eigen::Array3f::Constant(-INFINITY);
  for (uint32_t i : idx) {
    if (i >= map.size()) throwUsage("selection", "index past the map's end");
    const Eigen::Array3f p = map.points[i].array();
    if (!p.allFinite()) throwInput(map.sourcePath, "a point has a NaN or infinite coordinate");
    lo = lo.min(p);
    hi = hi.max(p);
  }
  auto cellOf = [inv](float v) { return std::floor(double(v) * inv); };
  Eigen::Array3d cLo, span;
  for (int d = 0; d < 3; ++d) {
    cLo[d] = cellOf(lo[d]);
    const double cHi = cellOf(hi[d]);
    if (std::abs(cLo[d]) > 1e9 || std::abs(cHi) > 1e9)
      throwUsage("--voxel", "the voxel size is too small for the map's extent", "use a larger voxel");
    span[d] = cHi - cLo[d] + 1;
  }
  if (span.prod() > 9.2e18)
    throwUsage("--voxel", "the voxel size is too small for the map's extent", "use a larger voxel");
  progress.check(0.2, "voxel grid");
  // Key x fastest, then y, then z; a stable sort keeps selection order within a voxel, so the first point of a
  // voxel in sorted order is its first point in selection order and sums run in selection order.
  const uint64_t sx = uint64_t(span.x()), sxy = sx * uint64_t(span.y());
  const int bits = detail::bitsFor(uint64_t(span.prod()) - 1);
  std::vector<uint32_t> order(idx.size());
  auto keyOf = [&](uint32_t i) {
    const Eigen::Vector3f& p = map.points[i];
    return uint64_t(cellOf(p.x()) - cLo.x()) + sx * uint64_t(cellOf(p.y()) - cLo.y()) +
           sxy * uint64_t(cellOf(p.z()) - cLo.z());
  };
  Map out;
  out.offset = map.offset;
  out.sourcePath = map.sourcePath;
  out.format = map.format;
  out.lasVersionMajor = map.lasVersionMajor;
  out.lasVersionMinor = map.lasVersionMinor;
  out.lasPointFormat = map.lasPointFormat;
  out.crs = map.crs;
  std::vector<uint32_t> first;
  auto sortAndAverage = [&](auto& keys) {
    for (size_t k = 0; k < idx.size(); ++k) keys[k] = keyOf(idx[k]), order[k] = uint32_t(k);
    detail::radixSortPairs(keys, order, bits);
    progress.check(0.7, "voxel grid");
    size_t voxels = 0;
    for (size_t q = 0; q < keys.size(); ++q) voxels += q == 0 || keys[q] != keys[q - 1];
    out.points.resize(voxels);
    first.resize(voxels);
    size_t v = 0;
    for (size_t a = 0; a < keys.size(); ++v) {
      const auto key = keys[a];
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      size_t b = a;
      for (; b < keys.size() && keys[b] == key; ++b) sum += map.points[idx[order[b]]].cast<double>();
      out.points[v] = (sum / double(b - a)).cast<float>();
      first[v] = idx[order[a]];
      a = b;
    }
  };
  if (bits <= 32) {
    std::vector<uint32_t> keys(idx.size());
    sortAndAverage(keys);
  } else {
    std::vector<uint64_t> keys(idx.size());
    sortAndAverage(keys);
  }
  pickFirst(map.intensity, first, out.intensity);
  pickFirst(map.classification, first, out.classification);
  pickFirst(map.returnNumber, first, out.returnNumber);
  pickFirst(map.numberOfReturns, first, out.numberOfReturns);
  pickFirst(map.rgb, first, out.rgb);
  pickFirst(map.gpsTime, first, out.gpsTime);
  for (const auto& f : map.extra) {
    ScalarField g{f.name, {}};
    pickFirst(f.values, first, g.values);
    out.extra.push_back(std::move(g));
  }
  progress.check(1.0, "voxel grid");
  return out;
}

}  // namespace cc
