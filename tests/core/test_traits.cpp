#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>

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

// Gift wrapping in long double as the reference: the strict hull vertices (no collinear ones) of pts.
std::set<std::pair<double, double>> giftWrap(const std::vector<Eigen::Vector2d>& pts) {
  size_t start = 0;
  for (size_t i = 1; i < pts.size(); ++i)
    if (pts[i].x() < pts[start].x() || (pts[i].x() == pts[start].x() && pts[i].y() < pts[start].y())) start = i;
  std::set<std::pair<double, double>> out;
  size_t cur = start;
  do {
    out.insert({pts[cur].x(), pts[cur].y()});
    size_t next = cur == 0 ? 1 : 0;
    for (size_t i = 0; i < pts.size(); ++i) {
      if (pts[i] == pts[cur]) continue;
      const long double ax = pts[next].x() - pts[cur].x(), ay = pts[next].y() - pts[cur].y();
      const long double bx = pts[i].x() - pts[cur].x(), by = pts[i].y() - pts[cur].y();
      const long double c = ax * by - ay * bx;
      // i is clockwise of next (or collinear and farther): wrap to it.
      if (pts[next] == pts[cur] || c < 0 || (c == 0 && bx * bx + by * by > ax * ax + ay * ay)) next = i;
    }
    cur = next;
  } while (cur != start && out.size() <= pts.size());
  return out;
}

TEST(Hull2D, DenseCrownsMatchGiftWrappingWithPointsOnTheExtremeOctagon) {
  // Dense crowns as float-derived coordinates (as the map gives them): discs, squares whose sides hold many
  // points exactly on the octagon of the extremes, and a thin rotated strip; hull vertex sets must match a
  // reference computed without any interior-point shortcut.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> U(-1, 1);
  for (int shape = 0; shape < 3; ++shape)
    for (int rep = 0; rep < 4; ++rep) {
      std::vector<Eigen::Vector2d> pts;
      const float cx = 37.25f * float(rep), cy = -12.5f;
      for (int i = 0; i < 3000; ++i) {
        float x = U(rng), y = U(rng);
        if (shape == 0 && x * x + y * y > 1) continue;
        if (shape == 1 && i % 10 == 0) (i % 20 == 0 ? x : y) = (i % 40 < 20) ? 1.0f : -1.0f;  // on the sides
        if (shape == 2) y *= 0.01f, x = x * 0.8f - y * 0.6f, y = x * 0.6f + y;
        pts.push_back({double(cx + 0.15f * x), double(cy + 0.15f * y)});
      }
      const auto h = convexHull2D(pts);
      std::set<std::pair<double, double>> got;
      for (const auto& p : h) got.insert({p.x(), p.y()});
      EXPECT_EQ(got, giftWrap(pts)) << "shape " << shape << " rep " << rep;
      EXPECT_EQ(got.size(), h.size());
    }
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
