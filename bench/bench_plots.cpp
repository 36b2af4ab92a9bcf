// Prints the time of the plot detection of 112 plots on a 5-million-point wheat-plots field (target < 3 s on the
// 2-core machine), of the per-plot table that follows, and of the local canopy split alone. Never asserts speed.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "cropcloud/ground.h"
#include "cropcloud/plots.h"
#include "cropcloud/synth.h"

namespace {
double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
// Process CPU seconds (every thread): the machine is shared, so wall time alone says little.
double cpuNow() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
}  // namespace

int main(int argc, char** argv) {
  cc::WheatPlotsParams wp;  // 14 x 8 = 112 plots, the Kentland trial of seed 000
  wp.common.points = argc > 1 ? size_t(std::atof(argv[1])) : 5000000;
  auto t0 = std::chrono::steady_clock::now();
  const cc::WheatPlotsScene scene = cc::makeWheatPlots(wp);
  std::printf("scene: %zu points, %zu plots (generated in %.2f s)\n", scene.map.size(), scene.plots.size(), since(t0));

  t0 = std::chrono::steady_clock::now();
  const cc::GroundModel ground = cc::fitGroundByName(scene.map, cc::allIndices(scene.map), "local");
  const double tGround = since(t0);

  cc::PlotDetectParams dp;
  dp.expectedCount = 112;
  t0 = std::chrono::steady_clock::now();
  const cc::PlotDetection det = cc::detectPlots(scene.map, ground, dp);
  const double tDetect = since(t0);

  t0 = std::chrono::steady_clock::now();
  const double c0 = cpuNow();
  cc::PlotMeasureParams mp;
  mp.canopySplit = &det.canopySplit;  // as `cropcloud-cli plots` measures after detecting
  const cc::PlotTable table = cc::measurePlots(scene.map, det.grid, ground, mp, cc::noProgress(), det.cellConfidence);
  const double tMeasure = since(t0), cMeasure = cpuNow() - c0;

  // The local canopy split alone (detectPlots reads it, measurePlots reads it again without the detection's).
  t0 = std::chrono::steady_clock::now();
  const double c1 = cpuNow();
  (void)cc::localCanopyThreshold(scene.map, ground);
  const double tSplit = since(t0), cSplit = cpuNow() - c1;

  std::printf("local ground:                 %8.3f s\n", tGround);
  std::printf("plot detection (112 plots):   %8.3f s   (target < 3 s; %zu canopy points, %zu sampled for k-means)\n",
              tDetect, det.canopyPoints, det.sampledPoints);
  std::printf("per-plot table (%zu plots):   %8.3f s   (CPU %.3f s)\n", table.plots.size(), tMeasure, cMeasure);
  std::printf("local canopy split:           %8.3f s   (CPU %.3f s)\n", tSplit, cSplit);
  std::printf("detected %d plots, %d x %d, angle %.3f deg (truth %.3f), %.3f x %.3f m, votes angle %d length %d "
              "width %d of %zu\n",
              det.occupiedCells, det.grid.rows, det.grid.cols, det.grid.angleRad * 180 / M_PI, wp.angleDeg,
              det.grid.plotLengthM, det.grid.plotWidthM, det.angleVotes, det.lengthVotes, det.widthVotes,
              det.clusterBoxes.size());
  return 0;
}
