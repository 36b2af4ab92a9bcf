// The grid-frame helpers of plot_grid.h against hand computations on a 2 x 3 grid turned by 30 degrees (cos 30 =
// sqrt(3)/2, sin 30 = 1/2, so every corner is written out with s3 = sqrt(3)), and plotLabels against points placed
// in known boxes, a brute-force test of every point against every box, and measurePlots' own counts.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cropcloud/error.h"
#include "cropcloud/ground.h"
#include "cropcloud/map.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/plots.h"
#include "cropcloud/synth.h"

namespace cc {
namespace {

const double s3 = std::sqrt(3.0);
const Eigen::Vector2d O(500000.5, 4000000.25);

// Rows 2, cols 3, plots 4 x 1.5 m, pitches 4.5 m along u and 2 m across; u = (s3/2, 1/2), v = (-1/2, s3/2).
PlotGrid turned() {
  PlotGrid g;
  g.origin = O;
  g.angleRad = M_PI / 6;
  g.plotLengthM = 4, g.plotWidthM = 1.5, g.colPitchM = 4.5, g.rowPitchM = 2;
  g.rows = 2, g.cols = 3;
  return g;
}

// The original-frame point at grid coordinates (a, b) of turned(): O + a u + b v, written out.
Eigen::Vector2d at(double a, double b) {
  return O + Eigen::Vector2d(a * s3 / 2 - b / 2, a / 2 + b * s3 / 2);
}

void expectNear(const Eigen::Vector2d& got, const Eigen::Vector2d& want, double tol, const char* what) {
  EXPECT_NEAR(got.x(), want.x(), tol) << what;
  EXPECT_NEAR(got.y(), want.y(), tol) << what;
}

TEST(GridFrame, TurnedTwoByThreeByHand) {
  const PlotGrid g = turned();
  expectNear(gridAxisU(g), {s3 / 2, 0.5}, 1e-15, "u");
  expectNear(gridAxisV(g), {-0.5, s3 / 2}, 1e-15, "v");
  // Extent: 2 pitches + a length along u = 13 m; 1 pitch + a width across = 3.5 m.
  expectNear(gridExtent(g), {13, 3.5}, 1e-12, "extent");
  // Centre: 6.5 u + 1.75 v from the origin.
  expectNear(gridCentre(g), O + Eigen::Vector2d(3.25 * s3 - 0.875, 3.25 + 0.875 * s3), 1e-9, "centre");
  // R02C03 (row 1, col 2): from 9 u + 2 v to 13 u + 3.5 v, centre 11 u + 2.75 v.
  const PlotCell c = plotCells(g)[5];
  ASSERT_EQ(c.id, "R02C03");
  expectNear(c.corners[0], O + Eigen::Vector2d(4.5 * s3 - 1, 4.5 + s3), 1e-9, "corner 0");
  expectNear(c.corners[1], O + Eigen::Vector2d(6.5 * s3 - 1, 6.5 + s3), 1e-9, "corner 1");
  expectNear(c.corners[2], O + Eigen::Vector2d(6.5 * s3 - 1.75, 6.5 + 1.75 * s3), 1e-9, "corner 2");
  expectNear(c.corners[3], O + Eigen::Vector2d(4.5 * s3 - 1.75, 4.5 + 1.75 * s3), 1e-9, "corner 3");
  expectNear(c.centre, O + Eigen::Vector2d(5.5 * s3 - 1.375, 5.5 + 1.375 * s3), 1e-9, "cell centre");
  // Grid coordinates of 3 u + 1 v.
  expectNear(gridCoordinates(g, O + Eigen::Vector2d(1.5 * s3 - 0.5, 1.5 + 0.5 * s3)), {3, 1}, 1e-9, "coordinates");
}

TEST(GridFrame, CentredGridPutsItsCentreThereAndKeepsTheRest) {
  PlotGrid g = turned();
  g.normalise();
  g.nudges[4] = {0.2, -0.1};
  g.enabled[2] = 0;
  const Eigen::Vector2d C(500100, 4000200);
  const PlotGrid c = centredGrid(g, C);
  expectNear(c.origin, C - Eigen::Vector2d(3.25 * s3 - 0.875, 3.25 + 0.875 * s3), 1e-9, "origin");
  expectNear(gridCentre(c), C, 1e-9, "centre");
  EXPECT_EQ(c.angleRad, g.angleRad);
  EXPECT_EQ(c.nudges, g.nudges);
  EXPECT_EQ(c.enabled, g.enabled);
  EXPECT_EQ(c.plotLengthM, 4);
}

TEST(GridFrame, RotatedGridTurnsAboutTheCentreWithItsNudges) {
  PlotGrid g = turned();
  g.normalise();
  g.nudges[4] = {0.2, -0.1};
  const Eigen::Vector2d centre = gridCentre(g);
  const Eigen::Vector2d nudgedBefore = plotCells(g)[4].centre;
  const PlotGrid r = rotatedGrid(g, M_PI / 2);
  EXPECT_NEAR(r.angleRad, 2 * M_PI / 3, 1e-12);
  expectNear(gridCentre(r), centre, 1e-9, "the pivot stays");
  // A quarter turn of O - centre = -(3.25 s3 - 0.875, 3.25 + 0.875 s3): (x, y) -> (-y, x).
  expectNear(r.origin, centre + Eigen::Vector2d(3.25 + 0.875 * s3, -(3.25 * s3 - 0.875)), 1e-9, "origin");
  expectNear(r.nudges[4], {0.1, 0.2}, 1e-12, "the nudge turns");
  const Eigen::Vector2d d = nudgedBefore - centre;
  expectNear(plotCells(r)[4].centre, centre + Eigen::Vector2d(-d.y(), d.x()), 1e-9, "the nudged box keeps its place");
  // The angle wraps to [-pi, pi]: 170 + 20 degrees is -170.
  PlotGrid w = turned();
  w.angleRad = 170 * M_PI / 180;
  EXPECT_NEAR(rotatedGrid(w, 20 * M_PI / 180).angleRad, -170 * M_PI / 180, 1e-12);
  EXPECT_NEAR(rotatedGrid(turned(), -M_PI / 6).angleRad, 0.0, 1e-15);
}

TEST(GridFrame, CellAtJustInsideAndOutsideTheEdges) {
  PlotGrid g = turned();
  // R02C03 (index 5) spans u [9, 13] and v [2, 3.5]; its neighbours end at u = 8.5 and v = 1.5.
  EXPECT_EQ(cellAt(g, at(9.001, 2.5)), 5);
  EXPECT_EQ(cellAt(g, at(8.999, 2.5)), -1);    // in the alley
  EXPECT_EQ(cellAt(g, at(9 - 5e-7, 2.5)), 5);  // the edge, to 1 um, is the box's
  EXPECT_EQ(cellAt(g, at(9 - 5e-6, 2.5)), -1);
  EXPECT_EQ(cellAt(g, at(12.999, 3.499)), 5);
  EXPECT_EQ(cellAt(g, at(13.001, 2.5)), -1);
  EXPECT_EQ(cellAt(g, at(11, 3.501)), -1);
  EXPECT_EQ(cellAt(g, at(11, 1.999)), -1);  // between the rows
  EXPECT_EQ(cellAt(g, at(0.5, 0.5)), 0);
  EXPECT_EQ(cellAt(g, at(5, 1)), 1);
  EXPECT_EQ(cellAt(g, at(-0.001, 0.5)), -1);
  // Disabled boxes are found too (the tool enables them with a click).
  g.enabled.assign(6, 1);
  g.enabled[5] = 0;
  EXPECT_EQ(cellAt(g, at(11, 2.5)), 5);
  // Overlapping boxes (5 m long at a 4.5 m pitch): the lower index wins where both hold the point.
  PlotGrid o = turned();
  o.plotLengthM = 5;
  EXPECT_EQ(cellAt(o, at(4.7, 0.5)), 0);
  EXPECT_EQ(cellAt(o, at(5.2, 0.5)), 1);
}

TEST(GridFrame, CellAtFindsBoxesNudgedBeyondAPitch) {
  PlotGrid g = turned();
  g.normalise();
  g.nudges[0] = -3.0 * Eigen::Vector2d(-0.5, s3 / 2);  // 1.5 row pitches out of the grid: v [-3, -1.5]
  g.nudges[5] = 6.75 * Eigen::Vector2d(s3 / 2, 0.5);   // 1.5 column pitches beyond the last: u [15.75, 19.75]
  EXPECT_EQ(cellAt(g, at(2, -2.9)), 0);
  EXPECT_EQ(cellAt(g, at(3.9, -1.6)), 0);
  EXPECT_EQ(cellAt(g, at(2, 0.5)), -1);  // where it was
  EXPECT_EQ(cellAt(g, at(19.5, 3)), 5);
  EXPECT_EQ(cellAt(g, at(11, 2.5)), -1);
}

// turned() with plot 1 (R01C01) nudged 1.5 row pitches out of the grid, R01C03 disabled and R02C01 nudged 1 m along
// u into R02C02. Serpentine numbering: R01C01..R01C03 are plots 1..3 (R01C03 disabled, so none), R02C03 is 3,
// R02C02 4, R02C01 5.
PlotGrid edited() {
  PlotGrid g = turned();
  g.normalise();
  g.nudges[0] = -3.0 * Eigen::Vector2d(-0.5, s3 / 2);
  g.enabled[2] = 0;
  g.nudges[3] = Eigen::Vector2d(s3 / 2, 0.5);
  return g;
}

TEST(GridFrame, PlotLabelsOfPointsPlacedInKnownBoxes) {
  const PlotGrid g = edited();
  std::vector<std::pair<Eigen::Vector2d, int>> placed = {
      {{2, -2.9}, 0},   {{2, -1.6}, 0}, {{0.1, -2}, 0},  // plot 1, far from its lattice place (a 3 x 3 look missed it)
      {{2, 0.5}, -1},                                    // where plot 1 was
      {{6, 0.7}, 1},                                     // plot 2
      {{11, 0.7}, -1},                                   // R01C03, disabled
      {{11, 2.7}, 2},                                    // R02C03, plot 3
      {{7, 2.7}, 3},                                     // R02C02, plot 4
      {{4.8, 2.7}, 3},   // in R02C02 and the nudged R02C01 (plot 5): the lower number wins
      {{2, 2.7}, 4},     // R02C01, plot 5
      {{0.5, 2.7}, -1},  // left of R02C01, which now starts at u = 1
      {{20, 20}, -1}};
  std::vector<Eigen::Vector3d> pts;
  for (const auto& [ab, label] : placed) {
    const Eigen::Vector2d xy = at(ab.x(), ab.y());
    pts.push_back({xy.x(), xy.y(), 100.0});
  }
  const Map map = mapFromOriginal(pts);
  const std::vector<int> labels = plotLabels(map, g);
  ASSERT_EQ(labels.size(), placed.size());
  for (size_t i = 0; i < placed.size(); ++i)
    EXPECT_EQ(labels[i], placed[i].second) << "point at u " << placed[i].first.x() << ", v " << placed[i].first.y();
  // No map point, no grid: empty labels; an invalid grid is refused.
  EXPECT_TRUE(plotLabels(Map{}, g).empty());
  PlotGrid bad = g;
  bad.rowPitchM = 0;
  EXPECT_THROW(plotLabels(map, bad), Error);
}

TEST(GridFrame, PlotLabelsAgreeWithEveryPointAgainstEveryBox) {
  const PlotGrid g = edited();
  // The boxes by hand: (u0, v0) corners in grid coordinates, 4 x 1.5 m, with their plot numbers.
  struct Box {
    double u0, v0;
    int plot;
  };
  const std::vector<Box> boxes = {{0, -3, 1}, {4.5, 0, 2}, {9, 2, 3}, {4.5, 2, 4}, {1, 2, 5}};
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> U(-2, 21), V(-4, 5);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 40000; ++i) {
    const Eigen::Vector2d xy = at(U(rng), V(rng));
    pts.push_back({xy.x(), xy.y(), 100.0});
  }
  const Map map = mapFromOriginal(pts);
  const std::vector<int> labels = plotLabels(map, g);
  ASSERT_EQ(labels.size(), pts.size());
  size_t checked = 0, inside = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    // The point as the map holds it (local floats), back in grid coordinates.
    const Eigen::Vector2d d = Eigen::Vector2d(double(map.points[i].x()) + map.offset.x() - O.x(),
                                              double(map.points[i].y()) + map.offset.y() - O.y());
    const double a = d.x() * s3 / 2 + d.y() / 2, b = -d.x() / 2 + d.y() * s3 / 2;
    int want = -1;
    bool nearEdge = false;
    for (const Box& x : boxes) {
      const double da = a - x.u0, db = b - x.v0;
      nearEdge = nearEdge || (std::min({std::abs(da), std::abs(da - 4)}) < 1e-5 && db > -1e-5 && db < 1.5 + 1e-5) ||
                 (std::min({std::abs(db), std::abs(db - 1.5)}) < 1e-5 && da > -1e-5 && da < 4 + 1e-5);
      if (da >= 0 && da <= 4 && db >= 0 && db <= 1.5 && (want < 0 || x.plot - 1 < want)) want = x.plot - 1;
    }
    if (nearEdge) continue;
    ++checked;
    inside += want >= 0;
    EXPECT_EQ(labels[i], want) << "point " << i << " at u " << a << ", v " << b;
  }
  EXPECT_GT(checked, 39900u);
  EXPECT_GT(inside, 5000u);  // 30 m2 of boxes in 207 m2
}

TEST(GridFrame, PlotLabelsCountWhatMeasurePlotsCounts) {
  // A generated wheat trial with its true grid, one plot nudged 1.5 row pitches onto two disabled plots' ground.
  WheatPlotsParams p;
  p.rows = 4, p.cols = 5, p.angleDeg = 7.5;
  p.common.seed = 11, p.common.points = 60000;
  const WheatPlotsScene scene = makeWheatPlots(p);
  PlotGrid g;
  for (const PlotTruth& t : scene.plots)
    if (t.id == "R01C01") g.origin = t.corners[0];
  g.angleRad = p.angleDeg * M_PI / 180;
  g.plotLengthM = p.plotLengthM, g.plotWidthM = p.plotWidthM;
  g.colPitchM = p.plotLengthM + p.gapLengthM, g.rowPitchM = p.plotWidthM + p.gapWidthM;
  g.rows = p.rows, g.cols = p.cols;
  g.normalise();
  g.nudges[0] = 1.5 * g.rowPitchM * Eigen::Vector2d(-std::sin(g.angleRad), std::cos(g.angleRad));
  g.enabled[size_t(1 * g.cols)] = 0, g.enabled[size_t(2 * g.cols)] = 0;
  const GroundModel ground = planeModel(scene.groundPlane.head<3>(), scene.groundPlane.w(), "truth");
  const PlotTable t = measurePlots(scene.map, g, ground);
  const std::vector<int> labels = plotLabels(scene.map, g);
  ASSERT_EQ(labels.size(), scene.map.size());
  ASSERT_EQ(t.plots.size(), 18u);
  std::vector<size_t> count(t.plots.size(), 0);
  for (int l : labels) {
    ASSERT_GE(l, -1);
    ASSERT_LT(l, int(t.plots.size()));
    if (l >= 0) ++count[size_t(l)];
  }
  for (size_t k = 0; k < t.plots.size(); ++k) {
    EXPECT_EQ(t.plots[k].cell.plotNumber, int(k) + 1);
    EXPECT_EQ(count[k], t.plots[k].nPoints) << t.plots[k].cell.id;
  }
  EXPECT_EQ(t.plots[0].cell.id, "R01C01");
  EXPECT_GT(count[0], 500u);  // the nudged plot has its points where it now lies
}

}  // namespace
}  // namespace cc
