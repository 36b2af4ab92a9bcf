// pasture: the sward grows with the week, sits on a tilted plane inside a mowed band (seed 000, 4.3).
#include <gtest/gtest.h>

#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/synth.h"

using namespace cc;

namespace {
PastureParams small(int week, uint64_t seed = 5) {
  PastureParams p;
  p.common.seed = seed;
  p.common.points = 50'000;
  p.week = week;
  return p;
}
bool inside(const std::array<Eigen::Vector2d, 4>& r, const Eigen::Vector2d& q) {
  return q.x() > r[0].x() && q.x() < r[1].x() && q.y() > r[0].y() && q.y() < r[2].y();
}
}  // namespace

TEST(SynthPasture, Reproducible) {
  EXPECT_TRUE(makePasture(small(2, 1)).map.points == makePasture(small(2, 1)).map.points);
  EXPECT_FALSE(makePasture(small(2, 1)).map.points == makePasture(small(2, 2)).map.points);
}

TEST(SynthPasture, RegionIsThe30FootSquareInsideTheBand) {
  PastureParams p = small(1);
  p.common.noiseM = 0;  // horizontal noise would carry points across the sward's edge
  const PastureScene s = makePasture(p);
  EXPECT_NEAR((s.region[1] - s.region[0]).norm(), 9.144, 1e-9);
  EXPECT_NEAR((s.region[3] - s.region[0]).norm(), 9.144, 1e-9);
  EXPECT_NEAR(s.region[0].x() - p.common.origin.x(), 1.5, 1e-9);
  const Eigen::Vector2d e1 = s.region[1] - s.region[0], e2 = s.region[2] - s.region[1];
  EXPECT_GT(e1.x() * e2.y() - e1.y() * e2.x(), 0);  // counter-clockwise
  for (size_t i = 0; i < s.map.size(); i += 7)
    EXPECT_EQ(s.isGround[i] == 1, !inside(s.region, s.map.toOriginal(s.map.points[i]).head<2>()));
}

TEST(SynthPasture, MeanHeightGrowsWeekByWeek) {
  double last = 0;
  for (int week = 1; week <= 4; ++week) {
    const PastureScene s = makePasture(small(week));
    const double nominal = 0.05 + 0.04 * (week - 1);
    EXPECT_NEAR(s.meanHeightM, nominal, 0.05 * nominal) << "week " << week;
    EXPECT_GT(s.meanHeightM, last);
    // Seed 000's turf: p99 is ~3.9 x the median, ~3.3 x the mean.
    EXPECT_NEAR(s.p99HeightM / s.meanHeightM, 3.3, 0.5);
    last = s.meanHeightM;
  }
}

TEST(SynthPasture, TiltedSoilPlaneCarriesTheBandAndTheSward) {
  const PastureParams p = small(3);
  const PastureScene s = makePasture(p);
  const Eigen::Vector3d n = s.groundPlane.head<3>();
  EXPECT_NEAR(std::acos(n.z()) * 180 / M_PI, p.tiltDeg, 1e-9);
  double band = 0, sward = 0;
  size_t nb = 0, ns = 0;
  for (size_t i = 0; i < s.map.size(); ++i) {
    const double h = n.dot(s.map.points[i].cast<double>()) + s.groundPlane[3];
    if (s.isGround[i])
      band += h, ++nb;
    else
      sward += h, ++ns;
  }
  // The mowed grass stands 0-2 cm, so the band's points average 1 cm above the soil.
  EXPECT_NEAR(band / nb, 0.5 * p.mowedHeightM, 0.002);
  EXPECT_NEAR(sward / ns, s.meanHeightM, 0.002);
  EXPECT_NEAR(static_cast<double>(ns) / s.map.size(), 9.144 * 9.144 / (12.144 * 12.144), 0.01);
}

TEST(SynthPasture, BadWeekIsAUsageError) { EXPECT_THROW(makePasture(small(0)), Error); }
