// Filters against hand computations and planted truth.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cropcloud/error.h"
#include "cropcloud/filters.h"

namespace cc {
namespace {

Map mapOf(const std::vector<Eigen::Vector3f>& pts) {
  Map m;
  m.points = pts;
  return m;
}

// A flat 10 x 10 m patch with 2 cm spacing (z noise 5 mm) plus planted outliers far from it.
Map patchWithOutliers(std::vector<uint32_t>& outliers) {
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.f, 0.005f);
  Map m;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) m.points.emplace_back(i * 0.02f, j * 0.02f, noise(rng));
  const Eigen::Vector3f planted[] = {{1, 1, 2}, {2.5f, 3, -1.5f}, {3.9f, 0.1f, 1}, {0.5f, 3.5f, 3}};
  for (const auto& p : planted) {
    outliers.push_back(uint32_t(m.points.size()));
    m.points.push_back(p);
  }
  return m;
}

TEST(VoxelGrid, CentroidsAndFirstPointAttributesByHand) {
  Map m = mapOf({{0.01f, 0.01f, 0.01f}, {0.03f, 0.04f, 0.02f}, {0.12f, 0.01f, 0.01f}, {0.02f, 0.02f, 0.09f}});
  m.intensity = {10, 20, 30, 40};
  const Map v = voxelGrid(m, allIndices(m), {0.05});
  ASSERT_EQ(v.size(), 3u);
  // Voxel (0,0,0) holds points 0 and 1: centroid (0.02, 0.025, 0.015), attributes of point 0.
  EXPECT_NEAR(v.points[0].x(), 0.02, 1e-6);
  EXPECT_NEAR(v.points[0].y(), 0.025, 1e-6);
  EXPECT_NEAR(v.points[0].z(), 0.015, 1e-6);
  EXPECT_EQ(v.intensity[0], 10);
  // Ordered x fastest: (2,0,0) then (0,0,1).
  EXPECT_NEAR(v.points[1].x(), 0.12, 1e-6);
  EXPECT_EQ(v.intensity[1], 30);
  EXPECT_NEAR(v.points[2].z(), 0.09, 1e-6);
  EXPECT_EQ(v.intensity[2], 40);
}

TEST(VoxelGrid, SparseCloudTakesTheRadixPathWithTheSameRules) {
  // Three points over 100 m: too many (x, y) columns to count, so the keys are radix-sorted instead.
  Map m = mapOf({{100, 100, 0}, {0.01f, 0.01f, 0.02f}, {0.03f, 0.02f, 0.04f}});
  m.intensity = {1, 2, 3};
  const Map v = voxelGrid(m, allIndices(m), {0.05});
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NEAR(v.points[0].x(), 0.02, 1e-6);
  EXPECT_NEAR(v.points[0].z(), 0.03, 1e-6);
  EXPECT_EQ(v.intensity[0], 2);  // first point of the voxel in selection order
  EXPECT_EQ(v.intensity[1], 1);
}

TEST(VoxelGrid, NegativeCoordinatesFloorIntoTheirOwnVoxel) {
  const Map m = mapOf({{-0.01f, 0, 0}, {0.01f, 0, 0}});
  EXPECT_EQ(voxelGrid(m, allIndices(m), {0.05}).size(), 2u);
}

TEST(VoxelGrid, Validation) {
  const Map m = mapOf({{0, 0, 0}});
  EXPECT_THROW(voxelGrid(m, allIndices(m), {0.0}), Error);
  EXPECT_THROW(voxelGrid(m, {}, {0.05}), Error);
}

TEST(CropBox, AxisAlignedOrientedAndUnbounded) {
  const Map m = mapOf({{0, 0, 0}, {1.5f, 0, 0}, {0, 0.8f, 0}, {0, 0, 5}, {0.9f, 0.9f, 0}});
  EXPECT_EQ(cropBox(m, allIndices(m), axisAlignedBox({-1, -1, -1}, {1, 1, 1})), (Indices{0, 2, 4}));
  EXPECT_EQ(cropBox(m, allIndices(m), axisAlignedBox({-1, -1, 0}, {1, 1, 0}, true)), (Indices{0, 2, 3, 4}));
  // A 2 x 0.2 box turned 45 degrees keeps the diagonal point (0.9, 0.9) and the origin only.
  CropBoxParams b;
  b.halfSizeM = {1.5, 0.1, 1};
  b.yawRad = M_PI / 4;
  EXPECT_EQ(cropBox(m, allIndices(m), b), (Indices{0, 4}));
  b.keepInside = false;
  EXPECT_EQ(cropBox(m, allIndices(m), b), (Indices{1, 2, 3}));
}

TEST(CropBox, NegativeSizeThrows) {
  const Map m = mapOf({{0, 0, 0}});
  EXPECT_THROW(cropBox(m, allIndices(m), axisAlignedBox({1, 1, 1}, {0, 0, 0})), Error);
}

TEST(StatisticalOutlierRemoval, RemovesPlantedOutliersOnly) {
  std::vector<uint32_t> outliers;
  const Map m = patchWithOutliers(outliers);
  const Indices kept = statisticalOutlierRemoval(m, allIndices(m), {20, 2.0});
  for (uint32_t o : outliers) EXPECT_FALSE(std::binary_search(kept.begin(), kept.end(), o)) << o;
  // The patch is uniform: almost all of its points stay (edge points have larger mean distances).
  EXPECT_GT(kept.size(), 0.97 * 40000);
}

TEST(StatisticalOutlierRemoval, MeanDistanceByHand) {
  // Five points on a line 1 apart and one 10 away: with k = 1 mean distances are 1,1,1,1,1,9.
  const Map m = mapOf({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {13, 0, 0}});
  // mean = 14/6, sd = sqrt(sum((d-mean)^2)/5) = 3.266; 9 > mean + 1 sd = 5.6 but < mean + 3 sd.
  EXPECT_EQ(statisticalOutlierRemoval(m, allIndices(m), {1, 1.0}).size(), 5u);
  EXPECT_EQ(statisticalOutlierRemoval(m, allIndices(m), {1, 3.0}).size(), 6u);
}

// The spacing rule by hand: seven points on a line 1 apart (x 0..6), one at x 11 and one at x 31. With k = 1 the
// mean distances are 1 (seven times), 5 and 20; their median is 1. At 4 x the median both far points go, at 6 x
// only the one 20 away, at 25 x none. Seed 001's rule at 1 sd (mean 32/9 = 3.56, sd 6.31: limit 9.86) keeps x 11.
TEST(StatisticalOutlierRemoval, SpacingRuleByHand) {
  const Map m = mapOf({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {5, 0, 0}, {6, 0, 0}, {11, 0, 0},
                       {31, 0, 0}});
  EXPECT_EQ(statisticalOutlierRemoval(m, allIndices(m), {1, 0.0, 4.0}), (Indices{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(statisticalOutlierRemoval(m, allIndices(m), {1, 0.0, 6.0}), (Indices{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(statisticalOutlierRemoval(m, allIndices(m), {1, 0.0, 25.0}).size(), 9u);
  EXPECT_EQ(statisticalOutlierRemoval(m, allIndices(m), {1, 1.0}), (Indices{0, 1, 2, 3, 4, 5, 6, 7}));
  // Points repeated more than k times (mean distance 0) do not pull the reference to 0: the median of the positive
  // means (1, 1, 1, 1, 1, 1, 5, 20: the upper median 1) is taken, so the line stays and the two far points go.
  Map d = m;
  for (int r = 0; r < 20; ++r) d.points.emplace_back(0.f, 0.f, 0.f);
  EXPECT_EQ(statisticalOutlierRemoval(d, allIndices(d), {1, 0.0, 4.0}).size(), d.size() - 2);
  // Every point repeated: nothing is isolated, nothing goes.
  const Map same = mapOf({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}});
  EXPECT_EQ(statisticalOutlierRemoval(same, allIndices(same), {1, 0.0, 4.0}).size(), 3u);
  EXPECT_THROW(statisticalOutlierRemoval(m, allIndices(m), {1, 0.0, -1.0}), Error);
  EXPECT_THROW(statisticalOutlierRemoval(m, allIndices(m), {1, 0.0, NAN}), Error);
  EXPECT_EQ(outlierRuleText({3, 0.0, 4.0}), "k 3, 4 x the median spacing");
  EXPECT_EQ(outlierRuleText({6, 1.5}), "k 6, 1.5 sd");
}

TEST(StatisticalOutlierRemoval, Validation) {
  const Map m = mapOf({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  EXPECT_THROW(statisticalOutlierRemoval(m, allIndices(m), {3, 1.0}), Error);  // k >= point count
  EXPECT_THROW(statisticalOutlierRemoval(m, allIndices(m), {0, 1.0}), Error);
  EXPECT_THROW(statisticalOutlierRemoval(m, {}, {1, 1.0}), Error);
}

TEST(RadiusOutlierRemoval, RemovesPlantedOutliersOnly) {
  std::vector<uint32_t> outliers;
  const Map m = patchWithOutliers(outliers);
  // 2 cm grid: within 4.5 cm an inner point has 20 neighbours (|(i,j)| <= 2.25 cells), a corner 7.
  const Indices kept = radiusOutlierRemoval(m, allIndices(m), {0.045, 5});
  EXPECT_EQ(kept.size(), 40000u);
  for (uint32_t o : outliers) EXPECT_FALSE(std::binary_search(kept.begin(), kept.end(), o));
}

TEST(RadiusOutlierRemoval, NeighbourCountByHand) {
  const Map m = mapOf({{0, 0, 0}, {0.03f, 0, 0}, {0.06f, 0, 0}, {1, 0, 0}});
  // Radius 0.035: points 0 and 2 have one neighbour, point 1 has two, point 3 none.
  EXPECT_EQ(radiusOutlierRemoval(m, allIndices(m), {0.035, 2}), (Indices{1}));
  EXPECT_EQ(radiusOutlierRemoval(m, allIndices(m), {0.035, 1}), (Indices{0, 1, 2}));
}

TEST(RadiusOutlierRemoval, Validation) {
  const Map m = mapOf({{0, 0, 0}});
  EXPECT_THROW(radiusOutlierRemoval(m, allIndices(m), {0.0, 2}), Error);
  EXPECT_THROW(radiusOutlierRemoval(m, allIndices(m), {-0.1, 2}), Error);
  EXPECT_THROW(radiusOutlierRemoval(m, {}, {0.1, 2}), Error);
}

TEST(Recentre, OffsetAbsorbsTheShiftAndOriginalCoordinatesSurvive) {
  Map m = mapOf({{0, 0, 0}, {10, 20, 4}});
  m.offset = {500000, 5000000, 100};
  Eigen::Vector3d shift;
  const Map r = recentre(m, {}, &shift);
  EXPECT_NEAR(shift.x(), 5, 1e-9);
  EXPECT_NEAR(shift.y(), 10, 1e-9);
  EXPECT_NEAR(r.points[0].x(), -5, 1e-6);
  for (size_t i = 0; i < m.size(); ++i)
    EXPECT_LT((r.toOriginal(r.points[i]) - m.toOriginal(m.points[i])).norm(), 1e-3);
}

TEST(Level, TiltedPlaneBecomesHorizontal) {
  // Ground plane z = 0.1 x + 0.05 y: normal (-0.1, -0.05, 1) / |.|.
  Map m;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) m.points.emplace_back(i * 0.5f, j * 0.5f, 0.1f * i * 0.5f + 0.05f * j * 0.5f);
  const Eigen::Vector3d n = Eigen::Vector3d(-0.1, -0.05, 1).normalized();
  const GroundModel plane = planeModel(n, 0, "test");
  const LevelResult lv = level(m, allIndices(m), plane);
  EXPECT_NEAR((lv.transform.topLeftCorner<3, 3>() * n - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
  double zmin = INFINITY, zmax = -INFINITY;
  for (const auto& p : lv.map.points) zmin = std::min(zmin, double(p.z())), zmax = std::max(zmax, double(p.z()));
  EXPECT_LT(zmax - zmin, 1e-4);
  // transform maps each input point to its levelled position.
  const Eigen::Vector4d p0 = lv.transform * Eigen::Vector4d(m.points[37].x(), m.points[37].y(), m.points[37].z(), 1);
  EXPECT_NEAR((p0.head<3>() - lv.map.points[37].cast<double>()).norm(), 0, 1e-5);
}

}  // namespace
}  // namespace cc
