// Interim k-means (Lloyd's iterations, k-means++ seeding) until the cluster module's kMeans lands; see the report.
#include <algorithm>
#include <limits>
#include <random>

#include "cropcloud/error.h"
#include "plots/plot_kmeans.h"

namespace cc::plots_detail {

std::vector<int> kmeansLabels(const std::vector<Eigen::Vector2d>& pts, int k, uint64_t seed, bool plusPlus,
                              int maxIterations, Progress& progress) {
  const size_t n = pts.size();
  if (k < 1 || size_t(k) > n) throwUsage("k-means", "k = " + std::to_string(k) + " but only " + std::to_string(n) +
                                                        " points");
  std::mt19937_64 rng(seed);
  std::vector<Eigen::Vector2d> c;
  c.reserve(k);
  std::vector<double> d2(n, std::numeric_limits<double>::infinity());
  if (plusPlus) {
    c.push_back(pts[std::uniform_int_distribution<size_t>(0, n - 1)(rng)]);
    while (int(c.size()) < k) {
      double sum = 0;
      for (size_t i = 0; i < n; ++i) {
        d2[i] = std::min(d2[i], (pts[i] - c.back()).squaredNorm());
        sum += d2[i];
      }
      double r = std::uniform_real_distribution<double>(0, sum)(rng);
      size_t pick = n - 1;
      for (size_t i = 0; i < n; ++i) {
        r -= d2[i];
        if (r <= 0) {
          pick = i;
          break;
        }
      }
      c.push_back(pts[pick]);
    }
  } else {
    std::vector<size_t> idx(n);
    for (size_t i = 0; i < n; ++i) idx[i] = i;
    for (int j = 0; j < k; ++j) {
      std::swap(idx[j], idx[j + std::uniform_int_distribution<size_t>(0, n - 1 - j)(rng)]);
      c.push_back(pts[idx[j]]);
    }
  }
  std::vector<int> label(n, -1);
  for (int it = 0; it < maxIterations; ++it) {
    progress.check(double(it) / maxIterations, "k-means");
    bool changed = false;
    for (size_t i = 0; i < n; ++i) {
      int best = 0;
      double bd = std::numeric_limits<double>::infinity();
      for (int j = 0; j < k; ++j) {
        const double d = (pts[i] - c[j]).squaredNorm();
        if (d < bd) bd = d, best = j;
      }
      if (label[i] != best) label[i] = best, changed = true;
    }
    if (!changed) break;
    std::vector<Eigen::Vector2d> sum(k, Eigen::Vector2d::Zero());
    std::vector<size_t> cnt(k, 0);
    for (size_t i = 0; i < n; ++i) sum[label[i]] += pts[i], ++cnt[label[i]];
    for (int j = 0; j < k; ++j)
      if (cnt[j] > 0) c[j] = sum[j] / double(cnt[j]);
  }
  return label;
}

}  // namespace cc::plots_detail
