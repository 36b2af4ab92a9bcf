// Neighbourhood routines on a dense close-range scan (issue 14, item 4): a ~9 cm seedling scanned at 0.1-0.2 mm
// detail over a small soil patch, ~340,000 points, 1 % of them scattered outliers. Times weighted-sum soil
// segmentation (seed 003's 150 mm radius and a smaller one), statistical and radius outlier removal, and prints
// wall and process-CPU seconds (the machine is shared: CPU is what a routine costs, summed over threads).
// Never asserts. Usage: bench_dense [points] [outlier fraction] (default 340000 0.01).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>

#include "bench_util.h"
#include "cropcloud/filters.h"
#include "cropcloud/ground.h"
#include "cropcloud/threads.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

// Soil patch 8 x 8 cm with 1 mm relief; a stem of radius 1 mm up to 6 cm; two cotyledons at 3.5 cm and four
// curved leaves up to 9 cm; every surface sampled uniformly at random with 0.05 mm jitter. Shares: 45 % soil,
// 5 % stem, 50 % leaves (about 0.12 mm spacing on the leaves, 0.18 mm on the soil).
cc::Map makeSeedling(size_t n, double outlierFraction, uint64_t seed = 7) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> jitter(0, 0.00005);
  cc::Map m;
  m.offset = {500000, 5000000, 100};
  m.points.reserve(n);
  auto add = [&](double x, double y, double z) {
    m.points.emplace_back(float(x + jitter(rng)), float(y + jitter(rng)), float(z + jitter(rng)));
  };
  auto soilZ = [](double x, double y) { return 0.001 * std::sin(90 * x) * std::cos(70 * y); };
  const size_t outliers = size_t(double(n) * outlierFraction), surface = n - outliers;
  for (size_t i = 0; i < surface; ++i) {
    const double r = u(rng);
    if (r < 0.45) {
      const double x = 0.08 * u(rng) - 0.04, y = 0.08 * u(rng) - 0.04;
      add(x, y, soilZ(x, y));
    } else if (r < 0.50) {
      const double a = 2 * kPi * u(rng), z = 0.06 * u(rng);
      add(0.001 * std::cos(a), 0.001 * std::sin(a), z);
    } else {
      // Leaf k: an ellipse along its azimuth, rising then drooping; cotyledons (k < 2) small and low.
      const int k = int(6 * u(rng));
      const double az = k * 2.1 + 0.4, len = k < 2 ? 0.012 : 0.035, wid = k < 2 ? 0.005 : 0.012;
      const double base = k < 2 ? 0.035 : 0.05 + 0.008 * (k - 2);
      double s, t;
      do s = u(rng), t = 2 * u(rng) - 1;
      while (t * t > 4 * s * (1 - s));  // inside the leaf outline
      const double along = len * s, across = 0.5 * wid * t;
      const double z = base + 0.5 * along - 0.9 * along * along / len + 0.002 * t * t;
      add(along * std::cos(az) - across * std::sin(az), along * std::sin(az) + across * std::cos(az), z);
    }
  }
  for (size_t i = 0; i < outliers; ++i) add(0.12 * u(rng) - 0.06, 0.12 * u(rng) - 0.06, 0.1 * u(rng) - 0.005);
  return m;
}

void row(const char* what, const std::function<std::string()>& f) {
  const cc::bench::Stopwatch t;
  const std::string note = f();
  std::printf("  %-44s %8.3f s wall %8.3f s CPU   %s\n", what, t.wallMs() / 1e3, t.cpuMsSince() / 1e3, note.c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const size_t n = argc > 1 ? size_t(std::atof(argv[1])) : 340000;
  const double outliers = argc > 2 ? std::atof(argv[2]) : 0.01;
  const cc::Map m = makeSeedling(n, outliers);
  const cc::Indices all = cc::allIndices(m);
  std::printf("dense seedling: %zu points (%.1f %% outliers), %u threads\n", m.size(), 100 * outliers,
              cc::maxThreads());
  for (double radius : {0.15, 0.05, 0.01}) {
    const std::string what = "weighted-sum radius " + std::to_string(int(radius * 1000)) + " mm";
    row(what.c_str(), [&] {
      cc::WeightedSumParams p;
      p.radiusM = radius;
      p.gridCellM = 0.005;
      const cc::GroundModel g = cc::fitWeightedSum(m, all, p);
      return std::to_string(g.groundPoints) + " soil points";
    });
  }
  row("statistical outliers k=20 std 2", [&] {
    return std::to_string(m.size() - cc::statisticalOutlierRemoval(m, all, {20, 2.0}).size()) + " removed";
  });
  for (auto [radius, minN] : {std::pair{0.04, 15}, {0.005, 15}, {0.001, 10}}) {
    const std::string what =
        "radius outliers r=" + std::to_string(radius * 1000).substr(0, 4) + " mm n=" + std::to_string(minN);
    row(what.c_str(), [&] {
      return std::to_string(m.size() - cc::radiusOutlierRemoval(m, all, {radius, minN}).size()) + " removed";
    });
  }
  return 0;
}
