#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/filters.h"

namespace cc {
namespace {

// Stable LSD radix sort of 64-bit keys (11-bit digits) carrying a payload; only the passes the key range needs.
void radixSort(std::vector<uint64_t>& keys, std::vector<uint32_t>& payload, int bits) {
  const size_t n = keys.size();
  std::vector<uint64_t> k2(n);
  std::vector<uint32_t> p2(n);
  for (int shift = 0; shift < bits; shift += 11) {
    std::vector<uint32_t> count(2049, 0);
    for (uint64_t k : keys) ++count[((k >> shift) & 2047) + 1];
    for (int b = 0; b < 2048; ++b) count[b + 1] += count[b];
    for (size_t i = 0; i < n; ++i) {
      const uint32_t pos = count[(keys[i] >> shift) & 2047]++;
      k2[pos] = keys[i];
      p2[pos] = payload[i];
    }
    keys.swap(k2);
    payload.swap(p2);
  }
}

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
  Eigen::Vector3i lo = Eigen::Vector3i::Constant(INT32_MAX), hi = Eigen::Vector3i::Constant(INT32_MIN);
  std::vector<Eigen::Vector3i> cells(idx.size());
  for (size_t k = 0; k < idx.size(); ++k) {
    if (idx[k] >= map.size()) throwUsage("selection", "index past the map's end");
    const Eigen::Vector3f& p = map.points[idx[k]];
    if (!p.allFinite()) throwInput(map.sourcePath, "a point has a NaN or infinite coordinate");
    const Eigen::Vector3d c = (p.cast<double>() * inv).array().floor();
    if ((c.array().abs() > 1e9).any())
      throwUsage("--voxel", "the voxel size is too small for the map's extent", "use a larger voxel");
    cells[k] = c.cast<int>();
    lo = lo.cwiseMin(cells[k]);
    hi = hi.cwiseMax(cells[k]);
  }
  progress.check(0.2, "voxel grid");
  // Stable sort of the points by voxel key (x fastest, then y, then z), as positions into idx.
  const Eigen::Array3d span = (hi - lo).cast<double>().array() + 1;
  std::vector<uint64_t> keys(idx.size());
  std::vector<uint32_t> order(idx.size());
  const double roomy = 4.0 * double(idx.size()) + 1024;
  if (span.x() * span.y() <= roomy && span.z() <= roomy) {
    // Columns (x, y) are few enough to count: two counting-sort scatters instead of a 3-4 pass radix sort.
    const int nz = int(span.z());
    const uint32_t sx = uint32_t(span.x());
    const size_t columns = size_t(span.x()) * size_t(span.y());
    std::vector<uint32_t> col(idx.size());
    std::vector<uint32_t> start(columns + 1, 0);
    for (size_t k = 0; k < idx.size(); ++k) {
      const Eigen::Vector3i c = cells[k] - lo;
      col[k] = uint32_t(c.x()) + sx * uint32_t(c.y());
      ++start[col[k] + 1];
    }
    for (size_t c = 0; c < columns; ++c) start[c + 1] += start[c];
    // Stable by column, then stable by z: (z, column) order, i.e. x fastest, then y, then z; ties keep idx order.
    std::vector<uint32_t> byCol(idx.size());
    for (size_t k = 0; k < idx.size(); ++k) byCol[start[col[k]]++] = uint32_t(k);
    std::vector<uint32_t> zStart(size_t(nz) + 1, 0);
    for (const auto& c : cells) ++zStart[size_t(c.z() - lo.z()) + 1];
    for (int z = 0; z < nz; ++z) zStart[z + 1] += zStart[z];
    for (uint32_t k : byCol) order[zStart[size_t(cells[k].z() - lo.z())]++] = k;
    for (size_t q = 0; q < order.size(); ++q) {
      const Eigen::Vector3i c = cells[order[q]] - lo;
      keys[q] = uint64_t(col[order[q]]) + uint64_t(columns) * uint64_t(c.z());
    }
  } else {
    const int bits = int(std::ceil(std::log2(span.prod() + 1)));
    if (bits > 63) throwUsage("--voxel", "the voxel size is too small for the map's extent", "use a larger voxel");
    const uint64_t sx = uint64_t(span.x()), sxy = uint64_t(span.x()) * uint64_t(span.y());
    for (size_t k = 0; k < idx.size(); ++k) {
      const Eigen::Vector3i c = cells[k] - lo;
      keys[k] = uint64_t(c.x()) + sx * uint64_t(c.y()) + sxy * uint64_t(c.z());
      order[k] = uint32_t(k);
    }
    radixSort(keys, order, std::max(bits, 1));
  }
  cells = {};
  progress.check(0.7, "voxel grid");

  Map out;
  out.offset = map.offset;
  out.sourcePath = map.sourcePath;
  out.format = map.format;
  out.lasVersionMajor = map.lasVersionMajor;
  out.lasVersionMinor = map.lasVersionMinor;
  out.lasPointFormat = map.lasPointFormat;
  out.crs = map.crs;
  std::vector<uint32_t> first;
  for (size_t a = 0; a < keys.size();) {
    size_t b = a;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    uint32_t firstPos = order[a];
    for (; b < keys.size() && keys[b] == keys[a]; ++b) {
      sum += map.points[idx[order[b]]].cast<double>();
      firstPos = std::min(firstPos, order[b]);
    }
    out.points.push_back((sum / double(b - a)).cast<float>());
    first.push_back(idx[firstPos]);
    a = b;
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
