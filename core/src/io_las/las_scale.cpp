// The LAS grid a map is written on (io.h lasQuantizationFor): the map's own LAS grid when it has one, else the
// coarsest 1-2-5 step that keeps 1 % of the median point spacing and merges no two distinct points. A fixed 1 mm
// kept 2,821 of the 338,450 distinct points of a seedling scan with 0.1 mm detail (issue 14).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "cropcloud/units.h"
#include "filters/radix_sort.h"

namespace cc {
namespace {

constexpr double kInt32Max = 2147483647.0;
constexpr double kCoarsest = 0.001;  // never coarser than 1 mm (issue 14)

// The largest value of the 1-2-5 series (1, 2, 5 x 10^e) that is <= t; t > 0.
double seriesAtMost(double t) {
  const int e = static_cast<int>(std::floor(std::log10(t)));
  const double decade = e >= 0 ? std::pow(10.0, e) : 1.0 / std::pow(10.0, -e);
  const double m = t / decade;
  const double pick = m >= 5 - 1e-9 ? 5 : m >= 2 - 1e-9 ? 2 : 1;
  return e >= 0 ? pick * decade : pick / std::pow(10.0, -e);
}
// The next finer step of the series: 5 -> 2 -> 1 -> 0.5 ...
double seriesFiner(double s) {
  return seriesAtMost(s * 0.999999);
}

// The largest |coordinate relative to the LAS offset| / scale over the map, per axis.
Eigen::Vector3d largestSteps(const Map& m, const Eigen::Vector3d& scale, const Eigen::Vector3d& offset) {
  const Eigen::Vector3d shift = m.offset - offset;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const auto& p : m.points) {
    lo = lo.cwiseMin(p.cast<double>());
    hi = hi.cwiseMax(p.cast<double>());
  }
  Eigen::Vector3d steps;
  for (int k = 0; k < 3; ++k) steps[k] = std::max(std::abs(lo[k] + shift[k]), std::abs(hi[k] + shift[k])) / scale[k];
  return steps;
}

bool fits(const Map& m, const Eigen::Vector3d& scale, const Eigen::Vector3d& offset) {
  if (m.empty()) return true;
  const Eigen::Vector3d steps = largestSteps(m, scale, offset);
  return steps.allFinite() && steps.maxCoeff() < kInt32Max - 1;
}

// Distinct points (different floats) that share a LAS integer triple at scale s with the map's offset.
uint64_t mergedAt(const Map& m, double s) {
  const size_t n = m.size();
  const auto triple = [&](uint32_t i) {
    std::array<int32_t, 3> t;
    for (int k = 0; k < 3; ++k) t[size_t(k)] = static_cast<int32_t>(std::nearbyint(double(m.points[i][k]) / s));
    return t;
  };
  std::vector<uint64_t> keys(n);
  std::vector<uint32_t> order(n);
  for (size_t i = 0; i < n; ++i) {
    const std::array<int32_t, 3> t = triple(static_cast<uint32_t>(i));
    uint64_t h = 0x9E3779B97F4A7C15ull;
    for (int32_t v : t) {
      h = (h ^ uint32_t(v)) * 0xBF58476D1CE4E5B9ull;
      h ^= h >> 29;
    }
    keys[i] = h;
    order[i] = static_cast<uint32_t>(i);
  }
  detail::radixSortPairs(keys, order, 64);
  const auto bits = [&](uint32_t i) {
    std::array<uint32_t, 3> b;
    std::memcpy(b.data(), m.points[i].data(), sizeof b);
    for (auto& v : b) v = v == 0x80000000u ? 0 : v;  // -0 and +0 are one point
    return b;
  };
  uint64_t merged = 0;
  for (size_t a = 0; a < n;) {
    size_t b = a + 1;
    while (b < n && keys[b] == keys[a]) ++b;
    if (b - a > 1) {
      // Equal hashes (rare but for duplicates): by integer triple, then the distinct floats within each triple.
      std::sort(order.begin() + long(a), order.begin() + long(b), [&](uint32_t x, uint32_t y) {
        const auto tx = triple(x), ty = triple(y);
        return tx != ty ? tx < ty : bits(x) < bits(y);
      });
      for (size_t i = a + 1; i < b; ++i)
        if (triple(order[i]) == triple(order[i - 1]) && bits(order[i]) != bits(order[i - 1])) ++merged;
    }
    a = b;
  }
  return merged;
}

std::string text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

std::string describeLasScale(const LasQuantization& q, const std::string& unit) {
  if (q.scale.x() == q.scale.y() && q.scale.y() == q.scale.z()) return text(q.scale.x()) + " " + unit;
  return text(q.scale.x()) + " " + text(q.scale.y()) + " " + text(q.scale.z()) + " " + unit;
}

LasQuantization lasQuantizationFor(const Map& map, const WriteOptions& opt) {
  LasQuantization q;
  q.offset = map.offset;
  if (opt.lasScale != 0) {
    if (!std::isfinite(opt.lasScale) || opt.lasScale < 0)
      throwUsage("LAS scale", "must be a positive number, got " + std::to_string(opt.lasScale));
    q.scale.setConstant(opt.lasScale);
    q.origin = LasQuantization::Origin::Requested;
    return q;
  }
  const bool grid = map.lasScale.allFinite() && map.lasScale.minCoeff() > 0 && map.lasOffset.allFinite();
  if (grid) {
    q.scale = map.lasScale;
    q.origin = LasQuantization::Origin::Source;
    q.offset = map.lasOffset;
    if (fits(map, q.scale, q.offset)) return q;
    q.offset = map.offset;
    if (fits(map, q.scale, q.offset)) {
      q.note = "the points moved out of the source LAS offset's range: written on its scale with offset " +
               text(q.offset.x()) + " " + text(q.offset.y()) + " " + text(q.offset.z());
      return q;
    }
  }
  q.origin = LasQuantization::Origin::Chosen;
  q.scale.setConstant(kCoarsest);
  if (map.empty()) return q;
  if (!fits(map, q.scale, q.offset)) return q;  // writeLas refuses it, naming the coordinate
  const double finest = largestSteps(map, Eigen::Vector3d::Ones(), q.offset).maxCoeff() / (kInt32Max - 2);
  q.medianSpacing = medianPointSpacing(map);
  const double target = std::isfinite(q.medianSpacing) ? 0.01 * q.medianSpacing / (std::sqrt(3.0) / 2) : kCoarsest;
  double s = target > 0 ? seriesAtMost(std::min(kCoarsest, target)) : kCoarsest;
  if (s < finest) {
    s = seriesAtMost(kCoarsest);
    while (seriesFiner(s) >= finest) s = seriesFiner(s);
    q.note = "the LAS integers cannot hold " + text(target) + " steps over this extent: written at " + text(s) +
             ", whose error exceeds 1 % of the median point spacing (" + text(q.medianSpacing) + ")";
  }
  for (;;) {
    q.mergedPoints = mergedAt(map, s);
    if (q.mergedPoints == 0 || seriesFiner(s) < finest) break;
    s = seriesFiner(s);
  }
  q.scale.setConstant(s);
  if (q.mergedPoints)
    q.note = std::to_string(q.mergedPoints) + " distinct points share a LAS coordinate at the finest scale the " +
             "integers allow over this extent (" + text(s) + "); PLY, PCD or CSV keep them apart";
  return q;
}

}  // namespace cc
