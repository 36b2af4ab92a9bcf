// wheat-plots: the scene matches its parameters (seed 000's trial geometry) and is reproducible from its seed.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "cropcloud/error.h"
#include "cropcloud/synth.h"

using namespace cc;

namespace {

WheatPlotsParams small(uint64_t seed = 3) {
  WheatPlotsParams p;
  p.common.seed = seed;
  p.common.points = 60'000;
  return p;
}

double signedArea(const std::array<Eigen::Vector2d, 4>& c) {
  double a = 0;
  // Relative to the first corner: UTM-sized products would eat the digits.
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d p = c[i] - c[0], q = c[(i + 1) % 4] - c[0];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

bool insideRect(const std::array<Eigen::Vector2d, 4>& c, const Eigen::Vector2d& q, double pad) {
  const Eigen::Vector2d u = (c[1] - c[0]).normalized(), v = (c[3] - c[0]).normalized();
  const double lu = (c[1] - c[0]).norm(), lv = (c[3] - c[0]).norm();
  const double a = (q - c[0]).dot(u), b = (q - c[0]).dot(v);
  return a > -pad && a < lu + pad && b > -pad && b < lv + pad;
}

}  // namespace

TEST(SynthWheat, SameSeedSamePointsOtherSeedOtherPoints) {
  const WheatPlotsScene a = makeWheatPlots(small(5)), b = makeWheatPlots(small(5)), c = makeWheatPlots(small(6));
  ASSERT_EQ(a.map.size(), b.map.size());
  EXPECT_EQ(a.map.offset, b.map.offset);
  EXPECT_TRUE(a.map.points == b.map.points);
  EXPECT_EQ(a.isGround, b.isGround);
  EXPECT_EQ(a.plots[17].p99HeightM, b.plots[17].p99HeightM);
  EXPECT_FALSE(a.map.points == c.map.points);
  EXPECT_NE(a.plots[17].heightM, c.plots[17].heightM);
}

TEST(SynthWheat, PlotGridMatchesParameters) {
  WheatPlotsParams p = small();
  p.angleDeg = 7.5;
  const WheatPlotsScene s = makeWheatPlots(p);
  ASSERT_EQ(s.plots.size(), 112u);
  EXPECT_EQ(s.plots.front().id, "R01C01");
  EXPECT_EQ(s.plots[1].id, "R01C02");
  EXPECT_EQ(s.plots[8].id, "R02C01");
  EXPECT_EQ(s.plots.back().id, "R14C08");
  EXPECT_DOUBLE_EQ(s.angleDeg, 7.5);
  EXPECT_NEAR(s.colPitchM, 4.8, 1e-12);
  EXPECT_NEAR(s.rowPitchM, 1.9, 1e-12);
  for (const PlotTruth& t : s.plots) {
    EXPECT_NEAR((t.corners[1] - t.corners[0]).norm(), 4.0, 1e-6) << t.id;
    EXPECT_NEAR((t.corners[3] - t.corners[0]).norm(), 1.5, 1e-6) << t.id;
    const Eigen::Vector2d e = t.corners[1] - t.corners[0];
    EXPECT_NEAR(std::atan2(e.y(), e.x()) * 180 / M_PI, 7.5, 1e-6) << t.id;
    EXPECT_NEAR(signedArea(t.corners), 6.0, 1e-6) << t.id;  // counter-clockwise
    EXPECT_LT((0.25 * (t.corners[0] + t.corners[1] + t.corners[2] + t.corners[3]) - t.centre).norm(), 1e-6);
    EXPECT_GE(t.heightM, 0.5);
    EXPECT_LE(t.heightM, 1.1);
  }
  // Neighbours along a row are one column pitch apart along the plot axis; rows one row pitch across.
  const Eigen::Vector2d along(std::cos(7.5 * M_PI / 180), std::sin(7.5 * M_PI / 180)), across(-along.y(), along.x());
  EXPECT_NEAR((s.plots[1].centre - s.plots[0].centre).dot(along), 4.8, 1e-6);
  EXPECT_NEAR((s.plots[8].centre - s.plots[0].centre).dot(across), 1.9, 1e-6);
}

TEST(SynthWheat, HeightsVaryPerPlotAndP99SitsNearTheCanopyTop) {
  const WheatPlotsScene s = makeWheatPlots(small());
  double lo = 10, hi = 0;
  for (const PlotTruth& t : s.plots) {
    lo = std::min(lo, t.heightM);
    hi = std::max(hi, t.heightM);
    // The ears scatter 2 cm around the top, so the 99th percentile lies a little above or below it.
    EXPECT_GT(t.p99HeightM, t.heightM - 0.03) << t.id;
    EXPECT_LT(t.p99HeightM, t.heightM + 0.06) << t.id;
    EXPECT_GT(t.canopyPoints, 300u);
  }
  EXPECT_LT(lo, 0.6);
  EXPECT_GT(hi, 1.0);
}

TEST(SynthWheat, GroundPointsLieOnTheGroundPlaneWithinTheNoise) {
  WheatPlotsParams p = small();
  p.common.origin = {500000.123, 5000000.456, 100.789};
  const WheatPlotsScene s = makeWheatPlots(p);
  const Eigen::Vector3d n = s.groundPlane.head<3>();
  EXPECT_NEAR(n.norm(), 1.0, 1e-12);
  EXPECT_GT(n.z(), 0.99);
  double sum = 0, sum2 = 0, sumOrig = 0;
  size_t count = 0;
  for (size_t i = 0; i < s.map.size(); ++i) {
    if (!s.isGround[i]) continue;
    const double r = n.dot(s.map.points[i].cast<double>()) + s.groundPlane[3];
    sum += r;
    sum2 += r * r;
    // The same ground in the original frame, from the parameters: z = origin.z + slopes . (xy - origin.xy).
    const Eigen::Vector3d q = s.map.toOriginal(s.map.points[i]);
    sumOrig += q.z() - (p.common.origin.z() + p.slopeX * (q.x() - p.common.origin.x()) +
                        p.slopeY * (q.y() - p.common.origin.y()));
    ++count;
  }
  ASSERT_GT(count, 1000u);
  EXPECT_NEAR(static_cast<double>(count) / s.map.size(), p.groundFraction, 0.002);
  EXPECT_LT(std::abs(sum / count), 0.002);
  EXPECT_NEAR(std::sqrt(sum2 / count), p.common.noiseM, 0.003);
  // Mean residual in the original frame: its standard error is 0.03 / sqrt(9000) = 0.3 mm, so 1.5 mm catches
  // any loss of millimetres between local floats and the UTM-sized offset.
  EXPECT_LT(std::abs(sumOrig / count), 0.0015);
  EXPECT_EQ(s.map.classification[0] == 2, s.isGround[0] == 1);
}

TEST(SynthWheat, CanopyPointsFallInsideTheirPlotsAndBoundsStartNearTheOrigin) {
  const WheatPlotsParams p = small();
  const WheatPlotsScene s = makeWheatPlots(p);
  EXPECT_EQ(s.map.format, "synth");
  size_t outside = 0, canopy = 0;
  for (size_t i = 0; i < s.map.size(); ++i) {
    if (s.isGround[i]) continue;
    ++canopy;
    const Eigen::Vector2d q = s.map.toOriginal(s.map.points[i]).head<2>();
    // Plot index from the grid parameters, independently of the truth ordering.
    bool in = false;
    for (const PlotTruth& t : s.plots)
      if (insideRect(t.corners, q, 0.05)) {
        in = true;
        break;
      }
    outside += !in;
  }
  EXPECT_LT(static_cast<double>(outside) / canopy, 0.002);
  const Bounds b = originalBounds(s.map);
  // The trial (8 x 4.8 - 0.8 by 14 x 1.9 - 0.4, plus 1 m margins: 39.6 x 28.2) rotated by 4 degrees about the origin.
  EXPECT_NEAR(b.min.x(), p.common.origin.x() - 28.2 * std::sin(4 * M_PI / 180), 0.5);
  EXPECT_NEAR(b.min.y(), p.common.origin.y(), 0.5);
  EXPECT_NEAR(b.max.x() - b.min.x(), 39.6 * std::cos(4 * M_PI / 180) + 28.2 * std::sin(4 * M_PI / 180), 0.8);
  EXPECT_EQ(s.map.offset, (Eigen::Vector3d(std::floor(b.min.x()), std::floor(b.min.y()), std::floor(b.min.z()))));
}

TEST(SynthWheat, PointCountFollowsTheParameter) {
  WheatPlotsParams p = small();
  p.common.points = 123'456;
  EXPECT_EQ(makeWheatPlots(p).map.size(), 123'456u);
  p.rows = 3;
  p.cols = 5;
  p.common.points = 10'000;
  EXPECT_EQ(makeWheatPlots(p).plots.size(), 15u);
}

TEST(SynthWheat, NoiseWidensTheCanopyTopAboveTheNoiselessPercentile) {
  const WheatPlotsScene s = makeWheatPlots(small());
  double bias = 0;
  for (const PlotTruth& t : s.plots) bias += t.p99PointsHeightM - t.p99HeightM;
  bias /= s.plots.size();
  std::cout << "[ info ] mean p99 of noisy canopy points minus noiseless p99: " << bias << " m\n";
  EXPECT_GT(bias, 0.0);
  EXPECT_LT(bias, 0.06);
}

TEST(SynthWheat, BadParametersAreUsageErrors) {
  WheatPlotsParams p = small();
  p.rows = 0;
  EXPECT_THROW(makeWheatPlots(p), Error);
  p = small();
  p.groundFraction = 1.0;
  EXPECT_THROW(makeWheatPlots(p), Error);
  p = small();
  p.angleDeg = std::nan("");
  EXPECT_THROW(makeWheatPlots(p), Error);
  p = small();
  p.maxHeightM = 0.3;
  EXPECT_THROW(makeWheatPlots(p), Error);
  p = small();
  p.common.origin.x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(makeWheatPlots(p), Error);
}
