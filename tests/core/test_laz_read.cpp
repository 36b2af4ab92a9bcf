// readLas on LAZ files: the map must equal the one read from the uncompressed twin (the LAS reader is the
// oracle's interpreter here; the twin's records were checked byte for byte in test_laz_twins.cpp).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "core/test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"

namespace cc {
namespace {

void expectSameMap(const Map& a, const Map& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_EQ(a.offset, b.offset) << what;
  EXPECT_EQ(a.points, b.points) << what;
  EXPECT_EQ(a.intensity, b.intensity) << what;
  EXPECT_EQ(a.classification, b.classification) << what;
  EXPECT_EQ(a.returnNumber, b.returnNumber) << what;
  EXPECT_EQ(a.numberOfReturns, b.numberOfReturns) << what;
  EXPECT_EQ(a.rgb, b.rgb) << what;
  // Bitwise: random-valued files hold NaN times, which never compare equal.
  ASSERT_EQ(a.gpsTime.size(), b.gpsTime.size()) << what;
  EXPECT_EQ(std::memcmp(a.gpsTime.data(), b.gpsTime.data(), a.gpsTime.size() * sizeof(double)), 0) << what;
  ASSERT_EQ(a.extra.size(), b.extra.size()) << what;
  for (size_t i = 0; i < a.extra.size(); ++i)
    EXPECT_EQ(std::memcmp(a.extra[i].values.data(), b.extra[i].values.data(), a.extra[i].values.size() * 8), 0)
        << what;
  EXPECT_EQ(a.lasPointFormat, b.lasPointFormat) << what;
  EXPECT_EQ(a.crs, b.crs) << what;
}

TEST(LazRead, EveryLazOpensAsTheSameMapAsItsTwin) {
  CC_REQUIRE_SHARED(laz, "laz");
  CC_REQUIRE_SHARED(real, "real");
  std::vector<std::string> bases;
  for (const auto& e : std::filesystem::directory_iterator(laz))
    if (e.path().extension() == ".laz")
      bases.push_back((e.path().parent_path() / e.path().stem()).string());
  for (const char* r : {"chablais3-forest-inventory/las_chablais3", "lidr-megaplot/Megaplot",
                        "lidr-mixedconifer/MixedConifer", "lidr-topography/Topography"})
    bases.push_back(real + "/" + r);
  EXPECT_EQ(bases.size(), 19u);
  for (const auto& b : bases) {
    const Map z = readMap(b + ".laz");
    expectSameMap(z, readMap(b + ".las"), b);
    EXPECT_EQ(z.format, "las");
    EXPECT_NE(z.lasCompression.find("LASzip"), std::string::npos) << z.lasCompression;
    EXPECT_TRUE(z.lazCompressor >= 1 && z.lazCompressor <= 3);
    EXPECT_EQ(z.sourcePath, b + ".laz");
  }
}

TEST(LazRead, ReportsCompressorAndChunkSize) {
  CC_REQUIRE_SHARED(laz, "laz");
  const Map copc = readLas(laz + "/pf7_simple_copc.laz");
  EXPECT_EQ(copc.lazCompressor, 3);
  EXPECT_EQ(copc.lazChunkSize, 0xFFFFFFFFu);
  const Map c10k = readLas(laz + "/pf1_extrabytes_mixedconifer_c10k.laz");
  EXPECT_EQ(c10k.lazCompressor, 2);
  EXPECT_EQ(c10k.lazChunkSize, 10000u);
}

TEST(LazRead, LegacyPointwiseLazOpens) {
  CC_REQUIRE_SHARED(laz, "laz");
  const Map m = readLas(laz + "/pf0_pointwise_v1.laz");
  EXPECT_EQ(m.size(), 11781u);
  EXPECT_EQ(m.lazCompressor, 1);
  EXPECT_NE(m.lasCompression.find("pointwise (1)"), std::string::npos) << m.lasCompression;
}

}  // namespace
}  // namespace cc
