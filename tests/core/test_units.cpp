// crsLengthUnit: the unit a map's CRS names, against the units the data providers document (autzen: international
// foot; PDAL 4_6_crop: US survey foot; Lambert-93: metre), the feet key surviving a LAS rewrite, and the list of
// readable types an unknown extension gets.
#include <gtest/gtest.h>

#include <fstream>

#include "cropcloud/io.h"
#include "cropcloud/units.h"
#include "test_util.h"

using namespace cc;

TEST(Units, WktProjectedCrsNamesItsLinearUnitAfterTheDegree) {
  const std::string wkt =
      "PROJCS[\"NAD_1983_HARN_Lambert_Conformal_Conic\",GEOGCS[\"GCS\",DATUM[\"D\",SPHEROID[\"GRS_1980\",6378137,"
      "298.257222101]],PRIMEM[\"Greenwich\",0],UNIT[\"degree\",0.0174532925199433]],PROJECTION[\"LCC\"],"
      "UNIT[\"foot\",0.3048,AUTHORITY[\"EPSG\",\"9002\"]]]";
  const LengthUnit u = crsLengthUnit(wkt);
  EXPECT_TRUE(u.fromCrs);
  EXPECT_EQ(u.symbol, "ft");
  EXPECT_DOUBLE_EQ(u.metres, 0.3048);
  EXPECT_EQ(crsLengthUnit("PROJCS[\"WGS 84 / UTM zone 33N\",GEOGCS[\"WGS 84\"],UNIT[\"metre\",1]]").symbol, "m");
}

TEST(Units, Wkt2LengthUnitAndAngleUnit) {
  const LengthUnit u = crsLengthUnit(
      "PROJCRS[\"x\",BASEGEOGCRS[\"y\",ANGLEUNIT[\"degree\",0.0174532925199433]],CS[Cartesian,2],"
      "LENGTHUNIT[\"US survey foot\",0.304800609601219]]");
  EXPECT_EQ(u.symbol, "US ft");
  EXPECT_NEAR(u.metres, 1200.0 / 3937.0, 1e-12);
}

TEST(Units, NoCrsOrAnEpsgCodeAloneIsMetresAssumed) {
  EXPECT_FALSE(crsLengthUnit("").fromCrs);
  EXPECT_EQ(crsLengthUnit("").symbol, "m");
  EXPECT_FALSE(crsLengthUnit("EPSG:2154").fromCrs);
  const LengthUnit u = crsLengthUnit("EPSG:2903; unknown|NAD83(HARN)|unknown|; linear unit: US survey foot");
  EXPECT_TRUE(u.fromCrs);
  EXPECT_EQ(u.symbol, "US ft");
}

TEST(Units, FeetGeoKeySurvivesALasRewrite) {
  Map m = mapFromOriginal({{1639600.0, 1454500.0, 7077.9}, {1639700.5, 1454600.25, 7100.0}});
  m.crs = "EPSG:2903; linear unit: US survey foot";
  const std::string path = test::scratchDir("units_rewrite") + "/ft.las";
  writeLas(m, path);
  const Map r = readLas(path);
  EXPECT_EQ(r.crs, "EPSG:2903; linear unit: US survey foot");
  EXPECT_EQ(crsLengthUnit(r.crs).symbol, "US ft");
  // A metre map keeps its plain description.
  m.crs = "EPSG:32633";
  writeLas(m, path);
  EXPECT_EQ(readLas(path).crs, "EPSG:32633");
}

TEST(Units, RealFilesSayTheUnitTheirProvidersDocument) {
  CC_REQUIRE_SHARED(real, "real");
  EXPECT_EQ(crsLengthUnit(readMap(real + "/autzen-als/autzen_trim.las").crs).symbol, "ft");
  EXPECT_EQ(crsLengthUnit(readMap(real + "/autzen-als/autzen_trim_7.las").crs).symbol, "ft");
  EXPECT_EQ(crsLengthUnit(readMap(real + "/pdal-4_6-crop/4_6_crop.las").crs).symbol, "US ft");
  EXPECT_EQ(crsLengthUnit(readMap(real + "/chablais3-forest-inventory/las_chablais3.laz").crs).symbol, "m");
  EXPECT_EQ(crsLengthUnit(readMap(real + "/lidr-topography/Topography.laz").crs).symbol, "m");
}

TEST(Units, UnknownExtensionListsLaz) {
  // The inventory's .rda next to the Chablais map: the hint names every type readMap opens, .laz included.
  const std::string path = test::scratchDir("units_ext") + "/inventory.rda";
  { std::ofstream(path) << "RDX3\n"; }
  try {
    readMap(path);
    FAIL() << "an .rda file was read as a map";
  } catch (const Error& e) {
    EXPECT_NE(e.hint().find(".laz"), std::string::npos) << e.hint();
    EXPECT_NE(e.hint().find(".las"), std::string::npos) << e.hint();
  }
}
