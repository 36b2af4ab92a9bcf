// Frames to one map: world = platform(t) * mount * sensor point, in double, stored as floats around an offset
// taken from the first pose.
#include <cmath>

#include "cropcloud/assemble.h"
#include "cropcloud/error.h"
#include "cropcloud/filters.h"
#include "cropcloud/parallel.h"

namespace cc {

namespace {

double firstTime(const Frame& f) { return f.points.hasGpsTime() ? f.points.gpsTime.front() : f.timeS; }

}  // namespace

Map assembleFrames(const std::vector<SensorFrames>& sensors, const PlatformMotion& motion,
                   const AssembleParams& params, Progress& progress) {
  if (!std::isfinite(params.voxelM) || params.voxelM < 0)
    throwUsage("--voxel", "the voxel size must be 0 (none) or a positive number of metres");
  if (motion.kind == PlatformMotion::Kind::Trajectory) validateTrajectory(motion.trajectory);
  else if (!motion.startM.allFinite() || !motion.velocityMps.allFinite() || !std::isfinite(motion.startTimeS) ||
           !motion.headingRpyDeg.allFinite())
    throwUsage("--speed", "the push-broom motion has a NaN or infinite value");
  size_t total = 0, frames = 0;
  bool intensity = true;
  const Frame* first = nullptr;
  for (const auto& s : sensors) {
    if (!s.sensorToPlatform.allFinite()) throwUsage("--mount", "the sensor mount has a NaN or infinite value");
    for (const auto& f : s.frames) {
      if (f.points.empty()) continue;
      if (!first) first = &f;
      total += f.points.size();
      ++frames;
      intensity = intensity && f.points.hasIntensity();
    }
  }
  if (!first) throwInput(sensors.empty() || sensors[0].frames.empty() ? "frames" : sensors[0].frames[0].name,
                         "no frame holds a point");
  Map out;
  out.format = "assembled";
  out.offset = chooseOffset(platformPose(motion, firstTime(*first), first->name).topRightCorner<3, 1>());
  out.points.resize(total);
  out.gpsTime.resize(total);
  if (intensity) out.intensity.resize(total);
  ScalarField frameField{"frame", std::vector<double>(total)}, sensorField{"sensor", std::vector<double>(total)};
  size_t at = 0, done = 0;
  for (size_t si = 0; si < sensors.size(); ++si) {
    const Eigen::Matrix4d mount = sensors[si].sensorToPlatform;
    for (size_t fi = 0; fi < sensors[si].frames.size(); ++fi) {
      const Frame& f = sensors[si].frames[fi];
      progress.check(double(done++) / double(frames), "assembling frames");
      const size_t n = f.points.size();
      if (n == 0) continue;
      const Eigen::Vector3d frameOffset = f.points.offset;
      // The whole frame at one pose, or each point at its own.
      Eigen::Matrix4d framePose = Eigen::Matrix4d::Identity();
      if (!f.points.hasGpsTime()) framePose = platformPose(motion, f.timeS, f.name) * mount;
      parallelChunks(n, 8192, [&](size_t b, size_t e, const std::atomic<bool>&) {
        for (size_t i = b; i < e; ++i) {
          const double t = f.points.hasGpsTime() ? f.points.gpsTime[i] : f.timeS;
          const Eigen::Matrix4d m = f.points.hasGpsTime() ? Eigen::Matrix4d(platformPose(motion, t, f.name) * mount) : framePose;
          const Eigen::Vector3d x = f.points.points[i].cast<double>() + frameOffset;
          const Eigen::Vector3d w = m.topLeftCorner<3, 3>() * x + m.topRightCorner<3, 1>();
          if (!w.allFinite()) throwInput(f.name, "a point has a NaN or infinite coordinate");
          out.points[at + i] = (w - out.offset).cast<float>();
          out.gpsTime[at + i] = t;
        }
      });
      for (size_t i = 0; i < n; ++i) {
        frameField.values[at + i] = double(fi);
        sensorField.values[at + i] = double(si + 1);
        if (intensity) out.intensity[at + i] = f.points.intensity[i];
      }
      at += n;
    }
  }
  out.extra.push_back(std::move(frameField));
  out.extra.push_back(std::move(sensorField));
  if (params.voxelM > 0) out = voxelGrid(out, VoxelGridParams{params.voxelM}, progress);
  return out;
}

}  // namespace cc
