#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/register.h"

namespace cc {

namespace {
constexpr double kDeg = M_PI / 180.0;
}

Eigen::Matrix3d rotationFromRpyDeg(double rollDeg, double pitchDeg, double yawDeg) {
  return (Eigen::AngleAxisd(yawDeg * kDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitchDeg * kDeg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rollDeg * kDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpyDegFromRotation(const Eigen::Matrix3d& r) {
  // R = Rz(y) Ry(p) Rx(r): r20 = -sin p, r21 = cos p sin r, r22 = cos p cos r, r10 = sin y cos p, r00 = cos y cos p.
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  double roll, yaw;
  if (std::abs(r(2, 0)) < 1 - 1e-12) {
    roll = std::atan2(r(2, 1), r(2, 2));
    yaw = std::atan2(r(1, 0), r(0, 0));
  } else {  // gimbal lock: only roll - yaw (or roll + yaw) is defined; put it all in yaw
    roll = 0;
    yaw = std::atan2(-r(0, 1), r(1, 1));
  }
  return Eigen::Vector3d(roll, pitch, yaw) / kDeg;
}

Eigen::Matrix4d rigidFromRpyDeg(const Eigen::Vector3d& translationM, double rollDeg, double pitchDeg, double yawDeg) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = rotationFromRpyDeg(rollDeg, pitchDeg, yawDeg);
  t.topRightCorner<3, 1>() = translationM;
  return t;
}

double rotationAngleDeg(const Eigen::Matrix4d& t) {
  const double c = (t.topLeftCorner<3, 3>().trace() - 1) / 2;
  // acos loses precision near 0: use the antisymmetric part's norm there.
  const Eigen::Matrix3d r = t.topLeftCorner<3, 3>();
  const double s = 0.5 * Eigen::Vector3d(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1)).norm();
  return std::atan2(s, c) / kDeg;
}

Map transformMap(const Map& map, const Eigen::Matrix4d& t) {
  if (!t.allFinite()) throwUsage("transform", "the transform has a NaN or infinite entry");
  const Eigen::Matrix3d r = t.topLeftCorner<3, 3>();
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || r.determinant() < 0)
    throwUsage("transform", "the transform is not a rotation plus a translation");
  // original' = R (local + offset) + t = R local + c with c = R offset + t - offset relative to the same offset.
  // Both terms are computed in double; the large parts cancel exactly enough (1e-16 x 5e6 m).
  Map out = map;
  const Eigen::Vector3d c = r * map.offset + t.topRightCorner<3, 1>() - map.offset;
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  if (c.cwiseAbs().maxCoeff() > 1000) shift = c.array().round();
  out.offset = map.offset + shift;
  const Eigen::Vector3d rest = c - shift;
  for (auto& p : out.points) p = (r * p.cast<double>() + rest).cast<float>();
  return out;
}

Indices pointsOfClasses(const Map& map, const std::vector<int>& classes, const std::string& mapName) {
  if (classes.empty()) return allIndices(map);
  if (!map.hasClassification())
    throwInput(mapName, "the map has no classification, so classes cannot pick its points",
               "classify the ground first (cropcloud-cli ground) or align on every point");
  Indices idx;
  for (uint32_t i = 0; i < map.size(); ++i)
    if (std::find(classes.begin(), classes.end(), int(map.classification[i])) != classes.end()) idx.push_back(i);
  if (idx.empty()) throwInput(mapName, "no point has one of the classes asked for");
  return idx;
}

}  // namespace cc
