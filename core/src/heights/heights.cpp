#include "cropcloud/heights.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "cropcloud/error.h"

namespace cc {

namespace {

void checkPercentiles(const std::vector<double>& p) {
  for (double q : p)
    if (!std::isfinite(q) || q < 0 || q > 100)
      throwUsage("percentiles", "percentile " + std::to_string(q) + " is outside [0, 100]");
}

}  // namespace

std::vector<double> percentilesLinear(std::vector<float>& values, const std::vector<double>& p) {
  checkPercentiles(p);
  const size_t n = values.size();
  if (n == 0) throwUsage("selection", "no points to take percentiles of", "the region holds no points");
  // Visit the percentiles in ascending order so each selection works on the range right of the previous one.
  std::vector<size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return p[a] < p[b]; });
  std::vector<double> out(p.size());
  // Invariant: values[0..lo) are each <= every value of values[lo..n), and values[lo - 1] is order statistic lo-1.
  size_t lo = 0;
  auto select = [&](size_t k) -> double {
    if (k >= lo) {
      std::nth_element(values.begin() + lo, values.begin() + k, values.end());
      lo = k + 1;
    }
    return values[k];  // k < lo only when k == lo - 1: percentiles come in ascending order
  };
  for (size_t oi : order) {
    const double h = double(n - 1) * p[oi] / 100.0;
    const size_t k = std::min(size_t(std::floor(h)), n - 1);
    const double frac = h - double(k);
    const double a = select(k);
    double b = a;
    if (frac > 0 && k + 1 < n) {
      // The next order statistic is the minimum of the range right of k.
      b = *std::min_element(values.begin() + k + 1, values.end());
    }
    out[oi] = a + frac * (b - a);
  }
  return out;
}

HeightStats heightStatsOfValues(std::vector<float>& values, const HeightStatsParams& params) {
  checkPercentiles(params.percentiles);
  if (!std::isfinite(params.potHeightM)) throwUsage("pot-height", "the pot height is not finite");
  if (values.empty()) throwUsage("selection", "no points to take heights of", "the region holds no points");
  HeightStats s;
  s.count = values.size();
  double sum = 0, mx = -HUGE_VAL, mn = HUGE_VAL;
  for (float v : values) {
    if (!std::isfinite(v)) throwProcessing("heights", "a height above ground is not finite");
    sum += v;
    mx = std::max(mx, double(v));
    mn = std::min(mn, double(v));
  }
  s.maxM = mx - params.potHeightM;
  s.minM = mn - params.potHeightM;
  s.meanM = sum / double(values.size()) - params.potHeightM;
  s.percentiles = params.percentiles;
  s.valuesM = percentilesLinear(values, params.percentiles);
  for (double& v : s.valuesM) v -= params.potHeightM;
  return s;
}

HeightStats regionHeights(const Map& map, const Indices& idx, const GroundModel& g, const HeightStatsParams& params,
                          Progress& progress) {
  if (idx.empty()) throwUsage("selection", "no points to take heights of", "the region holds no points");
  std::vector<float> h(idx.size());
  constexpr size_t block = 1 << 20;
  for (size_t k0 = 0; k0 < idx.size(); k0 += block) {
    progress.check(double(k0) / double(idx.size()), "heights above ground");
    const size_t k1 = std::min(idx.size(), k0 + block);
    for (size_t k = k0; k < k1; ++k) {
      if (idx[k] >= map.size()) throwUsage("selection", "index " + std::to_string(idx[k]) + " is past the map's end");
      h[k] = float(g.heightOf(map.points[idx[k]]));
    }
  }
  return heightStatsOfValues(h, params);
}

std::string percentileColumnName(double p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", p);
  std::string s = buf;
  std::replace(s.begin(), s.end(), '.', '_');
  return "h_p" + s;
}

Indices regionIndices(const Map& map, const Indices& idx, const Region& region) {
  Indices out;
  for (const Polygon& p : region.polygons) {
    Indices part = pointsInPolygon(map, idx, p);
    out.insert(out.end(), part.begin(), part.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace cc
