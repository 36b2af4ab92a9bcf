// Region height statistics of a plot's points above its ground (seed 000: max, mean, percentiles 50..99.5).
#pragma once
#include <vector>

namespace cc {

struct RegionHeightStats {
  double max, mean;
  std::vector<double> percentiles;  // NaN when there are no heights
};

namespace plots_detail {
// Percentiles by linear interpolation between order statistics (rank p/100 * (n-1)), O(n) selection per percentile.
RegionHeightStats regionHeightStats(std::vector<double> h, const std::vector<double>& percentiles);
}  // namespace plots_detail

}  // namespace cc
