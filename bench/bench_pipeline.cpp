// The whole field pipeline of issue 3 on a 5-million-point wheat trial read from a LAS file: voxel grid 0.05 m,
// statistical outlier removal k = 20, RANSAC ground plane + refit, Euclidean clustering of the canopy, and heights
// with percentiles for the 112 plots. Prints wall and CPU milliseconds per stage and in total (target <= 3 s on
// the 2-core machine; PCL 1.13's classes took 21.8 s there, per the issue), and resident memory per point: after
// reading, and the peak of each stage (the map read is released once voxelised, as a batch job would). Never asserts. Usage: bench_pipeline [points] (default 5 M).
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench_util.h"
#include "cropcloud/cluster.h"
#include "cropcloud/filters.h"
#include "cropcloud/geo.h"
#include "cropcloud/ground.h"
#include "cropcloud/heights.h"
#include "cropcloud/io.h"
#include "cropcloud/synth.h"
#include "cropcloud/threads.h"

using cc::bench::Stopwatch;
using cc::bench::statusKb;

namespace {

struct Stage {
  double wall = 0, cpu = 0;
};

// Peak resident during the stage, in bytes per input point above what was resident before the whole run.
double gPoints = 1;
long gBaseKb = 0;
bool gPeakReset = false;
long gMaxPeakKb = 0;

void report(const char* name, const Stage& s, const std::string& what) {
  const long peak = statusKb("VmHWM:");
  gMaxPeakKb = std::max(gMaxPeakKb, peak);
  if (gPeakReset && peak > 0)
    std::printf("  %-34s %8.1f ms wall %8.1f ms CPU  peak %5.1f B/pt  %s\n", name, s.wall, s.cpu,
                (peak - gBaseKb) * 1024.0 / gPoints, what.c_str());
  else
    std::printf("  %-34s %8.1f ms wall %8.1f ms CPU   %s\n", name, s.wall, s.cpu, what.c_str());
  gPeakReset = cc::bench::resetPeakResident();
}

}  // namespace

int main(int argc, char** argv) {
  const size_t n = argc > 1 ? size_t(std::atof(argv[1])) : 5000000;
  const std::string path =
      (std::filesystem::temp_directory_path() / ("cc_bench_pipeline_" + std::to_string(getpid()) + ".las")).string();
  std::vector<cc::Region> plots;
  {
    cc::WheatPlotsParams wp;  // 14 x 8 plots of 4 x 1.5 m rotated 4 deg, 3 cm noise (seed 000's Kentland trial)
    wp.common.points = n;
    const cc::WheatPlotsScene scene = cc::makeWheatPlots(wp);
    cc::writeMap(scene.map, path);
    for (const cc::PlotTruth& t : scene.plots) {
      cc::Region r;
      r.id = t.id;
      r.polygons.push_back({{t.corners.begin(), t.corners.end()}, {}});
      plots.push_back(std::move(r));
    }
  }
  malloc_trim(0);
  const long baseKb = statusKb("VmRSS:");
  gBaseKb = baseKb;
  gPoints = double(n);
  gPeakReset = cc::bench::resetPeakResident();

  Stopwatch sw;
  cc::Map map = cc::readMap(path);
  std::filesystem::remove(path);
  const Stage read{sw.wallMs(), sw.cpuMsSince()};
  const double pts = double(map.size());
  gPoints = pts;
  const long loadedKb = statusKb("VmRSS:");
  std::printf("bench_pipeline: %zu points (%s), %u threads, %zu plots\n", map.size(), map.attributeNames().empty()
              ? "xyz" : ("xyz + " + std::to_string(map.attributeNames().size()) + " attributes").c_str(),
              cc::maxThreads(), plots.size());
  report("read LAS", read, "(not part of the pipeline)");

  const Stopwatch total;
  sw = Stopwatch();
  const cc::Map vox = cc::voxelGrid(map, cc::VoxelGridParams{0.05});
  map = cc::Map();  // a batch pipeline keeps only what its next stage needs: the voxels
  const Stage sVox{sw.wallMs(), sw.cpuMsSince()};
  report("voxel grid 0.05 m", sVox, std::to_string(vox.size()) + " voxels");

  sw = Stopwatch();
  const cc::Indices kept = cc::statisticalOutlierRemoval(vox, cc::allIndices(vox));
  const Stage sSor{sw.wallMs(), sw.cpuMsSince()};
  report("statistical outliers k=20 std 2", sSor, std::to_string(vox.size() - kept.size()) + " removed");

  sw = Stopwatch();
  const cc::GroundModel ground = cc::fitGroundByName(vox, kept, "ransac-plane");
  const Stage sGround{sw.wallMs(), sw.cpuMsSince()};
  report("ground: RANSAC plane + refit", sGround, std::to_string(ground.groundPoints) + " ground points");

  sw = Stopwatch();
  cc::Indices canopy;
  for (uint32_t i : kept)
    if (ground.heightOf(vox.points[i]) > 0.15) canopy.push_back(i);
  const cc::ClusterSet clusters = cc::euclideanClusters(vox, canopy, {0.075, 5, 0});
  const Stage sCluster{sw.wallMs(), sw.cpuMsSince()};
  report("canopy + Euclidean clusters 0.075", sCluster,
         std::to_string(clusters.clusters.size()) + " clusters of " + std::to_string(canopy.size()) + " points");

  sw = Stopwatch();
  const cc::XYGridIndex index(vox, &kept);
  double meanP99 = 0;
  for (const cc::Region& r : plots) meanP99 += cc::regionHeights(vox, index.inRegion(r), ground).valuesM[5];
  const Stage sPct{sw.wallMs(), sw.cpuMsSince()};
  char buf[64];
  std::snprintf(buf, sizeof buf, "mean p99 %.3f m", meanP99 / double(plots.size()));
  report("plot heights + percentiles", sPct, buf);

  const Stage all{total.wallMs(), total.cpuMsSince()};
  std::printf("  %-34s %8.1f ms wall %8.1f ms CPU   (target <= 3000 ms wall; PCL 21,800 ms)\n", "whole pipeline",
              all.wall, all.cpu);
  const long peakKb = gMaxPeakKb;
  std::printf("  resident: %.1f bytes/point after reading (above the process's %ld kB before it)\n",
              (loadedKb - baseKb) * 1024.0 / pts, baseKb);
  if (gPeakReset && peakKb > 0)
    std::printf("  resident: peak %.1f bytes/point while reading and running the pipeline (target <= 32)\n",
                (peakKb - baseKb) * 1024.0 / pts);
  return 0;
}
