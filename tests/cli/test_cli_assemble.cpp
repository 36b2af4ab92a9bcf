// End to end: cropcloud-cli assemble rebuilds known maps from frames written in the sensors' frames, for each
// set-up of its help, and refuses bad trajectories with exit code 2 and a message naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "core/assemble_util.h"
#include "core/test_util.h"
#include "cropcloud/io.h"
#include "cropcloud/synth.h"

namespace {

using cc::test::apply;
using cc::test::handRigid;
using cc::test::runCli;
using cc::test::slurpFile;
using cc::test::TruthMotion;

std::vector<Eigen::Vector3d> world(size_t n) {
  cc::WheatPlotsParams p;
  p.rows = 3, p.cols = 3;
  p.common.points = n;
  return cc::test::originalPoints(cc::makeWheatPlots(p).map);
}

cc::Map sensorMap(const std::vector<Eigen::Vector3d>& pts) {
  cc::Map m;
  for (const auto& p : pts) m.points.push_back(p.cast<float>());
  return m;
}

double worst(const std::string& path, const std::vector<Eigen::Vector3d>& truth) {
  return cc::test::worstError(cc::readMap(path), truth);
}

// Frames of the wheat scene as seed 000's lidar (mount roll 0, pitch 90, yaw 90) saw them from the truth motion.
std::vector<Eigen::Vector3d> writeUavFrames(const std::string& dir, const TruthMotion& m) {
  const auto w = world(8000);
  std::vector<Eigen::Vector3d> truth;
  std::filesystem::create_directories(dir + "/frames");
  for (int k = 0; k < 10; ++k) {
    const Eigen::Matrix4d toSensor = (m.pose(0.05 + k / 10.0) * handRigid({0, 0, -0.2}, 0, 90, 90)).inverse();
    std::vector<Eigen::Vector3d> s;
    for (size_t i = k; i < w.size(); i += 10) s.push_back(apply(toSensor, w[i])), truth.push_back(w[i]);
    cc::writeMap(sensorMap(s), dir + "/frames/frame_" + std::to_string(k) + ".pcd");
  }
  return truth;
}

TEST(CliAssemble, FramesTrajectoryAndMountRebuildTheMap) {
  const std::string dir = cc::test::scratchDir("cli_assemble_uav");
  const TruthMotion m;
  cc::test::writeTrajectory(m, 0, 1.2, 10, dir + "/traj.csv", false);
  const auto truth = writeUavFrames(dir, m);
  std::string out;
  ASSERT_EQ(runCli(dir, "assemble --frames " + dir + "/frames --trajectory " + dir + "/traj.csv --frame-rate 10 "
                         "--start-time 0.05 --mount 0,0,-0.2,0,90,90 --out " + dir + "/map.las --json", out), 0)
      << slurpFile(dir + "/err.txt");
  EXPECT_LT(worst(dir + "/map.las", truth), 0.01);
  EXPECT_EQ(nlohmann::json::parse(out)["points"].get<size_t>(), truth.size());
  // Down-sampled on request.
  ASSERT_EQ(runCli(dir, "assemble --frames " + dir + "/frames --trajectory " + dir + "/traj.csv --frame-rate 10 "
                         "--start-time 0.05 --mount 0,0,-0.2,0,90,90 --voxel 0.5 --out " + dir + "/coarse.las", out), 0);
  EXPECT_LT(cc::readMap(dir + "/coarse.las").size(), truth.size() / 2);
}

TEST(CliAssemble, BadTrajectoriesAreRefusedNamingTheFile) {
  const std::string dir = cc::test::scratchDir("cli_assemble_bad");
  const TruthMotion m;
  writeUavFrames(dir, m);
  std::ofstream(dir + "/back.csv") << "time,x,y,z,roll,pitch,yaw\n0,500000,5000000,100,0,0,0\n2,500001,5000000,100,0,0,0\n"
                                      "1,500002,5000000,100,0,0,0\n";
  std::ofstream(dir + "/nan.csv") << "time,x,y,z,qw,qx,qy,qz\n0,500000,5000000,100,1,0,0,0\n2,500001,nan,100,1,0,0,0\n";
  cc::test::writeTrajectory(m, 0, 0.5, 10, dir + "/short.csv", true);
  const std::string common = "assemble --frames " + dir + "/frames --frame-rate 10 --out " + dir + "/map.las --trajectory ";
  std::string out;
  EXPECT_EQ(runCli(dir, common + dir + "/back.csv", out), 2);
  EXPECT_NE(slurpFile(dir + "/err.txt").find("back.csv: line 4: time 1 is not after"), std::string::npos)
      << slurpFile(dir + "/err.txt");
  EXPECT_EQ(runCli(dir, common + dir + "/nan.csv", out), 2);
  EXPECT_NE(slurpFile(dir + "/err.txt").find("nan.csv: line 3: the pose has a NaN"), std::string::npos)
      << slurpFile(dir + "/err.txt");
  EXPECT_EQ(runCli(dir, common + dir + "/short.csv", out), 2);
  const std::string err = slurpFile(dir + "/err.txt");
  EXPECT_NE(err.find("frame_6.pcd: time 0.6 is outside the span 0 .. 0.5"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/map.las"));
  // Both motions, or neither, is a usage error.
  EXPECT_EQ(runCli(dir, "assemble --frames " + dir + "/frames --frame-rate 10 --out " + dir + "/map.las", out), 1);
}

TEST(CliAssemble, PushBroomWithASecondSensorAndTwoDimensionalScans) {
  const std::string dir = cc::test::scratchDir("cli_assemble_broom");
  const auto w = world(6000);
  const Eigen::Vector3d origin(499995, 4999998, 100);
  const double v = 2 / 3.6, rate = 50;
  const Eigen::Matrix4d mount = handRigid({0, 0, 1}, 180, 0, 0), second = handRigid({0, 0.4, 0.05}, 0, 30, 0);
  std::filesystem::create_directories(dir + "/l1");
  std::filesystem::create_directories(dir + "/l2");
  std::vector<Eigen::Vector3d> t1, t2;
  for (int k = 0; k < 12; ++k) {
    Eigen::Matrix4d platform = Eigen::Matrix4d::Identity();
    platform.topRightCorner<3, 1>() = origin + Eigen::Vector3d(v * k / rate, 0, 0);
    std::vector<Eigen::Vector3d> a, b;
    for (size_t i = k; i < w.size(); i += 12) {
      if ((i / 12) % 2) a.push_back(apply((platform * mount).inverse(), w[i])), t1.push_back(w[i]);
      else b.push_back(apply((platform * mount * second).inverse(), w[i])), t2.push_back(w[i]);
    }
    char name[32];
    std::snprintf(name, sizeof name, "/s%02d.csv", k);
    cc::writeMap(sensorMap(a), dir + "/l1" + name);
    cc::writeMap(sensorMap(b), dir + "/l2" + name);
  }
  std::string out;
  ASSERT_EQ(runCli(dir, "assemble --frames " + dir + "/l1 --frame-rate 50 --speed 0.5555555555555556 --axis x "
                         "--origin 499995,4999998,100 --mount 0,0,1,180,0,0 --second-frames " + dir +
                         "/l2 --second-transform 0,0.4,0.05,0,30,0 --out " + dir + "/strip.las", out), 0)
      << slurpFile(dir + "/err.txt");
  t1.insert(t1.end(), t2.begin(), t2.end());
  EXPECT_LT(worst(dir + "/strip.las", t1), 0.01);

  // Seed 002: ranges at 4 Hz from a rover on the truth trajectory, lidar tilted 45 degrees, 0.6 m up.
  const TruthMotion m;
  cc::test::writeTrajectory(m, 0, 3, 10, dir + "/ekf.csv", false);
  std::ofstream csv(dir + "/scans.csv");
  csv.precision(12);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> range(0.5, 8);
  std::vector<Eigen::Vector3d> truth;
  const Eigen::Matrix4d chain = handRigid({0, 0, 0.6}, 0, 0, 0) * handRigid({0, 0, 0}, 0, 45, 0);
  for (int k = 0; k < 10; ++k) {
    csv << k;  // the scan number: --frame-times gives the times
    for (int i = 0; i < 49; ++i) {
      const double r = range(rng), h = (-120 + 5.0 * i) * M_PI / 180;
      csv << "," << r;
      truth.push_back(apply(m.pose(0.1 + k / 4.0) * chain, {r * std::sin(h), r * std::cos(h), 0}));
    }
    csv << "\n";
  }
  csv.close();
  ASSERT_EQ(runCli(dir, "assemble --scans " + dir + "/scans.csv --angle-start -120 --angle-increment 5 --trajectory " +
                         dir + "/ekf.csv --frame-times " + dir + "/times.txt --mount 0,0,0,0,45,0 --mount 0,0,0.6,0,0,0 "
                         "--out " + dir + "/orchard.las", out), 2);  // times.txt does not exist yet
  std::ofstream times(dir + "/times.txt");
  for (int k = 0; k < 10; ++k) times << 0.1 + k / 4.0 << "\n";
  times.close();
  ASSERT_EQ(runCli(dir, "assemble --scans " + dir + "/scans.csv --angle-start -120 --angle-increment 5 --trajectory " +
                         dir + "/ekf.csv --frame-times " + dir + "/times.txt --mount 0,0,0,0,45,0 --mount 0,0,0.6,0,0,0 "
                         "--out " + dir + "/orchard.las", out), 0)
      << slurpFile(dir + "/err.txt");
  EXPECT_LT(worst(dir + "/orchard.las", truth), 0.01);
}

TEST(CliAssemble, BlocksStitchedByShiftAndIcp) {
  const std::string dir = cc::test::scratchDir("cli_assemble_blocks");
  cc::LettucePotsParams lp;
  lp.strips = 2, lp.potsPerStrip = 14;
  lp.common.points = 80000;
  const auto w = cc::test::originalPoints(cc::makeLettucePots(lp).map);
  double x0 = 1e300;
  for (const auto& p : w) x0 = std::min(x0, p.x());
  const Eigen::Matrix4d err = handRigid({0.02, -0.015, 0.01}, 0, 0, 0);
  std::vector<Eigen::Vector3d> truth;
  std::string args = "assemble --block-spacing 1.9 --block-overlap 0.3 --block-axis x --json --out " + dir + "/strip.las --blocks";
  for (int k = 0; k < 2; ++k) {
    std::vector<Eigen::Vector3d> pts;
    for (const auto& p : w)
      if (p.x() >= x0 + 1.9 * k && p.x() < x0 + 1.9 * k + 1.9 / 0.7) {
        truth.push_back(p);
        pts.push_back(apply(k ? err : Eigen::Matrix4d::Identity(), p - Eigen::Vector3d(1.9 * k, 0, 0)));
      }
    const std::string path = dir + "/b" + std::to_string(k + 1) + ".las";
    cc::writeMap(cc::mapFromOriginal(pts), path);
    args += " " + path;
  }
  std::string out;
  ASSERT_EQ(runCli(dir, args, out), 0) << slurpFile(dir + "/err.txt");
  EXPECT_LT(worst(dir + "/strip.las", truth), 0.01);
  EXPECT_NEAR(nlohmann::json::parse(out)["blocks"][0]["overlap_fraction"].get<double>(), 0.3, 0.05);
}

TEST(CliAssemble, HelpExplainsEverySetUp) {
  const std::string dir = cc::test::scratchDir("cli_assemble_help");
  std::string out;
  ASSERT_EQ(runCli(dir, "assemble --help", out), 0);
  for (const char* s : {"seed 000", "Push-broom", "second-transform", "2D range/angle scans", "Blocks", "slerp"})
    EXPECT_NE(out.find(s), std::string::npos) << s;
}

}  // namespace
