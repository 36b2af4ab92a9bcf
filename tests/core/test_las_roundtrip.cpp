// LAS writer -> reader round trips with UTM-sized coordinates: every written point format, every attribute,
// extra fields, CRS text. The truth is the map built here, compared to 1 mm in the original frame.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "core/test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"

namespace cc {
namespace {

struct Want {
  bool gps = false, rgb = false;
  uint8_t maxClass = 31, maxReturn = 5;
};

Map utmMap(const Want& w, size_t n = 2000) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0, 300), uz(0, 40);
  std::vector<Eigen::Vector3d> original;
  for (size_t i = 0; i < n; ++i) original.push_back({500000.123 + ux(rng), 5000000.456 + ux(rng), 100 + uz(rng)});
  Map m = mapFromOriginal(original);
  for (size_t i = 0; i < n; ++i) {
    m.intensity.push_back(static_cast<uint16_t>(rng() & 0xFFFF));
    m.classification.push_back(static_cast<uint8_t>(rng() % (w.maxClass + 1u)));
    const uint8_t num = static_cast<uint8_t>(1 + rng() % w.maxReturn);
    m.numberOfReturns.push_back(num);
    m.returnNumber.push_back(static_cast<uint8_t>(1 + rng() % num));
    if (w.rgb)
      m.rgb.push_back({static_cast<uint16_t>(rng() & 0xFFFF), static_cast<uint16_t>(rng() & 0xFFFF),
                       static_cast<uint16_t>(rng() & 0xFFFF)});
    if (w.gps) m.gpsTime.push_back(300000.0 + i * 0.0001234);
  }
  m.classification[0] = 2;  // ground must survive
  return m;
}

void expectSamePoints(const Map& a, const Map& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    const Eigen::Vector3d pa = a.toOriginal(a.points[i]), pb = b.toOriginal(b.points[i]);
    ASSERT_LE((pa - pb).cwiseAbs().maxCoeff(), 0.001) << "point " << i;
  }
}

void expectSameAttributes(const Map& a, const Map& b) {
  EXPECT_EQ(a.intensity, b.intensity);
  EXPECT_EQ(a.classification, b.classification);
  EXPECT_EQ(a.returnNumber, b.returnNumber);
  EXPECT_EQ(a.numberOfReturns, b.numberOfReturns);
  if (a.hasRgb()) EXPECT_EQ(a.rgb, b.rgb);
  if (a.hasGpsTime()) EXPECT_EQ(a.gpsTime, b.gpsTime);
}

struct Case {
  Want want;
  int minor;
  int expectedFormat;
  int expectedMinor;
};

class LasRoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(LasRoundTrip, KeepsCoordinatesToOneMillimetreAndEveryAttribute) {
  const Case c = GetParam();
  const Map m = utmMap(c.want);
  const std::string path = test::scratchDir("las_rt_" + std::to_string(c.expectedFormat)) + "/m.las";
  WriteOptions opt;
  opt.lasMinorVersion = c.minor;
  writeLas(m, path, opt);
  const Map r = readLas(path);
  EXPECT_EQ(r.format, "las");
  EXPECT_EQ(r.lasVersionMajor, 1);
  EXPECT_EQ(r.lasVersionMinor, c.expectedMinor);
  EXPECT_EQ(r.lasPointFormat, c.expectedFormat);
  EXPECT_EQ(r.hasRgb(), c.want.rgb);
  EXPECT_EQ(r.droppedInvalid, 0u);
  expectSamePoints(m, r);
  expectSameAttributes(m, r);
  EXPECT_EQ(r.classification[0], 2);
  // The header bounds were computed from the data: the map offset is their floor, as for any LAS.
  const Bounds b = originalBounds(m);
  EXPECT_EQ(r.offset, chooseOffset(b.min)) << "offset from header min";
}

INSTANTIATE_TEST_SUITE_P(Formats, LasRoundTrip,
                         ::testing::Values(Case{{false, false}, 2, 0, 2}, Case{{true, false}, 2, 1, 2},
                                           Case{{false, true}, 2, 2, 2}, Case{{true, true}, 2, 3, 2},
                                           Case{{true, false}, 4, 6, 4}, Case{{true, true}, 4, 7, 4},
                                           Case{{true, false, 200, 5}, 2, 6, 4}, Case{{false, true, 31, 12}, 2, 7, 4}));

TEST(LasRoundTrip, ExtraFieldsBecomeDoubleExtraBytes) {
  Map m = utmMap({true, false}, 500);
  ScalarField tree{"treeID", {}}, h{"height_above_ground", {}};
  for (size_t i = 0; i < m.size(); ++i) {
    tree.values.push_back(static_cast<double>(i % 37));
    h.values.push_back(0.001 * i - 0.25);
  }
  m.extra = {tree, h};
  const std::string path = test::scratchDir("las_rt_extra") + "/m.las";
  writeLas(m, path);
  const Map r = readLas(path);
  ASSERT_EQ(r.extra.size(), 2u);
  EXPECT_EQ(r.extra[0].name, "treeID");
  EXPECT_EQ(r.extra[1].name, "height_above_ground");
  EXPECT_EQ(r.extra[0].values, tree.values);
  EXPECT_EQ(r.extra[1].values, h.values);
  expectSamePoints(m, r);
}

TEST(LasRoundTrip, WktCrsIsKeptVerbatim) {
  Map m = utmMap({}, 10);
  m.crs = "PROJCS[\"WGS 84 / UTM zone 33N\",GEOGCS[\"WGS 84\"],UNIT[\"metre\",1]]";
  const std::string dir = test::scratchDir("las_rt_crs");
  for (int minor : {2, 4}) {
    WriteOptions opt;
    opt.lasMinorVersion = minor;
    writeLas(m, dir + "/m.las", opt);
    EXPECT_EQ(readLas(dir + "/m.las").crs, m.crs) << "LAS 1." << minor;
  }
}

TEST(LasRoundTrip, EpsgCrsBecomesGeoKeys) {
  Map m = utmMap({}, 10);
  m.crs = "EPSG:32633";
  const std::string path = test::scratchDir("las_rt_epsg") + "/m.las";
  writeLas(m, path);
  EXPECT_EQ(readLas(path).crs, "EPSG:32633");
}

TEST(LasRoundTrip, CoarserScaleRoundsToThatScale) {
  const Map m = utmMap({}, 300);
  WriteOptions opt;
  opt.lasScale = 0.01;
  const std::string path = test::scratchDir("las_rt_scale") + "/m.las";
  writeLas(m, path, opt);
  const Map r = readLas(path);
  ASSERT_EQ(r.size(), m.size());
  for (size_t i = 0; i < m.size(); ++i)
    ASSERT_LE((m.toOriginal(m.points[i]) - r.toOriginal(r.points[i])).cwiseAbs().maxCoeff(), 0.005 + 1e-4);
}

TEST(LasRoundTrip, EmptyMapWritesAValidFile) {
  Map m;
  const std::string path = test::scratchDir("las_rt_empty") + "/m.las";
  writeLas(m, path);
  EXPECT_EQ(readLas(path).size(), 0u);
}

TEST(LasWriter, RejectsBadOptions) {
  const Map m = utmMap({}, 5);
  const std::string path = test::scratchDir("las_w_bad") + "/m.las";
  WriteOptions negative;  // 0 asks for the automatic scale (lasQuantizationFor); a negative one is an error
  negative.lasScale = -0.001;
  EXPECT_THROW(writeLas(m, path, negative), Error);
  WriteOptions v3;
  v3.lasMinorVersion = 3;
  EXPECT_THROW(writeLas(m, path, v3), Error);
}

TEST(LasWriter, RefusesCoordinatesThatDoNotFitTheScale) {
  Map m = utmMap({}, 5);
  m.points[3].x() = 3.0e6f;  // 3000 km from the offset: more than 2^31 mm
  const std::string path = test::scratchDir("las_w_range") + "/m.las";
  EXPECT_THROW(writeLas(m, path), Error);
  EXPECT_FALSE(std::filesystem::exists(path)) << "no half file under the target name";
}

}  // namespace
}  // namespace cc
