// orchard: tree layout, heights and crowns match the parameters (seed 002's citrus furrows).
#include <gtest/gtest.h>

#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/synth.h"

using namespace cc;

namespace {
OrchardParams small(uint64_t seed = 2) {
  OrchardParams p;
  p.common.seed = seed;
  p.common.points = 80'000;
  p.furrows = 3;
  p.treesPerFurrow = 5;
  return p;
}
}  // namespace

TEST(SynthOrchard, Reproducible) {
  const OrchardScene a = makeOrchard(small(9)), b = makeOrchard(small(9)), c = makeOrchard(small(10));
  EXPECT_TRUE(a.map.points == b.map.points);
  EXPECT_FALSE(a.map.points == c.map.points);
}

TEST(SynthOrchard, TreesFollowTheFurrowLayout) {
  const OrchardParams p = small();
  const OrchardScene s = makeOrchard(p);
  ASSERT_EQ(s.trees.size(), 15u);
  for (size_t i = 0; i < s.trees.size(); ++i) {
    const TreeTruth& t = s.trees[i];
    EXPECT_EQ(t.furrow, static_cast<int>(i) / 5 + 1);
    EXPECT_EQ(t.tree, static_cast<int>(i) % 5 + 1);
    EXPECT_GE(t.crownDiameterM, 2.0);
    EXPECT_LE(t.crownDiameterM, 4.0);
    EXPECT_NEAR(t.heightM, 2.5, 0.3 + 1e-12);
    if (t.tree > 1) {
      const TreeTruth& prev = s.trees[i - 1];
      EXPECT_NEAR(t.centre.x() - prev.centre.x(), 5.0, 2 * p.positionJitterM + 1e-9);
    }
    if (t.furrow > 1) EXPECT_NEAR(t.centre.y() - s.trees[i - 5].centre.y(), 8.0, 2 * p.positionJitterM + 1e-9);
  }
  EXPECT_DOUBLE_EQ(s.groundZ, p.common.origin.z());
}

TEST(SynthOrchard, CanopyPointsReachTheTreeTopAndStayInsideTheCrown) {
  OrchardParams p = small();
  p.common.noiseM = 0;
  const OrchardScene s = makeOrchard(p);
  for (const TreeTruth& t : s.trees) {
    const double r = t.crownDiameterM / 2;
    double top = -1e9;
    size_t n = 0;
    for (size_t i = 0; i < s.map.size(); ++i) {
      if (s.isGround[i]) continue;
      const Eigen::Vector3d q = s.map.toOriginal(s.map.points[i]);
      const double d = (q.head<2>() - t.centre).norm();
      if (d > r + 0.5) continue;
      EXPECT_LE(d, r + 1e-3);
      top = std::max(top, q.z() - s.groundZ);
      ++n;
    }
    EXPECT_GT(n, 1000u);
    EXPECT_LE(top, t.heightM + 1e-3);
    EXPECT_GT(top, t.heightM - 0.05) << "tree " << t.furrow << "/" << t.tree;
  }
}

TEST(SynthOrchard, GroundIsFlatAtGroundZWithinTheNoise) {
  const OrchardParams p = small();
  const OrchardScene s = makeOrchard(p);
  double sum = 0, sum2 = 0;
  size_t n = 0;
  for (size_t i = 0; i < s.map.size(); ++i)
    if (s.isGround[i]) {
      const double r = s.map.toOriginal(s.map.points[i]).z() - s.groundZ;
      sum += r, sum2 += r * r, ++n;
    }
  ASSERT_GT(n, 20'000u);
  EXPECT_LT(std::abs(sum / n), 0.001);
  EXPECT_NEAR(std::sqrt(sum2 / n), p.common.noiseM, 0.002);
}

TEST(SynthOrchard, BadParametersAreUsageErrors) {
  OrchardParams p = small();
  p.furrows = 0;
  EXPECT_THROW(makeOrchard(p), Error);
  p = small();
  p.maxCrownRadiusM = 0.5;
  EXPECT_THROW(makeOrchard(p), Error);
}
