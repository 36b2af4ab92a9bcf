// Every LAZ oracle in ../shared/data/laz (and the LAZ files in ../shared/data/real with a LAS beside them)
// must decode to its uncompressed twin's point records, byte for byte. The twins were made by laz-perf and
// checked with LASzip (see the README there), so they are independent of this decoder.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/laz_twin_util.h"
#include "cropcloud/error.h"
#include "core/test_util.h"
#include "io_laz/laz_decoder.h"

namespace cc {
namespace {

std::vector<uint8_t> decodeAll(const std::string& path, unsigned threads, LazInfo* infoOut = nullptr) {
  const test::LasHeaderFacts h = test::readHeaderFacts(path);
  const LazInfo info = parseLazVlr(h.lazVlr.data(), h.lazVlr.size(), path);
  if (infoOut) *infoOut = info;
  LazFileSource src(path);
  std::vector<uint8_t> out;
  LazDecodeOptions opt;
  opt.threads = threads;
  decodeLazPoints(src, info, {h.pointOffset, h.pointCount, h.recordLength},
                  [&](const uint8_t* r, size_t n) { out.insert(out.end(), r, r + n * h.recordLength); },
                  noProgress(), opt);
  return out;
}

void expectTwin(const std::string& laz, const std::string& las) {
  const test::LasHeaderFacts twin = test::readHeaderFacts(las);
  const std::vector<uint8_t> want = test::pointBlock(twin);
  for (unsigned threads : {1u, 2u}) {
    const std::vector<uint8_t> got = decodeAll(laz, threads);
    ASSERT_EQ(got.size(), want.size()) << laz;
    size_t firstDiff = 0;
    while (firstDiff < got.size() && got[firstDiff] == want[firstDiff]) ++firstDiff;
    EXPECT_EQ(firstDiff, got.size()) << laz << ": first difference at record " << firstDiff / twin.recordLength
                                     << " byte " << firstDiff % twin.recordLength << " (threads " << threads << ")";
  }
}

class LazTwin : public ::testing::TestWithParam<const char*> {};

TEST_P(LazTwin, DecodesToTwinRecords) {
  CC_REQUIRE_SHARED(dir, "laz");
  const std::string base = dir + "/" + GetParam();
  expectTwin(base + ".laz", base + ".las");
}

INSTANTIATE_TEST_SUITE_P(Oracles, LazTwin,
                         ::testing::Values("pf0_point10", "pf0_pointwise_v1", "pf1_1815", "pf1_extrabytes_mixedconifer_c10k",
                                           "pf2_point_color", "pf3_point_color_time", "pf3_autzen_trim",
                                           "pf3_extrabytes", "pf3_extrabytes_las14", "pf6_1_4_w_evlr",
                                           "pf6_rand_c20k", "pf7_autzen_trim", "pf7_simple_copc",
                                           "pf8_terrascan", "pf8_terrascan_c10k"));

class RealLazTwin : public ::testing::TestWithParam<const char*> {};

TEST_P(RealLazTwin, DecodesToTwinRecords) {
  CC_REQUIRE_SHARED(dir, "real");
  const std::string base = dir + "/" + GetParam();
  expectTwin(base + ".laz", base + ".las");
}

INSTANTIATE_TEST_SUITE_P(Real, RealLazTwin,
                         ::testing::Values("chablais3-forest-inventory/las_chablais3", "lidr-megaplot/Megaplot",
                                           "lidr-mixedconifer/MixedConifer", "lidr-topography/Topography"));

TEST(LazTwinInfo, VlrFieldsMatchTheReadmeTable) {
  CC_REQUIRE_SHARED(dir, "laz");
  const test::LasHeaderFacts h = test::readHeaderFacts(dir + "/pf7_simple_copc.laz");
  const LazInfo info = parseLazVlr(h.lazVlr.data(), h.lazVlr.size(), "copc");
  EXPECT_EQ(info.compressor, 3);
  EXPECT_TRUE(info.variableChunks());
  EXPECT_EQ(info.versionMajor, 3);
  EXPECT_EQ(info.versionMinor, 4);
  EXPECT_EQ(info.versionRevision, 3);
  ASSERT_EQ(info.items.size(), 2u);
  EXPECT_EQ(info.items[1].type, LazItemType::Rgb14);
  LazFileSource src(dir + "/pf7_simple_copc.laz");
  EXPECT_EQ(readLazChunkTable(src, info, {h.pointOffset, h.pointCount, h.recordLength}).size(), 65u);
}

}  // namespace
}  // namespace cc
