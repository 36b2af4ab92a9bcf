#include <gtest/gtest.h>

#include <fstream>

#include "cropcloud/error.h"
#include "cropcloud/geo.h"
#include "test_util.h"

using namespace cc;

namespace {
std::string writeText(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST(GeoJson, ReadsIdsPolygonsAndMultiPolygons) {
  const std::string dir = test::scratchDir("geo_read");
  const std::string p = writeText(dir, "r.geojson", R"({"type":"FeatureCollection","features":[
    {"type":"Feature","properties":{"name":"n1","plot_id":"P7"},
     "geometry":{"type":"Polygon","coordinates":[[[500000.001,5000000.002],[500004,5000000],[500004,5000001.5],[500000,5000001.5],[500000.001,5000000.002]]]}},
    {"type":"Feature","properties":{"id":12,"rep":2},
     "geometry":{"type":"MultiPolygon","coordinates":[[[[0,0],[1,0],[1,1]]],[[[5,5],[6,5],[6,6],[5,6]],[[5.2,5.2],[5.8,5.2],[5.8,5.8]]]]}},
    {"type":"Feature","properties":null,"geometry":{"type":"Polygon","coordinates":[[[0,0],[2,0],[2,2],[0,2]]]}}]})");
  const auto r = readGeoJsonRegions(p);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].id, "P7");
  ASSERT_EQ(r[0].polygons.size(), 1u);
  EXPECT_EQ(r[0].polygons[0].outer.size(), 4u);  // closing vertex dropped
  EXPECT_DOUBLE_EQ(r[0].polygons[0].outer[0].x(), 500000.001);
  EXPECT_EQ(r[1].id, "12");
  ASSERT_EQ(r[1].polygons.size(), 2u);
  EXPECT_EQ(r[1].polygons[1].holes.size(), 1u);
  EXPECT_EQ(r[2].id, "2");  // no property: the feature index
  const Eigen::Vector2d c = regionCentroid(r[0]);
  EXPECT_NEAR(c.x(), 500002.0, 1e-3);
  EXPECT_NEAR(c.y(), 5000000.75, 1e-3);
}

TEST(GeoJson, RejectsBadInput) {
  const std::string dir = test::scratchDir("geo_bad");
  EXPECT_THROW(readGeoJsonRegions(dir + "/missing.geojson"), Error);
  EXPECT_THROW(readGeoJsonRegions(writeText(dir, "a", "{not json")), Error);
  EXPECT_THROW(readGeoJsonRegions(writeText(dir, "b", R"({"type":"FeatureCollection","features":[]})")), Error);
  EXPECT_THROW(readGeoJsonRegions(writeText(
                   dir, "c", R"({"type":"Feature","geometry":{"type":"Point","coordinates":[1,2]}})")),
               Error);
  EXPECT_THROW(readGeoJsonRegions(writeText(
                   dir, "d", R"({"type":"Polygon","coordinates":[[[0,0],[1,1],[0,0]]]})")),
               Error);
  EXPECT_THROW(readGeoJsonRegions(writeText(dir, "e", R"({"type":"Polygon","coordinates":[[[0,0],[1,"x"],[2,0]]]})")),
               Error);
}

TEST(PointInPolygon, SquareWithHoleAndConcave) {
  Polygon sq{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {2, 1}, {2, 2}, {1, 2}}}};
  EXPECT_TRUE(pointInPolygon(sq, 0.5, 0.5));
  EXPECT_FALSE(pointInPolygon(sq, 1.5, 1.5));
  EXPECT_FALSE(pointInPolygon(sq, 4.5, 1));
  const Ring l = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};  // an L
  EXPECT_TRUE(pointInRing(l, 0.5, 2.5));
  EXPECT_FALSE(pointInRing(l, 2, 2));
  EXPECT_DOUBLE_EQ(ringArea(l), 5.0);
}

TEST(XYGridIndex, CircleAndBoxMatchBruteForce) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 40; ++j) pts.push_back({i * 0.1, j * 0.1, 0});
  const Map m = mapFromOriginal(pts);
  const XYGridIndex g(m, nullptr, 0.25);
  const Indices c = g.inCircle(2.0, 2.0, 0.5);
  Indices brute;
  for (uint32_t i = 0; i < m.size(); ++i)
    if (std::hypot(m.points[i].x() - 2.0, m.points[i].y() - 2.0) <= 0.5) brute.push_back(i);
  EXPECT_EQ(c, brute);
  EXPECT_TRUE(g.inCircle(100, 100, 1).empty());
  EXPECT_THROW(g.inCircle(0, 0, -1), Error);
}
