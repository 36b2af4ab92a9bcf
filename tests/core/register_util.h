// Test helpers for registration: a rigid motion about a point, and maps moved by it computed independently of
// cc::transformMap (original coordinates in double, moved with Eigen, rebuilt with mapFromOriginal).
#pragma once
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "cropcloud/map.h"

namespace cc::test {

// Rotation about x by roll, then y by pitch, then z by yaw (degrees), written out by hand (seed 002 eq. 27-29).
inline Eigen::Matrix3d handRotation(double rollDeg, double pitchDeg, double yawDeg) {
  const double r = rollDeg * M_PI / 180, p = pitchDeg * M_PI / 180, y = yawDeg * M_PI / 180;
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r);
  ry << std::cos(p), 0, std::sin(p), 0, 1, 0, -std::sin(p), 0, std::cos(p);
  rz << std::cos(y), -std::sin(y), 0, std::sin(y), std::cos(y), 0, 0, 0, 1;
  return rz * ry * rx;
}

// x -> R (x - pivot) + pivot + shift, as a 4x4 on original coordinates.
inline Eigen::Matrix4d motionAbout(const Eigen::Vector3d& pivot, const Eigen::Matrix3d& r, const Eigen::Vector3d& shift) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = r;
  t.topRightCorner<3, 1>() = pivot + shift - r * pivot;
  return t;
}

inline std::vector<Eigen::Vector3d> originalPoints(const Map& m, size_t first = 0, size_t step = 1) {
  std::vector<Eigen::Vector3d> out;
  for (size_t i = first; i < m.size(); i += step) out.push_back(m.toOriginal(m.points[i]));
  return out;
}

inline Map movedMap(const std::vector<Eigen::Vector3d>& pts, const Eigen::Matrix4d& t) {
  std::vector<Eigen::Vector3d> moved;
  moved.reserve(pts.size());
  for (const auto& p : pts) moved.push_back(t.topLeftCorner<3, 3>() * p + t.topRightCorner<3, 1>());
  return mapFromOriginal(moved);
}

}  // namespace cc::test
