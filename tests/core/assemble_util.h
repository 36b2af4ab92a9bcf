// Truth for the assembly tests: a platform that moves at constant velocity and turns at a constant yaw rate with
// fixed roll and pitch. Linear interpolation of its position and slerp of its orientation between any two samples
// are then exact, so frames placed by an interpolated trajectory must land exactly where the truth puts them.
#pragma once
#include <Eigen/Geometry>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <string>
#include <vector>

#include "core/register_util.h"
#include "cropcloud/map.h"

namespace cc::test {

struct TruthMotion {
  Eigen::Vector3d start{500010.0, 5000005.0, 120.0};  // UTM-sized
  Eigen::Vector3d velocity{1.5, 0.4, 0.05};            // m/s
  double yaw0Deg = 20, yawRateDegS = 4, rollDeg = 1.5, pitchDeg = -2.0;

  Eigen::Matrix4d pose(double t) const {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = handRotation(rollDeg, pitchDeg, yaw0Deg + yawRateDegS * t);
    m.topRightCorner<3, 1>() = start + velocity * t;
    return m;
  }
};

inline Eigen::Matrix4d handRigid(const Eigen::Vector3d& t, double r, double p, double y) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = handRotation(r, p, y);
  m.topRightCorner<3, 1>() = t;
  return m;
}

inline Eigen::Vector3d apply(const Eigen::Matrix4d& m, const Eigen::Vector3d& x) {
  return m.topLeftCorner<3, 3>() * x + m.topRightCorner<3, 1>();
}

// Samples of the truth at rate Hz over [t0, t1], as time,x,y,z,roll,pitch,yaw (degrees) or with a quaternion.
inline void writeTrajectory(const TruthMotion& m, double t0, double t1, double hz, const std::string& path,
                            bool quaternion) {
  std::ofstream out(path);
  out << std::setprecision(15);
  out << (quaternion ? "time,x,y,z,qx,qy,qz,qw\n" : "time,x,y,z,roll,pitch,yaw\n");
  for (int k = 0;; ++k) {
    const double t = t0 + k / hz;
    if (t > t1 + 1e-9) break;
    const Eigen::Matrix4d p = m.pose(t);
    out << t << "," << p(0, 3) << "," << p(1, 3) << "," << p(2, 3) << ",";
    if (quaternion) {
      const Eigen::Quaterniond q(Eigen::Matrix3d(p.topLeftCorner<3, 3>()));
      out << q.x() << "," << q.y() << "," << q.z() << "," << q.w() << "\n";
    } else {
      out << m.rollDeg << "," << m.pitchDeg << "," << m.yaw0Deg + m.yawRateDegS * t << "\n";
    }
  }
}

// Largest distance between the assembled points and the truth, point by point (same order).
inline double worstError(const Map& assembled, const std::vector<Eigen::Vector3d>& truth) {
  if (assembled.size() != truth.size()) return 1e9;
  double worst = 0;
  for (size_t i = 0; i < truth.size(); ++i)
    worst = std::max(worst, (assembled.toOriginal(assembled.points[i]) - truth[i]).norm());
  return worst;
}

}  // namespace cc::test
