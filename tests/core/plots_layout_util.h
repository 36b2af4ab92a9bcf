// Plot detection on a generated wheat-plots scene scored against the generator's own plots: how many plots the grid
// holds, the worst distance from a true plot's centre to the nearest detected box centre, and the mean relative
// error of the 99th-percentile height of that box against the map points' p99 (PlotTruth::p99PointsHeightM).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "cropcloud/ground.h"
#include "cropcloud/plots.h"
#include "cropcloud/synth.h"
#include "plots_test_util.h"

namespace cc::test {

struct LayoutScore {
  PlotDetection det;
  size_t plots = 0;             // enabled cells of the grid
  double worstCentreM = 0;      // over true plots: distance to the nearest detected box centre
  double meanRelP99Error = 0;   // over true plots, against the box nearest to each
};

// The scene's true ground plane, so the score measures the detection and the extraction alone.
inline LayoutScore scoreLayout(const WheatPlotsParams& wp, const PlotDetectParams& dp) {
  const WheatPlotsScene scene = makeWheatPlots(wp);
  const Eigen::Vector4d& gp = scene.groundPlane;
  const GroundModel ground = planeModel(gp.head<3>(), gp.w(), "truth-plane");
  LayoutScore s;
  s.det = detectPlots(scene.map, ground, dp);
  const PlotTable table = measurePlots(scene.map, s.det.grid, ground);
  const size_t p99 = size_t(std::find(table.percentiles.begin(), table.percentiles.end(), 99.0) -
                            table.percentiles.begin());
  s.plots = table.plots.size();
  if (table.plots.empty() || p99 >= table.percentiles.size()) {
    s.worstCentreM = s.meanRelP99Error = std::numeric_limits<double>::infinity();
    return s;
  }
  for (const PlotTruth& t : scene.plots) {
    double best = std::numeric_limits<double>::infinity();
    size_t at = 0;
    for (size_t i = 0; i < table.plots.size(); ++i) {
      const auto& c = table.plots[i].cell.corners;
      const Eigen::Vector2d centre = 0.25 * (c[0] + c[1] + c[2] + c[3]);
      const double d = (centre - t.centre).norm();
      if (d < best) best = d, at = i;
    }
    s.worstCentreM = std::max(s.worstCentreM, best);
    const double est = table.plots[at].hPercentiles[p99];
    s.meanRelP99Error += std::isfinite(est) ? std::abs(est - t.p99PointsHeightM) / t.p99PointsHeightM : 1.0;
  }
  s.meanRelP99Error /= double(scene.plots.size());
  return s;
}

// Detection and table on a scene scored against its truth by box overlap (plots_test_util.h's IoU, written apart
// from core): every true plot's best box, every box's best true plot, and the p99 of each true plot's best box
// against PlotTruth::p99PointsHeightM (a plot without a box counts 100 %). The path `cropcloud-cli plots` takes:
// detectPlots, then measurePlots with the detection's threshold and confidence.
struct TrialScore {
  PlotDetection det;
  PlotTable table;
  double worstTruthIoU = 1, worstBoxIoU = 1;
  double mapdPercent = 0, worstPercent = 0;  // p99: mean and worst absolute percent difference over true plots
  std::string worstPlot;                     // the true plot of worstPercent
};

inline TrialScore scoreTrial(const WheatPlotsScene& scene, const GroundModel& ground, const PlotDetectParams& dp) {
  TrialScore s;
  s.det = detectPlots(scene.map, ground, dp);
  PlotMeasureParams mp;
  mp.canopyThresholdM = s.det.canopyThresholdM;
  mp.canopySplit = &s.det.canopySplit;
  s.table = measurePlots(scene.map, s.det.grid, ground, mp, noProgress(), s.det.cellConfidence);
  const size_t p99 = size_t(std::find(s.table.percentiles.begin(), s.table.percentiles.end(), 99.0) -
                            s.table.percentiles.begin());
  for (const PlotTruth& t : scene.plots) {
    double best = 0;
    const PlotMeasurement* at = nullptr;
    for (const PlotMeasurement& m : s.table.plots) {
      const double iou = quadIoU(t.corners, m.cell.corners);
      if (iou > best) best = iou, at = &m;
    }
    s.worstTruthIoU = std::min(s.worstTruthIoU, best);
    const double est = at && p99 < at->hPercentiles.size() ? at->hPercentiles[p99] : NAN;
    const double e = std::isfinite(est) ? 100 * std::abs(est - t.p99PointsHeightM) / t.p99PointsHeightM : 100.0;
    s.mapdPercent += e / double(scene.plots.size());
    if (e >= s.worstPercent) s.worstPercent = e, s.worstPlot = t.id;
  }
  for (const PlotMeasurement& m : s.table.plots) {
    double best = 0;
    for (const PlotTruth& t : scene.plots) best = std::max(best, quadIoU(t.corners, m.cell.corners));
    s.worstBoxIoU = std::min(s.worstBoxIoU, best);
  }
  return s;
}

}  // namespace cc::test
