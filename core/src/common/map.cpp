#include "cropcloud/map.h"

#include <cmath>
#include <limits>

#include "cropcloud/error.h"

namespace cc {

std::vector<std::string> Map::attributeNames() const {
  std::vector<std::string> names;
  if (hasIntensity()) names.push_back("intensity");
  if (hasClassification()) names.push_back("classification");
  if (hasReturns()) {
    names.push_back("return_number");
    if (!numberOfReturns.empty()) names.push_back("number_of_returns");
  }
  if (hasRgb()) names.push_back("rgb");
  if (hasGpsTime()) names.push_back("gps_time");
  for (const auto& f : extra) names.push_back(f.name);
  return names;
}

void Map::validate() const {
  const size_t n = points.size();
  auto ok = [n](size_t m) { return m == 0 || m == n; };
  bool good = ok(intensity.size()) && ok(classification.size()) && ok(returnNumber.size()) &&
              ok(numberOfReturns.size()) && ok(rgb.size()) && ok(gpsTime.size());
  for (const auto& f : extra) good = good && f.values.size() == n;
  if (!good) throwProcessing(sourcePath, "attribute arrays do not match the point count");
}

namespace {
template <class T>
void pick(const std::vector<T>& src, const Indices& idx, std::vector<T>& dst) {
  if (src.empty()) return;
  dst.resize(idx.size());
  for (size_t i = 0; i < idx.size(); ++i) dst[i] = src[idx[i]];
}
}  // namespace

Map Map::subset(const Indices& idx) const {
  Map m;
  m.offset = offset;
  m.sourcePath = sourcePath;
  m.format = format;
  m.lasVersionMajor = lasVersionMajor;
  m.lasVersionMinor = lasVersionMinor;
  m.lasPointFormat = lasPointFormat;
  m.crs = crs;
  m.lasScale = lasScale;
  m.lasOffset = lasOffset;
  m.unitSource = unitSource;
  m.declaredUnit = declaredUnit;
  for (uint32_t i : idx)
    if (i >= points.size()) throwUsage("selection", "index " + std::to_string(i) + " is past the map's end");
  pick(points, idx, m.points);
  pick(intensity, idx, m.intensity);
  pick(classification, idx, m.classification);
  pick(returnNumber, idx, m.returnNumber);
  pick(numberOfReturns, idx, m.numberOfReturns);
  pick(rgb, idx, m.rgb);
  pick(gpsTime, idx, m.gpsTime);
  for (const auto& f : extra) {
    ScalarField g{f.name, {}};
    pick(f.values, idx, g.values);
    m.extra.push_back(std::move(g));
  }
  return m;
}

Bounds localBounds(const Map& map) {
  Bounds b;
  if (map.empty()) return b;
  Eigen::Vector3f lo = map.points[0], hi = map.points[0];
  for (const auto& p : map.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  b.min = lo.cast<double>();
  b.max = hi.cast<double>();
  b.valid = true;
  return b;
}

Bounds originalBounds(const Map& map) {
  Bounds b = localBounds(map);
  if (b.valid) {
    b.min += map.offset;
    b.max += map.offset;
  }
  return b;
}

Indices allIndices(const Map& map) {
  Indices idx(map.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<uint32_t>(i);
  return idx;
}

Eigen::Vector3d chooseOffset(const Eigen::Vector3d& minCorner) {
  Eigen::Vector3d o;
  for (int k = 0; k < 3; ++k) o[k] = std::isfinite(minCorner[k]) ? std::floor(minCorner[k]) : 0.0;
  return o;
}

Map mapFromOriginal(const std::vector<Eigen::Vector3d>& original) {
  Map m;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  for (const auto& p : original)
    if (p.allFinite()) lo = lo.cwiseMin(p);
  m.offset = chooseOffset(lo);
  m.points.reserve(original.size());
  for (const auto& p : original) {
    if (p.allFinite())
      m.points.push_back((p - m.offset).cast<float>());
    else
      ++m.droppedInvalid;
  }
  return m;
}

}  // namespace cc
