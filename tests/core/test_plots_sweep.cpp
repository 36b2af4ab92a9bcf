// The wheat bar of issue 3 (99th-percentile height mean absolute percent difference under 3 %) on many trial
// layouts, through the path `cropcloud-cli plots` takes (the field's local ground, detectPlots with the plot count,
// measurePlots with the detection's canopy threshold), against the generator's p99 of each plot's points above the
// true ground (PlotTruth::p99PointsHeightM). Layouts: the Kentland default, the two a sweep once found at 3.0-3.2 %
// (3 x 1 m plots on one row; 2 m gaps between 1 m rows), then rows 1-16, cols 1-20, angles over the half-turn,
// plot sizes and alleys drawn from a fixed seed. Point counts are small (~700 a plot) to keep it fast.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <random>
#include <string>

#include "cropcloud/ground.h"
#include "cropcloud/plots.h"
#include "cropcloud/synth.h"

namespace cc {
namespace {

struct Layout {
  int rows, cols;
  double angleDeg, lengthM, widthM, gapLengthM, gapWidthM;
  uint64_t seed;
};

std::string describe(const Layout& l) {
  char s[160];
  std::snprintf(s, sizeof s, "%dx%d plots %.2fx%.2f m, alleys %.2f/%.2f m, %.0f deg, seed %llu", l.rows, l.cols,
                l.lengthM, l.widthM, l.gapLengthM, l.gapWidthM, l.angleDeg, static_cast<unsigned long long>(l.seed));
  return s;
}

WheatPlotsParams params(const Layout& l) {
  WheatPlotsParams p;
  p.common.seed = l.seed;
  p.rows = l.rows, p.cols = l.cols, p.angleDeg = l.angleDeg;
  p.plotLengthM = l.lengthM, p.plotWidthM = l.widthM, p.gapLengthM = l.gapLengthM, p.gapWidthM = l.gapWidthM;
  p.common.points = std::clamp<size_t>(size_t(1200 * l.rows * l.cols), 12000, 300000);
  return p;
}

struct Score {
  size_t plots = 0, matched = 0;  // table rows; true plots with a box centre within kMatchM
  double worstCentreM = 0;        // over the matched plots
  double mapdPercent = 0, worstPercent = 0;
  double groundBiasM = 0;         // mean over matched plots of the table's ground_z minus the true ground there
};

// Detection is not this test's subject (test_plots_detect, test_plots_layouts): a box farther than this from a
// true centre is a missed plot, counted, and left out of the height figures.
constexpr double kMatchM = 0.3;

Score score(const Layout& l, double groundRingM) {
  const WheatPlotsScene scene = makeWheatPlots(params(l));
  const GroundModel ground = fitGroundByName(scene.map, allIndices(scene.map), "local");
  PlotDetectParams dp;
  dp.expectedCount = l.rows * l.cols;
  const PlotDetection det = detectPlots(scene.map, ground, dp);
  PlotMeasureParams mp;
  mp.canopyThresholdM = det.canopyThresholdM;
  mp.groundRingM = groundRingM;
  const PlotTable table = measurePlots(scene.map, det.grid, ground, mp, noProgress(), det.cellConfidence);
  const size_t p99 = size_t(std::find(table.percentiles.begin(), table.percentiles.end(), 99.0) -
                            table.percentiles.begin());
  Score s;
  s.plots = table.plots.size();
  const Eigen::Vector4d& gp = scene.groundPlane;
  for (const PlotTruth& t : scene.plots) {
    size_t at = 0;
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < table.plots.size(); ++i) {
      const double d = (table.plots[i].cell.centre - t.centre).norm();
      if (d < best) best = d, at = i;
    }
    if (!(best <= kMatchM)) continue;
    ++s.matched;
    s.worstCentreM = std::max(s.worstCentreM, best);
    const PlotMeasurement& m = table.plots[at];
    const double est = m.hPercentiles[p99];
    const double e = std::isfinite(est) ? 100 * std::abs(est - t.p99PointsHeightM) / t.p99PointsHeightM : 100.0;
    s.mapdPercent += e;
    s.worstPercent = std::max(s.worstPercent, e);
    // The true ground under the box centre, from the scene's plane in the map's local frame.
    const Eigen::Vector2d c = m.cell.centre - scene.map.offset.head<2>();
    const double trueZ = -(gp.x() * c.x() + gp.y() * c.y() + gp.w()) / gp.z() + scene.map.offset.z();
    s.groundBiasM += m.groundZ - trueZ;
  }
  if (s.matched) s.mapdPercent /= double(s.matched), s.groundBiasM /= double(s.matched);
  return s;
}

std::vector<Layout> layouts() {
  std::vector<Layout> v{
      {14, 8, 4.0, 4.0, 1.5, 0.8, 0.4, 1},   // the Kentland-like default
      {1, 3, 0.0, 3.0, 1.0, 0.8, 0.4, 3},    // 3 x 1 m plots on one row
      {1, 10, 30.0, 3.0, 1.0, 0.8, 0.4, 4},
      {4, 6, 10.0, 4.0, 1.0, 0.8, 2.0, 5},   // 2 m gaps between 1 m rows
      {2, 6, 15.0, 4.0, 1.0, 0.8, 2.0, 2},
      {16, 20, -33.0, 2.5, 1.2, 0.5, 0.3, 6},  // the largest trial the sweep spans
      {1, 1, 60.0, 4.0, 1.5, 0.8, 0.4, 7},   // one plot
  };
  // Drawn from a fixed engine (the stream std::mt19937_64 gives is fixed by the standard).
  std::mt19937_64 e(2026);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * double(e() >> 11) * 0x1.0p-53; };
  for (int i = 0; i < 16; ++i) {
    Layout l;
    l.rows = 1 + int(e() % 16);
    l.cols = 1 + int(e() % 20);
    l.angleDeg = std::round(uniform(-90, 90));
    l.widthM = std::round(uniform(0.8, 2.5) * 10) / 10;
    l.lengthM = std::round(uniform(l.widthM + 0.5, 6.0) * 10) / 10;
    l.gapLengthM = std::round(uniform(0.2, 2.0) * 10) / 10;
    l.gapWidthM = std::round(uniform(0.2, 2.0) * 10) / 10;
    l.seed = 100 + uint64_t(i);
    v.push_back(l);
  }
  return v;
}

TEST(PlotsSweep, P99WithinThreePercentOnEveryLayout) {
  for (const Layout& l : layouts()) {
    SCOPED_TRACE(describe(l));
    const Score s = score(l, PlotMeasureParams{}.groundRingM);
    std::cout << "[ info ] " << describe(l) << ": p99 MAPD " << s.mapdPercent << " % (worst plot " << s.worstPercent
              << " %), " << s.matched << " of " << l.rows * l.cols << " plots found\n";
    EXPECT_GE(double(s.matched), 0.98 * l.rows * l.cols) << "detection missed plots";
    EXPECT_LT(s.mapdPercent, 3.0);
  }
}

// The cause the sweep once found: a plot plane through the box's own points at ground level also takes the low
// leaves and stems there, and stands 2-2.5 cm above the soil where little soil shows (one row in bare margins,
// wide gaps between rows); the ground between the plots does not.
TEST(PlotsSweep, GroundBetweenPlotsIsTheSoilTheBoxOwnPointsLiftIt) {
  for (const Layout& l : {Layout{1, 3, 0.0, 3.0, 1.0, 0.8, 0.4, 3}, Layout{4, 6, 10.0, 4.0, 1.0, 0.8, 2.0, 5}}) {
    SCOPED_TRACE(describe(l));
    const Score ring = score(l, PlotMeasureParams{}.groundRingM), own = score(l, 0.0);
    EXPECT_LT(std::abs(ring.groundBiasM), 0.005);
    EXPECT_GT(own.groundBiasM, 0.015);
    EXPECT_GT(own.mapdPercent, 3.0);
  }
}

}  // namespace
}  // namespace cc
