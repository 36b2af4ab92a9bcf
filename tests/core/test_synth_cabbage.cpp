// cabbage-strip: ridged soil a single plane cannot follow, soil/plant labels and plant layout (seed 003).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/synth.h"

using namespace cc;

namespace {
CabbageStripParams small(uint64_t seed = 4) {
  CabbageStripParams p;
  p.common.seed = seed;
  p.common.points = 60'000;
  return p;
}
}  // namespace

TEST(SynthCabbage, Reproducible) {
  const auto a = makeCabbageStrip(small(1)), b = makeCabbageStrip(small(1)), c = makeCabbageStrip(small(2));
  EXPECT_TRUE(a.map.points == b.map.points);
  EXPECT_EQ(a.isPlant, b.isPlant);
  EXPECT_FALSE(a.map.points == c.map.points);
}

TEST(SynthCabbage, PlantsSitOnFourRowsAtThePlantingDistance) {
  const CabbageStripParams p = small();
  const CabbageStripScene s = makeCabbageStrip(p);
  ASSERT_EQ(s.plants.size(), s.plantRow.size());
  const int perRow = 30;  // 12 m / 0.4 m
  EXPECT_GT(s.plants.size(), static_cast<size_t>(4 * perRow * 0.85));
  EXPECT_LE(s.plants.size(), static_cast<size_t>(4 * perRow));
  int touching = 0;
  for (size_t i = 0; i < s.plants.size(); ++i) {
    EXPECT_GE(s.plantRow[i], 1);
    EXPECT_LE(s.plantRow[i], 4);
    const double rowY = s.firstRowY + (s.plantRow[i] - 1) * 0.75;
    EXPECT_NEAR(s.plants[i].y(), rowY, 0.07);
    const double slot = (s.plants[i].x() - p.common.origin.x() - 0.5) / 0.4 - 0.5;
    EXPECT_NEAR(slot, std::round(slot), 0.4);
    if (i > 0 && s.plantRow[i] == s.plantRow[i - 1] &&
        (s.plants[i] - s.plants[i - 1]).norm() < s.plantRadiusM[i] + s.plantRadiusM[i - 1])
      ++touching;
  }
  EXPECT_GT(touching, 3) << "some neighbours must touch, as in the seed's figure 4";
}

TEST(SynthCabbage, LabelsAgreeWithHeightOverTheRidgedSurface) {
  CabbageStripParams p = small();
  p.common.noiseM = 0;
  const CabbageStripScene s = makeCabbageStrip(p);
  ASSERT_EQ(s.isPlant.size(), s.map.size());
  size_t plants = 0;
  for (size_t i = 0; i < s.map.size(); ++i) {
    const Eigen::Vector3d q = s.map.toOriginal(s.map.points[i]);
    const double h = q.z() - s.soilZ(q.x(), q.y());
    if (s.isPlant[i]) {
      ++plants;
      EXPECT_GT(h, 0.15 * p.minPlantHeightM - 1e-3);
      EXPECT_LT(h, p.maxPlantHeightM + p.ridgeHeightM + 1e-3);
    } else {
      EXPECT_NEAR(h, 0.0, 1e-3);
    }
    EXPECT_EQ(s.map.classification[i], s.isPlant[i] ? 1 : 2);
  }
  EXPECT_GT(plants, s.map.size() / 10);
  EXPECT_LT(plants, s.map.size() / 2);
}

TEST(SynthCabbage, OnePlaneCannotFollowTheRidges) {
  const CabbageStripParams p = small();
  const CabbageStripScene s = makeCabbageStrip(p);
  // Least-squares plane z = a x + b y + c through the soil points, from the points alone.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < s.map.size(); ++i)
    if (!s.isPlant[i]) {
      const Eigen::Vector3d q = s.map.points[i].cast<double>();
      const Eigen::Vector3d row(q.x(), q.y(), 1);
      A += row * row.transpose();
      rhs += row * q.z();
    }
  const Eigen::Vector3d abc = A.ldlt().solve(rhs);
  double ss = 0;
  size_t n = 0;
  for (size_t i = 0; i < s.map.size(); ++i)
    if (!s.isPlant[i]) {
      const Eigen::Vector3f& q = s.map.points[i];
      const double r = q.z() - (abc[0] * q.x() + abc[1] * q.y() + abc[2]);
      ss += r * r, ++n;
    }
  // A sinusoid of peak-to-peak 6 cm has RMS 6 / (2 sqrt 2) = 2.1 cm around its mean: well above the 1.2 cm noise.
  EXPECT_GT(std::sqrt(ss / n), std::hypot(p.ridgeHeightM / (2 * std::sqrt(2.0)), p.common.noiseM) * 0.9);
}

TEST(SynthCabbage, BadParametersAreUsageErrors) {
  CabbageStripParams p = small();
  p.plantingDistanceM = 0;
  EXPECT_THROW(makeCabbageStrip(p), Error);
  p = small();
  p.missingFraction = 1;
  EXPECT_THROW(makeCabbageStrip(p), Error);
}
