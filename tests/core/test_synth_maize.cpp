// maize-rows: 41 plants per row with Gaussian spacing, heights in range, sparse scan-line points (seed 004).
#include <gtest/gtest.h>

#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/synth.h"

using namespace cc;

namespace {
MaizeRowsParams small(uint64_t seed = 6) {
  MaizeRowsParams p;
  p.common.seed = seed;
  return p;
}
}  // namespace

TEST(SynthMaize, Reproducible) {
  EXPECT_TRUE(makeMaizeRows(small(1)).map.points == makeMaizeRows(small(1)).map.points);
  EXPECT_FALSE(makeMaizeRows(small(1)).map.points == makeMaizeRows(small(2)).map.points);
}

TEST(SynthMaize, FortyOnePlantsPerRowAtGaussianSpacing) {
  const MaizeRowsParams p = small();
  const MaizeRowsScene s = makeMaizeRows(p);
  ASSERT_EQ(s.plants.size(), 82u);
  double sum = 0, sum2 = 0;
  int gaps = 0;
  for (size_t i = 0; i < s.plants.size(); ++i) {
    EXPECT_EQ(s.plantRow[i], static_cast<int>(i) / 41 + 1);
    EXPECT_GE(s.heightsM[i], 0.12);
    EXPECT_LE(s.heightsM[i], 0.23);
    if (i % 41 == 0) continue;
    const double d = s.plants[i].x() - s.plants[i - 1].x();
    sum += d, sum2 += d * d, ++gaps;
    EXPECT_NEAR(s.plants[i].y(), s.plants[i - 1].y(), 0.05);
  }
  const double mean = sum / gaps, sd = std::sqrt(sum2 / gaps - mean * mean);
  EXPECT_NEAR(mean, 0.15, 0.005);
  EXPECT_NEAR(sd, 0.015, 0.005);
  EXPECT_NEAR(s.plants[41].y() - s.plants[0].y(), 0.75, 0.05);
}

TEST(SynthMaize, EveryPlantIsSeenButSparselyAndStaysBelowItsTop) {
  MaizeRowsParams p = small();
  p.common.noiseM = 0;
  const MaizeRowsScene s = makeMaizeRows(p);
  std::vector<int> hits(s.plants.size(), 0);
  for (size_t i = 0; i < s.map.size(); ++i) {
    if (s.isGround[i]) continue;
    const Eigen::Vector3d q = s.map.toOriginal(s.map.points[i]);
    size_t best = 0;
    double bestD = 1e9;
    for (size_t k = 0; k < s.plants.size(); ++k) {
      const double d = (q.head<2>() - s.plants[k].head<2>()).norm();
      if (d < bestD) bestD = d, best = k;
    }
    // Leaves are at most 0.9 x 0.23 m long.
    EXPECT_LT(bestD, 0.21);
    if (bestD < 0.02) {
      EXPECT_LE(q.z() - s.plants[best].z(), s.heightsM[best] + 1e-3);
      ++hits[best];
    }
  }
  for (size_t k = 0; k < s.plants.size(); ++k) EXPECT_GE(hits[k], 5) << "plant " << k + 1 << " barely seen";
  const size_t plantPoints = std::count(s.isGround.begin(), s.isGround.end(), 0);
  EXPECT_LT(plantPoints / s.plants.size(), 400u);
}

TEST(SynthMaize, GroundIsUnevenButClose) {
  MaizeRowsParams p = small();
  p.common.noiseM = 0;
  const MaizeRowsScene s = makeMaizeRows(p);
  double lo = 1e9, hi = -1e9;
  for (size_t i = 0; i < s.map.size(); ++i)
    if (s.isGround[i]) {
      const double z = s.map.toOriginal(s.map.points[i]).z() - p.common.origin.z();
      lo = std::min(lo, z), hi = std::max(hi, z);
    }
  // Bumps of +-1.2 cm on a 0.3 % slope along ~6.6 m of row.
  EXPECT_GT(hi - lo, 0.02);
  EXPECT_LT(hi - lo, 2 * p.groundRoughnessM + 0.003 * 7.0 + 1e-3);
}

TEST(SynthMaize, BadParametersAreUsageErrors) {
  MaizeRowsParams p = small();
  p.plantsPerRow = 0;
  EXPECT_THROW(makeMaizeRows(p), Error);
}
