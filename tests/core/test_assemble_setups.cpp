// Frames cut from a known map (a wheat-plots scene at UTM coordinates), moved into each sensor's frame by the truth
// motion and mount, written to files, and assembled back: every point must return within 1 cm (issue 6), for each
// acquisition set-up of the seeds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/assemble_util.h"
#include "core/test_util.h"
#include "cropcloud/assemble.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "cropcloud/synth.h"

namespace cc {
namespace {

using test::apply;
using test::handRigid;
using test::TruthMotion;

std::vector<Eigen::Vector3d> scenePoints(size_t n) {
  WheatPlotsParams p;
  p.rows = 3, p.cols = 3;
  p.common.points = n;
  const Map m = makeWheatPlots(p).map;
  return test::originalPoints(m);
}

Map sensorMap(const std::vector<Eigen::Vector3d>& pts) {
  Map m;
  for (const auto& p : pts) m.points.push_back(p.cast<float>());
  return m;
}

// Seed 000's UAV: world <- body (trajectory) <- lidar (roll 0, pitch 90, yaw 90, a little below the body).
const Eigen::Matrix4d kUavMount = handRigid({0.1, 0, -0.2}, 0, 90, 90);
const std::vector<RigidStep> kUavSteps = {{{0.1, 0, -0.2}, 0, 90, 90}};

TEST(AssembleSetups, FolderOfFramesWithTrajectoryAndSeedZeroMount) {
  const std::string dir = test::scratchDir("assemble_folder");
  const TruthMotion motion;
  test::writeTrajectory(motion, 0, 2, 10, dir + "/traj.csv", false);
  const auto world = scenePoints(20000);
  const int frames = 20;
  const double rate = 15, start = 0.05;  // frame times fall between trajectory samples
  std::vector<Eigen::Vector3d> truth;
  std::filesystem::create_directories(dir + "/frames");
  for (int k = 0; k < frames; ++k) {
    const Eigen::Matrix4d toSensor = (motion.pose(start + k / rate) * kUavMount).inverse();
    std::vector<Eigen::Vector3d> s;
    for (size_t i = k; i < world.size(); i += frames) s.push_back(apply(toSensor, world[i])), truth.push_back(world[i]);
    char name[64];
    std::snprintf(name, sizeof name, "/frames/f%03d.pcd", k);
    writeMap(sensorMap(s), dir + name);
  }
  PlatformMotion pm;
  pm.kind = PlatformMotion::Kind::Trajectory;
  pm.trajectory = readTrajectoryCsv(dir + "/traj.csv");
  FrameTiming timing;
  timing.frameRateHz = rate;
  timing.startTimeS = start;
  const Map out = assembleFrames({{loadFrames(dir + "/frames", timing), chainTransform(kUavSteps)}}, pm);
  EXPECT_LT(test::worstError(out, truth), 0.01);
  EXPECT_LT(test::worstError(out, truth), 0.001);  // in fact: the error is float storage of the sensor points
  ASSERT_TRUE(out.hasGpsTime());
  EXPECT_DOUBLE_EQ(out.gpsTime.back(), start + (frames - 1) / rate);

  // A frame later than the trajectory's end is refused, naming it.
  timing.startTimeS = 0.9;
  try {
    assembleFrames({{loadFrames(dir + "/frames", timing), chainTransform(kUavSteps)}}, pm);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("f017.pcd"), std::string::npos) << e.what();
  }
}

TEST(AssembleSetups, OneFileWithPerPointTimesAndOneWithAFrameColumn) {
  const std::string dir = test::scratchDir("assemble_onefile");
  const TruthMotion motion;
  test::writeTrajectory(motion, 0, 2, 10, dir + "/traj.csv", true);
  const auto world = scenePoints(10000);
  Map timed, framed;
  std::vector<double> frameNo;
  for (size_t i = 0; i < world.size(); ++i) {
    const double t = 0.01 + 1.98 * double(i) / double(world.size());
    timed.points.push_back(apply((motion.pose(t) * kUavMount).inverse(), world[i]).cast<float>());
    timed.gpsTime.push_back(t);
    const int k = int(i % 7);
    framed.points.push_back(apply((motion.pose(0.2 + k * 0.25) * kUavMount).inverse(), world[i]).cast<float>());
    frameNo.push_back(k);
  }
  framed.extra.push_back({"frame", frameNo});
  writeMap(timed, dir + "/timed.csv");
  writeMap(framed, dir + "/framed.csv");
  PlatformMotion pm;
  pm.kind = PlatformMotion::Kind::Trajectory;
  pm.trajectory = readTrajectoryCsv(dir + "/traj.csv");
  const Map a = assembleFrames({{loadFrames(dir + "/timed.csv", {}), kUavMount}}, pm);
  EXPECT_LT(test::worstError(a, world), 0.01);
  FrameTiming ft;
  ft.frameRateHz = 4, ft.startTimeS = 0.2;
  const Map b = assembleFrames({{loadFrames(dir + "/framed.csv", ft), kUavMount}}, pm);
  std::vector<Eigen::Vector3d> byFrame;  // the output is frame by frame
  for (int k = 0; k < 7; ++k)
    for (size_t i = k; i < world.size(); i += 7) byFrame.push_back(world[i]);
  EXPECT_LT(test::worstError(b, byFrame), 0.01);
  // Without a frame rate the frames of framed.csv have no time.
  EXPECT_THROW(loadFrames(dir + "/framed.csv", {}), Error);
}

// Seed 003: a tractor at 2 km/h, lidars at 50 Hz about 1 m above the soil; lidar 1 looks straight down, lidar 2 is
// tilted forward by 30 degrees and sits 0.4 m to the side: a fixed transform from lidar 2 to lidar 1.
TEST(AssembleSetups, PushBroomAtTwoKilometresPerHourWithASecondSensor) {
  const auto world = scenePoints(12000);
  PlatformMotion pm;
  pm.startM = Eigen::Vector3d(499995.0, 4999998.0, 100.0);
  pm.velocityMps = Eigen::Vector3d(2.0 / 3.6, 0, 0);
  const double rate = 50;
  const Eigen::Matrix4d mount1 = handRigid({0, 0, 1.0}, 180, 0, 0);
  const Eigen::Matrix4d second = handRigid({0, 0.4, 0.05}, 0, 30, 0);  // lidar 2 -> lidar 1
  const int frames = 40;
  SensorFrames s1, s2;
  s1.sensorToPlatform = chainTransform({{{0, 0, 1.0}, 180, 0, 0}});
  s2.sensorToPlatform = s1.sensorToPlatform * chainTransform({{{0, 0.4, 0.05}, 0, 30, 0}});
  std::vector<Eigen::Vector3d> truth1, truth2;
  for (int k = 0; k < frames; ++k) {
    Eigen::Matrix4d platform = Eigen::Matrix4d::Identity();
    platform.topRightCorner<3, 1>() = pm.startM + pm.velocityMps * (k / rate);
    std::vector<Eigen::Vector3d> a, b;
    for (size_t i = k; i < world.size(); i += frames) {
      if ((i / frames) % 2) a.push_back(apply((platform * mount1).inverse(), world[i])), truth1.push_back(world[i]);
      else b.push_back(apply((platform * mount1 * second).inverse(), world[i])), truth2.push_back(world[i]);
    }
    s1.frames.push_back({sensorMap(a), k / rate, "lidar1"});
    s2.frames.push_back({sensorMap(b), k / rate, "lidar2"});
  }
  const Map out = assembleFrames({s1, s2}, pm);
  std::vector<Eigen::Vector3d> truth = truth1;
  truth.insert(truth.end(), truth2.begin(), truth2.end());
  EXPECT_LT(test::worstError(out, truth), 0.01);
  ASSERT_EQ(out.extra.size(), 2u);
  EXPECT_EQ(out.extra[1].name, "sensor");
  EXPECT_EQ(out.extra[1].values.back(), 2);
}

// Seed 001's slide rail: the lidar moves at a = 344 cm/min, 15 fps: frame k is shifted by k a / 15 along the rail.
TEST(AssembleSetups, SlideRailFrameKShiftedByKaOverFifteen) {
  const auto world = scenePoints(6000);
  PlatformMotion pm;
  pm.startM = Eigen::Vector3d(500001.0, 5000001.0, 101.0);
  const double a = 3.44 / 60;
  pm.velocityMps = Eigen::Vector3d(0, a, 0);
  SensorFrames s;
  std::vector<Eigen::Vector3d> truth;
  const int frames = 30;
  for (int k = 0; k < frames; ++k) {
    const Eigen::Vector3d shift = pm.startM + Eigen::Vector3d(0, k * a / 15, 0);
    std::vector<Eigen::Vector3d> pts;
    for (size_t i = k; i < world.size(); i += frames) pts.push_back(world[i] - shift), truth.push_back(world[i]);
    s.frames.push_back({sensorMap(pts), NAN, "rail"});
  }
  FrameTiming ft;
  ft.frameRateHz = 15;
  for (size_t k = 0; k < s.frames.size(); ++k) s.frames[k].timeS = double(k) / ft.frameRateHz;
  EXPECT_LT(test::worstError(assembleFrames({s}, pm), truth), 0.01);
}

// Seed 002: P0 = Tp4 Tp3 Tp2 Tp1 P1 with P1 = (R sin H, R cos H, 0), Tp1 = Ry(45) T1 (servo tilt), Tp2 = IMU
// attitude Rz Ry Rx T2, Tp3 = T3 (height above the floor), Tp4 = the rover's pose from the trajectory.
TEST(AssembleSetups, TwoDimensionalScansThroughSeedTwoChain) {
  const std::string dir = test::scratchDir("assemble_scans");
  const TruthMotion motion;
  test::writeTrajectory(motion, 0, 3, 20, dir + "/traj.csv", false);
  auto tp = [](const Eigen::Vector3d& t, double r, double p, double y) -> Eigen::Matrix4d {
    Eigen::Matrix4d tr = Eigen::Matrix4d::Identity();
    tr.topRightCorner<3, 1>() = t;
    return handRigid(Eigen::Vector3d::Zero(), r, p, y) * tr;
  };
  const Eigen::Matrix4d chain = tp({0, 0, 0.6}, 0, 0, 0) * tp({0.05, 0, 0.1}, 1, -2, 3) * tp({0, 0.02, 0.08}, 0, 45, 0);
  const std::vector<RigidStep> steps = {{{0, 0.02, 0.08}, 0, 0, 0}, {{0, 0, 0}, 0, 45, 0}, {{0.05, 0, 0.1}, 0, 0, 0},
                                        {{0, 0, 0}, 1, -2, 3}, {{0, 0, 0.6}, 0, 0, 0}};
  Scan2dParams sp;
  sp.angleStartDeg = -120, sp.angleIncrementDeg = 2.5;
  const int beams = 97, scans = 40;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> range(0.5, 12);
  std::ofstream csv(dir + "/scans.csv");
  csv.precision(12);
  csv << "time";
  for (int i = 0; i < beams; ++i) csv << ",r" << i;
  csv << "\n";
  std::vector<Eigen::Vector3d> truth;
  for (int k = 0; k < scans; ++k) {
    const double t = 0.1 + 0.07 * k;
    csv << t;
    for (int i = 0; i < beams; ++i) {
      const double r = (i % 11 == 3) ? 0.0 : range(rng);  // some beams return nothing
      csv << "," << r;
      if (r == 0) continue;
      const double h = (-120 + 2.5 * i) * M_PI / 180;
      truth.push_back(apply(motion.pose(t) * chain, Eigen::Vector3d(r * std::sin(h), r * std::cos(h), 0)));
    }
    csv << "\n";
  }
  csv.close();
  PlatformMotion pm;
  pm.kind = PlatformMotion::Kind::Trajectory;
  pm.trajectory = readTrajectoryCsv(dir + "/traj.csv");
  const auto frames = readScans2dCsv(dir + "/scans.csv", sp, {});
  ASSERT_EQ(frames.size(), size_t(scans));
  EXPECT_LT(test::worstError(assembleFrames({{frames, chainTransform(steps)}}, pm), truth), 0.01);
}

}  // namespace
}  // namespace cc
