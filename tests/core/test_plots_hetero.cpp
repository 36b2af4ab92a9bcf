// Plots of heterogeneous trials (issue 14): every plot's canopy top drawn at random from 0.3-1.3 m (dwarf and tall
// lines side by side), on layouts, angles and densities (300-2000 points a plot) drawn from a seed the code was not
// tuned on, and on 1 plot, 1 row and 1 column; scored against the generator's plots through the path the CLI takes
// (the field's local ground): every true plot has a box with IoU >= 0.8, every box lies on a true plot, the table
// holds exactly the count when one is given (and every plot without one), and the p99 bar of the sweep holds (mean
// absolute percent difference under 3 % against PlotTruth::p99PointsHeightM). Plots with no canopy stay in the
// table with their flags; a hedge whose canopy thins between its plants is one plot; a count the canopy cannot hold
// is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>

#include "cropcloud/error.h"
#include "cropcloud/ground.h"
#include "cropcloud/plots.h"
#include "cropcloud/synth.h"
#include "plots_layout_util.h"
#include "plots_test_util.h"
#include "test_util.h"

namespace cc {
namespace {

constexpr double kMinIoU = 0.8, kBarPercent = 3.0;
// A plot's own p99 rests on its top ~1 % of points: at 300 points a plot, the 3rd and 4th highest, 1-2 cm apart
// on a short plot. The worst single plot is held to this, the mean to the bar.
constexpr double kWorstPlotPercent = 6.0;

std::string describe(const WheatPlotsParams& wp, int count) {
  char s[200];
  std::snprintf(s, sizeof s, "%dx%d plots %.1fx%.1f m, alleys %.1f/%.1f m, %.0f deg, %zu points, seed %llu, count %d",
                wp.rows, wp.cols, wp.plotLengthM, wp.plotWidthM, wp.gapLengthM, wp.gapWidthM, wp.angleDeg,
                wp.common.points, static_cast<unsigned long long>(wp.common.seed), count);
  return s;
}

void expectEveryPlot(const WheatPlotsScene& scene, const WheatPlotsParams& wp, const PlotDetectParams& dp) {
  SCOPED_TRACE(describe(wp, dp.expectedCount));
  const GroundModel ground = fitGroundByName(scene.map, allIndices(scene.map), "local");
  const test::TrialScore s = test::scoreTrial(scene, ground, dp);
  SCOPED_TRACE(detectionSummaryJson(s.det));
  std::cout << "[ info ] " << describe(wp, dp.expectedCount) << ": " << s.table.plots.size() << " plots, IoU >= "
            << s.worstTruthIoU << ", p99 MAPD " << s.mapdPercent << " % (worst plot " << s.worstPlot << " "
            << s.worstPercent << " %)\n";
  EXPECT_EQ(s.table.plots.size(), size_t(wp.rows * wp.cols));
  EXPECT_GE(s.worstTruthIoU, kMinIoU) << "a true plot has no box";
  EXPECT_GE(s.worstBoxIoU, kMinIoU) << "a box lies off the plots";
  EXPECT_LT(s.mapdPercent, kBarPercent);
  EXPECT_LT(s.worstPercent, kWorstPlotPercent) << s.worstPlot;
}

WheatPlotsParams heterogeneous(uint64_t seed, int rows, int cols, double angleDeg, double pointsPerPlot) {
  WheatPlotsParams wp;
  wp.common.seed = seed;
  wp.rows = rows, wp.cols = cols, wp.angleDeg = angleDeg;
  wp.minHeightM = 0.3, wp.maxHeightM = 1.3;
  // The generator puts 85 % of the points on the plots, 15 % on the ground.
  wp.common.points = std::max<size_t>(4000, size_t(pointsPerPlot * rows * cols / 0.85));
  return wp;
}

// Within margin of a counter-clockwise quadrilateral (the sensor's horizontal noise puts points just outside).
bool insideQuad(const std::array<Eigen::Vector2d, 4>& q, const Eigen::Vector2d& p, double margin) {
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d e = (q[(k + 1) % 4] - q[k]).normalized();
    if (e.x() * (p.y() - q[k].y()) - e.y() * (p.x() - q[k].x()) < -margin) return false;
  }
  return true;
}

PlotDetectParams count(int n) {
  PlotDetectParams dp;
  dp.expectedCount = n;
  return dp;
}

// A trial's layout drawn by hand (from a sweep's draw): plots, alleys, angle, points and the generator's seed.
struct Layout {
  int rows, cols;
  double length, width, gapLength, gapWidth, angle;
  size_t points;
  uint64_t seed;
};

WheatPlotsParams layoutParams(const Layout& c) {
  WheatPlotsParams wp = heterogeneous(c.seed, c.rows, c.cols, c.angle, 0);
  wp.plotLengthM = c.length, wp.plotWidthM = c.width, wp.gapLengthM = c.gapLength, wp.gapWidthM = c.gapWidth;
  wp.common.points = c.points;
  return wp;
}

// Every plot of each layout, given its count and without one.
void expectEveryLayout(const std::vector<Layout>& layouts) {
  for (const Layout& c : layouts) {
    const WheatPlotsParams wp = layoutParams(c);
    const WheatPlotsScene scene = makeWheatPlots(wp);
    expectEveryPlot(scene, wp, count(c.rows * c.cols));
    expectEveryPlot(scene, wp, count(0));
  }
}

// The local split by hand: a 0.3 m plot 0.5 m from a 1.2 m plot on level soil (points every 5 cm). A point is
// canopy above 0.4 x the lowest cell top around it, never below the 0.15 m floor: 0.15 m over the short plot (the
// whole map's rule, 0.4 x its 99th percentile, put it at 0.48 m, above the short plot's top), 0.48 m over the tall
// one, the floor over bare soil.
TEST(PlotsCanopy, EachPlotIsSplitByItsOwnTop) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 80; ++i)
    for (int j = 0; j <= 90; ++j) {
      const double x = -1 + 0.05 * i, y = -1 + 0.05 * j;
      const bool inX = x >= 0 && x <= 2;
      const double h = inX && y >= 0 && y <= 0.95 ? 0.3 : inX && y >= 1.45 && y <= 2.45 ? 1.2 : 0.0;
      pts.push_back({700000 + x, 300000 + y, 20 + h});
    }
  const Map m = mapFromOriginal(pts);
  const GroundModel g = planeModel({0, 0, 1}, -(20 - m.offset.z()), "level");
  const CanopyThreshold t = localCanopyThreshold(m, g);
  auto at = [&](double x, double y) { return t.at(700000 + x - m.offset.x(), 300000 + y - m.offset.y()); };
  EXPECT_NEAR(at(1, 0.5), 0.15, 1e-6);
  EXPECT_NEAR(at(1, 0.9), 0.15, 1e-6) << "the short plot's edge facing the tall one";
  EXPECT_NEAR(at(1, 2.0), 0.48, 1e-6);
  EXPECT_NEAR(at(1, 1.6), 0.48, 1e-6) << "the tall plot's edge facing the alley";
  EXPECT_NEAR(at(-0.8, -0.8), 0.15, 1e-6);
  EXPECT_NEAR(t.lowestM(), 0.15, 1e-6);
  EXPECT_NEAR(t.highestM(), 0.48, 1e-6);
  EXPECT_NEAR(t.mapP99M(), 1.2, 1e-6);
  EXPECT_EQ(CanopyThreshold::fixed(0.5).at(1e9, -1e9), 0.5);
  CanopyThresholdParams bad;
  bad.fraction = 1.5;
  EXPECT_EQ(test::errorKindOf([&] { localCanopyThreshold(m, g, bad); }), ErrorKind::Usage);
}

TEST(PlotsHetero, RandomTrialsKeepEveryPlot) {
  // A fixed engine (its stream is fixed by the standard) and a seed no test used before.
  std::mt19937_64 e(9001);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * double(e() >> 11) * 0x1.0p-53; };
  for (int i = 0; i < 8; ++i) {
    const int rows = 1 + int(e() % 10), cols = 1 + int(e() % 12);
    WheatPlotsParams wp = heterogeneous(900 + uint64_t(i), rows, cols, std::round(uniform(-90, 90)), uniform(300, 2000));
    wp.plotWidthM = std::round(uniform(0.8, 2.0) * 10) / 10;
    wp.plotLengthM = std::round(uniform(wp.plotWidthM + 0.5, 5.0) * 10) / 10;
    wp.gapLengthM = std::round(uniform(0.2, 1.5) * 10) / 10;
    wp.gapWidthM = std::round(uniform(0.2, 1.5) * 10) / 10;
    const WheatPlotsScene scene = makeWheatPlots(wp);
    expectEveryPlot(scene, wp, count(rows * cols));
    expectEveryPlot(scene, wp, count(0));
  }
}

// Layouts from the same draw on other seeds where the boxes sat off their plots or a row's plots were not found:
// on sparse maps the fundamental's phase sat 0.1-0.2 m off the folded pulse's centre (two rows of four plots, a
// row of nine), and one raw bin dipping below half inside a pulse read as a second pulse (a row of five at 4000
// points), which refused the count. Truth: the generator's plots.
TEST(PlotsHetero, SparseRowsAndSmallTrialsKeepEveryPlot) {
  expectEveryLayout({Layout{1, 4, 3.6, 1.6, 1.2, 1.5, 16, 4420, 904}, Layout{1, 4, 3.4, 1.5, 0.3, 1.4, 65, 4000, 903},
                        Layout{1, 9, 4.8, 1.3, 0.3, 0.3, 56, 5974, 902}, Layout{1, 5, 4.7, 1.1, 0.6, 0.6, 13, 4000, 901},
                        Layout{2, 2, 4.7, 1.5, 0.2, 0.9, -67, 9303, 903}, Layout{2, 5, 4.8, 1.5, 0.7, 1.0, -31, 6134, 906},
                        Layout{5, 6, 4.2, 1.2, 1.4, 1.2, 70, 14221, 901}});
}

// Layouts from the same draw on other seeds (engines 1, 58, 1007, 1011) whose boxes were right but one plot's p99
// read 6-16 % off: at 270-370 points a plot the ring held 8-29 soil points, and the plane through their level took
// the field model's slope across the plot's middle, where the model rose 10-20 cm over the lowest leaves (tilts up
// to 10 %); on short plots, edge leaves in the ring's band lifted the plane 2-3 cm. Truth: the generator's plots.
// Without its count the 4 x 6 trial's 0.30 m plot R03C04 holds little canopy (the local ground model stands 22 cm
// over it): it was left out of the table; it lies between plots, so it is kept, flagged, and named in a note.
TEST(PlotsHetero, SparsePlotPlanesStandOnTheRingsSoil) {
  const Layout hidden{4, 6, 3.9, 1.8, 0.5, 1.5, 83, 8852, 902};
  expectEveryLayout({Layout{5, 9, 5.0, 1.4, 1.0, 1.4, 4, 17639, 905}, Layout{4, 6, 4.2, 1.7, 1.2, 1.3, 53, 9595, 903},
                     hidden, Layout{10, 12, 4.2, 0.8, 0.5, 1.4, 69, 45771, 905}});
  // R03C04 holds little canopy here: it is kept because plots lie on both sides of it, and named.
  const WheatPlotsScene scene = makeWheatPlots(layoutParams(hidden));
  const GroundModel ground = fitGroundByName(scene.map, allIndices(scene.map), "local");
  const PlotDetection d = detectPlots(scene.map, ground, count(0));
  bool named = d.occupiedCells == hidden.rows * hidden.cols;
  for (const std::string& n : d.notes)
    named = named || (n.find("with little canopy kept, as they lie between plots") != std::string::npos &&
                      n.find("R03C04") != std::string::npos);
  EXPECT_TRUE(named) << detectionSummaryJson(d);
}

// Layouts from the same draw (engines 59, 1025) where a fold over a pitch that does not divide the canopy's range
// found a "gap" in the range's end bins: a column of three 2.9 m plots read as six half plots (pitch 1.78 m), a
// row pair of 4.8 m plots with a 0.2 m alley as two 6.8 m plots 7.1 m apart (IoU 0.55 and 0.67, exit 0). A pitch
// now needs two pulses inside the range. Without a count the pair's single alley gives no pitch; it read as one
// plot per row (a note said so) until the pieces between clear breaks were read as the plots.
TEST(PlotsHetero, APitchNeedsTwoPlotsInsideTheCanopy) {
  expectEveryLayout({Layout{3, 1, 2.9, 1.1, 0.9, 1.4, -65, 6595, 901}, Layout{7, 2, 4.8, 1.2, 0.2, 0.8, -30, 23469, 900}});
}

// Axes with one to three alleys, where no gap repeats: rows of two plots with 0.2 m alleys (sweep engines 77, 1003,
// 1025, 1069; they read as one 9-10 m plot per row), three columns with 0.2 m alleys (engine 35), and a 1 x 2 trial
// whose count of 2 was refused (engine 60). Truth: the generator's plots.
TEST(PlotsHetero, PlotsBetweenFewAlleysAreFound) {
  expectEveryLayout({Layout{8, 2, 4.9, 1.5, 0.2, 0.6, -27, 24391, 907}, Layout{2, 2, 4.1, 1.7, 0.2, 1.3, -24, 4000, 901},
                        Layout{10, 2, 3.4, 1.1, 0.2, 0.5, -72, 30288, 901}, Layout{10, 3, 4.6, 1.5, 0.2, 0.6, 55, 41225, 902},
                        Layout{1, 2, 4.4, 2.0, 1.4, 0.6, 76, 4000, 905}, Layout{1, 3, 3.1, 1.2, 0.3, 1.0, 12, 4000, 911},
                        Layout{2, 1, 2.6, 1.4, 0.8, 0.4, -48, 4000, 912}});
}

// Pitches the autocorrelation misread, from the same draw on engines never used before (1028, 2070, 5047, 7039):
// twelve 4.9 m plots whose pitch stopped at 6.01 m of 6.1 after two centroid passes (the last box a metre off); a
// sparse row of eleven plots (three points a 5 cm bin) whose counting noise hid the pitch's peak (one 52 m plot);
// two rows with a 0.2 m alley folded at 2.11 m, both boxes 0.4 m beyond the canopy; nine rows with 0.2 m alleys
// whose canopy range strays stretch 1 m past the last row (kept periodic: the boxes are checked against the
// canopy's half-plateau ends, not its extreme points).
TEST(PlotsHetero, PitchesOfLongSparseAndTwoPlotAxes) {
  expectEveryLayout({Layout{2, 12, 4.9, 1.6, 1.2, 0.5, 86, 12469, 904}, Layout{1, 11, 4.5, 0.9, 0.3, 0.4, -13, 4079, 906},
                        Layout{2, 8, 4.5, 1.5, 1.0, 0.2, 88, 7525, 901}, Layout{9, 11, 2.5, 1.0, 1.1, 0.2, 37, 77551, 901}});
}

// The trial: 10 x 12 plots of 0.40-1.20 m, where 20 of the 120 (always the shortest) were missing and
// `--count 120` wrote 100.
TEST(PlotsHetero, TheShortestPlotsOfA120PlotTrialArePresent) {
  WheatPlotsParams wp = heterogeneous(14, 10, 12, 8.0, 700);
  wp.minHeightM = 0.4, wp.maxHeightM = 1.2;
  const WheatPlotsScene scene = makeWheatPlots(wp);
  expectEveryPlot(scene, wp, count(120));
}

TEST(PlotsHetero, OnePlotOneRowOneColumn) {
  struct Case {
    int rows, cols;
    double angle;
  };
  uint64_t seed = 950;
  for (const Case& c : {Case{1, 1, 37.0}, Case{1, 1, -71.0}, Case{1, 8, -24.0}, Case{9, 1, 63.0}}) {
    const WheatPlotsParams wp = heterogeneous(seed++, c.rows, c.cols, c.angle, 900);
    const WheatPlotsScene scene = makeWheatPlots(wp);
    expectEveryPlot(scene, wp, count(c.rows * c.cols));
    expectEveryPlot(scene, wp, count(0));
    PlotDetectParams fixed;
    fixed.rows = c.rows, fixed.cols = c.cols;
    expectEveryPlot(scene, wp, fixed);
  }
}

// Three plots lose their canopy (a failed line: only their soil is left). Given the count, or rows and cols, they
// stay in the grid and in the table, flagged empty and named in a note.
TEST(PlotsHetero, PlotsWithoutCanopyStayInTheTableFlagged) {
  const WheatPlotsParams wp = heterogeneous(31, 5, 6, -12.0, 900);
  WheatPlotsScene scene = makeWheatPlots(wp);
  const std::vector<std::string> failed{"R01C01", "R03C04", "R05C02"};  // a corner, the inside, an edge
  std::vector<Eigen::Vector3d> kept;
  for (size_t i = 0; i < scene.map.size(); ++i) {
    const Eigen::Vector3d p = scene.map.points[i].cast<double>() + scene.map.offset;
    bool drop = false;
    for (const PlotTruth& t : scene.plots)
      if (!scene.isGround[i] && std::find(failed.begin(), failed.end(), t.id) != failed.end())
        drop = drop || insideQuad(t.corners, p.head<2>(), 0.05);
    if (!drop) kept.push_back(p);
  }
  scene.map = mapFromOriginal(kept);
  const GroundModel ground = fitGroundByName(scene.map, allIndices(scene.map), "local");
  PlotDetectParams byRowsCols;
  byRowsCols.rows = 5, byRowsCols.cols = 6;
  for (const PlotDetectParams& dp : {count(30), byRowsCols}) {
    const test::TrialScore s = test::scoreTrial(scene, ground, dp);
    SCOPED_TRACE(detectionSummaryJson(s.det));
    ASSERT_EQ(s.table.plots.size(), 30u);
    EXPECT_GE(s.worstTruthIoU, kMinIoU);
    for (const PlotMeasurement& m : s.table.plots) {
      const bool isFailed = std::find(failed.begin(), failed.end(), m.cell.id) != failed.end();
      EXPECT_EQ(m.empty, isFailed) << m.cell.id;
    }
    bool named = false;
    for (const std::string& n : s.det.notes)
      named = named || (n.find("3 plot(s) with little canopy kept") != std::string::npos &&
                        n.find("R01C01") != std::string::npos && n.find("R03C04") != std::string::npos);
    EXPECT_TRUE(named) << "the kept plots without canopy are named";
  }
  // Without a count: R03C04 and R05C02 lie between plots along their row or column and stay, flagged; the corner
  // R01C01 cannot be told from the field's edge: left out, and named.
  const test::TrialScore s = test::scoreTrial(scene, ground, count(0));
  SCOPED_TRACE(detectionSummaryJson(s.det));
  ASSERT_EQ(s.table.plots.size(), 29u);
  for (const PlotMeasurement& m : s.table.plots) {
    EXPECT_NE(m.cell.id, "R01C01");
    EXPECT_EQ(m.empty, m.cell.id == "R03C04" || m.cell.id == "R05C02") << m.cell.id;
  }
  bool flagged = false, named = false;
  for (const std::string& n : s.det.notes) {
    flagged = flagged || (n.find("2 plot(s) with little canopy kept, as they lie between plots") != std::string::npos &&
                    n.find("R03C04") != std::string::npos && n.find("R05C02") != std::string::npos);
    named = named || (n.find("1 cell(s) on the grid's rim hold little canopy") != std::string::npos &&
                      n.find("R01C01") != std::string::npos);
  }
  EXPECT_TRUE(flagged);
  EXPECT_TRUE(named);
}

// A vine row: one hedge of 10 plants 1.2 m apart, its foliage (0.6 m wide, 0.7-1.8 m high) thinning between the
// plants to `dip` of its density at them; trunks below, soil around. One canopy: one plot, never one per plant.
Map vineRow(double dip, double angleDeg, uint64_t seed) {
  std::mt19937_64 e(seed);
  std::uniform_real_distribution<double> U(0, 1);
  std::normal_distribution<double> N(0, 1);
  const double a = angleDeg * M_PI / 180, c = std::cos(a), s = std::sin(a), pitch = 1.2, length = 12;
  std::vector<Eigen::Vector3d> pts;
  auto put = [&](double u, double v, double z) {
    pts.push_back({500000 + u * c - v * s, 5000000 + u * s + v * c, 100 + z + 0.02 * N(e)});
  };
  for (int i = 0; i < 30000;) {
    const double u = U(e) * length, v = (U(e) - 0.5) * 0.6, z = 0.7 + 1.1 * std::sqrt(U(e));
    const double phase = std::fmod(u, pitch) / pitch - 0.5;
    if (U(e) > dip + (1 - dip) * (0.5 + 0.5 * std::cos(2 * M_PI * phase))) continue;
    put(u, v, z);
    ++i;
  }
  for (int k = 0; k < 10; ++k)
    for (int i = 0; i < 150; ++i) put((k + 0.5) * pitch + 0.03 * N(e), 0.03 * N(e), 0.7 * U(e));
  for (int i = 0; i < 12000; ++i) put(-1.5 + (length + 3) * U(e), -2 + 4 * U(e), 0);
  return mapFromOriginal(pts);
}

TEST(PlotsHetero, AVineRowIsOnePlot) {
  uint64_t seed = 40;
  for (double dip : {0.2, 0.35, 0.6})
    for (double angle : {0.0, 33.0}) {
      const Map m = vineRow(dip, angle, seed++);
      const GroundModel g = fitGroundByName(m, allIndices(m), "local");
      const double a = angle * M_PI / 180;
      const Eigen::Vector2d o(500000, 5000000), u(std::cos(a), std::sin(a)), v(-u.y(), u.x());
      const std::array<Eigen::Vector2d, 4> hedge{o - 0.3 * v, o + 12 * u - 0.3 * v, o + 12 * u + 0.3 * v, o + 0.3 * v};
      for (int n : {0, 1}) {
        SCOPED_TRACE("dip " + std::to_string(dip) + ", angle " + std::to_string(angle) + ", count " + std::to_string(n));
        const PlotDetection d = detectPlots(m, g, count(n));
        SCOPED_TRACE(detectionSummaryJson(d));
        ASSERT_EQ(d.occupiedCells, 1);
        EXPECT_GE(test::quadIoU(hedge, enabledPlots(d.grid).front().corners), kMinIoU);
      }
    }
}

TEST(PlotsHetero, ACountOrAGridMostlyOnBareGroundIsRefused) {
  const WheatPlotsParams wp = heterogeneous(52, 3, 4, 15.0, 800);
  const WheatPlotsScene scene = makeWheatPlots(wp);
  const GroundModel ground = fitGroundByName(scene.map, allIndices(scene.map), "local");
  EXPECT_EQ(test::errorKindOf([&] { detectPlots(scene.map, ground, count(30)); }), ErrorKind::Usage);
  PlotDetectParams big;
  big.rows = 6, big.cols = 8;
  EXPECT_EQ(test::errorKindOf([&] { detectPlots(scene.map, ground, big); }), ErrorKind::Usage);
  // A few more than the plots (a guess, or failed border plots): kept, and the table says so.
  const PlotDetection d = detectPlots(scene.map, ground, count(14));
  EXPECT_EQ(d.occupiedCells, 14);
}

}  // namespace
}  // namespace cc
