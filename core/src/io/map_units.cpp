// Declared units, the map's scale (median point spacing) and what follows from it: the GUI's millimetre question
// and the decimals of tables (units.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include "cropcloud/error.h"
#include "cropcloud/units.h"
#include "filters/knn_grid.h"

namespace cc {

void applyDeclaredUnit(Map& map, const std::string& unitName) {
  const LengthUnit crs = crsLengthUnit(map.crs);
  map.declaredUnit.clear();
  map.unitSource = crs.fromCrs ? "crs" : "assumed";
  if (unitName.empty()) return;
  const LengthUnit declared = declaredLengthUnit(unitName);
  map.declaredUnit = unitName;
  if (crs.fromCrs) {
    if (std::abs(crs.metres / declared.metres - 1) > 1e-9)
      throwInput(map.sourcePath,
                 "its CRS says the coordinates are in " + crs.name + ", not in " + declared.name + " (--units " +
                     unitName + ")",
                 "drop --units: it is for files that cannot say their unit (PLY, PCD, ASCII, LAS without a CRS)");
    return;  // the CRS's unit it is: the map stays in it, as without the declaration
  }
  map.unitSource = "declared";
  if (declared.metres == 1) return;
  // Scaled in double, about a whole-unit offset again (chooseOffset), so original = local + offset stays exact to
  // float precision and the offset prints as the file's did.
  const double f = declared.metres;
  const Eigen::Vector3d scaled = map.offset * f;
  const Eigen::Vector3d offset = chooseOffset(scaled), rest = scaled - offset;
  for (auto& p : map.points) p = (p.cast<double>() * f + rest).cast<float>();
  map.offset = offset;
  map.lasScale *= f;
  map.lasOffset *= f;
}

MapUnitInfo mapUnitInfo(const Map& map) {
  MapUnitInfo u;
  u.source = map.unitSource;
  if (map.unitSource == "declared" && !map.declaredUnit.empty()) {
    u.fileUnit = declaredLengthUnit(map.declaredUnit);
    u.heldSymbol = "m";
    return u;
  }
  u.fileUnit = crsLengthUnit(map.crs);
  if (u.fileUnit.fromCrs)
    u.source = "crs";
  else if (u.source == "crs")
    u.source = "assumed";  // a CRS without a unit (an EPSG code alone)
  u.heldSymbol = u.fileUnit.symbol;
  return u;
}

namespace {

// Indices of the points of map whose coordinate on axis ranks in [lo, hi): a slab across that axis.
Indices slab(const Map& map, int axis, size_t lo, size_t hi) {
  Indices order = allIndices(map);
  const auto less = [&](uint32_t a, uint32_t b) { return map.points[a][axis] < map.points[b][axis]; };
  std::nth_element(order.begin(), order.begin() + static_cast<long>(lo), order.end(), less);
  std::nth_element(order.begin() + static_cast<long>(lo), order.begin() + static_cast<long>(hi), order.end(), less);
  return Indices(order.begin() + static_cast<long>(lo), order.begin() + static_cast<long>(hi));
}

}  // namespace

double medianPointSpacing(const Map& map, size_t maxPoints) {
  const double none = std::numeric_limits<double>::infinity();
  Indices idx;
  if (map.size() > std::max<size_t>(maxPoints, 2)) {
    const Bounds b = localBounds(map);
    int axis = 0;
    (b.max - b.min).maxCoeff(&axis);
    const size_t lo = (map.size() - maxPoints) / 2;
    idx = slab(map, axis, lo, lo + maxPoints);
  } else {
    idx = allIndices(map);
  }
  idx.erase(std::remove_if(idx.begin(), idx.end(), [&](uint32_t i) { return !map.points[i].allFinite(); }), idx.end());
  // Duplicates are not neighbours: their zero distances would make the spacing of a map scanned twice zero.
  const auto lexLess = [&](uint32_t a, uint32_t b) {
    const auto &p = map.points[a], &q = map.points[b];
    return p.x() != q.x() ? p.x() < q.x() : p.y() != q.y() ? p.y() < q.y() : p.z() < q.z();
  };
  std::sort(idx.begin(), idx.end(), lexLess);
  idx.erase(std::unique(idx.begin(), idx.end(), [&](uint32_t a, uint32_t b) { return map.points[a] == map.points[b]; }),
            idx.end());
  if (idx.size() < 2) return none;
  std::vector<double> d(idx.size());
  detail::forEachKnn(map, idx, 1, noProgress(), "point spacing",
                     [&](size_t p, const float* d2) { d[p] = std::sqrt(double(d2[0])); });
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

bool looksLikeMillimetres(const Map& map, double spacing) {
  if (map.unitSource != "assumed" || !map.crs.empty()) return false;  // a georeferenced map is a survey
  const Bounds b = localBounds(map);
  if (!b.valid) return false;
  const Eigen::Vector3d extent = b.max - b.min;
  // A 3D object in any orientation (plant scans are often y-up), not a sheet of terrain.
  const bool object = extent.minCoeff() >= 0.2 * extent.maxCoeff();
  return object && (spacing >= 0.02 || extent.minCoeff() >= 50);
}

TableDigits tableDigits(double scale) {
  TableDigits d;
  if (!std::isfinite(scale) || scale <= 0) return d;
  const int extra = std::clamp(static_cast<int>(std::ceil(-std::log10(scale) - 1e-9)) - 3, 0, 4);
  d.coordinate += extra;
  d.length += extra;
  d.area += extra;
  d.volume += extra;
  return d;
}

}  // namespace cc
