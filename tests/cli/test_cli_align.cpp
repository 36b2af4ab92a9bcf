// End to end: cropcloud-cli align on an orchard whose second half was moved by a known transform at UTM
// coordinates: the JSON transform undoes it within 1 cm / 0.05 degrees, the aligned LAS lands on the truth, and
// bad requests get the documented exit codes.
#include <gtest/gtest.h>

#include <fstream>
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
