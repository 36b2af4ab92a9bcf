// The LAS reader on files hand-built from the ASPRS tables (las_builder.h): every point format 0-10 with known
// field values at their documented byte positions, every LAS version, extra-bytes types with scale and offset,
// and CRS records. The truth is the values written here.
#include <gtest/gtest.h>

#include "core/las_builder.h"
#include "core/test_util.h"
#include "cropcloud/io.h"

namespace cc {
namespace {

using test::poke;

struct Fmt {
  int pf;
  int minor;
  int length;
};

// Fields of point i, chosen so that every bit field is exercised.
uint16_t intensityOf(size_t i) {
  return static_cast<uint16_t>(1000 + 37 * i);
}
uint8_t classOf(size_t i, bool extended) {
  return static_cast<uint8_t>(extended ? 40 + i : (2 + i) % 32);
}

std::vector<uint8_t> record(const Fmt& f, size_t i) {
  std::vector<uint8_t> r(f.length, 0);
  poke<int32_t>(r, 0, static_cast<int32_t>(123456 + 1000 * i));  // x = 500123.456 + i
  poke<int32_t>(r, 4, -7890 - static_cast<int32_t>(i));          // y = 4999992.110 - i mm
  poke<int32_t>(r, 8, 250);
  poke<uint16_t>(r, 12, intensityOf(i));
  const bool ext = f.pf >= 6;
  const uint8_t ret = static_cast<uint8_t>(ext ? 1 + i % 15 : 1 + i % 7);
  const uint8_t num = static_cast<uint8_t>(ext ? 15 : 7);
  if (ext) {
    r[14] = static_cast<uint8_t>(ret | num << 4);
    r[15] = 0xFF;  // classification flags, scanner channel, scan direction, edge: must not leak into the class
    r[16] = classOf(i, true);
  } else {
    r[14] = static_cast<uint8_t>(ret | num << 3 | 0xC0);
    r[15] = static_cast<uint8_t>(classOf(i, false) | 0xE0);  // synthetic/key-point/withheld flags set
  }
  const double gps = 1.5e8 + 0.25 * i;
  switch (f.pf) {
    case 1:
    case 3:
    case 4:
    case 5: poke<double>(r, 20, gps); break;
    case 6:
    case 7:
    case 8:
    case 9:
    case 10: poke<double>(r, 22, gps); break;
    default: break;
  }
  const int rgbAt = f.pf == 2 ? 20 : (f.pf == 3 || f.pf == 5) ? 28 : (f.pf == 7 || f.pf == 8 || f.pf == 10) ? 30 : -1;
  if (rgbAt >= 0)
    for (int c = 0; c < 3; ++c) poke<uint16_t>(r, rgbAt + 2 * c, static_cast<uint16_t>(10000 * c + i));
  return r;
}

class LasFormats : public ::testing::TestWithParam<Fmt> {};

TEST_P(LasFormats, DecodesEveryFieldAtItsDocumentedPosition) {
  const Fmt f = GetParam();
  test::LasSpec s;
  s.minor = f.minor;
  s.pointFormat = f.pf;
  s.recordLength = f.length;
  s.count = 20;
  s.ccddGap = f.minor == 0;
  for (size_t i = 0; i < s.count; ++i) {
    const auto r = record(f, i);
    s.points.insert(s.points.end(), r.begin(), r.end());
  }
  s.min = {500123.456, 4999992.091, 0.25};
  s.max = {500142.456, 4999992.110, 0.25};
  const std::string path =
      test::scratchDir("las_fmt_" + std::to_string(f.pf) + "_" + std::to_string(f.minor)) + "/f.las";
  test::writeBytes(path, test::buildLas(s));
  const Map m = readLas(path);
  ASSERT_EQ(m.size(), 20u);
  EXPECT_EQ(m.lasPointFormat, f.pf);
  EXPECT_EQ(m.lasVersionMinor, f.minor);
  EXPECT_EQ(m.offset, Eigen::Vector3d(500123, 4999992, 0));
  const bool ext = f.pf >= 6;
  const bool hasGps = f.pf != 0 && f.pf != 2;
  const bool hasRgb = f.pf == 2 || f.pf == 3 || f.pf == 5 || f.pf == 7 || f.pf == 8 || f.pf == 10;
  EXPECT_EQ(m.hasGpsTime(), hasGps);
  EXPECT_EQ(m.hasRgb(), hasRgb);
  for (size_t i = 0; i < m.size(); ++i) {
    const Eigen::Vector3d p = m.toOriginal(m.points[i]);
    EXPECT_NEAR(p.x(), 500123.456 + i, 1e-4);
    EXPECT_NEAR(p.y(), 4999992.110 - 0.001 * i, 1e-4);
    EXPECT_NEAR(p.z(), 0.25, 1e-6);
    EXPECT_EQ(m.intensity[i], intensityOf(i));
    EXPECT_EQ(m.classification[i], classOf(i, ext));
    EXPECT_EQ(m.returnNumber[i], ext ? 1 + i % 15 : 1 + i % 7);
    EXPECT_EQ(m.numberOfReturns[i], ext ? 15 : 7);
    if (hasGps) EXPECT_EQ(m.gpsTime[i], 1.5e8 + 0.25 * i);
    if (hasRgb) {
      EXPECT_EQ(m.rgb[i][0], i);
      EXPECT_EQ(m.rgb[i][1], 10000 + i);
      EXPECT_EQ(m.rgb[i][2], 20000 + i);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllFormats, LasFormats,
                         ::testing::Values(Fmt{0, 0, 20}, Fmt{1, 1, 28}, Fmt{2, 2, 26}, Fmt{3, 2, 34}, Fmt{4, 3, 57},
                                           Fmt{5, 3, 63}, Fmt{6, 4, 30}, Fmt{7, 4, 36}, Fmt{8, 4, 38}, Fmt{9, 4, 59},
                                           Fmt{10, 4, 67}, Fmt{1, 4, 28}, Fmt{0, 2, 25}));

TEST(LasExtraBytes, TypesScaleOffsetArraysAndUndocumentedBytes) {
  test::LasSpec s = test::smallPf1(4);
  // 28 base + u8 (1) + undocumented 3 + i16 scaled (2) + double (8) + u16[2] (4) + 5 trailing undocumented = 51
  s.recordLength = 51;
  std::vector<uint8_t> desc;
  for (const auto& d : {test::extraDescriptor("cls8", 1, 0), test::extraDescriptor("", 0, 3),
                        test::extraDescriptor("height", 4, 8 | 16, 0.01, 100.0), test::extraDescriptor("dbl", 10, 0),
                        test::extraDescriptor("pair", 13, 0)})
    desc.insert(desc.end(), d.begin(), d.end());
  s.vlrs.push_back({"LASF_Spec", 4, desc});
  std::vector<uint8_t> pts;
  for (size_t i = 0; i < 4; ++i) {
    std::vector<uint8_t> r(s.points.begin() + 28 * i, s.points.begin() + 28 * (i + 1));
    r.resize(51, 0xAB);
    r[28] = static_cast<uint8_t>(200 + i);
    poke<int16_t>(r, 32, static_cast<int16_t>(-150 + i));
    poke<double>(r, 34, 0.125 * i);
    poke<uint16_t>(r, 42, static_cast<uint16_t>(7 * i));
    poke<uint16_t>(r, 44, static_cast<uint16_t>(60000));
    pts.insert(pts.end(), r.begin(), r.end());
  }
  s.points = pts;
  const std::string path = test::scratchDir("las_extra") + "/e.las";
  test::writeBytes(path, test::buildLas(s));
  const Map m = readLas(path);
  ASSERT_EQ(m.size(), 4u);
  ASSERT_EQ(m.extra.size(), 5u);
  EXPECT_EQ(m.extra[0].name, "cls8");
  EXPECT_EQ(m.extra[1].name, "height");
  EXPECT_EQ(m.extra[2].name, "dbl");
  EXPECT_EQ(m.extra[3].name, "pair[0]");
  EXPECT_EQ(m.extra[4].name, "pair[1]");
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(m.extra[0].values[i], 200.0 + i);
    EXPECT_NEAR(m.extra[1].values[i], (-150.0 + i) * 0.01 + 100.0, 1e-12);
    EXPECT_EQ(m.extra[2].values[i], 0.125 * i);
    EXPECT_EQ(m.extra[3].values[i], 7.0 * i);
    EXPECT_EQ(m.extra[4].values[i], 60000.0);
  }
}

TEST(LasExtraBytes, BytesWithoutDescriptorsAreSkipped) {
  test::LasSpec s = test::smallPf1(3);
  s.recordLength = 40;
  std::vector<uint8_t> pts;
  for (size_t i = 0; i < 3; ++i) {
    pts.insert(pts.end(), s.points.begin() + 28 * i, s.points.begin() + 28 * (i + 1));
    pts.insert(pts.end(), 12, 0x5A);
  }
  s.points = pts;
  const std::string path = test::scratchDir("las_extra_skip") + "/e.las";
  test::writeBytes(path, test::buildLas(s));
  const Map m = readLas(path);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_TRUE(m.extra.empty());
  EXPECT_NEAR(m.toOriginal(m.points[2]).y(), 5000004.0, 1e-6);
}

std::vector<uint8_t> bytesOf(const std::string& s) {
  std::vector<uint8_t> b(s.begin(), s.end());
  b.push_back(0);
  return b;
}

TEST(LasCrs, GeoTiffProjectedKeyAndAsciiParams) {
  test::LasSpec s = test::smallPf1(2);
  const uint16_t keys[] = {1, 1, 0, 3, 1024, 0, 1, 1, 3072, 0, 1, 32633, 3073, 34737, 20, 0};
  std::vector<uint8_t> k(reinterpret_cast<const uint8_t*>(keys), reinterpret_cast<const uint8_t*>(keys) + sizeof keys);
  s.vlrs.push_back({"LASF_Projection", 34735, k});
  s.vlrs.push_back({"LASF_Projection", 34737, bytesOf("WGS 84 / UTM zone 33N|")});
  const std::string path = test::scratchDir("las_crs_geotiff") + "/c.las";
  test::writeBytes(path, test::buildLas(s));
  EXPECT_EQ(readLas(path).crs, "EPSG:32633; WGS 84 / UTM zone 33N|");
}

TEST(LasCrs, GeographicKey) {
  test::LasSpec s = test::smallPf1(2);
  const uint16_t keys[] = {1, 1, 0, 1, 2048, 0, 1, 4326};
  std::vector<uint8_t> k(reinterpret_cast<const uint8_t*>(keys), reinterpret_cast<const uint8_t*>(keys) + sizeof keys);
  s.vlrs.push_back({"LASF_Projection", 34735, k});
  const std::string path = test::scratchDir("las_crs_geo") + "/c.las";
  test::writeBytes(path, test::buildLas(s));
  EXPECT_EQ(readLas(path).crs, "EPSG:4326");
}

TEST(LasCrs, WktInAnEvlrOfLas14) {
  test::LasSpec s = test::smallPf1(2);
  s.minor = 4;
  const std::string wkt = "PROJCS[\"ETRS89 / UTM zone 32N\",GEOGCS[\"ETRS89\"]]";
  s.evlrs.push_back({"LASF_Projection", 2112, bytesOf(wkt)});
  const std::string path = test::scratchDir("las_crs_evlr") + "/c.las";
  test::writeBytes(path, test::buildLas(s));
  const Map m = readLas(path);
  EXPECT_EQ(m.crs, wkt);
  EXPECT_EQ(m.size(), 2u);
}

TEST(LasHeaderBounds, ZeroBoundsDoNotCostUtmPrecision) {
  // A writer that left the bounds zero: the first point decides the offset, so millimetres survive.
  test::LasSpec s = test::smallPf1(5);
  s.min = {0, 0, 0};
  s.max = {0, 0, 0};
  const std::string path = test::scratchDir("las_zero_bounds") + "/z.las";
  test::writeBytes(path, test::buildLas(s));
  const Map m = readLas(path);
  EXPECT_EQ(m.offset, Eigen::Vector3d(500000, 5000000, 0));
  EXPECT_NEAR(m.toOriginal(m.points[4]).y(), 5000008.0, 1e-6);
}

}  // namespace
}  // namespace cc
