// Ground models on the real airborne files of ../shared/data/real, scored against the providers' class 2:
// recall = share of their class-2 points called ground; specificity = share of the points more than 1 m above a
// TIN of their class-2 points (ground_truth_tin.h) called non-ground. PCL's progressive morphological filter
// (default-like parameters scaled to the file's unit) is scored on the same points. Never asserts.
// Usage: bench_ground_real [DATA_DIR] (default: the configured ../shared/data/real).
#include <pcl/filters/extract_indices.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/progressive_morphological_filter.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cropcloud/ground.h"
#include "cropcloud/io.h"
#include "ground_truth_tin.h"

#ifndef CC_REAL_DATA_DIR
#define CC_REAL_DATA_DIR ""
#endif

namespace {

struct File {
  const char* path;
  double unitsPerMetre;  // 1 for metres, 3.2808 for (international or US survey) feet
};

std::vector<uint8_t> pclPmf(const cc::Map& m, double unitsPerMetre) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(m.size());
  for (size_t i = 0; i < m.size(); ++i) (*cloud)[i] = pcl::PointXYZ(m.points[i].x(), m.points[i].y(), m.points[i].z());
  pcl::ProgressiveMorphologicalFilter<pcl::PointXYZ> pmf;
  pmf.setInputCloud(cloud);
  // The PCL tutorial's values (metres), converted to the file's unit.
  pmf.setMaxWindowSize(20);
  pmf.setSlope(1.0f);
  pmf.setInitialDistance(float(0.5 * unitsPerMetre));
  pmf.setMaxDistance(float(3.0 * unitsPerMetre));
  pmf.setCellSize(float(1.0 * unitsPerMetre));
  pcl::Indices ground;
  pmf.extract(ground);
  std::vector<uint8_t> g(m.size(), 0);
  for (int i : ground) g[size_t(i)] = 1;
  return g;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : CC_REAL_DATA_DIR;
  const File files[] = {{"lidr-topography/Topography.las", 1},
                        {"chablais3-forest-inventory/las_chablais3.las", 1},
                        {"autzen-als/autzen_trim.las", 3.2808},
                        {"autzen-als/autzen_trim_7.las", 3.2808},
                        {"pdal-4_6-crop/4_6_crop.las", 3.2808},
                        {"lidr-megaplot/Megaplot.las", 1},
                        {"lidr-mixedconifer/MixedConifer.las", 1}};
  std::printf("%-46s %-13s %8s %8s %8s %9s\n", "file", "model", "recall", "spec.", "ground", "ms");
  for (const File& f : files) {
    const std::string path = dir + "/" + f.path;
    if (!std::filesystem::exists(path)) {
      std::printf("%-46s (missing, skipped)\n", f.path);
      continue;
    }
    const cc::Map m = cc::readMap(path);
    if (!m.hasClassification()) continue;
    const cc::bench::GroundTin tin = cc::bench::class2Tin(m);
    const cc::Indices all = cc::allIndices(m);
    auto report = [&](const char* name, const std::vector<uint8_t>& isGround, double ms) {
      const auto s = cc::bench::scoreGround(m, isGround, tin, f.unitsPerMetre);
      size_t n = 0;
      for (uint8_t v : isGround) n += v;
      std::printf("%-46s %-13s %8.3f %8.3f %8zu %9.1f\n", f.path, name, s.recall, s.specificity, n, ms);
    };
    for (const std::string& method : {"local", "ransac-plane", "weighted-sum"}) {
      const auto t0 = std::chrono::steady_clock::now();
      try {
        const cc::GroundModel g = cc::fitGroundByName(m, all, method);
        report(method.c_str(), g.isGround,
               std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      } catch (const std::exception& e) {
        std::printf("%-46s %-13s failed: %s\n", f.path, method.c_str(), e.what());
      }
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto pmf = pclPmf(m, f.unitsPerMetre);
    report("pcl-pmf", pmf, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return 0;
}
