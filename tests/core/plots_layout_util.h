// Plot detection on a generated wheat-plots scene scored against the generator's own plots: how many plots the grid
// holds, the worst distance from a true plot's centre to the nearest detected box centre, and the mean relative
// error of the 99th-percentile height of that box against the map points' p99 (PlotTruth::p99PointsHeightM).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

#include "cropcloud/ground.h"
#include "cropcloud/plots.h"
#include "cropcloud/synth.h"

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

}  // namespace cc::test
