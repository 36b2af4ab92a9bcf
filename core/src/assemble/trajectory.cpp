#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

#include "assemble/csv_rows.h"
#include "cropcloud/assemble.h"
#include "cropcloud/error.h"

namespace cc {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string num(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}

}  // namespace

Trajectory readTrajectoryCsv(const std::string& path) {
  const auto rows = detail::readCsvRows(path);
  if (rows.empty() || !detail::csvIsHeader(rows[0]))
    throwInput(path, "a trajectory needs a header row naming its columns",
               "e.g. time,x,y,z,qw,qx,qy,qz or time,x,y,z,roll,pitch,yaw (degrees)");
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < rows[0].fields.size(); ++i) col[lower(rows[0].fields[i])] = i;
  auto find = [&](std::initializer_list<const char*> names) -> long {
    for (const char* n : names)
      if (auto it = col.find(n); it != col.end()) return long(it->second);
    return -1;
  };
  const long ct = find({"time", "t", "timestamp", "gps_time", "stamp"});
  const long cx = find({"x"}), cy = find({"y"}), cz = find({"z"});
  if (ct < 0 || cx < 0 || cy < 0 || cz < 0)
    throwInput(path, "the header lacks one of the columns time, x, y, z", "name them in the first row");
  const long qw = find({"qw"}), qx = find({"qx"}), qy = find({"qy"}), qz = find({"qz"});
  const bool quat = qw >= 0 && qx >= 0 && qy >= 0 && qz >= 0;
  long cr = find({"roll"}), cp = find({"pitch"}), cyaw = find({"yaw"});
  double angleUnit = M_PI / 180;
  if (cr < 0 && cp < 0 && cyaw < 0) {
    cr = find({"roll_rad"}), cp = find({"pitch_rad"}), cyaw = find({"yaw_rad"});
    angleUnit = 1;
  }
  const bool rpy = cr >= 0 && cp >= 0 && cyaw >= 0;
  if (!quat && !rpy)
    throwInput(path, "the header has neither a quaternion (qw qx qy qz) nor roll pitch yaw columns");
  Trajectory t;
  t.sourcePath = path;
  for (size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    auto v = [&](long c) { return detail::csvNumber(path, row, size_t(c)); };
    TrajectoryPose p;
    p.timeS = v(ct);
    p.positionM = Eigen::Vector3d(v(cx), v(cy), v(cz));
    Eigen::Vector4d q;
    if (quat) {
      q = Eigen::Vector4d(v(qw), v(qx), v(qy), v(qz));
    } else {
      const Eigen::Vector3d a(v(cr) * angleUnit, v(cp) * angleUnit, v(cyaw) * angleUnit);
      if (!a.allFinite())
        throwInput(path, "line " + std::to_string(row.line) + ": the pose has a NaN or infinite angle");
      const Eigen::Quaterniond e = Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX());
      q = Eigen::Vector4d(e.w(), e.x(), e.y(), e.z());
    }
    if (!std::isfinite(p.timeS) || !p.positionM.allFinite() || !q.allFinite())
      throwInput(path, "line " + std::to_string(row.line) + ": the pose has a NaN or infinite value",
                 "remove or fix the pose");
    if (q.norm() < 1e-6) throwInput(path, "line " + std::to_string(row.line) + ": the quaternion is zero");
    q.normalize();
    p.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    // The table is validated below; keep the line to name it.
    t.poses.push_back(p);
    if (t.poses.size() >= 2 && !(p.timeS > t.poses[t.poses.size() - 2].timeS))
      throwInput(path, "line " + std::to_string(row.line) + ": time " + num(p.timeS) +
                           " is not after the previous pose's " + num(t.poses[t.poses.size() - 2].timeS),
                 "a trajectory must be sorted by strictly increasing time");
  }
  validateTrajectory(t);
  return t;
}

void validateTrajectory(const Trajectory& t) {
  if (t.poses.size() < 2)
    throwInput(t.sourcePath, "a trajectory needs at least 2 poses, it has " + std::to_string(t.poses.size()));
  for (size_t i = 0; i < t.poses.size(); ++i) {
    const auto& p = t.poses[i];
    if (!std::isfinite(p.timeS) || !p.positionM.allFinite() || !p.orientation.coeffs().allFinite())
      throwInput(t.sourcePath, "pose " + std::to_string(i + 1) + " has a NaN or infinite value");
    if (std::abs(p.orientation.norm() - 1) > 1e-6)
      throwInput(t.sourcePath, "pose " + std::to_string(i + 1) + " has a quaternion that is not of unit length");
    if (i > 0 && !(p.timeS > t.poses[i - 1].timeS))
      throwInput(t.sourcePath, "pose " + std::to_string(i + 1) + ": time " + num(p.timeS) +
                                   " is not after the previous pose's " + num(t.poses[i - 1].timeS),
                 "a trajectory must be sorted by strictly increasing time");
  }
}

Eigen::Matrix4d poseAt(const Trajectory& t, double timeS, const std::string& who) {
  if (t.poses.size() < 2) validateTrajectory(t);
  const double t0 = t.poses.front().timeS, t1 = t.poses.back().timeS;
  if (!std::isfinite(timeS)) throwInput(who, "has no time (NaN), so no pose can be found for it");
  if (timeS < t0 || timeS > t1)
    throwInput(who, "time " + num(timeS) + " is outside the span " + num(t0) + " .. " + num(t1) + " of trajectory " +
                        t.sourcePath,
               "check the frame times (--frame-rate, --start-time) against the trajectory's clock");
  auto it = std::upper_bound(t.poses.begin(), t.poses.end(), timeS,
                             [](double v, const TrajectoryPose& p) { return v < p.timeS; });
  if (it == t.poses.end()) --it;  // timeS == t1
  const TrajectoryPose& b = *it;
  const TrajectoryPose& a = *(it - 1);
  const double f = (timeS - a.timeS) / (b.timeS - a.timeS);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = a.orientation.slerp(f, b.orientation).toRotationMatrix();
  m.topRightCorner<3, 1>() = a.positionM + f * (b.positionM - a.positionM);
  return m;
}

Eigen::Matrix4d platformPose(const PlatformMotion& motion, double timeS, const std::string& who) {
  if (motion.kind == PlatformMotion::Kind::Trajectory) return poseAt(motion.trajectory, timeS, who);
  if (!std::isfinite(timeS)) throwInput(who, "has no time (NaN), so no position can be found for it");
  Eigen::Matrix4d m = rigidFromRpyDeg(motion.startM + motion.velocityMps * (timeS - motion.startTimeS),
                                      motion.headingRpyDeg.x(), motion.headingRpyDeg.y(), motion.headingRpyDeg.z());
  return m;
}

Eigen::Matrix4d chainTransform(const std::vector<RigidStep>& steps) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (const auto& s : steps) {
    if (!s.translationM.allFinite() || !std::isfinite(s.rollDeg) || !std::isfinite(s.pitchDeg) || !std::isfinite(s.yawDeg))
      throwUsage("--mount", "a transform step has a NaN or infinite value");
    m = rigidFromRpyDeg(s.translationM, s.rollDeg, s.pitchDeg, s.yawDeg) * m;
  }
  return m;
}

}  // namespace cc
