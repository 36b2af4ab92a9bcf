// Interim region heights until the heights module lands; see the report.
#include "plots/plot_heights.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cc::plots_detail {

RegionHeightStats regionHeightStats(std::vector<double> h, const std::vector<double>& ps) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  RegionHeightStats s{nan, nan, std::vector<double>(ps.size(), nan)};
  if (h.empty()) return s;
  s.max = *std::max_element(h.begin(), h.end());
  double sum = 0;
  for (double v : h) sum += v;
  s.mean = sum / double(h.size());
  for (size_t i = 0; i < ps.size(); ++i) {
    const double rank = ps[i] / 100.0 * double(h.size() - 1);
    const size_t lo = size_t(std::floor(rank));
    std::nth_element(h.begin(), h.begin() + long(lo), h.end());
    const double a = h[lo];
    const double b = lo + 1 < h.size() ? *std::min_element(h.begin() + long(lo) + 1, h.end()) : a;
    s.percentiles[i] = a + (rank - double(lo)) * (b - a);
  }
  return s;
}

}  // namespace cc::plots_detail
