// Dated maps aligned onto the first map: the project's per-map rigid transforms saved additively (old files load,
// identity is not written, a matrix that is not a rotation plus a translation is an Input error), and computeGrowth
// measuring each map moved by its transform: a flight displaced by a known motion, given the motion's inverse,
// measures as the undisplaced flight does.
#include <gtest/gtest.h>

#include "core/register_util.h"
#include "cropcloud/error.h"
#include "cropcloud/growth.h"
#include "cropcloud/io.h"
#include "cropcloud/project.h"
#include "cropcloud/synth.h"
#include "test_util.h"

using namespace cc;

TEST(GrowthAlign, TransformsRoundTripAdditively) {
  Project p;
  p.mapPaths = {"/w1.las", "/w2.las", "/w3.las"};
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = test::handRotation(0.1, -0.2, 1.7);
  t.topRightCorner<3, 1>() = Eigen::Vector3d(123456.789012, -4567.123456, 0.3);
  p.mapTransforms = {Eigen::Matrix4d::Identity(), t, Eigen::Matrix4d::Identity()};
  const std::string text = projectToJson(p);
  EXPECT_NE(text.find("map_transforms"), std::string::npos);
  const Project q = projectFromJson(text, "t");
  ASSERT_EQ(q.mapTransforms.size(), 3u);
  EXPECT_EQ(q.mapTransforms[0], Eigen::Matrix4d::Identity());
  EXPECT_EQ(q.mapTransforms[1], t);  // bit for bit: the growth tables of run and the GUI stay identical
  p.mapTransforms.assign(3, Eigen::Matrix4d::Identity());
  EXPECT_EQ(projectToJson(p).find("map_transforms"), std::string::npos);
  EXPECT_TRUE(projectFromJson(R"({"schema_version":1,"maps":["/a.las","/b.las"]})", "old").mapTransforms.empty());
  // A short list is padded with identities.
  const Project s = projectFromJson(
      R"({"schema_version":1,"maps":["/a.las","/b.las"],"map_transforms":[[[1,0,0,2],[0,1,0,0],[0,0,1,0],[0,0,0,1]]]})",
      "p");
  ASSERT_EQ(s.mapTransforms.size(), 2u);
  EXPECT_EQ(s.mapTransforms[0](0, 3), 2.0);
  EXPECT_EQ(s.mapTransforms[1], Eigen::Matrix4d::Identity());
}

TEST(GrowthAlign, BadTransformsAreInputErrors) {
  for (const char* bad : {
           R"({"schema_version":1,"maps":["/a.las"],"map_transforms":[[[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]]})",
           R"({"schema_version":1,"maps":["/a.las"],"map_transforms":[[[-1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]]})",
           R"({"schema_version":1,"maps":["/a.las"],"map_transforms":[[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]]})",
           R"({"schema_version":1,"maps":["/a.las"],"map_transforms":[[[1,0,0,0],[0,1,0,0],[0,0,1,0]]]})",
           R"({"schema_version":1,"maps":["/a.las"],"map_transforms":[null,null]})",
           R"({"schema_version":1,"maps":["/a.las"],"map_transforms":["identity"]})"})
    test::expectProjectRejected(bad);
}

TEST(GrowthAlign, ADisplacedFlightMeasuresAsTheUndisplacedOneOnceAligned) {
  const std::string dir = test::scratchDir("growth_align");
  PastureParams a, b;
  a.week = 1, b.week = 2;
  a.common.points = b.common.points = 80000;
  const PastureScene w1 = makePasture(a), w2 = makePasture(b);
  const Bounds box = originalBounds(w2.map);
  // Displaced by a known motion (built here, independently of transformMap): 2.5 m across, 4 degrees of heading.
  const Eigen::Matrix4d motion =
      test::motionAbout(0.5 * (box.min + box.max), test::handRotation(0.2, -0.1, 4.0), {2.5, -1.0, 0.4});
  writeMap(w1.map, dir + "/w1.las");
  writeMap(w2.map, dir + "/w2.las");
  writeMap(test::movedMap(test::originalPoints(w2.map), motion), dir + "/w2_moved.las");

  Project p;
  p.mapPaths = {dir + "/w1.las", dir + "/w2_moved.las"};
  p.mapDates = {"2024-05-15", "2024-05-22"};
  p.growthRegion.assign(w1.region.begin(), w1.region.end());
  const auto p99Growth = [&](const Project& project, std::vector<std::string> paths) {
    const GrowthTable t = computeGrowth(projectGrowthRequest(project, GrowthSubject::Region, paths));
    return std::make_pair(t.growth(1, 0, t.statisticIndex("p99")), t.growth(1, 0, t.statisticIndex("mean")));
  };
  const auto straight = p99Growth(p, {dir + "/w1.las", dir + "/w2.las"});
  const auto unaligned = p99Growth(p, p.mapPaths);
  p.mapTransforms = {Eigen::Matrix4d::Identity(), motion.inverse()};
  const auto aligned = p99Growth(projectFromJson(projectToJson(p), "p"), p.mapPaths);
  const double truth = w2.p99HeightM - w1.p99HeightM;
  EXPECT_NEAR(straight.first, truth, 0.01);
  EXPECT_NEAR(aligned.first, truth, 0.01);
  EXPECT_NEAR(aligned.first, straight.first, 1e-3);   // the same points, moved back to within float rounding
  EXPECT_NEAR(aligned.second, straight.second, 1e-3);
  EXPECT_GT(std::abs(unaligned.second - straight.second), 0.005) << "the displacement must matter to this test";
  p.mapTransforms.resize(1);
  EXPECT_THROW(projectGrowthRequest(p, GrowthSubject::Region, p.mapPaths), Error);
}
