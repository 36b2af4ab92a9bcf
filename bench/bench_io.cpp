// Load speed of cropcloud's readers next to PCL's own loader: a 20-million-point LAS (point format 1) and a binary
// PCD (x y z float) are generated into a scratch folder, then each is read twice (the second read is from the page
// cache) and the points per second are printed. Prints figures only; never asserts.
// Usage: bench_io [POINTS] [SCRATCH_DIR]
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <random>
#include <string>

#include "cropcloud/io.h"

namespace {

double lastCpuSeconds = 0;  // CPU time of the last secondsOf(): on a shared machine wall time says little

double secondsOf(const std::function<size_t()>& body, size_t& count) {
  const std::clock_t c0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  count = body();
  lastCpuSeconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

cc::Map syntheticField(size_t n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> xy(0.0f, 500.0f), z(0.0f, 3.0f);
  cc::Map m;
  m.offset = {500000.0, 5000000.0, 100.0};
  m.points.resize(n);
  m.gpsTime.resize(n);
  for (size_t i = 0; i < n; ++i) {
    m.points[i] = {xy(rng), xy(rng), z(rng)};
    m.gpsTime[i] = 1.0e5 + 1e-5 * static_cast<double>(i);
  }
  return m;
}

void writeBinaryPcd(const cc::Map& m, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f,
               "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
               "COUNT 1 1 1\nWIDTH %zu\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %zu\nDATA binary\n",
               m.size(), m.size());
  std::fwrite(m.points.data(), sizeof(Eigen::Vector3f), m.size(), f);
  std::fclose(f);
}

void report(const char* what, double s, size_t n) {
  std::printf("%-34s %10zu points %8.3f s wall %8.2f M points/s (cpu %.3f s: %.2f M points/s)\n", what, n, s,
              n / s / 1e6, lastCpuSeconds, n / std::max(lastCpuSeconds, 1e-9) / 1e6);
}

// One reader failing (e.g. a format not built) must not hide the other figures.
void timed(const char* what, const std::function<size_t()>& body) {
  try {
    size_t got = 0;
    const double s = secondsOf(body, got);
    report(what, s, got);
  } catch (const std::exception& e) {
    std::printf("%-34s failed: %s\n", what, e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 20000000;
  const std::string dir = argc > 2 ? argv[2] : (std::filesystem::temp_directory_path() / "cropcloud-bench-io").string();
  std::filesystem::create_directories(dir);
  const std::string las = dir + "/field.las", pcd = dir + "/field.pcd";
  try {
    {
      const cc::Map m = syntheticField(n);
      size_t dummy = 0;
      report("write LAS 1.2 pf1 (cc::writeLas)",
             secondsOf(
                 [&] {
                   cc::writeLas(m, las);
                   return m.size();
                 },
                 dummy),
             m.size());
      writeBinaryPcd(m, pcd);
    }
    for (int pass = 1; pass <= 2; ++pass) {
      std::printf("pass %d%s\n", pass, pass == 1 ? " (files may still be in the page cache from writing)" : "");
      timed("cc::readMap LAS pf1", [&] { return cc::readMap(las).size(); });
      timed("cc::readMap PCD binary", [&] { return cc::readMap(pcd).size(); });
      timed("pcl::io::loadPCDFile PointXYZ", [&] {
        pcl::PointCloud<pcl::PointXYZ> cloud;
        if (pcl::io::loadPCDFile(pcd, cloud) != 0) throw std::runtime_error("PCL could not load " + pcd);
        return cloud.size();
      });
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_io: %s\n", e.what());
    return 1;
  }
  std::filesystem::remove(las);
  std::filesystem::remove(pcd);
  return 0;
}
