// Benchmarks of the traits module on a 5-million-point field and a 380,000-point potted plant, next to PCL's
// own classes on the same data in one run. Prints figures (process CPU milliseconds: every thread's time, so a
// parallel routine shows what it costs on one core); asserts nothing.
#include <pcl/ml/kmeans.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "cropcloud/cluster.h"
#include "cropcloud/geo.h"
#include "cropcloud/heights.h"
#include "cropcloud/traits.h"
#ifdef CC_HAVE_FILTERS
#include "cropcloud/filters.h"
#endif

using namespace cc;


namespace {

// CPU time of the process: the machine is shared, so wall time overstates what a routine costs; summed over
// threads it is the one-core figure for the parallel outlier removal too.
struct CpuClock {
  using time_point = double;
  static double now() {
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
  }
};
double msSince(double t0) { return CpuClock::now() - t0; }

// A wheat-like trial: 12 x 10 plots of 4 x 1.5 m with 0.8 / 0.4 m alleys on a gently sloping ground; canopy
// points fill each plot up to its height (denser near the top, as a UAV sees it).
struct Field {
  Map map;
  Indices canopy;
  std::vector<Region> plots;
  GroundModel ground;
};

Field makeField(size_t total, size_t canopyPoints, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  std::normal_distribution<double> N(0, 0.01);
  const int rows = 12, cols = 10;
  const double L = 4.0, W = 1.5, gl = 0.8, gw = 0.4;
  const double fieldX = cols * (L + gl), fieldY = rows * (W + gw);
  const Eigen::Vector3d origin(500000, 5000000, 100);
  auto groundZ = [](double x, double y) { return 0.01 * x - 0.006 * y; };
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(total);
  Field f;
  std::vector<double> heights(rows * cols);
  for (auto& h : heights) h = 0.5 + 0.6 * U(rng);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      Region reg;
      reg.id = "R" + std::to_string(r + 1) + "C" + std::to_string(c + 1);
      const double x0 = c * (L + gl) + gl / 2, y0 = r * (W + gw) + gw / 2;
      reg.polygons.push_back(
          {{{x0 + origin.x(), y0 + origin.y()}, {x0 + L + origin.x(), y0 + origin.y()},
            {x0 + L + origin.x(), y0 + W + origin.y()}, {x0 + origin.x(), y0 + W + origin.y()}},
           {}});
      f.plots.push_back(reg);
    }
  for (size_t i = 0; i < canopyPoints; ++i) {
    const int p = int(U(rng) * rows * cols) % (rows * cols);
    const int r = p / cols, c = p % cols;
    const double x = c * (L + gl) + gl / 2 + U(rng) * L, y = r * (W + gw) + gw / 2 + U(rng) * W;
    const double h = heights[p] * (1 - 0.6 * U(rng) * U(rng));
    pts.push_back(origin + Eigen::Vector3d(x, y, groundZ(x, y) + h + N(rng)));
  }
  while (pts.size() < total) {
    const double x = U(rng) * fieldX, y = U(rng) * fieldY;
    pts.push_back(origin + Eigen::Vector3d(x, y, groundZ(x, y) + N(rng)));
  }
  f.map = mapFromOriginal(pts);
  f.canopy.resize(canopyPoints);
  for (size_t i = 0; i < canopyPoints; ++i) f.canopy[i] = uint32_t(i);
  // z = 0.01 x - 0.006 y in scene coordinates, i.e. in the map's local frame shifted by origin - offset.
  const Eigen::Vector3d s = origin - f.map.offset;
  f.ground = planeModel({-0.01, 0.006, 1}, -(s.z() - 0.01 * s.x() + 0.006 * s.y()), "known");
  return f;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const Map& m, const Indices& idx) {
  auto c = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  c->reserve(idx.size());
  for (uint32_t i : idx) c->push_back(pcl::PointXYZ(m.points[i].x(), m.points[i].y(), m.points[i].z()));
  return c;
}

void benchField(bool withPcl) {
  std::printf("== field: 5,000,000 points, 1,300,000 canopy points, 120 plots\n");
  auto t0 = CpuClock::now();
  const Field f = makeField(5000000, 1300000, 42);
  std::printf("  (generated in %.0f ms)\n", msSince(t0));

  EuclideanClusterParams ep;
  ep.toleranceM = 0.075;
  ep.minPoints = 5;
  t0 = CpuClock::now();
  const ClusterSet cs = euclideanClusters(f.map, f.canopy, ep);
  const double tEuc = msSince(t0);
  std::printf("  euclidean clusters (tol 0.075 m): %8.1f ms  -> %zu clusters (target <= 500 ms)\n", tEuc,
              cs.clusters.size());

  KMeansParams kp;
  kp.k = 120;
  t0 = CpuClock::now();
  const KMeansResult km = kMeans(f.map, f.canopy, kp);
  const double tKm = msSince(t0);
  std::printf("  k-means k=120 (XY):               %8.1f ms  -> %d iterations, converged %d (target <= 1000 ms)\n",
              tKm, km.iterations, int(km.converged));

  // Percentiles for 120 plots: region lookup through a grid index built once, then heights + 7 percentiles.
  t0 = CpuClock::now();
  const XYGridIndex grid(f.map);
  const double tGrid = msSince(t0);
  t0 = CpuClock::now();
  std::vector<Indices> plotIdx;
  for (const Region& r : f.plots) plotIdx.push_back(grid.inRegion(r));
  const double tLookup = msSince(t0);
  t0 = CpuClock::now();
  double sink = 0;
  for (const Indices& idx : plotIdx) sink += regionHeights(f.map, idx, f.ground).valuesM[5];
  const double tPct = msSince(t0);
  std::printf("  percentiles for 120 plots:        %8.1f ms  (+ region lookup %.1f ms, grid index build %.1f ms;"
              " target <= 100 ms) [mean p99 %.3f m]\n",
              tPct, tLookup, tGrid, sink / 120);
  // The same 120 rows from the map and the polygons in one call (no index to build): CPU of all threads and wall.
  const auto w0 = std::chrono::steady_clock::now();
  t0 = CpuClock::now();
  const std::vector<HeightStats> rows = regionsHeights(f.map, f.plots, f.ground);
  const double tRows = msSince(t0);
  const double wRows = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count();
  double sinkRows = 0;
  for (const HeightStats& s : rows) sinkRows += s.valuesM[5];
  std::printf("  regionsHeights, 120 plots:        %8.1f ms  (wall %.1f ms; lookup + heights + percentiles;"
              " target <= 100 ms) [mean p99 %.3f m]\n",
              tRows, wRows, sinkRows / 120);

  if (!withPcl) return;
  auto cloud = toPcl(f.map, f.canopy);
  t0 = CpuClock::now();
  auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ece;
  ece.setClusterTolerance(0.075);
  ece.setMinClusterSize(5);
  ece.setMaxClusterSize(int(f.canopy.size()));
  ece.setSearchMethod(tree);
  ece.setInputCloud(cloud);
  std::vector<pcl::PointIndices> pclClusters;
  ece.extract(pclClusters);
  const double tPclEuc = msSince(t0);
  std::printf("  PCL EuclideanClusterExtraction:   %8.1f ms  -> %zu clusters (ours %.1fx faster)\n", tPclEuc,
              pclClusters.size(), tPclEuc / tEuc);

  pcl::Kmeans pk(unsigned(f.canopy.size()), 2);
  std::vector<pcl::Kmeans::Point> data(f.canopy.size());
  for (size_t i = 0; i < f.canopy.size(); ++i) data[i] = {f.map.points[i].x(), f.map.points[i].y()};
  t0 = CpuClock::now();
  pk.setClusterSize(120);
  pk.setInputData(data);
  pk.kMeans();
  const double tPclKm = msSince(t0);
  std::printf("  PCL pcl::Kmeans k=120:            %8.1f ms  (ours %.1fx faster)\n", tPclKm, tPclKm / tKm);
}

// A potted lettuce: floor disc, pot wall, a dome-shaped head; 380,000 points as seed 001's scans.
void benchPlant() {
  std::printf("== per-plant pipeline: one potted plant of 380,000 points (seed 001: 12,628 ms per plant)\n");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  std::normal_distribution<double> N(0, 0.002);
  std::vector<Eigen::Vector3d> pts;
  const Eigen::Vector3d o(500000, 5000000, 50);
  const double potH = 0.12, potR = 0.08, plantR = 0.15, plantH = 0.18;
  for (int i = 0; i < 100000; ++i) {
    const double r = 0.4 * std::sqrt(U(rng)), a = 2 * M_PI * U(rng);
    if (r < potR) continue;
    pts.push_back(o + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), N(rng)));
  }
  for (int i = 0; i < 40000; ++i) {
    const double a = 2 * M_PI * U(rng);
    pts.push_back(o + Eigen::Vector3d(potR * std::cos(a), potR * std::sin(a), potH * U(rng)));
  }
  while (pts.size() < 380000) {
    const double r = plantR * std::sqrt(U(rng)), a = 2 * M_PI * U(rng);
    const double top = plantH * std::sqrt(std::max(0.0, 1 - (r / plantR) * (r / plantR)));
    pts.push_back(o + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), potH + top * (0.7 + 0.3 * U(rng)) + N(rng)));
  }
  const Map m = mapFromOriginal(pts);
  const auto tStart = CpuClock::now();
  auto t0 = tStart;
  Indices all = allIndices(m);
#ifdef CC_HAVE_FILTERS
  all = statisticalOutlierRemoval(m, all);
  std::printf("  statistical outlier removal:  %8.1f ms\n", msSince(t0));
  t0 = CpuClock::now();
  GroundModel g = fitGroundByName(m, all, "ransac-plane");
  std::printf("  ground (ransac-plane):        %8.1f ms\n", msSince(t0));
  t0 = CpuClock::now();
  const LevelResult lv = level(m, all, g);
  const Map& work = lv.map;
  g = planeModel({0, 0, 1}, -lv.pivot.z(), "levelled");  // the pivot lies on the plane, which is now level
  std::printf("  levelling:                    %8.1f ms\n", msSince(t0));
#else
  // Hook: outlier removal, ground fitting and levelling come from the ground helper's filters.h/ground.h and are
  // timed here once they are on main (CC_HAVE_FILTERS); until then the known floor plane stands in.
  const Map& work = m;
  const GroundModel g = planeModel({0, 0, 1}, -(o.z() - m.offset.z()), "known floor");
  std::printf("  outlier removal, ground, levelling: not timed (filters/ground not linked yet)\n");
#endif
  t0 = CpuClock::now();
  Indices above;
  for (uint32_t i : all)
    if (g.heightOf(work.points[i]) > potH + 0.01) above.push_back(i);
  std::printf("  canopy selection:             %8.1f ms (%zu points)\n", msSince(t0), above.size());
  t0 = CpuClock::now();
  EuclideanClusterParams ep;
  ep.toleranceM = 0.01;
  const ClusterSet cs = euclideanClusters(work, above, ep);
  std::printf("  euclidean clustering:         %8.1f ms (%zu clusters)\n", msSince(t0), cs.clusters.size());
  t0 = CpuClock::now();
  size_t big = 0;
  for (size_t c = 1; c < cs.clusters.size(); ++c)
    if (cs.clusters[c].size() > cs.clusters[big].size()) big = c;
  PlantTraitsParams tp;
  tp.potHeightM = potH;
  tp.computeVolume = false;
  const PlantTraits t = plantTraits(work, cs.clusters.at(big), g, tp);
  std::printf("  height + crown width + area:  %8.1f ms (h %.3f m, width %.3f m)\n", msSince(t0), t.heightM,
              t.crownWidthM);
  const double total = msSince(tStart);
  t0 = CpuClock::now();
  std::vector<Eigen::Vector3d> pv;
  for (uint32_t i : cs.clusters[big]) pv.push_back(work.points[i].cast<double>());
  const double vol = convexHullVolume(pv);
  std::printf("  (3D hull volume, extra:       %8.1f ms, %.5f m3)\n", msSince(t0), vol);
  std::printf("  per-plant pipeline total:     %8.1f ms  -> %.0fx faster than 12,628 ms (target >= 50x)\n", total,
              12628.0 / total);
}

}  // namespace

int main(int argc, char** argv) {
  bool withPcl = true;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--no-pcl") == 0) withPcl = false;
  benchField(withPcl);
  benchPlant();
  return 0;
}
