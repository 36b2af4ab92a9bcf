#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/filters.h"

namespace cc {

CropBoxParams axisAlignedBox(const Eigen::Vector3d& minCorner, const Eigen::Vector3d& maxCorner, bool zUnbounded) {
  CropBoxParams b;
  b.centre = 0.5 * (minCorner + maxCorner);
  b.halfSizeM = 0.5 * (maxCorner - minCorner);
  b.zUnbounded = zUnbounded;
  return b;
}

Indices cropBox(const Map& map, const Indices& idx, const CropBoxParams& box) {
  if (!box.centre.allFinite() || !box.halfSizeM.allFinite() || !std::isfinite(box.yawRad))
    throwUsage("--crop", "the box has a NaN or infinite value");
  if ((box.halfSizeM.head<2>().array() < 0).any() || (!box.zUnbounded && box.halfSizeM.z() < 0))
    throwUsage("--crop", "the box has a negative size", "give the minimum corner before the maximum");
  const double c = std::cos(box.yawRad), s = std::sin(box.yawRad);
  Indices out;
  for (uint32_t i : idx) {
    if (i >= map.size()) throwUsage("selection", "index past the map's end");
    const Eigen::Vector3d d = map.points[i].cast<double>() - box.centre;
    // Into the box's own axes: rotate by -yaw.
    const double u = c * d.x() + s * d.y(), v = -s * d.x() + c * d.y();
    const bool inside = std::abs(u) <= box.halfSizeM.x() && std::abs(v) <= box.halfSizeM.y() &&
                        (box.zUnbounded || std::abs(d.z()) <= box.halfSizeM.z());
    if (inside == box.keepInside) out.push_back(i);
  }
  return out;
}

Map recentre(const Map& map, const Indices& idx, Eigen::Vector3d* shiftOut) {
  Map out = map;
  if (map.empty()) {
    if (shiftOut) *shiftOut = Eigen::Vector3d::Zero();
    return out;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  auto grow = [&](uint32_t i) {
    if (i >= map.size()) throwUsage("selection", "index past the map's end");
    lo = lo.cwiseMin(map.points[i].cast<double>());
    hi = hi.cwiseMax(map.points[i].cast<double>());
  };
  if (idx.empty())
    for (uint32_t i = 0; i < map.size(); ++i) grow(i);
  else
    for (uint32_t i : idx) grow(i);
  if (!lo.allFinite() || !hi.allFinite()) throwInput(map.sourcePath, "a point has a NaN or infinite coordinate");
  // Rounded to 1 mm so that the offset stays a short decimal and the float shift is exact enough.
  const Eigen::Vector3d shift = (0.5 * (lo + hi) * 1000.0).array().round() / 1000.0;
  for (auto& p : out.points) p = (p.cast<double>() - shift).cast<float>();
  out.offset = map.offset + shift;
  if (shiftOut) *shiftOut = shift;
  return out;
}

LevelResult level(const Map& map, const Indices& idx, const GroundModel& plane) {
  if (plane.kind != GroundModel::Kind::Plane) throwUsage("level", "levelling needs a plane ground model");
  if (idx.empty()) throwUsage("selection", "the selection is empty; nothing to level");
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (uint32_t i : idx) {
    if (i >= map.size()) throwUsage("selection", "index past the map's end");
    centroid += map.points[i].cast<double>();
  }
  centroid /= double(idx.size());
  const Eigen::Vector3d n = plane.normal.normalized();
  // Pivot: the centroid dropped onto the plane, so the plane itself ends up at z = pivot.z.
  const Eigen::Vector3d pivot = centroid - (n.dot(centroid) + plane.d) * n;
  const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(n, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = pivot - R * pivot;
  LevelResult res{map, T, pivot};
  for (auto& p : res.map.points) p = (R * (p.cast<double>() - pivot) + pivot).cast<float>();
  return res;
}

}  // namespace cc
