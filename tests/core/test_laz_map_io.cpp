// writeMap to .laz then readMap: the map must come back exactly as the same map written to .las reads back
// (LAS 1.2 uses the point10 codecs, LAS 1.4 the layered point14 ones), with UTM-sized coordinates.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"

namespace cc {
namespace {

Map utmMap(size_t n, bool withRgb, bool withTime) {
  std::mt19937 rng(42);
  Map m;
  m.offset = {500000.0, 5000000.0, 100.0};
  for (size_t i = 0; i < n; ++i) {
    m.points.emplace_back(float(i % 1000) * 0.013f, float(i / 1000) * 0.021f, float(rng() % 3000) * 0.001f);
    m.intensity.push_back(uint16_t(rng() % 4000));
    m.classification.push_back(uint8_t(rng() % 5 ? 2 : 5));
    const uint8_t nr = uint8_t(1 + rng() % 3);
    m.numberOfReturns.push_back(nr);
    m.returnNumber.push_back(uint8_t(1 + rng() % nr));
    if (withRgb) m.rgb.push_back({uint16_t(rng()), uint16_t(rng() % 256 * 256), 1000});
    if (withTime) m.gpsTime.push_back(3.0e5 + double(i / 3) * 1e-5);
  }
  m.extra.push_back({"treeID", {}});
  for (size_t i = 0; i < n; ++i) m.extra[0].values.push_back(double(i % 77));
  m.format = "synth";
  return m;
}

void expectSame(const Map& a, const Map& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.offset, b.offset);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.intensity, b.intensity);
  EXPECT_EQ(a.classification, b.classification);
  EXPECT_EQ(a.returnNumber, b.returnNumber);
  EXPECT_EQ(a.numberOfReturns, b.numberOfReturns);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.gpsTime, b.gpsTime);
  ASSERT_EQ(a.extra.size(), b.extra.size());
  for (size_t i = 0; i < a.extra.size(); ++i) EXPECT_EQ(a.extra[i].values, b.extra[i].values);
}

TEST(LazMapIo, WriteThenReadIsTheSameAsThroughLas) {
  const std::string dir = test::scratchDir("laz_map_io");
  for (int minor : {2, 4}) {
    for (const bool rgb : {false, true}) {
      const Map m = utmMap(120007, rgb, true);
      WriteOptions wo;
      wo.lasMinorVersion = minor;
      const std::string las = dir + "/m.las", laz = dir + "/m.laz";
      writeMap(m, las, wo);
      writeMap(m, laz, wo);
      const Map viaLas = readMap(las), viaLaz = readMap(laz);
      expectSame(viaLaz, viaLas);
      EXPECT_EQ(viaLaz.lazCompressor, minor == 4 ? 3 : 2);
      // Coordinates survive to 1 mm in the original frame (a UTM-sized offset).
      for (size_t i = 0; i < m.size(); i += 997)
        EXPECT_LT((viaLaz.toOriginal(viaLaz.points[i]) - m.toOriginal(m.points[i])).norm(), 1e-3);
    }
  }
}

TEST(LazMapIo, EmptyMapWritesAReadableLaz) {
  const std::string dir = test::scratchDir("laz_map_io_empty");
  Map m;
  m.offset = {1, 2, 3};
  writeMap(m, dir + "/e.laz");
  EXPECT_EQ(readMap(dir + "/e.laz").size(), 0u);
}

}  // namespace
}  // namespace cc
