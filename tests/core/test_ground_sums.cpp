// Seed 003's weighted sums (ground/inverse_distance_sums.h) against all-pairs sums the test computes itself: hand
// sums of a few points, a dense seedling-like patch with scattered outliers at three radii (the approximation's
// stated bounds), and the weighted-sum labels of the ridged strips against labels from all-pairs sums and the cut
// rule ground.h states. Also: no result depends on the thread count, and a cancel stops the sums.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "core/ground_scenes.h"
#include "cropcloud/error.h"
#include "cropcloud/ground.h"
#include "cropcloud/threads.h"
#include "ground/inverse_distance_sums.h"
#include "test_util.h"

namespace cc {
namespace {

using detail::InverseDistanceSumParams;
using detail::inverseDistanceSums;

// J of every point by the definition, on an XY bucket grid of side R (float distances, as the old all-pairs code).
std::vector<double> allPairs(const Map& m, const std::vector<float>& w, double radius) {
  const float r = float(radius), r2 = r * r, floor = r / 100;
  float x0 = INFINITY, y0 = INFINITY;
  for (const auto& p : m.points) x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y());
  std::map<std::pair<long, long>, std::vector<uint32_t>> cells;
  auto cellOf = [&](const Eigen::Vector3f& p) {
    return std::pair<long, long>(long((p.x() - x0) / r), long((p.y() - y0) / r));
  };
  for (uint32_t i = 0; i < m.size(); ++i) cells[cellOf(m.points[i])].push_back(i);
  std::vector<double> J(m.size(), 0.0);
  for (uint32_t q = 0; q < m.size(); ++q) {
    const auto [cx, cy] = cellOf(m.points[q]);
    for (long dy = -1; dy <= 1; ++dy)
      for (long dx = -1; dx <= 1; ++dx) {
        auto it = cells.find({cx + dx, cy + dy});
        if (it == cells.end()) continue;
        for (uint32_t i : it->second) {
          const float d2 = (m.points[i] - m.points[q]).squaredNorm();
          if (i != q && d2 <= r2) J[q] += w[i] / std::max(std::sqrt(d2), floor);
        }
      }
  }
  return J;
}

// Weights h^2 above the 1st percentile of z, as fitWeightedSum makes them.
std::vector<float> heightWeights(const Map& m) {
  std::vector<float> z;
  for (const auto& p : m.points) z.push_back(p.z());
  std::vector<float> s = z;
  const size_t k = size_t(0.01 * double(s.size() - 1));
  std::nth_element(s.begin(), s.begin() + long(k), s.end());
  std::vector<float> w;
  for (float v : z) {
    const double h = std::max(0.0, double(v) - s[k]);
    w.push_back(float(h * h));
  }
  return w;
}

// A 4 x 4 cm soil patch and three 3 cm leaves rising to 5 cm, sampled at ~0.15-0.25 mm, 1 % scattered outliers.
Map denseSeedling(size_t n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> jitter(0, 0.00005);
  Map m;
  for (size_t i = 0; i < n; ++i) {
    double x, y, z;
    const double r = u(rng);
    if (r < 0.01) {
      x = 0.06 * u(rng) - 0.03, y = 0.06 * u(rng) - 0.03, z = 0.06 * u(rng);
    } else if (r < 0.5) {
      x = 0.04 * u(rng) - 0.02, y = 0.04 * u(rng) - 0.02, z = 0.0005 * std::sin(200 * x);
    } else {
      const double az = 2.1 * int(3 * u(rng)), s = u(rng), t = (2 * u(rng) - 1) * 0.004 * std::sin(M_PI * s);
      const double along = 0.03 * s;
      x = along * std::cos(az) - t * std::sin(az), y = along * std::sin(az) + t * std::cos(az);
      z = 0.02 + 0.05 * s - 0.03 * s * s;
    }
    m.points.emplace_back(float(x + jitter(rng)), float(y + jitter(rng)), float(z + jitter(rng)));
  }
  return m;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[size_t(q * double(v.size() - 1))];
}

// The cut rule of ground.h on given J: soil = J below the first sorted value past the 10th percentile that departs
// from the line through the 10th and 40th percentiles by more than 4 x the 40th percentile's J.
std::vector<uint8_t> soilByRule(const std::vector<double>& J) {
  std::vector<double> s = J;
  std::sort(s.begin(), s.end());
  const size_t n = s.size(), a = size_t(0.1 * double(n - 1)), b = size_t(0.4 * double(n - 1));
  const double slope = (s[b] - s[a]) / double(b - a);
  double cut = s.back() + 1;
  for (size_t k = a; k < n; ++k)
    if (s[k] - (s[a] + slope * double(k - a)) > 4 * std::max(s[b], 1e-300)) {
      cut = s[k];
      break;
    }
  std::vector<uint8_t> soil;
  for (double j : J) soil.push_back(j < cut);
  return soil;
}

TEST(InverseDistanceSums, HandSumsOfAFewPoints) {
  // R = 1, dMin = 0.01. Point 0 (w 1000) at the origin sees 1 (d 0.5, w 2), 2 (d 0.25, w 1) and 3 (coincident,
  // w 4: d counts as dMin), not itself (1000 / dMin = 100,000 more) nor 4 (d 1.5, w 80: 53 more). Point 3 sees 0
  // (coincident: 1000 / dMin), 1 and 2. Point 4 sees nothing within 1. Small sets are approximated too (pairs
  // of masses within theta): 2 % is well inside the stated bounds and far below what any rule broken would add.
  Map m;
  m.points = {{0, 0, 0}, {0.5f, 0, 0}, {0, 0.25f, 0}, {0, 0, 0}, {0, 0, 1.5f}};
  const std::vector<float> w = {1000, 2, 1, 4, 80};
  InverseDistanceSumParams p;
  p.radiusM = 1, p.floorM = 0.01;
  const std::vector<double> J = inverseDistanceSums(m, allIndices(m), w, p, noProgress(), "test");
  ASSERT_EQ(J.size(), 5u);
  const double j0 = 2 / 0.5 + 1 / 0.25 + 4 / 0.01, j3 = 1000 / 0.01 + 2 / 0.5 + 1 / 0.25;
  EXPECT_NEAR(J[0], j0, 0.02 * j0);
  EXPECT_NEAR(J[3], j3, 0.02 * j3);
  EXPECT_NEAR(J[4], 0.0, 1e-12);
}

// Stated bounds of the approximation (header) on a dense patch with outliers at three radii, against the
// definition: relative errors with median under 1 % and 99th percentile under 3 % where a point's sum is above
// the soil level (the 40th percentile of J, which the cut is measured against), and the cut rule's labels those
// of the all-pairs sums for at least 99.9 % of the points.
TEST(InverseDistanceSums, DensePatchWithinTheStatedBoundsOfAllPairs) {
  const Map m = denseSeedling(12000, 3);
  const std::vector<float> w = heightWeights(m);
  for (double radius : {0.15, 0.03, 0.006}) {
    InverseDistanceSumParams p;
    p.radiusM = radius, p.floorM = radius / 100;
    const std::vector<double> J = inverseDistanceSums(m, allIndices(m), w, p, noProgress(), "test");
    const std::vector<double> ref = allPairs(m, w, radius);
    const double level = quantile(ref, 0.4);
    std::vector<double> rel;
    for (size_t i = 0; i < m.size(); ++i)
      if (ref[i] > level) rel.push_back(std::abs(J[i] - ref[i]) / ref[i]);
    ASSERT_FALSE(rel.empty());
    EXPECT_LT(quantile(rel, 0.5), 0.01) << "radius " << radius;
    EXPECT_LT(quantile(rel, 0.99), 0.03) << "radius " << radius;
    const std::vector<uint8_t> a = soilByRule(J), b = soilByRule(ref);
    size_t same = 0;
    for (size_t i = 0; i < a.size(); ++i) same += a[i] == b[i];
    EXPECT_GE(double(same) / double(a.size()), 0.999) << "radius " << radius;
  }
}

TEST(WeightedSum, LabelsAsTheAllPairsSumsGiveThem) {
  for (double crest : {0.04, 0.08, 0.15}) {
    const test::LabelledScene s = test::ridgedStrip(crest, 21);
    const std::vector<uint8_t> ref = soilByRule(allPairs(s.map, heightWeights(s.map), 0.15));
    const GroundModel g = fitWeightedSum(s.map, allIndices(s.map));
    size_t same = 0;
    for (size_t i = 0; i < ref.size(); ++i) same += g.isGround[i] == ref[i];
    EXPECT_GE(double(same) / double(ref.size()), 0.999) << "crest " << crest;
  }
}

TEST(WeightedSum, SameLabelsOnOneTwoAndThreeThreads) {
  const Map m = denseSeedling(40000, 5);
  WeightedSumParams p;
  p.radiusM = 0.03, p.gridCellM = 0.005;
  setMaxThreads(1);
  const std::vector<uint8_t> one = fitWeightedSum(m, allIndices(m), p).isGround;
  InverseDistanceSumParams ip;
  ip.radiusM = 0.03, ip.floorM = 0.0003;
  const std::vector<float> w = heightWeights(m);
  const std::vector<double> j1 = inverseDistanceSums(m, allIndices(m), w, ip, noProgress(), "test");
  for (unsigned t : {2u, 3u}) {
    setMaxThreads(t);
    EXPECT_TRUE(fitWeightedSum(m, allIndices(m), p).isGround == one) << t << " threads";
    EXPECT_TRUE(inverseDistanceSums(m, allIndices(m), w, ip, noProgress(), "test") == j1) << t << " threads";
  }
  setMaxThreads(0);
}

struct CancelAfter : Progress {
  mutable int calls = 0;
  bool cancelled() const override { return ++calls > 3; }
};

TEST(WeightedSum, CancelStopsTheSums) {
  const Map m = denseSeedling(20000, 9);
  CancelAfter c;
  EXPECT_EQ(test::errorKindOf([&] { fitWeightedSum(m, allIndices(m), {}, c); }), ErrorKind::Cancelled);
}

}  // namespace
}  // namespace cc
