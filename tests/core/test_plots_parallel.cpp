// measurePlots on a rotated, nudged grid with a disabled and two overlapping boxes: box counts against a test of
// every point against every box written here in the original frame, and the whole table for 1, 2 and 3 threads.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cropcloud/ground.h"
#include "cropcloud/plots.h"

namespace cc {
namespace {

struct Scene {
  Map map;
  PlotGrid grid;
  GroundModel ground;
};

Scene scene() {
  Scene s;
  PlotGrid& g = s.grid;
  g.origin = {500010, 5000020};
  g.angleRad = 0.35;
  g.plotLengthM = 3, g.plotWidthM = 1.2, g.colPitchM = 3.8, g.rowPitchM = 1.7;
  g.rows = 5, g.cols = 6;
  g.enabled.assign(30, 1);
  g.enabled[7] = 0;
  g.nudges.assign(30, Eigen::Vector2d::Zero());
  g.nudges[12] = {0.9, 0.3};  // reaches into its neighbour
  g.nudges[20] = {-0.2, 0.1};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(0, 1);
  const Eigen::Vector2d u(std::cos(g.angleRad), std::sin(g.angleRad)), v(-u.y(), u.x());
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 150000; ++i) {
    const double a = -2 + 28 * U(rng), b = -2 + 12 * U(rng);
    const Eigen::Vector2d xy = g.origin + a * u + b * v;
    const double h = U(rng) < 0.6 ? 0.01 * (U(rng) - 0.5) : 0.9 * U(rng);
    pts.push_back({xy.x(), xy.y(), 80 + h});
  }
  s.map = mapFromOriginal(pts);
  s.ground = planeModel({0, 0, 1}, -(80 - s.map.offset.z()), "level");
  return s;
}

TEST(PlotsParallel, BoxCountsMatchEveryPointAgainstEveryBox) {
  const Scene s = scene();
  PlotMeasureParams p;
  p.groundMode = PlotGroundMode::FieldModel;
  const PlotTable t = measurePlots(s.map, s.grid, s.ground, p);
  ASSERT_EQ(t.plots.size(), 29u);
  const double c = std::cos(s.grid.angleRad), sn = std::sin(s.grid.angleRad);
  for (const PlotMeasurement& m : t.plots) {
    // corners[0] is the box's (u=0, v=0) corner; project every point on the box axes.
    const Eigen::Vector2d o = m.cell.corners[0];
    size_t n = 0;
    for (const auto& q : s.map.points) {
      const double x = q.x() + s.map.offset.x() - o.x(), y = q.y() + s.map.offset.y() - o.y();
      const double a = c * x + sn * y, b = -sn * x + c * y;
      n += a >= 0 && a <= s.grid.plotLengthM && b >= 0 && b <= s.grid.plotWidthM;
    }
    EXPECT_EQ(m.nPoints, n) << m.cell.id;
    EXPECT_GT(n, 1300u) << m.cell.id;
  }
}

TEST(PlotsParallel, SameTableForAnyThreadCount) {
  const Scene s = scene();
  PlotMeasureParams p;
  p.threads = 1;
  const PlotTable one = measurePlots(s.map, s.grid, s.ground, p);
  for (unsigned threads : {2u, 3u}) {
    p.threads = threads;
    const PlotTable t = measurePlots(s.map, s.grid, s.ground, p);
    ASSERT_EQ(t.plots.size(), one.plots.size());
    for (size_t i = 0; i < t.plots.size(); ++i) {
      const PlotMeasurement &a = t.plots[i], &b = one.plots[i];
      EXPECT_EQ(a.cell.id, b.cell.id);
      EXPECT_EQ(a.nPoints, b.nPoints);
      EXPECT_EQ(a.nHeightPoints, b.nHeightPoints);
      EXPECT_EQ(a.nCanopyPoints, b.nCanopyPoints);
      EXPECT_EQ(a.groundZ, b.groundZ);
      EXPECT_EQ(a.groundResidualM, b.groundResidualM);
      EXPECT_GT(a.groundResidualM, 0.0);
      EXPECT_EQ(a.hMax, b.hMax);
      EXPECT_EQ(a.hMean, b.hMean);
      EXPECT_EQ(a.hPercentiles, b.hPercentiles);
      EXPECT_EQ(a.overlapping, b.overlapping);
    }
  }
}

// A grid field ground (level, z = 80) and a box with no point near the ground: its plot plane cannot be fitted, so
// the field heights of all its points are needed after all. By hand: heights 0.1 .. 1.0 m, mean 0.55 m.
TEST(PlotsParallel, PlotWithoutGroundFallsBackToTheFieldGrid) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 1; i <= 10; ++i) pts.push_back({1000.2 + 0.15 * i, 2000.5, 80.0 + 0.1 * i});
  for (int i = 0; i < 20; ++i) pts.push_back({1003.1 + 0.09 * i, 2000.3 + 0.02 * i, 80.0 + (i % 2 ? 0.5 : 0.001)});
  const Map map = mapFromOriginal(pts);
  GroundModel g;
  g.kind = GroundModel::Kind::Grid;
  g.method = "test grid";
  g.x0 = 999 - map.offset.x(), g.y0 = 1999 - map.offset.y(), g.cellM = 0.5, g.nx = 14, g.ny = 6;
  g.gridZ.assign(size_t(g.nx) * g.ny, float(80.0 - map.offset.z()));
  PlotGrid grid;
  grid.origin = {1000, 2000};
  grid.plotLengthM = 2, grid.plotWidthM = 1, grid.colPitchM = 3, grid.rowPitchM = 2;
  grid.rows = 1, grid.cols = 2;
  const PlotTable t = measurePlots(map, grid, g);
  ASSERT_EQ(t.plots.size(), 2u);
  const PlotMeasurement& a = t.plots[0].cell.col == 1 ? t.plots[0] : t.plots[1];
  EXPECT_EQ(a.nPoints, 10u);
  EXPECT_EQ(a.nHeightPoints, 10u);
  EXPECT_NEAR(a.hMax, 1.0, 1e-4);
  EXPECT_NEAR(a.hMean, 0.55, 1e-4);
  EXPECT_NEAR(a.groundZ, 80.0, 1e-4);
  const PlotMeasurement& b = t.plots[0].cell.col == 1 ? t.plots[1] : t.plots[0];
  EXPECT_EQ(b.nPoints, 20u);
  EXPECT_EQ(b.nHeightPoints, 10u);  // the 0.5 m points; the 1 mm ones seed the plot plane
  EXPECT_NEAR(b.hMax, 0.499, 2e-3);
}

}  // namespace
}  // namespace cc
