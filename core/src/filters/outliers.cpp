#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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
  if (!(params.spacingMultiple >= 0) || !std::isfinite(params.spacingMultiple))
    throwUsage("--outliers", "the multiple of the median spacing must be a finite number >= 0");
  const std::vector<double> meanDist =
      detail::meanKnnDistances(map, idx, params.k, progress, "statistical outlier removal");
  double limit = INFINITY;
  if (params.spacingMultiple > 0) {
    // The median of the positive means: points repeated k + 1 times or more (mean 0) would otherwise pull the
    // reference to 0 and drop every other point.
    std::vector<double> positive;
    positive.reserve(meanDist.size());
    for (double m : meanDist)
      if (m > 0) positive.push_back(m);
    if (!positive.empty()) {
      auto mid = positive.begin() + std::ptrdiff_t(positive.size() / 2);
      std::nth_element(positive.begin(), mid, positive.end());
      limit = params.spacingMultiple * *mid;
    }
  } else {
    // Serial sums in selection order: the same on any number of threads.
    double sum = 0, sum2 = 0;
    for (double m : meanDist) sum += m;
    const double mean = sum / double(meanDist.size());
    for (double m : meanDist) sum2 += (m - mean) * (m - mean);
    const double sd = meanDist.size() > 1 ? std::sqrt(sum2 / double(meanDist.size() - 1)) : 0.0;
    limit = mean + params.stdMultiplier * sd;
  }
  Indices kept;
  kept.reserve(idx.size());
  for (size_t q = 0; q < idx.size(); ++q)
    if (meanDist[q] <= limit) kept.push_back(idx[q]);
  return kept;
}

std::string outlierRuleText(const StatisticalOutlierParams& p) {
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  return "k " + std::to_string(p.k) + ", " +
         (p.spacingMultiple > 0 ? num(p.spacingMultiple) + " x the median spacing" : num(p.stdMultiplier) + " sd");
}

}  // namespace cc
