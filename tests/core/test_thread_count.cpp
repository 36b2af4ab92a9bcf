// Issue 3: "Results must not change with the thread count." Every parallel routine of the field pipeline runs on
// one wheat-plots scene with 1, 2 and 3 threads (3 > this machine's cores: more workers than chunks of work
// change the interleaving again) and must give bit-identical results.
#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

#include "cropcloud/cluster.h"
#include "cropcloud/filters.h"
#include "cropcloud/ground.h"
#include "cropcloud/heights.h"
#include "cropcloud/plots.h"
#include "cropcloud/synth.h"
#include "cropcloud/threads.h"

namespace cc {
namespace {

// Everything printed with every bit of each float/double: two runs are identical iff the texts are.
struct Fingerprint {
  std::ostringstream out;
  void bits(const void* p, size_t n) {
    const unsigned char* b = static_cast<const unsigned char*>(p);
    static const char* hex = "0123456789abcdef";
    for (size_t i = 0; i < n; ++i) out << hex[b[i] >> 4] << hex[b[i] & 15];
    out << ' ';
  }
  void d(double v) { bits(&v, sizeof v); }
  template <class T>
  void vec(const std::vector<T>& v) {
    out << v.size() << ':';
    if (!v.empty()) bits(v.data(), v.size() * sizeof(T));
    out << '\n';
  }
};

std::string runPipeline(const WheatPlotsScene& scene, unsigned threads) {
  setMaxThreads(threads);
  Fingerprint f;
  const Map& m = scene.map;
  const Indices all = allIndices(m);

  const Map vox = voxelGrid(m, all, {0.05});
  f.vec(vox.points);
  f.out << "sor ";
  f.vec(statisticalOutlierRemoval(m, all));
  f.out << "radius ";
  f.vec(radiusOutlierRemoval(m, all, {0.1, 5}));

  const GroundModel plane = fitGroundByName(m, all, "ransac-plane");
  f.d(plane.normal.x()), f.d(plane.normal.y()), f.d(plane.normal.z()), f.d(plane.d);
  const GroundModel local = fitGroundByName(m, all, "local");
  f.vec(local.gridZ);
  f.vec(local.isGround);

  Indices canopy;
  for (uint32_t i : all)
    if (local.heightOf(m.points[i]) > 0.2) canopy.push_back(i);
  const ClusterSet cs = euclideanClusters(m, canopy, {0.075, 5, 0});
  f.out << "clusters " << cs.clusters.size() << '\n';
  for (const Indices& c : cs.clusters) f.vec(c);
  KMeansParams kp;
  kp.k = int(scene.plots.size());
  const KMeansResult km = kMeans(m, canopy, kp);
  f.vec(km.labels);
  for (const auto& c : km.centres) f.d(c.x()), f.d(c.y()), f.d(c.z());
  f.d(km.inertia);

  PlotDetectParams dp;
  dp.expectedCount = int(scene.plots.size());
  const PlotDetection det = detectPlots(m, local, dp);
  f.d(det.grid.angleRad), f.d(det.grid.plotLengthM), f.d(det.grid.plotWidthM);
  const PlotTable table = measurePlots(m, det.grid, local);
  for (const PlotMeasurement& p : table.plots) {
    f.out << p.nPoints << ' ' << p.nCanopyPoints << ' ';
    f.d(p.hMax), f.d(p.hMean);
    f.vec(p.hPercentiles);
  }
  f.vec(regionHeights(m, canopy, local).valuesM);
  setMaxThreads(0);
  return f.out.str();
}

TEST(ThreadCount, FieldPipelineIsBitIdenticalOnOneTwoAndThreeThreads) {
  WheatPlotsParams wp;
  wp.common.points = 300000;  // ~19 chunks of parallel work: enough for every thread to take several
  const WheatPlotsScene scene = makeWheatPlots(wp);
  const std::string one = runPipeline(scene, 1);
  ASSERT_GT(one.size(), 1000u);
  for (unsigned t : {2u, 3u}) {
    const std::string other = runPipeline(scene, t);
    EXPECT_TRUE(one == other) << "results differ between 1 and " << t << " threads";
  }
}

TEST(ThreadCount, SetMaxThreadsOverridesAndZeroRestoresTheDefault) {
  const unsigned def = maxThreads();
  EXPECT_GE(def, 1u);
  setMaxThreads(5);
  EXPECT_EQ(maxThreads(), 5u);
  setMaxThreads(0);
  EXPECT_EQ(maxThreads(), def);
}

}  // namespace
}  // namespace cc
