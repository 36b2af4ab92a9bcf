#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/filters.h"
#include "filters/knn_grid.h"

namespace cc {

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

}  // namespace cc
