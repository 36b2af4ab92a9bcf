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
  const Eigen::Array3d span = (hi - lo).cast<double>().array() + 1;
  const int bits = int(std::ceil(std::log2(span.prod() + 1)));
  if (bits > 63) throwUsage("--voxel", "the voxel size is too small for the map's extent", "use a larger voxel");
  const uint64_t sx = uint64_t(span.x()), sxy = uint64_t(span.x()) * uint64_t(span.y());
  std::vector<uint64_t> keys(idx.size());
  std::vector<uint32_t> order(idx.size());
  for (size_t k = 0; k < idx.size(); ++k) {
    const Eigen::Vector3i c = cells[k] - lo;
    keys[k] = uint64_t(c.x()) + sx * uint64_t(c.y()) + sxy * uint64_t(c.z());
    order[k] = uint32_t(k);
  }
  cells = {};
  radixSort(keys, order, std::max(bits, 1));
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
