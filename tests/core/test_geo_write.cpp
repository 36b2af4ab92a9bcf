#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "cropcloud/geo.h"
#include "test_util.h"

using namespace cc;

TEST(GeoJson, WriteThenReadRoundTripsExactly) {
  const std::string dir = test::scratchDir("geo_write");
  Region a;
  a.id = "R01C01";
  a.polygons.push_back({{{500000.123, 5000000.456}, {500004.5, 5000000.25}, {500004.5, 5000001.75}}, {}});
  a.properties = {{"row", "1"}, {"germplasm", "Kentland 7"}, {"h_p99", "0.8125"}};
  const std::string p = dir + "/out.geojson";
  writeGeoJsonRegions({a}, p, "EPSG:32616");
  const auto back = readGeoJsonRegions(p);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].id, "R01C01");
  EXPECT_EQ(back[0].polygons[0].outer, a.polygons[0].outer);
  std::ifstream in(p);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("EPSG:32616"), std::string::npos);
  EXPECT_NE(text.find("\"row\": 1"), std::string::npos);  // numbers stay numbers
}

