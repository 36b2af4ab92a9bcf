#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <limits>
#include <random>

#include "cropcloud/error.h"
#include "cropcloud/heights.h"

using namespace cc;

namespace {
std::vector<double> pct(std::vector<float> v, const std::vector<double>& p) { return percentilesLinear(v, p); }
}  // namespace

// Hand-computed with type 7: h = (n-1) p / 100.
TEST(Percentiles, LinearInterpolationOnSmallArray) {
  // sorted: 1 2 3 4 10 ; n-1 = 4
  const auto r = pct({10, 3, 1, 4, 2}, {0, 25, 50, 60, 90, 100});
  EXPECT_DOUBLE_EQ(r[0], 1.0);            // h = 0
  EXPECT_DOUBLE_EQ(r[1], 2.0);            // h = 1
  EXPECT_DOUBLE_EQ(r[2], 3.0);            // h = 2
  EXPECT_NEAR(r[3], 3.4, 1e-6);           // h = 2.4 -> 3 + 0.4 * 1
  EXPECT_NEAR(r[4], 7.6, 1e-6);           // h = 3.6 -> 4 + 0.6 * 6
  EXPECT_DOUBLE_EQ(r[5], 10.0);           // h = 4
}

TEST(Percentiles, OrderOfRequestDoesNotMatter) {
  const auto r = pct({10, 3, 1, 4, 2}, {90, 0, 60, 25});
  EXPECT_NEAR(r[0], 7.6, 1e-6);
  EXPECT_DOUBLE_EQ(r[1], 1.0);
  EXPECT_NEAR(r[2], 3.4, 1e-6);
  EXPECT_DOUBLE_EQ(r[3], 2.0);
}

TEST(Percentiles, Ties) {
  // sorted: 2 2 2 5 5 ; p = 50 -> h = 2 -> 2 ; p = 62.5 -> h = 2.5 -> 2 + 0.5 * 3 = 3.5 ; p = 80 -> h = 3.2 -> 5
  const auto r = pct({5, 2, 2, 5, 2}, {50, 62.5, 80});
  EXPECT_DOUBLE_EQ(r[0], 2.0);
  EXPECT_NEAR(r[1], 3.5, 1e-6);
  EXPECT_DOUBLE_EQ(r[2], 5.0);
}

TEST(Percentiles, SingleValue) {
  const auto r = pct({7.5f}, {0, 50, 99.5, 100});
  for (double v : r) EXPECT_DOUBLE_EQ(v, 7.5);
}

TEST(Percentiles, RepeatedPercentile) {
  const auto r = pct({4, 1, 3, 2}, {50, 50, 97.5});
  EXPECT_NEAR(r[0], 2.5, 1e-6);
  EXPECT_NEAR(r[1], 2.5, 1e-6);
  EXPECT_NEAR(r[2], 3.925, 1e-6);  // h = 2.925 -> 3 + 0.925
}

TEST(Percentiles, MatchesSortingOnRandomData) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> U(-5, 5);
  std::vector<float> v(1001);
  for (float& x : v) x = U(rng);
  std::vector<float> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  const std::vector<double> p = {0, 1, 33.3, 50, 75, 97.5, 99.9, 100};
  const auto r = pct(v, p);
  for (size_t i = 0; i < p.size(); ++i) {
    const double h = 1000 * p[i] / 100;
    const size_t k = size_t(std::floor(h));
    const double e = k + 1 < sorted.size() ? sorted[k] + (h - k) * (sorted[k + 1] - sorted[k]) : sorted[k];
    EXPECT_NEAR(r[i], e, 1e-5) << p[i];
  }
}

TEST(Percentiles, ColumnNames) {
  EXPECT_EQ(percentileColumnName(50), "h_p50");
  EXPECT_EQ(percentileColumnName(97.5), "h_p97_5");
  EXPECT_EQ(percentileColumnName(99.5), "h_p99_5");
}

TEST(Percentiles, RejectsEmptyAndOutOfRange) {
  EXPECT_THROW(pct({}, {50}), Error);
  EXPECT_THROW(pct({1, 2}, {-1}), Error);
  EXPECT_THROW(pct({1, 2}, {100.5}), Error);
  EXPECT_THROW(pct({1, 2}, {std::numeric_limits<double>::quiet_NaN()}), Error);
}

// Points at known heights 0.1 .. 1.0 above a tilted plane z = 0.1 x + 2.
TEST(RegionHeights, KnownPlaneAndPotHeight) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 1; i <= 10; ++i) {
    const double x = i * 0.7, y = -i * 0.3;
    const double h = i * 0.1;
    // distance along the plane normal n = (-0.1, 0, 1)/|.|: move along n by h.
    const Eigen::Vector3d n = Eigen::Vector3d(-0.1, 0, 1).normalized();
    pts.push_back(Eigen::Vector3d(x, y, 0.1 * x + 2) + h * n);
  }
  const Map m = mapFromOriginal(pts);
  // Plane in the local frame: -0.1 x_o + z_o - 2 = 0 with x_o = x + ox, z_o = z + oz.
  const GroundModel g =
      planeModel({-0.1, 0, 1}, -0.1 * m.offset.x() + m.offset.z() - 2, "test");
  HeightStatsParams p;
  p.percentiles = {0, 50, 100};
  HeightStats s = regionHeights(m, allIndices(m), g, p);
  EXPECT_EQ(s.count, 10u);
  EXPECT_NEAR(s.maxM, 1.0, 1e-5);
  EXPECT_NEAR(s.meanM, 0.55, 1e-5);
  EXPECT_NEAR(s.valuesM[0], 0.1, 1e-5);
  EXPECT_NEAR(s.valuesM[1], 0.55, 1e-5);
  p.potHeightM = 0.12;
  s = regionHeights(m, allIndices(m), g, p);
  EXPECT_NEAR(s.maxM, 0.88, 1e-5);
  EXPECT_NEAR(s.valuesM[2], 0.88, 1e-5);
  EXPECT_THROW(regionHeights(m, {}, g, p), Error);
  p.potHeightM = std::numeric_limits<double>::infinity();
  EXPECT_THROW(regionHeights(m, allIndices(m), g, p), Error);
}

TEST(RegionIndices, PolygonInOriginalFrameAtUtmScale) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) pts.push_back({500000.05 + i * 0.1, 5000000.05 + j * 0.1, 10});
  const Map m = mapFromOriginal(pts);
  Region r;
  r.polygons.push_back({{{500000.0, 5000000.0}, {500000.5, 5000000.0}, {500000.5, 5000000.3}, {500000.0, 5000000.3}},
                        {}});
  const Indices in = regionIndices(m, allIndices(m), r);
  EXPECT_EQ(in.size(), 15u);  // 5 columns x 3 rows
  XYGridIndex grid(m);
  Indices viaGrid = grid.inRegion(r);
  std::sort(viaGrid.begin(), viaGrid.end());
  EXPECT_EQ(viaGrid, in);
  // A hole removes the middle column 0.2..0.3 of x.
  r.polygons[0].holes.push_back({{500000.2, 4999999.0}, {500000.3, 4999999.0}, {500000.3, 5000001}, {500000.2, 5000001}});
  EXPECT_EQ(regionIndices(m, allIndices(m), r).size(), 12u);
  EXPECT_EQ(grid.inRegion(r).size(), 12u);
  Polygon bad;
  bad.outer = {{0, 0}, {1, 1}};
  EXPECT_THROW(pointsInPolygon(m, allIndices(m), bad), Error);
}

namespace cc {
namespace {

// Type 7 from a full sort: the definition the selection must reproduce to the last bit.
std::vector<double> sortedReference(std::vector<float> v, const std::vector<double>& p) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double q : p) {
    const double h = double(v.size() - 1) * q / 100.0;
    const size_t k = size_t(std::floor(h));
    const double a = v[k], b = k + 1 < v.size() ? v[k + 1] : v[k];
    out.push_back(a + (h - double(k)) * (b - a));
  }
  return out;
}

TEST(PercentilesEquivalence, HistogramSelectionEqualsAFullSort) {
  std::mt19937 rng(8);
  std::normal_distribution<float> g(0.8f, 0.2f);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  const std::vector<double> p = {0, 1, 50, 75, 90, 95, 97.5, 99, 99.5, 100, 33.3};
  for (size_t n : {1u, 2u, 7u, 1000u, 30000u, 200000u}) {
    std::vector<float> v(n);
    for (auto& x : v) {
      const float t = u(rng);
      // Heavy ties, a far outlier tail and a dense mode: some buckets hold most values, most hold none.
      x = t < 0.3f ? std::round(g(rng) * 20) / 20 : (t < 0.31f ? 50.f * u(rng) : g(rng));
    }
    std::vector<float> w = v;
    EXPECT_EQ(percentilesLinear(w, p), sortedReference(v, p)) << "n " << n;
  }
  std::vector<float> same(5000, 0.25f);
  EXPECT_EQ(percentilesLinear(same, p), std::vector<double>(p.size(), 0.25));
}

}  // namespace
}  // namespace cc
