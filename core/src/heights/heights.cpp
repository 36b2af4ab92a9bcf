#include "cropcloud/heights.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>

#include "cropcloud/error.h"
#include "heights/height_stats.h"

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
// of [mn, mx] (the values' range) and a selection inside the few buckets that hold them. Bucketing is monotone in
// the value, so the r-th smallest value lies in the bucket where the running count passes r: exact, O(n), and
// with no branch-heavy partitioning of the whole range as nth_element does. The bucket of each value is kept
// (2 bytes) so the gathering pass does not recompute it; the needed buckets are gathered into one buffer.
std::vector<double> orderStatistics(const float* values, size_t n, const std::vector<size_t>& ranks, float mn,
                                    float mx) {
  std::vector<double> out(ranks.size(), double(mn));
  if (!(mx > mn)) return out;
  int buckets = 4096;  // ~4 values a bucket or more: fewer buckets cost less to clear and scan for small regions
  while (buckets > 256 && size_t(buckets) * 4 > n) buckets /= 2;
  const double scale = buckets / (double(mx) - double(mn)), top = buckets - 1;
  std::vector<uint16_t> bucket(n);
  for (size_t k = 0; k < n; ++k) bucket[k] = uint16_t(std::min(top, (double(values[k]) - double(mn)) * scale));
  std::vector<uint32_t> cum(size_t(buckets) + 1, 0);
  for (size_t k = 0; k < n; ++k) ++cum[size_t(bucket[k]) + 1];
  for (int b = 0; b < buckets; ++b) cum[b + 1] += cum[b];
  std::vector<int> bucketOfRank(ranks.size());
  std::vector<uint32_t> start(size_t(buckets), UINT32_MAX);  // offset of a needed bucket in the gathered buffer
  uint32_t gathered = 0;
  for (size_t r = 0; r < ranks.size(); ++r) {
    const int b = int(std::upper_bound(cum.begin(), cum.end(), uint32_t(ranks[r])) - cum.begin()) - 1;
    bucketOfRank[r] = b;
    if (start[b] == UINT32_MAX) start[b] = gathered, gathered += cum[b + 1] - cum[b];
  }
  std::vector<float> members(gathered);
  std::vector<uint32_t> fill = start;
  for (size_t k = 0; k < n; ++k) {
    const uint32_t s = fill[bucket[k]];
    if (s != UINT32_MAX) members[s] = values[k], ++fill[bucket[k]];
  }
  for (size_t r = 0; r < ranks.size(); ++r) {
    const int b = bucketOfRank[r];
    float* first = members.data() + start[b];
    float* last = first + (cum[b + 1] - cum[b]);
    float* nth = first + (ranks[r] - cum[b]);
    std::nth_element(first, nth, last);
    out[r] = *nth;
  }
  return out;
}

// Type-7 percentiles of values whose range [mn, mx] is known; p already checked.
std::vector<double> percentilesInRange(const float* values, size_t n, const std::vector<double>& p, float mn,
                                       float mx) {
  // Each percentile needs order statistics floor(h) and floor(h) + 1 (type 7).
  std::vector<size_t> ranks;
  for (double q : p) {
    const double h = double(n - 1) * q / 100.0;
    const size_t k = std::min(size_t(std::floor(h)), n - 1);
    ranks.push_back(k);
    ranks.push_back(std::min(k + 1, n - 1));
  }
  const std::vector<double> stat = orderStatistics(values, n, ranks, mn, mx);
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

}  // namespace

std::vector<double> percentilesLinear(std::vector<float>& values, const std::vector<double>& p) {
  checkPercentiles(p);
  if (values.empty()) throwUsage("selection", "no points to take percentiles of", "the region holds no points");
  float mn = values[0], mx = values[0];
  for (float v : values) mn = std::min(mn, v), mx = std::max(mx, v);
  return percentilesInRange(values.data(), values.size(), p, mn, mx);
}

HeightStats heightStatsOfValues(std::vector<float>& values, const HeightStatsParams& params) {
  detail::checkHeightParams(params);
  if (values.empty()) throwUsage("selection", "no points to take heights of", "the region holds no points");
  return detail::heightStatsOfSpan(values.data(), values.size(), params);
}

namespace detail {

void checkHeightParams(const HeightStatsParams& params) {
  checkPercentiles(params.percentiles);
  if (!std::isfinite(params.potHeightM)) throwUsage("pot-height", "the pot height is not finite");
}

HeightStats heightStatsOfSpan(const float* values, size_t n, const HeightStatsParams& params) {
  HeightStats s;
  s.count = n;
  double sum = 0;
  float mn = values[0], mx = values[0];
  bool finite = true;
  // Plain comparisons rather than std::min/max, which return references and led GCC to keep mn and mx on the
  // stack: a store-to-load chain through every iteration.
  for (size_t k = 0; k < n; ++k) {
    const float v = values[k];
    finite &= std::isfinite(v);
    sum += v;
    mx = v > mx ? v : mx;
    mn = v < mn ? v : mn;
  }
  if (!finite) throwProcessing("heights", "a height above ground is not finite");
  s.maxM = double(mx) - params.potHeightM;
  s.minM = double(mn) - params.potHeightM;
  s.meanM = sum / double(n) - params.potHeightM;
  s.percentiles = params.percentiles;
  s.valuesM = percentilesInRange(values, n, params.percentiles, mn, mx);
  for (double& v : s.valuesM) v -= params.potHeightM;
  return s;
}

}  // namespace detail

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
