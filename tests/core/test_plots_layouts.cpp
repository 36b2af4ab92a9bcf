// Plot detection on trial layouts away from the Kentland default, scored against the generator's parameters (plot
// count, every true centre within 0.2 m of a box centre, mean p99 error under the wheat test's 3 %): a single row
// (drill rows inside it once read as 8 rows), two rows (their pitch once beyond the autocorrelation's reach), one
// plot per row, a narrow alley, other plot sizes, the whole half-turn of angles, and touching plots, which the
// canopy cannot separate: a count divides them, without one a note says so.
#include <gtest/gtest.h>

#include <string>

#include "plots_layout_util.h"
#include "plots_test_util.h"

namespace cc {
namespace {

PlotDetectParams detectParams(int count) {
  PlotDetectParams d;
  d.expectedCount = count;
  d.kmeansSamplePoints = 20000;
  return d;
}

bool hasNote(const PlotDetection& d, const std::string& part) {
  for (const std::string& n : d.notes)
    if (n.find(part) != std::string::npos) return true;
  return false;
}

void expectTruth(const test::LayoutScore& s, const WheatPlotsParams& wp) {
  SCOPED_TRACE(detectionSummaryJson(s.det));
  EXPECT_EQ(s.plots, size_t(wp.rows * wp.cols));
  EXPECT_LE(s.worstCentreM, 0.2);
  EXPECT_LT(s.meanRelP99Error, 0.03);
}

TEST(PlotsLayouts, SingleRowOfTenPlots) {
  const WheatPlotsParams wp = test::wheatLayout(3, 1, 10, 0.0, 30000);
  const test::LayoutScore s = test::scoreLayout(wp, detectParams(10));
  expectTruth(s, wp);
  EXPECT_EQ(s.det.grid.rows, 1);
  EXPECT_TRUE(hasNote(s.det, "single row of plots")) << "no row pitch to read must be said";
}

TEST(PlotsLayouts, TwoRowsRotatedMinus60) {
  const WheatPlotsParams wp = test::wheatLayout(3, 2, 12, -60.0, 40000);
  const test::LayoutScore s = test::scoreLayout(wp, detectParams(24));
  expectTruth(s, wp);
  EXPECT_NEAR(s.det.grid.rowPitchM, 1.9, 0.05);
}

TEST(PlotsLayouts, OnePlotPerRowCountEstimated) {
  const WheatPlotsParams wp = test::wheatLayout(5, 12, 1, 15.0, 30000);
  const test::LayoutScore s = test::scoreLayout(wp, detectParams(0));
  expectTruth(s, wp);
  EXPECT_TRUE(s.det.countEstimated);
  EXPECT_EQ(s.det.k, 12);
  EXPECT_TRUE(hasNote(s.det, "one plot per row"));
}

TEST(PlotsLayouts, TwoByTwoCountEstimated) {
  const WheatPlotsParams wp = test::wheatLayout(1, 2, 2, -45.0, 20000);
  const test::LayoutScore s = test::scoreLayout(wp, detectParams(0));
  expectTruth(s, wp);
  EXPECT_EQ(s.det.k, 4);
}

TEST(PlotsLayouts, NarrowAlleyOnOneRow) {
  WheatPlotsParams wp = test::wheatLayout(3, 1, 6, 45.0, 30000);
  wp.gapLengthM = 0.2;
  expectTruth(test::scoreLayout(wp, detectParams(6)), wp);
}

TEST(PlotsLayouts, SquarePlots) {
  WheatPlotsParams wp = test::wheatLayout(2, 4, 6, 20.0, 40000);
  wp.plotLengthM = 2.0, wp.plotWidthM = 2.0, wp.gapLengthM = 0.5, wp.gapWidthM = 0.5;
  expectTruth(test::scoreLayout(wp, detectParams(24)), wp);
}

TEST(PlotsLayouts, GapWiderThanThePlotsAcrossTwoRows) {
  WheatPlotsParams wp = test::wheatLayout(2, 2, 6, 15.0, 30000);
  wp.plotWidthM = 1.0, wp.gapWidthM = 2.0;
  expectTruth(test::scoreLayout(wp, detectParams(0)), wp);
}

TEST(PlotsLayouts, LongNarrowPlotsAcrossTheAxis) {
  WheatPlotsParams wp = test::wheatLayout(3, 2, 8, -40.0, 40000);
  wp.plotLengthM = 6.0, wp.plotWidthM = 1.0, wp.gapLengthM = 1.0, wp.gapWidthM = 0.3;
  expectTruth(test::scoreLayout(wp, detectParams(16)), wp);
}

TEST(PlotsLayouts, AnglesOverTheHalfTurn) {
  int i = 0;
  for (double a : {-90.0, -67.0, -30.0, 0.0, 37.0, 60.0, 89.0}) {
    SCOPED_TRACE("angle " + std::to_string(a));
    const WheatPlotsParams wp = test::wheatLayout(uint64_t(20 + i), 3, 4, a, 20000);
    expectTruth(test::scoreLayout(wp, detectParams(i % 2 ? 0 : 12)), wp);
    ++i;
  }
}

// No alley along the rows: plots touch there. With the count (or rows and cols) the rows are divided evenly (the boxes include the
// neighbours' edge returns, so p99 is not held to the bar); without it one long plot per row, and a note.
TEST(PlotsLayouts, TouchingPlotsAreDividedByTheCountOrReported) {
  WheatPlotsParams wp = test::wheatLayout(2, 4, 4, -5.0, 30000);
  wp.gapLengthM = 0;
  const test::LayoutScore s = test::scoreLayout(wp, detectParams(16));
  EXPECT_EQ(s.plots, 16u);
  EXPECT_LE(s.worstCentreM, 0.2);
  EXPECT_TRUE(hasNote(s.det, "divided evenly into 4 plots"));
  PlotDetectParams fixed = detectParams(16);
  fixed.rows = 4, fixed.cols = 4;
  const test::LayoutScore f = test::scoreLayout(wp, fixed);
  EXPECT_EQ(f.plots, 16u);
  EXPECT_LE(f.worstCentreM, 0.2);
  EXPECT_TRUE(hasNote(f.det, "as --rows/--cols say"));
  const test::LayoutScore e = test::scoreLayout(wp, detectParams(0));
  EXPECT_EQ(e.plots, 4u);
  EXPECT_TRUE(hasNote(e.det, "no gap repeats along the rows")) << "an unreadable layout must be reported";
}

}  // namespace
}  // namespace cc
