#include <gtest/gtest.h>

#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/trees.h"

using namespace cc;

namespace {

// Two furrows 8 m apart along a direction at 30 degrees, three trees each 5 m apart; each tree a filled cylinder
// of points of known radius and height over a flat ground grid at z = 200 (original frame, UTM-sized x, y).
struct Hand {
  Map map;
  std::vector<TreeInput> inputs;
  std::vector<double> heights, radii;
};

Hand orchard() {
  const Eigen::Vector2d o(500100, 5000200), u(std::cos(M_PI / 6), std::sin(M_PI / 6)), n(-u.y(), u.x());
  std::vector<Eigen::Vector3d> pts;
  for (int i = -40; i <= 60; ++i)
    for (int j = -40; j <= 60; ++j) pts.push_back({o.x() + i * 0.5, o.y() + j * 0.5, 200.0});
  Hand h;
  std::vector<Eigen::Vector2d> centres;
  for (int f = 0; f < 2; ++f)
    for (int t = 0; t < 3; ++t) {
      const Eigen::Vector2d c = o + 5.0 * t * u + 8.0 * f * n;
      const double r = 1.0 + 0.2 * t, ht = 2.0 + 0.3 * t + 0.1 * f;
      for (int a = 0; a < 36; ++a)
        for (double rr = 0.1; rr <= r * 0.95; rr += 0.1)
          for (double z = 0.5; z <= ht + 1e-9; z += 0.25 * (ht - 0.5) / 1.0) {
            const double th = 2 * M_PI * a / 36;
            pts.push_back({c.x() + rr * std::cos(th), c.y() + rr * std::sin(th), 200.0 + std::min(z, ht)});
          }
      centres.push_back(c);
      h.heights.push_back(ht);
      h.radii.push_back(r);
    }
  h.map = mapFromOriginal(pts);
  for (int f = 0; f < 2; ++f)
    for (int t = 0; t < 3; ++t) {
      TreeInput in;
      in.furrow = f + 1;
      in.tree = t + 1;
      in.centreLocal = centres[f * 3 + t] - h.map.offset.head<2>();
      in.radiusM = h.radii[f * 3 + t];
      h.inputs.push_back(in);
    }
  return h;
}

}  // namespace

TEST(Trees, CanopyHeightsDistancesAndFurrows) {
  const Hand h = orchard();
  const XYGridIndex index(h.map);
  const GroundModel zref = planeModel({0, 0, 1}, -(200.0 - h.map.offset.z()), "zref");
  // Give the trees out of order: the result is sorted by furrow then tree.
  std::vector<TreeInput> in = h.inputs;
  std::swap(in[0], in[4]);
  const OrchardResult r = measureOrchard(h.map, index, in, zref);
  ASSERT_EQ(r.trees.size(), 6u);
  for (size_t k = 0; k < 6; ++k) {
    const TreeResult& t = r.trees[k];
    EXPECT_EQ(t.furrow, int(k / 3) + 1);
    EXPECT_EQ(t.tree, int(k % 3) + 1);
    EXPECT_NEAR(t.canopyHeightM, h.heights[k], 1e-4);
    EXPECT_DOUBLE_EQ(t.crownDiameterM, 2 * h.radii[k]);
    // The outermost ring of points sits at the largest multiple of 0.1 below 0.95 r.
    const double ring = std::floor(h.radii[k] * 0.95 / 0.1 + 1e-9) * 0.1;
    EXPECT_NEAR(t.crownDiameterPointsM, 2 * ring, 0.01);
    EXPECT_GT(t.cylinderPoints.size(), t.canopyPoints);  // ground points under the crown are in R, not canopy
    if (k % 3 == 0)
      EXPECT_TRUE(std::isnan(t.treeToTreeM));
    else
      EXPECT_NEAR(t.treeToTreeM, 5.0, 1e-6);
  }
  ASSERT_EQ(r.furrows.size(), 2u);
  EXPECT_NEAR(r.furrows[0].furrowToNextM, 8.0, 1e-6);
  EXPECT_TRUE(std::isnan(r.furrows[1].furrowToNextM));
  EXPECT_NEAR(r.furrows[0].meanCanopyHeightM, (2.0 + 2.3 + 2.6) / 3, 1e-4);
  EXPECT_NEAR(r.furrows[1].meanCrownDiameterM, 2 * (1.0 + 1.2 + 1.4) / 3, 1e-9);
  EXPECT_NEAR(r.furrows[0].meanTreeToTreeM, 5.0, 1e-6);
  EXPECT_NEAR(r.meanFurrowToFurrowM, 8.0, 1e-6);
  EXPECT_NEAR(std::abs(r.furrows[0].lineDirection.dot(Eigen::Vector2d(std::cos(M_PI / 6), std::sin(M_PI / 6)))), 1.0,
              1e-9);
  EXPECT_NEAR(r.furrows[0].endA.x(), 500100.0, 1e-6);
  EXPECT_EQ(r.treesWithoutPoints, 0u);
}

TEST(Trees, FurrowDistanceOnKnownLines) {
  // Line a: y = 0 from x = 0 to 10; line b: slightly converging, y = 8 at x = 0 and y = 7 at x = 10.
  const Eigen::Vector2d db = Eigen::Vector2d(10, -1).normalized();
  const std::vector<Eigen::Vector2d> ta = {{0, 0}, {10, 0}}, tb = {{0, 8}, {10, 7}};
  const double d = furrowDistance({0, 0}, {1, 0}, ta, {0, 8}, db, tb);
  // Perpendicular distances from (0,0) and (10,0) to line b: |n . (p - (0,8))| with n = (1, 10)/sqrt(101).
  const double e = 0.5 * (80 / std::sqrt(101.0) + 70 / std::sqrt(101.0));
  EXPECT_NEAR(d, e, 1e-12);
  Eigen::Vector2d p, dir;
  EXPECT_FALSE(fitLine2D({{1, 1}}, p, dir));
  EXPECT_FALSE(fitLine2D({{1, 1}, {1, 1}}, p, dir));
  ASSERT_TRUE(fitLine2D({{0, 1}, {1, 3}, {2, 5}}, p, dir));
  EXPECT_NEAR(std::abs(dir.dot(Eigen::Vector2d(1, 2).normalized())), 1.0, 1e-12);
}

TEST(Trees, EmptyCylinderAndValidation) {
  const Hand h = orchard();
  const XYGridIndex index(h.map);
  const GroundModel zref = planeModel({0, 0, 1}, -(200.0 - h.map.offset.z()), "zref");
  TreeInput far;
  far.furrow = 1;
  far.tree = 1;
  far.centreLocal = {1000, 1000};
  far.radiusM = 1;
  const TreeResult t = measureTree(h.map, index, far, zref);
  EXPECT_TRUE(std::isnan(t.canopyHeightM));
  EXPECT_TRUE(std::isnan(t.crownDiameterPointsM));
  far.radiusM = 0;
  EXPECT_THROW(measureTree(h.map, index, far, zref), Error);
  EXPECT_THROW(measureOrchard(h.map, index, {}, zref), Error);
  std::vector<TreeInput> dup = {h.inputs[0], h.inputs[0]};
  EXPECT_THROW(measureOrchard(h.map, index, dup, zref), Error);
}
