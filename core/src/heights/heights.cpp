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

namespace {

// Order statistics ranks[] (ascending ranks into the sorted values) by one histogram pass over a linear bucketing
// of [min, max] and a selection inside the few buckets that hold them. Bucketing is monotone in the value, so
// the r-th smallest value lies in the bucket where the running count passes r: exact, O(n), and with no
// branch-heavy partitioning of the whole range as nth_element does.
std::vector<double> orderStatistics(const std::vector<float>& values, const std::vector<size_t>& ranks) {
  float mn = values[0], mx = values[0];
  for (float v : values) mn = std::min(mn, v), mx = std::max(mx, v);
  std::vector<double> out(ranks.size(), double(mn));
  if (!(mx > mn)) return out;
  constexpr int buckets = 4096;
  const double scale = buckets / (double(mx) - double(mn));
  auto bucketOf = [&](float v) { return std::min(buckets - 1, int((double(v) - double(mn)) * scale)); };
  std::vector<uint32_t> cum(buckets + 1, 0);
  for (float v : values) ++cum[size_t(bucketOf(v)) + 1];
  for (int b = 0; b < buckets; ++b) cum[b + 1] += cum[b];
  std::vector<int> bucketOfRank(ranks.size());
  std::vector<int> slot(buckets, -1);
  int slots = 0;
  for (size_t r = 0; r < ranks.size(); ++r) {
    const int b = int(std::upper_bound(cum.begin(), cum.end(), uint32_t(ranks[r])) - cum.begin()) - 1;
    bucketOfRank[r] = b;
    if (slot[b] < 0) slot[b] = slots++;
  }
  std::vector<std::vector<float>> members(static_cast<size_t>(slots));
  for (int b = 0; b < buckets; ++b)
    if (slot[b] >= 0) members[size_t(slot[b])].reserve(cum[b + 1] - cum[b]);
  for (float v : values) {
    const int s = slot[size_t(bucketOf(v))];
    if (s >= 0) members[size_t(s)].push_back(v);
  }
  for (size_t r = 0; r < ranks.size(); ++r) {
    std::vector<float>& m = members[size_t(slot[bucketOfRank[r]])];
    const size_t local = ranks[r] - cum[bucketOfRank[r]];
    std::nth_element(m.begin(), m.begin() + long(local), m.end());
    out[r] = m[local];
  }
  return out;
}

}  // namespace

std::vector<double> percentilesLinear(std::vector<float>& values, const std::vector<double>& p) {
  checkPercentiles(p);
  const size_t n = values.size();
  if (n == 0) throwUsage("selection", "no points to take percentiles of", "the region holds no points");
  // Each percentile needs order statistics floor(h) and floor(h) + 1 (type 7).
  std::vector<size_t> ranks;
  for (double q : p) {
    const double h = double(n - 1) * q / 100.0;
    const size_t k = std::min(size_t(std::floor(h)), n - 1);
    ranks.push_back(k);
    ranks.push_back(std::min(k + 1, n - 1));
  }
  const std::vector<double> stat = orderStatistics(values, ranks);
  std::vector<double> out(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    const double h = double(n - 1) * p[i] / 100.0;
    const size_t k = std::min(size_t(std::floor(h)), n - 1);
    const double frac = h - double(k);
    const double a = stat[2 * i];
    const double b = frac > 0 && k + 1 < n ? stat[2 * i + 1] : a;
    out[i] = a + frac * (b - a);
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
