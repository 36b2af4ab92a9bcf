// lettuce-pots: pot layout, heights above the rim and crown widths match the parameters (seed 001).
#include <gtest/gtest.h>

#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/synth.h"

using namespace cc;

namespace {
LettucePotsParams small(uint64_t seed = 8) {
  LettucePotsParams p;
  p.common.seed = seed;
  p.common.points = 40'000;
  return p;
}
}  // namespace

TEST(SynthLettuce, Reproducible) {
  const auto a = makeLettucePots(small(1)), b = makeLettucePots(small(1)), c = makeLettucePots(small(2));
  EXPECT_TRUE(a.map.points == b.map.points);
  EXPECT_FALSE(a.map.points == c.map.points);
}

TEST(SynthLettuce, PotsInStripsWithHeightsAndWidthsInRange) {
  const LettucePotsParams p = small();
  const LettucePotsScene s = makeLettucePots(p);
  ASSERT_EQ(s.plants.size(), 18u);
  EXPECT_DOUBLE_EQ(s.potHeightM, 0.12);
  EXPECT_DOUBLE_EQ(s.floorZ, p.common.origin.z());
  int touching = 0;
  for (size_t i = 0; i < s.plants.size(); ++i) {
    const LettuceTruth& t = s.plants[i];
    EXPECT_EQ(t.id, static_cast<int>(i) + 1);
    // The dome's apex is minHeight..maxHeight above the rim; sampling stops a hair below it.
    EXPECT_GT(t.heightM, p.minPlantHeightM - 0.005);
    EXPECT_LE(t.heightM, p.maxPlantHeightM + 1e-9);
    EXPECT_GT(t.crownWidthM, p.minCrownWidthM * 0.9);
    EXPECT_LE(t.crownWidthM, p.maxCrownWidthM + 1e-9);
    if (i % 6 != 0) {
      const LettuceTruth& prev = s.plants[i - 1];
      EXPECT_NEAR(t.centre.x() - prev.centre.x(), 0.30, 0.03);
      EXPECT_NEAR(t.centre.y() - prev.centre.y(), 0.0, 0.03);
      touching += 0.5 * (t.crownWidthM + prev.crownWidthM) > (t.centre - prev.centre).norm();
    } else if (i >= 6) {
      EXPECT_NEAR(t.centre.y() - s.plants[i - 6].centre.y(), 0.60, 0.03);
    }
  }
  EXPECT_GT(touching, 0) << "some neighbours must touch (seed 001 splits them with k-means)";
}

TEST(SynthLettuce, MapPointsAgreeWithTheTruthAndTheFloor) {
  LettucePotsParams p = small();
  p.common.noiseM = 0;
  const LettucePotsScene s = makeLettucePots(p);
  std::vector<double> top(s.plants.size(), -1e9);
  for (size_t i = 0; i < s.map.size(); ++i) {
    const Eigen::Vector3d q = s.map.toOriginal(s.map.points[i]);
    if (s.isGround[i]) {
      EXPECT_NEAR(q.z(), s.floorZ, 1e-4);
      continue;
    }
    size_t best = 0;
    for (size_t k = 1; k < s.plants.size(); ++k)
      if ((q.head<2>() - s.plants[k].centre).norm() < (q.head<2>() - s.plants[best].centre).norm()) best = k;
    EXPECT_LT((q.head<2>() - s.plants[best].centre).norm(), 0.5 * p.maxCrownWidthM + 1e-3);
    EXPECT_GE(q.z(), s.floorZ - 1e-4);
    top[best] = std::max(top[best], q.z());
  }
  for (size_t k = 0; k < s.plants.size(); ++k)
    EXPECT_NEAR(top[k] - s.floorZ - s.potHeightM, s.plants[k].heightM, 1e-3) << "plant " << k + 1;
}

TEST(SynthLettuce, BadParametersAreUsageErrors) {
  LettucePotsParams p = small();
  p.potSpacingM = 0.1;
  EXPECT_THROW(makeLettucePots(p), Error);
  p = small();
  p.potHeightM = -1;
  EXPECT_THROW(makeLettucePots(p), Error);
}
