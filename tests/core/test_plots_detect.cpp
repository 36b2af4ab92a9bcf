// Plot detection against the wheat-plots scene's truth (seed 000 sections 3.3-3.4): every true plot matched by a
// detected box with IoU >= 0.8, no box off the plots, the angle within 1°, the mean 99th-percentile height within
// 3 % of the scene's, for several seeds, rotations, counts and gaps, and with k-means runs that must merge or split.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "cropcloud/error.h"
#include "cropcloud/ground.h"
#include "cropcloud/plots.h"
#include "cropcloud/synth.h"
#include "plots/grid_fit.h"
#include "plots_test_util.h"

namespace cc {
namespace {

struct Outcome {
  PlotDetection det;
  PlotTable table;
  double worstTruthIoU = 1;    // over true plots: IoU with the best detected box
  double worstBoxIoU = 1;      // over detected boxes: IoU with the best true plot
  double meanRelP99Error = 0;  // |h_p99 - truth| / truth, averaged over plots, truth = the map points' p99
  double meanRelP99NoiselessError = 0;
};

// groundMethod empty: the scene's true ground plane, so the test measures the detection and extraction alone.
Outcome runScene(const WheatPlotsParams& wp, PlotDetectParams dp, const std::string& groundMethod = "") {
  const WheatPlotsScene scene = makeWheatPlots(wp);
  const Eigen::Vector4d& gp = scene.groundPlane;
  const GroundModel ground = groundMethod.empty() ? planeModel(gp.head<3>(), gp.w(), "truth-plane")
                                                  : fitGroundByName(scene.map, allIndices(scene.map), groundMethod);
  Outcome o;
  o.det = detectPlots(scene.map, ground, dp);
  o.table = measurePlots(scene.map, o.det.grid, ground, {}, noProgress(), o.det.cellConfidence);
  const std::vector<PlotCell> boxes = enabledPlots(o.det.grid);
  std::vector<int> matchOfTruth(scene.plots.size(), -1);
  for (size_t t = 0; t < scene.plots.size(); ++t) {
    double best = 0;
    for (size_t b = 0; b < boxes.size(); ++b) {
      const double iou = test::quadIoU(scene.plots[t].corners, boxes[b].corners);
      if (iou > best) best = iou, matchOfTruth[t] = int(b);
    }
    o.worstTruthIoU = std::min(o.worstTruthIoU, best);
  }
  for (const PlotCell& b : boxes) {
    double best = 0;
    for (const PlotTruth& t : scene.plots) best = std::max(best, test::quadIoU(t.corners, b.corners));
    o.worstBoxIoU = std::min(o.worstBoxIoU, best);
  }
  const size_t p99 = 5;  // index of 99 in the default percentiles
  EXPECT_EQ(o.table.percentiles[p99], 99.0);
  for (size_t t = 0; t < scene.plots.size(); ++t) {
    if (matchOfTruth[t] < 0) {
      o.meanRelP99Error = o.meanRelP99NoiselessError = 1e9;
      break;
    }
    const double est = o.table.plots[size_t(matchOfTruth[t])].hPercentiles[p99];
    o.meanRelP99Error += std::abs(est - scene.plots[t].p99PointsHeightM) / scene.plots[t].p99PointsHeightM;
    o.meanRelP99NoiselessError += std::abs(est - scene.plots[t].p99HeightM) / scene.plots[t].p99HeightM;
  }
  o.meanRelP99Error /= double(scene.plots.size());
  o.meanRelP99NoiselessError /= double(scene.plots.size());
  return o;
}

double angleErrorDeg(double detectedRad, double truthDeg) {
  double d = std::fmod(detectedRad * 180 / M_PI - truthDeg, 180.0);
  if (d > 90) d -= 180;
  if (d < -90) d += 180;
  return std::abs(d);
}

void expectGood(const Outcome& o, const WheatPlotsParams& wp) {
  SCOPED_TRACE(detectionSummaryJson(o.det));
  EXPECT_EQ(o.det.occupiedCells, wp.rows * wp.cols);
  EXPECT_GE(o.worstTruthIoU, 0.8) << "a true plot has no detected box";
  EXPECT_GE(o.worstBoxIoU, 0.8) << "a detected box lies off the plots (on a gap)";
  EXPECT_LE(angleErrorDeg(o.det.grid.angleRad, wp.angleDeg), 1.0);
  EXPECT_LT(o.meanRelP99Error, 0.03);
}

PlotDetectParams withCount(int n) {
  PlotDetectParams d;
  d.expectedCount = n;
  d.kmeansSamplePoints = 30000;
  return d;
}

TEST(PlotsDetect, KentlandLike112PlotsMatchTruth) {
  const WheatPlotsParams wp = test::wheatLayout(1, 14, 8, 4.0, 120000);
  const Outcome o = runScene(wp, withCount(112));
  expectGood(o, wp);
  EXPECT_EQ(o.det.grid.rows, 14);
  EXPECT_EQ(o.det.grid.cols, 8);
  EXPECT_NEAR(o.det.grid.colPitchM, 4.8, 0.05);
  EXPECT_NEAR(o.det.grid.rowPitchM, 1.9, 0.05);
  EXPECT_GT(o.det.angleVotes, 0);
  EXPECT_LE(o.det.angleVotes, 112);
  EXPECT_FALSE(o.det.countEstimated);
}

// The whole pipeline as the CLI runs it: the field's local ground model fitted to the map.
TEST(PlotsDetect, WithTheFittedLocalGround) {
  const WheatPlotsParams wp = test::wheatLayout(12, 8, 6, 6.0, 80000);
  expectGood(runScene(wp, withCount(48), "local"), wp);
}

TEST(PlotsDetect, TwentyPlotsUnrotatedNarrowGaps) {
  WheatPlotsParams wp = test::wheatLayout(2, 4, 5, 0.0, 40000);
  wp.gapLengthM = 0.5, wp.gapWidthM = 0.3;
  expectGood(runScene(wp, withCount(20)), wp);
}

TEST(PlotsDetect, Rotated45WideGaps) {
  WheatPlotsParams wp = test::wheatLayout(3, 6, 6, 45.0, 60000);
  wp.gapLengthM = 1.6, wp.gapWidthM = 1.0;
  expectGood(runScene(wp, withCount(36)), wp);
}

TEST(PlotsDetect, Rotated30SmallPlots) {
  WheatPlotsParams wp = test::wheatLayout(4, 8, 6, 30.0, 60000);
  wp.plotLengthM = 3.0, wp.plotWidthM = 1.2, wp.gapLengthM = 0.6, wp.gapWidthM = 0.25;
  expectGood(runScene(wp, withCount(48)), wp);
}

TEST(PlotsDetect, ThreeHundredPlotsRotated12) {
  const WheatPlotsParams wp = test::wheatLayout(5, 20, 15, 12.0, 240000);
  expectGood(runScene(wp, withCount(300)), wp);
}

TEST(PlotsDetect, NegativeAngleAndCountEstimated) {
  const WheatPlotsParams wp = test::wheatLayout(6, 7, 5, -17.0, 60000);
  PlotDetectParams dp;
  dp.kmeansSamplePoints = 30000;
  const Outcome o = runScene(wp, dp);
  expectGood(o, wp);
  EXPECT_TRUE(o.det.countEstimated);
  EXPECT_EQ(o.det.k, 35);
  ASSERT_FALSE(o.det.notes.empty());
}

// A count below the plot count forces k-means to merge plots (pigeonhole: at least 8 clusters hold two plots), one
// above it to split them; the grid's boxes must still be the true plots. The table then holds exactly the count:
// the plots with the most canopy (the others named in a note), or every plot and cells with no canopy (named).
bool hasNote(const PlotDetection& d, const std::string& part) {
  for (const std::string& n : d.notes)
    if (n.find(part) != std::string::npos) return true;
  return false;
}

TEST(PlotsDetect, KMeansForcedToMergePlots) {
  const WheatPlotsParams wp = test::wheatLayout(7, 10, 8, 8.0, 90000);
  PlotDetectParams dp = withCount(72);
  dp.kmeansSeed = 99;
  const Outcome o = runScene(wp, dp);
  SCOPED_TRACE(detectionSummaryJson(o.det));
  EXPECT_EQ(o.det.k, 72);
  EXPECT_EQ(o.det.occupiedCells, 72);
  EXPECT_EQ(o.table.plots.size(), 72u);
  EXPECT_GE(o.worstBoxIoU, 0.8) << "every kept box is a true plot";
  EXPECT_LE(angleErrorDeg(o.det.grid.angleRad, wp.angleDeg), 1.0);
  EXPECT_TRUE(hasNote(o.det, "8 cell(s) holding canopy are beyond the 72 plots")) << "the left-out plots are named";
}

TEST(PlotsDetect, KMeansForcedToSplitPlots) {
  const WheatPlotsParams wp = test::wheatLayout(8, 10, 8, 21.0, 90000);
  PlotDetectParams dp = withCount(95);
  dp.kmeansSeed = 12345;
  const Outcome o = runScene(wp, dp);
  SCOPED_TRACE(detectionSummaryJson(o.det));
  EXPECT_EQ(o.det.k, 95);
  EXPECT_EQ(o.det.occupiedCells, 95);
  EXPECT_EQ(o.table.plots.size(), 95u);
  EXPECT_GE(o.worstTruthIoU, 0.8) << "every true plot has its box";
  EXPECT_LE(angleErrorDeg(o.det.grid.angleRad, wp.angleDeg), 1.0);
  EXPECT_LT(o.det.lengthVotes, 95) << "split clusters must not all vote for the plot length";
  EXPECT_TRUE(hasNote(o.det, "15 plot(s) with little canopy kept")) << "the cells without canopy are named";
  size_t empty = 0;
  for (const PlotMeasurement& m : o.table.plots) empty += m.empty;
  EXPECT_GE(empty, 13u) << "the added cells lie on the bare margin: the table flags them empty";
}

TEST(PlotsDetect, LowNoiseP99MatchesNoiselessTruth) {
  WheatPlotsParams wp = test::wheatLayout(9, 6, 5, 10.0, 60000);
  wp.common.noiseM = 0.005;
  const Outcome o = runScene(wp, withCount(30));
  expectGood(o, wp);
  EXPECT_LT(o.meanRelP99NoiselessError, 0.03);
}

TEST(PlotsDetect, FixedRowsAndCols) {
  const WheatPlotsParams wp = test::wheatLayout(10, 5, 6, 3.0, 50000);
  PlotDetectParams dp = withCount(30);
  dp.rows = 5, dp.cols = 6;
  const Outcome o = runScene(wp, dp);
  expectGood(o, wp);
  EXPECT_EQ(o.det.grid.rows, 5);
  EXPECT_EQ(o.det.grid.cols, 6);
}

TEST(PlotsDetect, BadParametersAreClearErrors) {
  const WheatPlotsScene s = makeWheatPlots(test::wheatLayout(11, 3, 4, 0.0, 20000));
  const GroundModel g = fitGroundByName(s.map, allIndices(s.map), "ransac-plane");
  PlotDetectParams dp;
  dp.expectedCount = 12;
  dp.rows = 2, dp.cols = 5;
  try {
    detectPlots(s.map, g, dp);
    FAIL() << "rows x cols < count must throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
  }
  dp = {};
  dp.expectedCount = 10000000;
  try {
    detectPlots(s.map, g, dp);
    FAIL() << "k > canopy points must throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
  }
  dp = {};
  dp.rows = 3;
  EXPECT_THROW(detectPlots(s.map, g, dp), Error) << "rows without cols";
}

TEST(PlotsDetect, FieldWithoutCanopyIsAProcessingError) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) pts.emplace_back(500000 + 0.2 * i, 5000000 + 0.2 * j, 100 + 0.01 * ((i * 7 + j) % 3));
  const Map m = mapFromOriginal(pts);
  const GroundModel g = planeModel({0, 0, 1}, -m.points[0].z(), "zref");
  try {
    detectPlots(m, g, {});
    FAIL() << "no canopy must throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Processing);
  }
  PlotDetectParams dp;
  dp.minHeightM = 0.5;
  EXPECT_THROW(detectPlots(m, g, dp), Error);
}

}  // namespace
}  // namespace cc

namespace cc {
namespace {

// The size note: k-means on 4 x 1.5 m plots with narrow alleys makes squarish blobs spanning rows, which moved
// the voted box size by more than 25 % on correct runs; a grid whose box really is off must still be reported.
TEST(PlotsDetectNote, BoxesMissingTheCanopyAreDoubtful) {
  // Canopy filling 4 x 1.5 m plots at pitches 4.8 x 1.9: the fitted boxes hold it; boxes shrunk to half the
  // length (a wrong extent) leave about half of it outside.
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Eigen::Vector2d> pts;
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 6; ++c)
      for (int i = 0; i < 300; ++i) pts.push_back({c * 4.8 + 4 * U(rng), r * 1.9 + 1.5 * U(rng)});
  plots_detail::GridFit f = plots_detail::fitGrid(pts, 0.0, {});
  EXPECT_NEAR(f.u.extentM, 4.0, 0.3);
  EXPECT_FALSE(plots_detail::boxSizeDoubtful(f, pts));
  f.u.extentM *= 0.5;
  EXPECT_TRUE(plots_detail::boxSizeDoubtful(f, pts));
}

TEST(PlotsDetectNote, CorrectDetectionOfLongPlotsCarriesNoSizeNote) {
  // 4 x 1.5 m plots (the Kentland trial): the detection is right, so no note may say the box size is doubtful.
  for (uint64_t seed : {1u, 2u}) {
    WheatPlotsParams wp = test::wheatLayout(seed, 14, 8, 4.0, 120000);
    const WheatPlotsScene sc = makeWheatPlots(wp);
    const Eigen::Vector4d& gp = sc.groundPlane;
    const PlotDetection d = detectPlots(sc.map, planeModel(gp.head<3>(), gp.w(), "truth"), withCount(112));
    EXPECT_NEAR(d.grid.plotLengthM, 4.0, 0.4);
    for (const std::string& n : d.notes) EXPECT_EQ(n.find("box size"), std::string::npos) << n;
  }
}

}  // namespace
}  // namespace cc
