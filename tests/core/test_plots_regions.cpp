// Polygons measured as the plots of a grid (issue 14 item 8): measureRegions on hand-made polygons (an L-shaped
// plot and a triangle next to it, every expected number computed here), the grid's own boxes written as GeoJSON
// polygons and measured again (the same numbers, to the last bit, and the p99 bar against the generator's truth),
// and plots off the map or larger than it.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "cropcloud/error.h"
#include "cropcloud/geo.h"
#include "cropcloud/ground.h"
#include "cropcloud/heights.h"
#include "cropcloud/plots.h"
#include "cropcloud/synth.h"
#include "test_util.h"

namespace cc {
namespace {

constexpr double kX0 = 600000, kY0 = 4000000, kZ0 = 50, kSlope = 0.01;  // true ground z = kZ0 + kSlope (x - kX0)

Region polygon(const std::string& id, std::vector<Eigen::Vector2d> ring) {
  Region r;
  r.id = id;
  for (auto& p : ring) p += Eigen::Vector2d(kX0, kY0);
  r.polygons.push_back({ring, {}});
  return r;
}

// A: the L (0,0)-(2,0)-(2,1)-(1,1)-(1,2)-(0,2), area 3, centroid (5/6, 5/6). B: a triangle 0.3 m east of it, inside
// A's 0.5 m ring. Soil every 0.1 m over [-0.5, 4]x[-0.5, 2.5] on the tilted true ground; ten plant points in A at
// 0.1 ... 1.0 m above it, one at 1.2 m on A's edge x = 2; B's points stand 2 cm above the soil (in the ground band:
// taken for A's ground they would lift its plane).
struct HandScene {
  Map map;
  std::vector<Region> regions;
};

HandScene handScene() {
  HandScene s;
  s.regions = {polygon("A", {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}),
               polygon("B", {{2.3, 0}, {3.5, 0}, {2.3, 1.2}})};
  // Closed, as the polygons are (the lattice's doubles land within 1e-9 of B's edges).
  auto inB = [](double x, double y) { return x >= 2.3 - 1e-9 && y >= -1e-9 && x + y <= 3.5 + 1e-9; };
  std::vector<Eigen::Vector3d> pts;
  auto soil = [](double x) { return kZ0 + kSlope * x; };
  for (int i = 0; i <= 45; ++i)
    for (int j = 0; j <= 30; ++j) {
      const double x = -0.5 + 0.1 * i, y = -0.5 + 0.1 * j;
      pts.push_back({kX0 + x, kY0 + y, soil(x) + (inB(x, y) ? 0.02 : 0.0)});
    }
  for (int k = 1; k <= 10; ++k) {
    const double x = 0.15 + 0.07 * k, y = 0.45;
    pts.push_back({kX0 + x, kY0 + y, soil(x) + 0.1 * k});
  }
  pts.push_back({kX0 + 2, kY0 + 0.55, soil(2) + 1.2});
  s.map = mapFromOriginal(pts);
  return s;
}

// A field model 3 cm above the soil and level: the plot plane must not depend on it beyond the band.
GroundModel offField(const Map& m) { return planeModel({0, 0, 1}, -(kZ0 + 0.03 - m.offset.z()), "level+3cm"); }

TEST(PlotsRegions, PolygonOverTheGroundBetweenThePolygonsByHand) {
  const HandScene s = handScene();
  PlotMeasureParams p;
  p.canopyThresholdM = 0.35;
  const RegionHeights r = measureRegions(s.map, s.regions, offField(s.map), p);
  ASSERT_EQ(r.regions.size(), 2u);
  const RegionMeasurement& a = r.regions[0];
  // The ring plane is the true ground exactly; heights are distances to it (tilt 0.01: / sqrt(1 + 0.01^2)).
  const double norm = std::sqrt(1 + kSlope * kSlope);
  EXPECT_NEAR(a.groundZ, kZ0 + kSlope * 5.0 / 6.0, 1e-5);
  EXPECT_NEAR(a.groundResidualM, 0.0, 1e-5);
  EXPECT_NEAR(a.hMax, 1.2 / norm, 1e-5) << "the point on the edge belongs to the polygon";
  EXPECT_EQ(a.nHeightPoints, 11u);
  // 0.1 ... 1.0 and 1.2: mean 6.7 / 11, median 0.6 (the 6th of 11), p90 (rank 9) 1.0.
  EXPECT_NEAR(a.hMean, 6.7 / 11 / norm, 1e-5);
  EXPECT_NEAR(a.hPercentiles[0], 0.6 / norm, 1e-5);
  EXPECT_NEAR(a.hPercentiles[2], 1.0 / norm, 1e-5);
  EXPECT_EQ(a.nCanopyPoints, 8u);  // 0.4 ... 1.0 and 1.2 above 0.35
  // The soil inside A (3 m^2 of a 0.1 m lattice, edges included) and the 11 plant points.
  size_t soilInA = 0;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) soilInA += (i <= 20 && j <= 10) || (i <= 10 && j <= 20);
  EXPECT_EQ(a.nPoints, soilInA + 11);
  // B stands 2 cm above its ring's soil.
  EXPECT_NEAR(r.regions[1].groundZ, kZ0 + kSlope * (2.3 + 3.5 + 2.3) / 3, 1e-5);

  // The field model itself: 3 cm too high, level.
  p.groundMode = PlotGroundMode::FieldModel;
  const RegionHeights f = measureRegions(s.map, s.regions, offField(s.map), p);
  EXPECT_NEAR(f.regions[0].groundZ, kZ0 + 0.03, 1e-5);
  EXPECT_NEAR(f.regions[0].hMax, 1.2 + kSlope * 2 - 0.03, 1e-5);
}

TEST(PlotsRegions, WithoutTheRingThePolygonsOwnLowPointsLiftThePlane) {
  const HandScene s = handScene();
  PlotMeasureParams p;
  p.groundRingM = 0;
  const RegionHeights r = measureRegions(s.map, s.regions, offField(s.map), p);
  // A's band (within 8 cm of the field model, 3 cm above the soil) holds its soil and the 0.1 m plant point.
  EXPECT_GT(r.regions[0].groundZ, kZ0 + kSlope * 5.0 / 6.0 + 1e-4);
  EXPECT_NEAR(r.regions[1].groundZ, kZ0 + kSlope * (2.3 + 3.5 + 2.3) / 3 + 0.02, 1e-5) << "B on its own points";
}

// A sparse map's plot (issue 14 sweep: a plot of 4.2 x 1.7 m at 300 points read 16 % high): a 3 x 1.5 m box on
// the tilted soil with only 20 soil points in its ring (fewer than minRingGroundPoints: the plane's level through
// them at the field's slope), and two leaves of a neighbour 6 cm over the soil among them (in the band). The field
// model is a grid that rises 15 cm under the box's east half (the lowest leaves taken for soil): its slope across
// the box's middle is 7.5 % off, the ring's own soil is not. Canopy 0.5 m over the soil: every height 0.5 m.
TEST(PlotsRegions, ASparseRingSetsThePlaneOnItsSoilNotOnTheFieldsHumpNorStrayLeaves) {
  std::vector<Eigen::Vector3d> pts;
  auto soil = [](double x) { return kZ0 + kSlope * x; };
  for (int k = 0; k < 5; ++k) {
    const double t = k / 4.0;
    for (const Eigen::Vector2d& q : {Eigen::Vector2d(3 * t, -0.25), Eigen::Vector2d(3 * t, 1.75),
                                     Eigen::Vector2d(-0.25, 1.5 * t), Eigen::Vector2d(3.25, 1.5 * t)})
      pts.push_back({kX0 + q.x(), kY0 + q.y(), soil(q.x())});
  }
  pts.push_back({kX0 + 1.0, kY0 - 0.3, soil(1.0) + 0.06});
  pts.push_back({kX0 + 2.0, kY0 - 0.3, soil(2.0) + 0.06});
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 5; ++j) {
      const double x = 0.15 + 0.3 * i, y = 0.15 + 0.3 * j;
      pts.push_back({kX0 + x, kY0 + y, soil(x) + 0.5});
    }
  const Map m = mapFromOriginal(pts);
  GroundModel field;
  field.kind = GroundModel::Kind::Grid;
  field.method = "humped grid";
  field.cellM = 0.5, field.nx = 11, field.ny = 8;
  field.x0 = kX0 - 1 - m.offset.x(), field.y0 = kY0 - 1 - m.offset.y();
  for (int j = 0; j < field.ny; ++j)
    for (int i = 0; i < field.nx; ++i) {
      const double x = -1 + 0.5 * i, y = -1 + 0.5 * j;
      const bool hump = x >= 1.5 && x <= 2.5 && y >= 0.5 && y <= 1.0;
      field.gridZ.push_back(float(soil(x) + (hump ? 0.15 : 0.0) - m.offset.z()));
    }
  PlotMeasureParams p;
  p.canopyThresholdM = 0.2;
  const RegionHeights r = measureRegions(m, {polygon("A", {{0, 0}, {3, 0}, {3, 1.5}, {0, 1.5}})}, field, p);
  const RegionMeasurement& a = r.regions.at(0);
  const double norm = std::sqrt(1 + kSlope * kSlope);
  EXPECT_NEAR(a.groundZ, soil(1.5), 1e-4) << "the plane's level is the ring's soil, the leaves left out";
  EXPECT_NEAR(a.groundResidualM, 0.0, 1e-4);
  EXPECT_EQ(a.nHeightPoints, 50u);
  EXPECT_NEAR(a.hMax, 0.5 / norm, 1e-3);
  EXPECT_NEAR(a.hPercentiles[0], 0.5 / norm, 1e-3);
  EXPECT_NEAR(a.hPercentiles[5], 0.5 / norm, 1e-3) << "p99";
}

// The boxes of a detected grid, exported as GeoJSON polygons and read back, measure exactly as the grid.
TEST(PlotsRegions, TheGridsBoxesAsPolygonsGiveTheGridsHeights) {
  WheatPlotsParams wp;
  wp.common.seed = 77;
  wp.rows = 6, wp.cols = 7, wp.angleDeg = -28;
  wp.minHeightM = 0.3, wp.maxHeightM = 1.3;
  wp.common.points = 45000;
  const WheatPlotsScene scene = makeWheatPlots(wp);
  const GroundModel field = fitGroundByName(scene.map, allIndices(scene.map), "local");
  PlotDetectParams dp;
  dp.expectedCount = 42;
  const PlotDetection det = detectPlots(scene.map, field, dp);
  const PlotTable grid = measurePlots(scene.map, det.grid, field);
  const std::string path = test::scratchDir("plots_regions") + "/plots.geojson";
  writeTextFile(path, plotTableGeoJson(grid));
  const std::vector<Region> regions = readGeoJsonRegions(path);
  ASSERT_EQ(regions.size(), grid.plots.size());
  const RegionHeights poly = measureRegions(scene.map, regions, field);
  double mapd = 0, mapdField = 0;
  HeightStatsParams hp;
  const std::vector<HeightStats> overField = regionsHeights(scene.map, regions, field, hp);
  for (size_t i = 0; i < regions.size(); ++i) {
    const PlotMeasurement& g = grid.plots[i];
    const RegionMeasurement& r = poly.regions[i];
    ASSERT_EQ(regions[i].id, g.cell.id);
    EXPECT_EQ(r.nPoints, g.nPoints);
    EXPECT_EQ(r.nHeightPoints, g.nHeightPoints);
    EXPECT_EQ(r.nCanopyPoints, g.nCanopyPoints);
    EXPECT_EQ(r.groundZ, g.groundZ) << g.cell.id;
    EXPECT_EQ(r.hPercentiles, g.hPercentiles) << g.cell.id;
    const PlotTruth& t = scene.plots[size_t(g.cell.row - 1) * wp.cols + size_t(g.cell.col - 1)];
    ASSERT_EQ(t.id, g.cell.id);
    mapd += 100 * std::abs(r.hPercentiles[5] - t.p99PointsHeightM) / t.p99PointsHeightM / double(regions.size());
    mapdField += 100 * std::abs(overField[i].valuesM[5] - t.p99PointsHeightM) / t.p99PointsHeightM / double(regions.size());
  }
  std::cout << "[ info ] p99 MAPD of the polygons over their own ground " << mapd << " %, over the field model (all "
            << "points, the former heights --regions) " << mapdField << " %\n";
  EXPECT_LT(mapd, 3.0);
}

TEST(PlotsRegions, PlotsOffTheMapOrLargerThanItAreNotedAndNoneOnItIsRefused) {
  const HandScene s = handScene();
  const GroundModel g = offField(s.map);
  std::vector<Region> far = {polygon("far", {{5000, 0}, {5002, 0}, {5002, 1}})};
  EXPECT_EQ(test::errorKindOf([&] { measureRegions(s.map, far, g); }), ErrorKind::Processing);
  std::vector<Region> some = s.regions;
  some.push_back(far.front());
  const RegionHeights r = measureRegions(s.map, some, g);
  ASSERT_EQ(r.regions.size(), 3u);
  EXPECT_EQ(r.regions[2].nPoints, 0u);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("1 of the 3 plots lie off the map (first: far)"), std::string::npos) << r.notes[0];
  some.back() = polygon("huge", {{-100, -100}, {100, -100}, {100, 100}, {-100, 100}});
  const RegionHeights h = measureRegions(s.map, some, g);
  ASSERT_EQ(h.notes.size(), 1u);
  EXPECT_NE(h.notes[0].find("larger than the whole map (first: huge"), std::string::npos) << h.notes[0];
  // A grid laid on another map: measurePlots refuses it too.
  PlotGrid grid;
  grid.origin = {kX0 + 9000, kY0};
  grid.plotLengthM = 2, grid.plotWidthM = 1, grid.colPitchM = 3, grid.rowPitchM = 2, grid.rows = 2, grid.cols = 2;
  EXPECT_EQ(test::errorKindOf([&] { measurePlots(s.map, grid, g); }), ErrorKind::Processing);
}

}  // namespace
}  // namespace cc
