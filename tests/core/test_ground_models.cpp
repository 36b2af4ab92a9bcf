// zref, perimeter, weighted-sum and local ground models against generated truth.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/ground_scenes.h"
#include "cropcloud/error.h"
#include "cropcloud/ground.h"

namespace cc {
namespace {

double agreement(const test::LabelledScene& s, const GroundModel& g) {
  size_t ok = 0;
  for (size_t i = 0; i < s.map.size(); ++i) ok += g.isGround[i] == s.isGround[i];
  return double(ok) / s.map.size();
}

Map flatGrid(double z = 2.0) {
  Map m;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) m.points.emplace_back(i * 0.1f, j * 0.1f, float(z + ((i + j) % 2 ? 0.01 : -0.01)));
  return m;
}

TEST(ZRef, OnePickIsTheLevelThroughIt) {
  const Map m = flatGrid();
  const GroundModel g = groundFromPicks(m, allIndices(m), {{1, 1, 2.0}});
  EXPECT_NEAR(g.normal.z(), 1, 1e-12);
  EXPECT_NEAR(g.groundZAt(7, -3), 2.0, 1e-12);
  EXPECT_EQ(g.groundPoints, m.size());  // all within 5 cm
}

TEST(ZRef, TwoPicksUseTheirMeanZ) {
  const Map m = flatGrid();
  const GroundModel g = groundFromPicks(m, allIndices(m), {{0, 0, 1.9}, {3, 3, 2.3}});
  EXPECT_NEAR(g.groundZAt(1, 2), 2.1, 1e-12);
  EXPECT_NEAR(g.normal.z(), 1, 1e-12);
}

TEST(ZRef, ThreeOrMorePicksGiveTheirLeastSquaresPlane) {
  // Picks exactly on z = 1 + 0.1 x - 0.2 y.
  std::vector<Eigen::Vector3d> picks;
  for (auto [x, y] : {std::pair{0.0, 0.0}, {4.0, 0.0}, {0.0, 3.0}, {4.0, 3.0}}) picks.emplace_back(x, y, 1 + 0.1 * x - 0.2 * y);
  const Map m = flatGrid();
  const GroundModel g = groundFromPicks(m, allIndices(m), picks);
  EXPECT_NEAR(g.groundZAt(2, 1), 1 + 0.2 - 0.2, 1e-9);
  EXPECT_NEAR(g.groundZAt(10, 10), 1 + 1 - 2, 1e-9);
}

TEST(ZRef, CollinearPicksAreAClearError) {
  const Map m = flatGrid();
  try {
    groundFromPicks(m, allIndices(m), {{0, 0, 1}, {1, 1, 1.1}, {2, 2, 1.2}});
    FAIL() << "collinear picks accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Processing);
    EXPECT_NE(std::string(e.problem()).find("collinear"), std::string::npos);
  }
  EXPECT_THROW(groundFromPicks(m, allIndices(m), {}), Error);  // no picks
}

TEST(ZRef, LevelIsHorizontalAtThatZ) {
  const Map m = flatGrid();
  const GroundModel g = groundFromLevel(m, allIndices(m), 2.0);
  EXPECT_EQ(g.groundPoints, m.size());
  EXPECT_NEAR(g.residualRms, 0.01, 1e-6);
}

TEST(Perimeter, PlaneThroughTheMowedBandIgnoresTheSward) {
  // Tilted ground z = 0.02 x + 0.01 y; inside the 6 x 6 m sward the grass stands 0.1-0.3 m; a 1.5 m mowed band.
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.005);
  Map m;
  for (int k = 0; k < 30000; ++k) {
    const double x = -1.5 + 9 * u(rng), y = -1.5 + 9 * u(rng);
    const bool sward = x > 0 && x < 6 && y > 0 && y < 6;
    m.points.emplace_back(float(x), float(y), float(0.02 * x + 0.01 * y + (sward ? 0.1 + 0.2 * u(rng) : noise(rng))));
  }
  PerimeterParams p;
  p.polygon = {{0, 0}, {6, 0}, {6, 6}, {0, 6}};
  const GroundModel g = fitPerimeterPlane(m, allIndices(m), p);
  EXPECT_NEAR(g.groundZAt(3, 3), 0.09, 0.002);
  EXPECT_GT(g.normal.dot(Eigen::Vector3d(-0.02, -0.01, 1).normalized()), std::cos(0.001));
  p.polygon = {{0, 0}, {6, 0}};
  EXPECT_THROW(fitPerimeterPlane(m, allIndices(m), p), Error);
  p.polygon = {{0, 0}, {6, 0}, {6, 6}, {0, 6}};
  p.bandM = 0;
  EXPECT_THROW(fitPerimeterPlane(m, allIndices(m), p), Error);
  p.bandM = 1.5;
  p.polygon = {{100, 100}, {101, 100}, {101, 101}};  // no points in its band
  EXPECT_THROW(fitPerimeterPlane(m, allIndices(m), p), Error);
}

TEST(WeightedSum, LabelsARidgedStripWhereOnePlaneFails) {
  // 15 cm ridges: the soil's own relief exceeds RANSAC's 5 cm band.
  const test::LabelledScene s = test::ridgedStrip(0.15);
  const double ws = agreement(s, fitWeightedSum(s.map, allIndices(s.map)));
  const double plane = agreement(s, fitRansacPlane(s.map, allIndices(s.map)));
  EXPECT_GE(ws, 0.95) << "plane " << plane;
  EXPECT_LT(plane, ws - 0.15) << "weighted-sum " << ws;
}

TEST(WeightedSum, LowRidgesToo) {
  const test::LabelledScene s = test::ridgedStrip(0.04);
  EXPECT_GE(agreement(s, fitWeightedSum(s.map, allIndices(s.map))), 0.97);
}

TEST(WeightedSum, Validation) {
  const test::LabelledScene s = test::ridgedStrip(0.04);
  const Indices all = allIndices(s.map);
  EXPECT_THROW(fitWeightedSum(s.map, {}), Error);
  WeightedSumParams p;
  p.radiusM = 0;
  EXPECT_THROW(fitWeightedSum(s.map, all, p), Error);
  p = {};
  p.lowPercentile = 50, p.highPercentile = 40;
  EXPECT_THROW(fitWeightedSum(s.map, all, p), Error);
  p = {};
  p.threshold = -1;
  EXPECT_THROW(fitWeightedSum(s.map, all, p), Error);
}

TEST(LocalGround, FollowsHillsWhereOnePlaneFails) {
  const test::LabelledScene s = test::hillyField();
  const GroundModel g = fitLocalGround(s.map, allIndices(s.map));
  ASSERT_EQ(g.kind, GroundModel::Kind::Grid);
  const double local = agreement(s, g), plane = agreement(s, fitRansacPlane(s.map, allIndices(s.map)));
  EXPECT_GE(local, 0.97);
  EXPECT_LT(plane, 0.5);
  // The DTM against the generator's surface, away from the bushes' cover: median error under 5 cm.
  std::vector<double> err;
  for (double x = 5; x < 55; x += 1.7)
    for (double y = 5; y < 55; y += 1.3) err.push_back(std::abs(g.groundZAt(x, y) - test::hillZ(x, y)));
  std::nth_element(err.begin(), err.begin() + err.size() / 2, err.end());
  EXPECT_LT(err[err.size() / 2], 0.05);
}

TEST(LocalGround, SameLabelsInFeetAsInMetres) {
  const test::LabelledScene s = test::hillyField();
  Map feet = s.map;
  for (auto& p : feet.points) p *= 3.2808f;
  const GroundModel gm = fitLocalGround(s.map, allIndices(s.map)), gf = fitLocalGround(feet, allIndices(feet));
  size_t same = 0;
  for (size_t i = 0; i < s.map.size(); ++i) same += gm.isGround[i] == gf.isGround[i];
  EXPECT_GT(same, 0.995 * s.map.size());
  EXPECT_NEAR(gf.cellM / gm.cellM, 3.2808, 0.01);
}

TEST(LocalGround, Validation) {
  const test::LabelledScene s = test::hillyField();
  EXPECT_THROW(fitLocalGround(s.map, {}), Error);
  LocalGroundParams p;
  p.cellM = -1;
  EXPECT_THROW(fitLocalGround(s.map, allIndices(s.map), p), Error);
  p = {};
  p.maxSlope = 0;
  EXPECT_THROW(fitLocalGround(s.map, allIndices(s.map), p), Error);
}

TEST(AutoGround, PlaneOnAFlatFieldLocalOnHills) {
  const test::LabelledScene hills = test::hillyField();
  EXPECT_EQ(fitAutoGround(hills.map, allIndices(hills.map)).method, "local");
  Map flat;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0, 30);
  std::normal_distribution<double> noise(0, 0.02);
  for (int k = 0; k < 20000; ++k) flat.points.emplace_back(float(u(rng)), float(u(rng)), float(0.01 * u(rng) + noise(rng)));
  EXPECT_EQ(fitAutoGround(flat, allIndices(flat)).method, "ransac-plane");
}

}  // namespace
}  // namespace cc
