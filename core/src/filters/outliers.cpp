#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/filters.h"
#include "filters/knn_grid.h"
#include "filters/point_grid.h"

namespace cc {
namespace {

// Runs body over [0, n) in parallel, in a few batches so progress and cancel are checked on the caller's thread.
void batched(size_t n, Progress& progress, const char* stage, const std::function<void(size_t, size_t)>& body) {
  const size_t batches = 16;
  for (size_t b = 0; b < batches; ++b) {
    const size_t lo = n * b / batches, hi = n * (b + 1) / batches;
    detail::parallelFor(hi - lo, [&](size_t a, size_t z) { body(lo + a, lo + z); });
    progress.check(double(b + 1) / batches, stage);
  }
}

}  // namespace

Indices statisticalOutlierRemoval(const Map& map, const Indices& idx, const StatisticalOutlierParams& params,
                                  Progress& progress) {
  if (idx.empty()) throwUsage("selection", "the selection is empty; no outliers to remove");
  if (params.k < 1) throwUsage("--k", "the neighbour count must be at least 1");
  if (size_t(params.k) >= idx.size())
    throwUsage("--k", "k = " + std::to_string(params.k) + " neighbours but the selection holds only " +
                          std::to_string(idx.size()) + " points", "use a smaller k");
  if (!(params.stdMultiplier >= 0) || !std::isfinite(params.stdMultiplier))
    throwUsage("--std", "the standard-deviation multiplier must be a finite number >= 0");
  const std::vector<double> meanDist =
      detail::meanKnnDistances(map, idx, params.k, progress, "statistical outlier removal");
  // Serial sums in selection order: the same on any number of threads.
  double sum = 0, sum2 = 0;
  for (double m : meanDist) sum += m;
  const double mean = sum / double(meanDist.size());
  for (double m : meanDist) sum2 += (m - mean) * (m - mean);
  const double sd = meanDist.size() > 1 ? std::sqrt(sum2 / double(meanDist.size() - 1)) : 0.0;
  const double limit = mean + params.stdMultiplier * sd;
  Indices kept;
  kept.reserve(idx.size());
  for (size_t q = 0; q < idx.size(); ++q)
    if (meanDist[q] <= limit) kept.push_back(idx[q]);
  return kept;
}

Indices radiusOutlierRemoval(const Map& map, const Indices& idx, const RadiusOutlierParams& params,
                             Progress& progress) {
  if (idx.empty()) throwUsage("selection", "the selection is empty; no outliers to remove");
  if (!(params.radiusM > 0) || !std::isfinite(params.radiusM))
    throwUsage("--radius", "the search radius must be a positive number of metres");
  if (params.minNeighbours < 0) throwUsage("--min-neighbours", "the neighbour count must be >= 0");
  const detail::PointGrid grid(map, idx, params.radiusM);
  std::vector<uint8_t> keep(grid.size(), 0);
  const float r = float(params.radiusM);
  batched(grid.size(), progress, "radius outlier removal", [&](size_t a, size_t b) {
    for (size_t s = a; s < b; ++s) {
      int count = -1;  // the point finds itself
      grid.forEachInRadius(grid.point(s), r, [&](size_t, float) { ++count; });
      keep[s] = count >= params.minNeighbours;
    }
  });
  Indices kept;
  for (uint32_t i : idx)
    if (keep[grid.slotOf(i)]) kept.push_back(i);
  return kept;
}

}  // namespace cc
