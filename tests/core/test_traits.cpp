#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cropcloud/error.h"
#include "cropcloud/traits.h"

using namespace cc;

TEST(Hull2D, SquareWithInteriorAndEdgePoints) {
  std::vector<Eigen::Vector2d> pts = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}, {1, 0}, {2, 1}, {0.5, 1.5}, {0, 0}};
  const auto h = convexHull2D(pts);
  ASSERT_EQ(h.size(), 4u);  // edge midpoints and duplicates dropped
  EXPECT_DOUBLE_EQ(polygonArea(h), 4.0);
  const FarthestPair fp = farthestPair(h);
  EXPECT_NEAR(fp.distance, std::sqrt(8.0), 1e-12);
  EXPECT_NEAR((fp.a - fp.b).norm(), std::sqrt(8.0), 1e-12);
  // Counter-clockwise.
  double s = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    const auto& a = h[i];
    const auto& b = h[(i + 1) % h.size()];
    s += a.x() * b.y() - b.x() * a.y();
  }
  EXPECT_GT(s, 0);
}

TEST(Hull2D, CirclePointsDiameterAndArea) {
  std::vector<Eigen::Vector2d> pts;
  const int n = 360;
  for (int i = 0; i < n; ++i) pts.push_back({3 + 0.5 * std::cos(2 * M_PI * i / n), -1 + 0.5 * std::sin(2 * M_PI * i / n)});
  const auto h = convexHull2D(pts);
  EXPECT_EQ(h.size(), size_t(n));
  EXPECT_NEAR(farthestPair(h).distance, 1.0, 1e-12);  // opposite vertices exist (n even)
  EXPECT_NEAR(polygonArea(h), 0.5 * n * 0.25 * std::sin(2 * M_PI / n), 1e-12);
}

TEST(Hull2D, ElongatedAndDegenerate) {
  // A thin rotated rectangle 3 x 0.2: diameter = the diagonal.
  std::vector<Eigen::Vector2d> pts;
  const double c = std::cos(0.7), s = std::sin(0.7);
  for (double x : {0.0, 3.0})
    for (double y : {0.0, 0.2}) pts.push_back({c * x - s * y, s * x + c * y});
  EXPECT_NEAR(farthestPair(convexHull2D(pts)).distance, std::hypot(3.0, 0.2), 1e-12);
  EXPECT_EQ(farthestPair(convexHull2D({{1, 1}})).distance, 0.0);
  const auto line = convexHull2D({{0, 0}, {1, 1}, {2, 2}, {3, 3}});
  EXPECT_EQ(line.size(), 2u);
  EXPECT_NEAR(farthestPair(line).distance, std::sqrt(18.0), 1e-12);
  EXPECT_EQ(polygonArea(line), 0.0);
}

TEST(Hull3D, CubeVolumeAndDegenerateCases) {
  std::vector<Eigen::Vector3d> cube;
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j)
      for (int k = 0; k <= 4; ++k) cube.push_back({500000 + i * 0.05, 5000000 + j * 0.05, 100 + k * 0.05});
  EXPECT_NEAR(convexHullVolume(cube), 0.2 * 0.2 * 0.2, 1e-6);
  EXPECT_EQ(convexHullVolume({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), 0.0);
  std::vector<Eigen::Vector3d> flat;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) flat.push_back({i * 0.1, j * 0.1, 0.3 * i * 0.1});  // a tilted plane
  EXPECT_EQ(convexHullVolume(flat), 0.0);
  // A tetrahedron: 1/6.
  EXPECT_NEAR(convexHullVolume({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}), 1.0 / 6, 1e-6);
}

TEST(PlantTraits, BoxPlantOnFloorWithPot) {
  // A 0.3 x 0.2 x 0.25 box of points whose base is at z = 0.12 (the pot rim) over a floor at z = 100.
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; j <= 4; ++j)
      for (int k = 0; k <= 5; ++k) pts.push_back({500010 + i * 0.05, 5000020 + j * 0.05, 100.12 + k * 0.05});
  const Map m = mapFromOriginal(pts);
  const GroundModel g = planeModel({0, 0, 1}, -(100.0 - m.offset.z()), "test");
  PlantTraitsParams p;
  p.potHeightM = 0.12;
  const PlantTraits t = plantTraits(m, allIndices(m), g, p);
  EXPECT_EQ(t.points, pts.size());
  EXPECT_NEAR(t.heightM, 0.25, 1e-5);
  EXPECT_NEAR(t.crownWidthM, std::hypot(0.3, 0.2), 1e-5);
  EXPECT_NEAR(t.crownAreaM2, 0.06, 1e-5);
  EXPECT_NEAR(t.hullVolumeM3, 0.3 * 0.2 * 0.25, 1e-5);
  EXPECT_NEAR(t.position.x(), 500010.15, 1e-4);
  EXPECT_NEAR(t.position.y(), 5000020.10, 1e-4);
  EXPECT_NEAR(t.position.z(), 100.245, 1e-4);
  EXPECT_NEAR((t.crownWidthA - t.crownWidthB).norm(), t.crownWidthM, 1e-4);
  EXPECT_GT(t.crownWidthA.x(), 500000);  // original frame
  EXPECT_THROW(plantTraits(m, {}, g, p), Error);
  p.potHeightM = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(plantTraits(m, allIndices(m), g, p), Error);
}
