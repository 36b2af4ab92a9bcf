// End to end: cropcloud-cli align on an orchard whose second half was moved by a known transform at UTM
// coordinates: the JSON transform undoes it within 1 cm / 0.05 degrees, the aligned LAS lands on the truth, and
// bad requests get the documented exit codes.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "core/register_util.h"
#include "core/test_util.h"
#include "cropcloud/io.h"
#include "cropcloud/register.h"
#include "cropcloud/synth.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;

struct Scene {
  std::string ref, moving;
  std::vector<Eigen::Vector3d> truth;  // the moving half where it belongs
  Eigen::Matrix4d motion;
};

Scene writeScene(const std::string& dir) {
  cc::OrchardParams op;
  op.common.points = 60000;
  const cc::Map m = cc::makeOrchard(op).map;
  const cc::Bounds b = cc::originalBounds(m);
  Scene s;
  s.motion = cc::test::motionAbout(0.5 * (b.min + b.max), cc::test::handRotation(0.3, -0.2, 1.5), {0.3, -0.2, 0.12});
  s.truth = cc::test::originalPoints(m, 1, 2);
  s.ref = dir + "/ref.las";
  s.moving = dir + "/moved.las";
  cc::writeMap(cc::mapFromOriginal(cc::test::originalPoints(m, 0, 2)), s.ref);
  cc::writeMap(cc::test::movedMap(s.truth, s.motion), s.moving);
  return s;
}

TEST(CliAlign, UndoesAKnownMotionAndWritesTheAlignedMap) {
  const std::string dir = cc::test::scratchDir("cli_align");
  const Scene s = writeScene(dir);
  std::string out;
  ASSERT_EQ(runCli(dir, "align " + s.ref + " " + s.moving + " --out " + dir + "/aligned.las --max-distance 1 --json", out), 0)
      << slurpFile(dir + "/err.txt");
  const auto j = nlohmann::json::parse(out);
  Eigen::Matrix4d t;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) t(r, c) = j["transform"][r][c].get<double>();
  const Eigen::Matrix4d residual = t * s.motion;
  EXPECT_LT(cc::rotationAngleDeg(residual), 0.05);
  EXPECT_LT(j["rms_m"].get<double>(), 0.05);  // two noisy samplings (sd 2 cm) of the same surfaces
  EXPECT_GT(j["inlier_fraction"].get<double>(), 0.8);
  EXPECT_TRUE(j["converged"].get<bool>());
  const cc::Map aligned = cc::readMap(dir + "/aligned.las");
  ASSERT_EQ(aligned.size(), s.truth.size());
  double worst = 0;
  for (size_t i = 0; i < s.truth.size(); ++i)
    worst = std::max(worst, (aligned.toOriginal(aligned.points[i]) - s.truth[i]).norm());
  EXPECT_LT(worst, 0.01);
  // The plain report names the transform and the residual.
  ASSERT_EQ(runCli(dir, "align " + s.ref + " " + s.moving + " --out " + dir + "/aligned2.las --max-distance 1", out), 0);
  EXPECT_NE(out.find("transform (original frame"), std::string::npos);
  EXPECT_NE(out.find("residual RMS"), std::string::npos);
}

// A growing sward flown twice: week 6 stands 0.2 m taller than week 1 and its flight is tilted and 8 cm high.
// Aligned on every point the taller grass pulls the map down; aligned on the ground of both maps (--ground) the
// tilt and the height come back, within the stubble a ground model takes for soil in the short week-1 sward
// (about a centimetre). Ground alone is flat, so only z, roll and pitch are checked.
TEST(CliAlign, GroundOfAGrowingCropAlignsWhereEveryPointIsBiased) {
  const std::string dir = cc::test::scratchDir("cli_align_ground");
  cc::PastureParams pp;
  pp.common.points = 80000;
  const cc::Map week1 = cc::makePasture(pp).map;
  pp.week = 6;
  pp.common.seed = 2;
  const cc::Map week6 = cc::makePasture(pp).map;
  const cc::Bounds b = cc::originalBounds(week1);
  const Eigen::Vector3d pivot = 0.5 * (b.min + b.max);
  const Eigen::Matrix4d motion = cc::test::motionAbout(pivot, cc::test::handRotation(0.4, -0.3, 0), {0, 0, 0.08});
  cc::writeMap(week1, dir + "/week1.las");
  cc::writeMap(cc::test::movedMap(cc::test::originalPoints(week6), motion), dir + "/week6.las");
  auto residualOf = [&](const std::string& extra, double& dz, double& tiltDeg) {
    std::string out;
    // On flat ground x, y and the heading are unconstrained and ICP keeps sliding along them past 60 iterations:
    // it does not converge (exit 3 without --keep-unconverged); only z, roll and pitch are checked here.
    ASSERT_EQ(runCli(dir, "align " + dir + "/week1.las " + dir + "/week6.las --out " + dir + "/a.las --json "
                              "--keep-unconverged " + extra,
                     out), 0)
        << slurpFile(dir + "/err.txt");
    const auto j = nlohmann::json::parse(out);
    Eigen::Matrix4d t;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) t(r, c) = j["transform"][r][c].get<double>();
    const Eigen::Matrix4d residual = t * motion;
    dz = std::abs((residual.topLeftCorner<3, 3>() * pivot + residual.topRightCorner<3, 1>() - pivot).z());
    const Eigen::Vector3d up = residual.topLeftCorner<3, 3>() * Eigen::Vector3d::UnitZ();
    tiltDeg = std::acos(std::min(1.0, up.z())) * 180 / M_PI;
  };
  double dzAll = 0, tiltAll = 0, dzGround = 0, tiltGround = 0;
  residualOf("", dzAll, tiltAll);
  residualOf("--ground local", dzGround, tiltGround);
  EXPECT_LT(dzGround, 0.015) << "every point: " << dzAll;
  EXPECT_LT(tiltGround, 0.05) << "every point: " << tiltAll;
  EXPECT_GT(dzAll, 3 * dzGround);  // the biased alternative the option exists for
  std::string out;
  EXPECT_EQ(runCli(dir, "align " + dir + "/week1.las " + dir + "/week6.las --out " + dir + "/b.las --ground local "
                   "--classes 2", out), 1);
  EXPECT_EQ(runCli(dir, "align " + dir + "/week1.las " + dir + "/week6.las --out " + dir + "/b.las --ground flat",
                   out), 1);
}

TEST(CliAlign, ExitCodes) {
  const std::string dir = cc::test::scratchDir("cli_align_codes");
  const Scene s = writeScene(dir);
  std::string out;
  EXPECT_EQ(runCli(dir, "align " + dir + "/missing.las " + s.moving + " --out " + dir + "/a.las", out), 2);
  EXPECT_EQ(runCli(dir, "align " + s.ref + " " + s.moving + " --out " + dir + "/a.las --max-distance 0", out), 1);
  // 100 m away and no coarse step: nothing to pair, the routine cannot produce a result.
  EXPECT_EQ(runCli(dir, "align " + s.ref + " " + s.moving + " --out " + dir + "/a.las --initial-shift 100 0 0", out), 3);
  EXPECT_NE(slurpFile(dir + "/err.txt").find("--max-distance"), std::string::npos);
  EXPECT_FALSE(std::ifstream(dir + "/a.las").good());
  // --classes on maps without classification is bad input.
  EXPECT_EQ(runCli(dir, "align " + s.ref + " " + s.moving + " --out " + dir + "/a.las --classes 2", out), 2);
}

}  // namespace

namespace {

// Issue 14: "(not converged)" used to exit 0 with the unconverged map written. One iteration cannot undo the
// scene's 1.5 degrees and 0.3 m: exit 3, nothing written; --keep-unconverged writes it and exits 0. The text output
// prints every transform entry in full (it round-trips).
TEST(CliAlign, AnAlignmentThatDidNotConvergeWritesNothingUnlessAsked) {
  const std::string dir = cc::test::scratchDir("cli_align_unconverged");
  const Scene s = writeScene(dir);
  std::string out;
  const std::string base = "align " + s.ref + " " + s.moving + " --out " + dir + "/a.las --max-distance 1 --iterations 1";
  EXPECT_EQ(runCli(dir, base, out), 3) << slurpFile(dir + "/err.txt");
  EXPECT_FALSE(std::ifstream(dir + "/a.las").good()) << "nothing written";
  EXPECT_NE(slurpFile(dir + "/err.txt").find("did not converge"), std::string::npos);
  ASSERT_EQ(runCli(dir, base + " --keep-unconverged --json", out), 0) << slurpFile(dir + "/err.txt");
  EXPECT_FALSE(nlohmann::json::parse(out)["converged"].get<bool>());
  EXPECT_TRUE(std::ifstream(dir + "/a.las").good());
  // Converged, the text transform reads back to the JSON's doubles exactly.
  ASSERT_EQ(runCli(dir, "align " + s.ref + " " + s.moving + " --out " + dir + "/b.las --max-distance 1 --json", out), 0);
  const auto j = nlohmann::json::parse(out);
  ASSERT_EQ(runCli(dir, "align " + s.ref + " " + s.moving + " --out " + dir + "/b.las --max-distance 1", out), 0);
  std::istringstream text(out.substr(out.find(":\n") + 2));
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      double v = 0;
      text >> v;
      EXPECT_EQ(v, j["transform"][r][c].get<double>()) << r << "," << c;
    }
}

}  // namespace
