// Filters and the RANSAC ground on a generated 5-million-point field, each next to PCL's class on the same data
// (pcl::VoxelGrid, pcl::StatisticalOutlierRemoval, pcl::SACSegmentation), in one run. Prints ms and points/s,
// and resident memory. Never asserts. Usage: bench_ground [points] [voxel|local] (default 5,000,000; "voxel" stops
// after the voxel grids, "local" times only the local ground model, three runs: to time or profile one routine).
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <thread>

#include "cropcloud/filters.h"
#include "cropcloud/ground.h"

namespace {

// A 120 x 90 m trial: plots of 4 x 1.5 m with canopy 0.5-1.1 m, 15 % of the points on a gently sloped ground,
// 3 cm noise, 0.05 % scattered outliers.
cc::Map makeField(size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.03);
  cc::Map m;
  m.points.reserve(n);
  m.offset = {500000, 5000000, 100};
  while (m.points.size() < n) {
    const double x = 120 * u(rng), y = 90 * u(rng);
    const double ground = 0.01 * x - 0.006 * y;
    const int col = int(x / 4.8), row = int(y / 1.9);
    const bool inPlot = std::fmod(x, 4.8) < 4.0 && std::fmod(y, 1.9) < 1.5;
    double z = ground + noise(rng);
    if (u(rng) < 0.0005) z += 5 * u(rng) - 1;
    else if (inPlot && u(rng) > 0.15) z += (0.5 + 0.6 * ((col * 7 + row * 3) % 11) / 10.0) * std::sqrt(u(rng));
    m.points.emplace_back(float(x), float(y), float(z));
  }
  return m;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const cc::Map& m) {
  auto c = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  c->resize(m.size());
  for (size_t i = 0; i < m.size(); ++i) (*c)[i] = pcl::PointXYZ(m.points[i].x(), m.points[i].y(), m.points[i].z());
  return c;
}

double cpuMs() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

// Wall time, and the process CPU time of the same call (all threads): on a shared machine the CPU figure is the
// steadier one, and it is what a routine costs on one core.
double lastCpuMs = 0;
double timeMs(const std::function<void()>& f) {
  const double c0 = cpuMs();
  const auto t0 = std::chrono::steady_clock::now();
  f();
  lastCpuMs = cpuMs() - c0;
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void row(const char* what, double ms, size_t n, const std::string& result) {
  std::printf("%-40s %9.1f ms wall %9.1f ms CPU %12.0f points/s   %s\n", what, ms, lastCpuMs, n / (ms / 1000),
              result.c_str());
  std::fflush(stdout);
}

long statusKb(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(key, 0) == 0) return std::atol(line.c_str() + std::string(key).size());
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  const size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 5000000;
  std::printf("bench_ground: %zu points, %u hardware threads\n", n, std::thread::hardware_concurrency());
  const cc::Map field = makeField(n);
  const cc::Indices all = cc::allIndices(field);
  std::printf("resident after generating the map: %ld kB (%.1f bytes/point)\n", statusKb("VmRSS:"),
              statusKb("VmRSS:") * 1024.0 / n);
  auto timeLocal = [&] {
    cc::GroundModel local;
    const double ms = timeMs([&] { local = cc::fitLocalGround(field, all, {}); });
    row("cropcloud local ground (grid DTM)", ms, n,
      std::to_string(local.groundPoints) + " ground, cell " + std::to_string(local.cellM));
  };
  if (argc > 2 && std::string(argv[2]) == "local") {
    for (int run = 0; run < 3; ++run) timeLocal();
    return 0;
  }
  const auto cloud = toPcl(field);

  cc::Map voxels;
  {
    const double ms = timeMs([&] { voxels = cc::voxelGrid(field, cc::VoxelGridParams{0.05}); });
    row("cropcloud voxelGrid 0.05", ms, n,
      std::to_string(voxels.size()) + " voxels");
  };
  pcl::PointCloud<pcl::PointXYZ> pclVox;
  {
    const double ms = timeMs([&] {
        pcl::VoxelGrid<pcl::PointXYZ> vg;
        vg.setInputCloud(cloud);
        vg.setLeafSize(0.05f, 0.05f, 0.05f);
        vg.filter(pclVox);
      });
    row("pcl::VoxelGrid 0.05", ms, n, std::to_string(pclVox.size()) + " voxels");
  };
  if (argc > 2 && std::string(argv[2]) == "voxel") {
    std::printf("peak resident: %ld kB\n", statusKb("VmHWM:"));
    return 0;
  }

  cc::Indices kept;
  {
    const double ms = timeMs([&] { kept = cc::statisticalOutlierRemoval(field, all, {20, 2.0}); });
    row("cropcloud SOR k=20 std 2", ms, n,
      std::to_string(field.size() - kept.size()) + " removed");
  };
  pcl::PointCloud<pcl::PointXYZ> pclSor;
  {
    const double ms = timeMs([&] {
        pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
        sor.setInputCloud(cloud);
        sor.setMeanK(20);
        sor.setStddevMulThresh(2.0);
        sor.filter(pclSor);
      });
    row("pcl::StatisticalOutlierRemoval k=20 std 2", ms, n, std::to_string(cloud->size() - pclSor.size()) + " removed");
  };

  cc::GroundModel g;
  {
    const double ms = timeMs([&] { g = cc::fitRansacPlane(field, all, {}); });
    row("cropcloud RANSAC plane + refit 0.05", ms, n,
      std::to_string(g.groundPoints) + " inliers, n=(" + std::to_string(g.normal.x()) + "," +
          std::to_string(g.normal.y()) + "," + std::to_string(g.normal.z()) + ")");
  };
  pcl::PointIndices inl;
  pcl::ModelCoefficients coef;
  {
    const double ms = timeMs([&] {
        pcl::SACSegmentation<pcl::PointXYZ> seg;
        seg.setModelType(pcl::SACMODEL_PLANE);
        seg.setMethodType(pcl::SAC_RANSAC);
        seg.setDistanceThreshold(0.05);
        seg.setMaxIterations(1000);
        seg.setOptimizeCoefficients(true);
        seg.setInputCloud(cloud);
        seg.segment(inl, coef);
      });
    row("pcl::SACSegmentation plane 0.05", ms, n, std::to_string(inl.indices.size()) + " inliers");
  };

  timeLocal();
  std::printf("peak resident: %ld kB (%.1f bytes/point incl. the PCL copy)\n", statusKb("VmHWM:"),
              statusKb("VmHWM:") * 1024.0 / n);
  return 0;
}
