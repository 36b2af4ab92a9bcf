// Trajectory CSV reading, interpolation against the exact truth motion, mount chains against hand-multiplied
// matrices, and every refusal of a bad trajectory (named file, named line).
#include <gtest/gtest.h>

#include <fstream>

#include "core/assemble_util.h"
#include "core/test_util.h"
#include "cropcloud/assemble.h"
#include "cropcloud/error.h"

namespace cc {
namespace {

using test::TruthMotion;

std::string writeText(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

void expectInputError(const std::function<void()>& f, const std::string& file, const std::string& words) {
  try {
    f();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(Trajectory, InterpolatedPosesMatchTheTruthBetweenSamples) {
  const std::string dir = test::scratchDir("trajectory_interp");
  const TruthMotion m;
  for (bool quat : {false, true}) {
    const std::string path = dir + (quat ? "/q.csv" : "/rpy.csv");
    test::writeTrajectory(m, 0, 10, 5, path, quat);
    const Trajectory t = readTrajectoryCsv(path);
    ASSERT_EQ(t.poses.size(), 51u);
    for (double time : {0.0, 0.07, 3.333, 7.91, 10.0}) {
      const Eigen::Matrix4d got = poseAt(t, time, "test"), want = m.pose(time);
      EXPECT_LT((got.topRightCorner<3, 1>() - want.topRightCorner<3, 1>()).norm(), 1e-6) << time;
      EXPECT_LT((got.topLeftCorner<3, 3>() - want.topLeftCorner<3, 3>()).norm(), 1e-9) << time;
    }
  }
}

TEST(Trajectory, RadiansAndSpaceSeparatedColumnsInAnyOrder) {
  const std::string dir = test::scratchDir("trajectory_columns");
  const std::string p = writeText(dir, "t.txt", "# pose log\nyaw_rad pitch_rad roll_rad z y x t\n0 0 0 1 2 3 0\n"
                                              "1.5707963267948966 0 0 1 2 5 2\n");
  const Trajectory t = readTrajectoryCsv(p);
  const Eigen::Matrix4d mid = poseAt(t, 1, "test");
  EXPECT_NEAR(mid(0, 3), 4, 1e-12);
  EXPECT_NEAR(mid(1, 3), 2, 1e-12);
  // Half of a 90 degree yaw.
  EXPECT_NEAR(std::atan2(mid(1, 0), mid(0, 0)) * 180 / M_PI, 45, 1e-9);
}

TEST(Trajectory, RefusesNonMonotonicTimeNamingFileAndLine) {
  const std::string dir = test::scratchDir("trajectory_bad");
  const std::string p = writeText(dir, "back.csv", "time,x,y,z,roll,pitch,yaw\n0,0,0,0,0,0,0\n1,1,0,0,0,0,0\n"
                                                  "0.5,2,0,0,0,0,0\n");
  expectInputError([&] { readTrajectoryCsv(p); }, "back.csv", "line 4: time 0.5 is not after");
  const std::string same = writeText(dir, "same.csv", "time,x,y,z,roll,pitch,yaw\n0,0,0,0,0,0,0\n0,1,0,0,0,0,0\n");
  expectInputError([&] { readTrajectoryCsv(same); }, "same.csv", "not after");
}

TEST(Trajectory, RefusesNanPosesZeroQuaternionsAndMissingColumns) {
  const std::string dir = test::scratchDir("trajectory_nan");
  const std::string nan = writeText(dir, "nan.csv", "time,x,y,z,roll,pitch,yaw\n0,0,0,0,0,0,0\n1,nan,0,0,0,0,0\n");
  expectInputError([&] { readTrajectoryCsv(nan); }, "nan.csv", "line 3: the pose has a NaN");
  const std::string nanAngle = writeText(dir, "nanyaw.csv", "time,x,y,z,roll,pitch,yaw\n0,0,0,0,0,0,0\n1,0,0,0,0,0,nan\n");
  expectInputError([&] { readTrajectoryCsv(nanAngle); }, "nanyaw.csv", "NaN");
  const std::string zero = writeText(dir, "zero.csv", "time,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n1,0,0,0,0,0,0,0\n");
  expectInputError([&] { readTrajectoryCsv(zero); }, "zero.csv", "quaternion is zero");
  const std::string cols = writeText(dir, "cols.csv", "time,x,y,heading\n0,0,0,0\n");
  expectInputError([&] { readTrajectoryCsv(cols); }, "cols.csv", "time, x, y, z");
  const std::string one = writeText(dir, "one.csv", "time,x,y,z,roll,pitch,yaw\n0,0,0,0,0,0,0\n");
  expectInputError([&] { readTrajectoryCsv(one); }, "one.csv", "at least 2 poses");
  const std::string text = writeText(dir, "text.csv", "time,x,y,z,roll,pitch,yaw\n0,0,0,0,0,0,0\n1,east,0,0,0,0,0\n");
  expectInputError([&] { readTrajectoryCsv(text); }, "text.csv", "'east' is not a number");
}

TEST(Trajectory, RefusesTimesOutsideItsSpanNamingTheFrame) {
  const std::string dir = test::scratchDir("trajectory_span");
  test::writeTrajectory(TruthMotion{}, 2, 4, 10, dir + "/t.csv", false);
  const Trajectory t = readTrajectoryCsv(dir + "/t.csv");
  expectInputError([&] { poseAt(t, 1.9, "frame_007.pcd"); }, "frame_007.pcd", "outside the span 2 .. 4");
  expectInputError([&] { poseAt(t, 4.01, "frame_099.pcd"); }, "frame_099.pcd", "outside the span");
  expectInputError([&] { poseAt(t, NAN, "frame_001.pcd"); }, "frame_001.pcd", "NaN");
  Trajectory built = t;
  built.poses[3].timeS = built.poses[1].timeS;
  expectInputError([&] { validateTrajectory(built); }, "t.csv", "pose 4");
}

TEST(MountChain, SeedTwoChainEqualsHandMultipliedMatrices) {
  // Seed 002: Tp = Rz Ry Rx T (translate, then rotate). As steps: a translation, then a rotation.
  const Eigen::Vector3d t1(0, 0.05, 0.1), t2(0.2, 0, 0.3);
  auto tp = [](const Eigen::Vector3d& t, double r, double p, double y) -> Eigen::Matrix4d {
    Eigen::Matrix4d tr = Eigen::Matrix4d::Identity();
    tr.topRightCorner<3, 1>() = t;
    return test::handRigid(Eigen::Vector3d::Zero(), r, p, y) * tr;
  };
  const Eigen::Matrix4d want = tp(t2, 2, -3, 15) * tp(t1, 0, 45, 0);
  const Eigen::Matrix4d got = chainTransform({{t1, 0, 0, 0}, {{0, 0, 0}, 0, 45, 0}, {t2, 0, 0, 0}, {{0, 0, 0}, 2, -3, 15}});
  EXPECT_LT((got - want).norm(), 1e-12);
}

}  // namespace
}  // namespace cc
