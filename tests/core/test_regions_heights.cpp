// Many regions in one pass (pointsInRegions, regionsHeights) against the one-region routines they replace: the
// brute-force ring test over every point (pointsInPolygon) and regionHeights on those points in ascending order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cropcloud/error.h"
#include "cropcloud/geo.h"
#include "cropcloud/heights.h"

using namespace cc;

namespace {

constexpr double kOx = 500000, kOy = 5000000;  // UTM-sized original frame

Eigen::Vector2d at(double x, double y) { return {kOx + x, kOy + y}; }

Region box(const std::string& id, double x0, double y0, double x1, double y1) {
  Region r;
  r.id = id;
  r.polygons.push_back({{at(x0, y0), at(x1, y0), at(x1, y1), at(x0, y1)}, {}});
  return r;
}

// 40 x 20 m: uniform points in random order plus points exactly on a 5 cm lattice (so many lie on the edges and
// corners of the axis-aligned boxes below, where a raster cell's "wholly inside" shortcut would go wrong first).
Map testMap() {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 60000; ++i) {
    const double x = 40 * U(rng), y = 20 * U(rng);
    pts.push_back({kOx + x, kOy + y, 100 + 0.02 * x + 0.5 * U(rng)});
  }
  for (int i = 0; i <= 800; i += 3)
    for (int j = 0; j <= 400; j += 3) pts.push_back({kOx + i * 0.05, kOy + j * 0.05, 100.3});
  return mapFromOriginal(pts);
}

// Plots, a rotated plot, one with a hole, a two-part region, two overlapping ones, one off the map, one empty.
std::vector<Region> testRegions() {
  std::vector<Region> rs;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      rs.push_back(box("p" + std::to_string(r) + std::to_string(c), 1 + c * 4.8, 1 + r * 1.9, 5 + c * 4.8,
                       2.5 + r * 1.9));
  Region rot;
  rot.id = "rotated";
  const double a = 0.3, cx = 30, cy = 12;
  rot.polygons.resize(1);
  for (auto [u, v] : {std::pair{-3.0, -1.0}, {3.0, -1.0}, {3.0, 1.0}, {-3.0, 1.0}})
    rot.polygons[0].outer.push_back(at(cx + u * std::cos(a) - v * std::sin(a), cy + u * std::sin(a) + v * std::cos(a)));
  rs.push_back(rot);
  Region holed = box("holed", 2, 10, 12, 18);
  holed.polygons[0].holes.push_back({at(4, 12), at(8, 12), at(6, 16)});
  rs.push_back(holed);
  Region two = box("two", 20, 10, 22, 12);
  two.polygons.push_back(box("", 21, 11, 24, 14).polygons[0]);  // overlaps its first part
  rs.push_back(two);
  rs.push_back(box("overlapA", 14, 14, 18, 18));
  rs.push_back(box("overlapB", 16, 16, 19.95, 19.95));
  rs.push_back(box("off the map", 100, 100, 101, 101));
  Region none;
  none.id = "no polygon";
  rs.push_back(none);
  return rs;
}

Indices bruteForce(const Map& m, const Region& r) {
  Indices out;
  for (const Polygon& p : r.polygons) {
    const Indices part = pointsInPolygon(m, allIndices(m), p);
    out.insert(out.end(), part.begin(), part.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

GroundModel gridGround(const Map& m) {
  GroundModel g;
  g.kind = GroundModel::Kind::Grid;
  g.method = "test grid";
  g.cellM = 0.7;
  g.nx = 62;
  g.ny = 31;
  g.x0 = kOx - m.offset.x() - 1;
  g.y0 = kOy - m.offset.y() - 1;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) g.gridZ.push_back(float(100 - m.offset.z() + 0.01 * i + 0.1 * std::sin(j)));
  return g;
}

}  // namespace

TEST(PointsInRegions, MatchesTheRingTestOfEveryPoint) {
  const Map m = testMap();
  const std::vector<Region> rs = testRegions();
  const std::vector<Indices> got = pointsInRegions(m, rs);
  ASSERT_EQ(got.size(), rs.size());
  size_t onLattice = 0;
  for (size_t r = 0; r < rs.size(); ++r) {
    EXPECT_EQ(got[r], bruteForce(m, rs[r])) << rs[r].id;
    for (uint32_t i : got[r]) onLattice += i >= 60000;
  }
  EXPECT_GT(onLattice, 1000u);
  EXPECT_TRUE(got[rs.size() - 2].empty());
  EXPECT_TRUE(got[rs.size() - 1].empty());
  // A 4 x 1.5 m plot holds its area's share of the 60,000 uniform points (800 m^2), by hand: 450 expected.
  size_t uniform = 0;
  for (uint32_t i : got[0]) uniform += i < 60000;
  EXPECT_NEAR(double(uniform), 450.0, 90.0);
}

TEST(PointsInRegions, SameForAnyThreadCount) {
  const Map m = testMap();
  const std::vector<Region> rs = testRegions();
  const std::vector<Indices> one = pointsInRegions(m, rs, noProgress(), 1);
  EXPECT_EQ(pointsInRegions(m, rs, noProgress(), 2), one);
  EXPECT_EQ(pointsInRegions(m, rs, noProgress(), 3), one);
}

TEST(PointsInRegions, RejectsBadPolygons) {
  const Map m = testMap();
  std::vector<Region> rs = {box("a", 0, 0, 1, 1)};
  rs[0].polygons[0].outer.resize(2);
  EXPECT_THROW(pointsInRegions(m, rs), Error);
  rs = {box("a", 0, 0, 1, 1)};
  rs[0].polygons[0].outer[1].x() = std::nan("");
  EXPECT_THROW(pointsInRegions(m, rs), Error);
  EXPECT_TRUE(pointsInRegions(m, {}).empty());
}

TEST(RegionsHeights, EqualsRegionHeightsOfEachRegion) {
  const Map m = testMap();
  const std::vector<Region> rs = testRegions();
  const GroundModel plane = planeModel({-0.02, 0, 1}, -(100 - m.offset.z()) - 0.02 * (kOx - m.offset.x()), "test");
  for (const GroundModel& g : {plane, gridGround(m)}) {
    HeightStatsParams hp;
    hp.percentiles = {0, 1, 50, 75, 90, 95, 97.5, 99, 99.5, 100};
    hp.potHeightM = 0.05;
    const std::vector<HeightStats> got = regionsHeights(m, rs, g, hp);
    ASSERT_EQ(got.size(), rs.size());
    for (size_t r = 0; r < rs.size(); ++r) {
      const Indices idx = bruteForce(m, rs[r]);
      if (idx.empty()) {
        EXPECT_EQ(got[r].count, 0u) << rs[r].id;
        EXPECT_TRUE(std::isnan(got[r].meanM) && std::isnan(got[r].maxM)) << rs[r].id;
        ASSERT_EQ(got[r].valuesM.size(), hp.percentiles.size());
        for (double v : got[r].valuesM) EXPECT_TRUE(std::isnan(v));
        continue;
      }
      const HeightStats want = regionHeights(m, idx, g, hp);
      EXPECT_EQ(got[r].count, want.count) << rs[r].id;
      EXPECT_EQ(got[r].maxM, want.maxM) << rs[r].id;
      EXPECT_EQ(got[r].minM, want.minM) << rs[r].id;
      EXPECT_EQ(got[r].meanM, want.meanM) << rs[r].id;
      EXPECT_EQ(got[r].percentiles, hp.percentiles) << rs[r].id;
      EXPECT_EQ(got[r].valuesM, want.valuesM) << rs[r].id;
    }
  }
}

// Heights 0.1, 0.2, ..., 1.0 above z = 0 in one box, nothing else: mean 0.55, p50 0.55, p90 0.91 (type 7, by hand).
TEST(RegionsHeights, KnownValuesByHand) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 1; i <= 10; ++i) pts.push_back({kOx + 0.5 + 0.01 * i, kOy + 0.5, 0.1 * i});
  pts.push_back({kOx + 5, kOy + 5, 9});
  const Map m = mapFromOriginal(pts);
  const GroundModel g = planeModel({0, 0, 1}, m.offset.z(), "z=0");
  HeightStatsParams hp;
  hp.percentiles = {50, 90};
  const std::vector<HeightStats> s = regionsHeights(m, {box("a", 0, 0, 1, 1)}, g, hp);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].count, 10u);
  EXPECT_NEAR(s[0].meanM, 0.55, 1e-6);
  EXPECT_NEAR(s[0].maxM, 1.0, 1e-6);
  EXPECT_NEAR(s[0].valuesM[0], 0.55, 1e-6);
  EXPECT_NEAR(s[0].valuesM[1], 0.91, 1e-6);
}

TEST(RegionsHeights, SameForAnyThreadCount) {
  const Map m = testMap();
  const std::vector<Region> rs = testRegions();
  const GroundModel g = gridGround(m);
  HeightStatsParams hp;
  hp.threads = 1;
  const std::vector<HeightStats> one = regionsHeights(m, rs, g, hp);
  for (unsigned t : {2u, 3u}) {
    hp.threads = t;
    const std::vector<HeightStats> many = regionsHeights(m, rs, g, hp);
    ASSERT_EQ(many.size(), one.size());
    for (size_t r = 0; r < one.size(); ++r) {
      EXPECT_EQ(many[r].count, one[r].count);
      if (one[r].count == 0) continue;
      EXPECT_EQ(many[r].meanM, one[r].meanM);
      EXPECT_EQ(many[r].maxM, one[r].maxM);
      EXPECT_EQ(many[r].valuesM, one[r].valuesM);
    }
  }
}

TEST(RegionsHeights, RejectsBadParameters) {
  const Map m = testMap();
  const GroundModel g = planeModel({0, 0, 1}, 0, "flat");
  HeightStatsParams hp;
  hp.percentiles = {101};
  EXPECT_THROW(regionsHeights(m, {box("a", 0, 0, 1, 1)}, g, hp), Error);
  hp.percentiles = {50};
  hp.potHeightM = std::nan("");
  EXPECT_THROW(regionsHeights(m, {box("a", 0, 0, 1, 1)}, g, hp), Error);
}
