// Assembling a map from scans (issue 6): sensor frames are moved into the world by a platform pose and a sensor
// mount, as every seed builds its maps - seed 000's UAV (world <- body <- lidar, lidar at roll 0, pitch 90, yaw 90),
// seed 001's slide rail (frame k shifted by k a / 15) and its 190 cm blocks stitched by coarse shift then ICP,
// seed 002's 2D range/angle scans through a chain of transforms, seed 003's tractor at 2 km/h with two lidars.
// Transforms act on column vectors, x' = R x + t; angles are degrees, R = Rz(yaw) Ry(pitch) Rx(roll).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"
#include "cropcloud/register.h"

namespace cc {

// ---- platform motion ------------------------------------------------------------------------------------------
struct TrajectoryPose {
  double timeS = 0;
  Eigen::Vector3d positionM = Eigen::Vector3d::Zero();  // original (world) frame, e.g. UTM
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // platform -> world
};
struct Trajectory {
  std::vector<TrajectoryPose> poses;  // strictly increasing times
  std::string sourcePath;             // named in every error about it
};
// A trajectory CSV: a header row names the columns (case-insensitive, any order, separators , ; tab or spaces,
// '#' lines skipped): time (or t, timestamp, gps_time), x, y, z, then either a quaternion qw qx qy qz (normalised on
// read) or roll pitch yaw in degrees (roll_rad pitch_rad yaw_rad for radians). Throws Input naming the file and the
// line for a missing column, a non-number, NaN/Inf, a zero quaternion, fewer than 2 poses, or a time that is not
// after the previous one.
Trajectory readTrajectoryCsv(const std::string& path);
// The checks of readTrajectoryCsv, for trajectories built in code.
void validateTrajectory(const Trajectory& trajectory);
// Platform -> world at time t: position interpolated linearly, orientation by slerp between the two poses around t.
// Throws Input naming `who` (a frame's file) when t is NaN or outside the trajectory's time span.
Eigen::Matrix4d poseAt(const Trajectory& trajectory, double timeS, const std::string& who);

// Where the platform is at time t: a trajectory, or constant-velocity push-broom motion (seed 001's slide rail at
// a = 344 cm/min, 15 fps; seed 003's tractor at 2 km/h): position = startM + velocity (t - startTimeS), orientation
// fixed (headingRpyDeg).
struct PlatformMotion {
  enum class Kind { Trajectory, ConstantVelocity };
  Kind kind = Kind::ConstantVelocity;
  Trajectory trajectory;
  Eigen::Vector3d startM = Eigen::Vector3d::Zero();      // original frame
  Eigen::Vector3d velocityMps = Eigen::Vector3d::Zero();  // e.g. 2 km/h along x = (0.5556, 0, 0)
  double startTimeS = 0;
  Eigen::Vector3d headingRpyDeg = Eigen::Vector3d::Zero();  // platform orientation while it moves
};
Eigen::Matrix4d platformPose(const PlatformMotion& motion, double timeS, const std::string& who);

// One rigid step x -> R(roll, pitch, yaw) x + t. A chain lists steps innermost first: seed 002's
// P0 = Tp4 Tp3 Tp2 Tp1 P1 is given as {Tp1, Tp2, Tp3, Tp4} (its Tp = Rz Ry Rx T is a translation step followed
// by a rotation step in this convention).
struct RigidStep {
  Eigen::Vector3d translationM = Eigen::Vector3d::Zero();
  double rollDeg = 0, pitchDeg = 0, yawDeg = 0;
};
Eigen::Matrix4d chainTransform(const std::vector<RigidStep>& innermostFirst);

// ---- frames ---------------------------------------------------------------------------------------------------
struct Frame {
  Map points;         // sensor frame; when points.gpsTime is filled each point is placed at its own time
  double timeS = NAN;  // the frame's time (used for points without their own time)
  std::string name;    // file (and frame) named in errors
};

// How frames get their times when their points carry none: frame k (0-based, in file-name order or by the value
// of the frame column) is at startTimeS + k / frameRateHz, or at frameTimesS[k] when that list is given.
struct FrameTiming {
  double frameRateHz = 0;  // seed 001: 15 fps (VLP-16); seed 003: 50 Hz (LMS111)
  double startTimeS = 0;
  std::vector<double> frameTimesS;
  std::string frameColumn = "frame";  // one file holding every frame: the column giving each point's frame
  bool usePointTimes = true;          // false: ignore per-point times and place whole frames
};
// A folder of frame files (.pcd .ply .las .csv .xyz .txt, sorted by name) or one file: with a frame column it is
// split into frames; otherwise it is one frame whose points must carry times. Throws Input for an empty folder, a
// frame without a time, or a frame count that does not match frameTimesS.
std::vector<Frame> loadFrames(const std::string& path, const FrameTiming& timing, Progress& progress = noProgress());

// 2D range/angle scans (seed 002): one CSV row per scan, "time, r_0, r_1, ..., r_{N-1}" (ranges in metres; a
// header row and '#' lines are skipped). Beam i is at angle H = angleStartDeg + i angleIncrementDeg and gives the
// point (r sin H, r cos H, 0) of seed 002's eq. 32. When timing gives a frame rate or frame times, the first column
// is only the scan's number and scan k (0-based row) is timed by them instead.
struct Scan2dParams {
  double angleStartDeg = -120;     // seed 002: H0 = -120 degrees (240 degrees field of view)
  double angleIncrementDeg = 0.25;  // seed 002: Hokuyo UTM-30LX, 0.25 degrees
  double minRangeM = 0.1;          // returns nearer than this (and 0 = no return, NaN) are dropped
  double maxRangeM = 30;           // UTM-30LX: 30 m
};
std::vector<Frame> readScans2dCsv(const std::string& path, const Scan2dParams& params, const FrameTiming& timing,
                                  Progress& progress = noProgress());

// ---- assembly -------------------------------------------------------------------------------------------------
struct SensorFrames {
  std::vector<Frame> frames;
  Eigen::Matrix4d sensorToPlatform = Eigen::Matrix4d::Identity();  // the mount (chainTransform of its steps)
};
struct AssembleParams {
  double voxelM = 0;  // > 0: voxel grid down-sampling of the result (seed 000 down-sampled its concatenated map)
};
// Every point x of every frame goes to world = platformPose(t) * sensorToPlatform * x, t its own time or its
// frame's. The result holds the points in input order (sensor by sensor, frame by frame), gps_time = the time used,
// intensity when every frame has it, extra fields "frame" (0-based per sensor) and "sensor" (1-based); its offset
// is chosen from the first frame's pose, so UTM-sized worlds keep millimetres. Frames outside the trajectory's
// span are refused (Input naming the frame).
Map assembleFrames(const std::vector<SensorFrames>& sensors, const PlatformMotion& motion,
                   const AssembleParams& params = {}, Progress& progress = noProgress());

// Blocks acquired at a known spacing (seed 001: 190 cm apart along the rail axis, 30 % overlap): block k (0-based)
// is shifted by k spacingM along axis, then aligned by ICP to the blocks before it, on the points of the overlap.
struct BlockStitchParams {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // seed 001 moves along its z axis; our fields lie in x/y
  double spacingM = 1.90;        // seed 001: 190 cm
  double overlapFraction = 0.30;  // seed 001: 30 %; checked against the blocks' extents (0 = no check)
  IcpParams icp = [] {
    IcpParams p;
    p.maxCorrespondenceM = 0.10;  // after the coarse shift blocks are off by centimetres
    p.sampleSpacingM = 0.01;      // slide-rail blocks are dense (mm-level) and small
    return p;
  }();
  double voxelM = 0;  // > 0: voxel down-sampling of the stitched map
};
struct BlockStitchResult {
  Map map;                                   // every block's points, block by block, extra field "block"
  std::vector<Eigen::Matrix4d> transforms;   // per block, original frame (block 0: identity)
  std::vector<IcpResult> icp;                // per block from 1 on
  std::vector<double> overlapFractions;      // measured per block from 1 on, after the coarse shift
};
BlockStitchResult stitchBlocks(const std::vector<Map>& blocks, const BlockStitchParams& params,
                               Progress& progress = noProgress());

}  // namespace cc
