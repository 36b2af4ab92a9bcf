// `cropcloud-cli convert` between LAS and LAZ with no processing option copies the point records: every LAZ
// oracle converted to LAS must hold its twin's records byte for byte (the twins come from laz-perf and LASzip,
// see ../shared/data/laz/README.md), and LAS -> LAZ -> LAS must give back the same file. A generated file with
// random record bytes, VLRs and an EVLR covers the same without ../shared.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "core/las_builder.h"
#include "core/laz_twin_util.h"
#include "core/test_util.h"

namespace {

using cc::test::LasHeaderFacts;

double f64(const std::vector<uint8_t>& b, size_t at) {
  double v;
  std::memcpy(&v, &b.at(at), 8);
  return v;
}

int32_t i32(const uint8_t* p) {
  int32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

std::string q(const std::string& p) { return "'" + p + "'"; }

void convert(const std::string& dir, const std::string& from, const std::string& to) {
  std::string out;
  ASSERT_EQ(cc::test::runCli(dir, "convert " + q(from) + " " + q(to), out), 0)
      << from << " -> " << to << ": " << cc::test::slurpFile(dir + "/err.txt");
}

// Record block equal, and the header describes it: format, length, count, scale, offset, bounds.
void expectSameRecords(const std::string& wrotePath, const std::string& twinPath) {
  const LasHeaderFacts got = cc::test::readHeaderFacts(wrotePath), want = cc::test::readHeaderFacts(twinPath);
  ASSERT_EQ(got.bytes.at(104) & 0x3F, want.bytes.at(104) & 0x3F) << wrotePath;
  ASSERT_EQ(got.recordLength, want.recordLength) << wrotePath;
  ASSERT_EQ(got.pointCount, want.pointCount) << wrotePath;
  EXPECT_TRUE(std::equal(got.bytes.begin() + 131, got.bytes.begin() + 179, want.bytes.begin() + 131))
      << wrotePath << ": scale or offset changed";
  const std::vector<uint8_t> a = cc::test::pointBlock(got), b = cc::test::pointBlock(want);
  size_t firstDiff = 0;
  while (firstDiff < a.size() && a[firstDiff] == b[firstDiff]) ++firstDiff;
  ASSERT_EQ(firstDiff, a.size()) << wrotePath << ": first difference at record " << firstDiff / got.recordLength
                                 << " byte " << firstDiff % got.recordLength;
  // Bounds from the twin's integers, by hand: max, then min, per axis.
  for (int k = 0; k < 3; ++k) {
    int32_t lo = INT32_MAX, hi = INT32_MIN;
    for (size_t i = 0; i < b.size(); i += want.recordLength) {
      lo = std::min(lo, i32(&b[i + 4 * k]));
      hi = std::max(hi, i32(&b[i + 4 * k]));
    }
    const double scale = f64(want.bytes, 131 + 8 * k), offset = f64(want.bytes, 155 + 8 * k);
    EXPECT_DOUBLE_EQ(f64(got.bytes, 179 + 16 * k), hi * scale + offset) << wrotePath << " axis " << k;
    EXPECT_DOUBLE_EQ(f64(got.bytes, 187 + 16 * k), lo * scale + offset) << wrotePath << " axis " << k;
  }
  EXPECT_TRUE(got.lazVlr.empty()) << wrotePath << ": a LAS file kept the LASzip VLR";
  EXPECT_EQ(got.bytes.at(104) & 0xC0, 0) << wrotePath << ": compression bits left set";
}

void expectPairConverts(const std::string& base, const std::string& tag) {
  const std::string dir = cc::test::scratchDir("cli_laz_copy_" + tag);
  const std::string las = dir + "/a.las", laz = dir + "/b.laz", back = dir + "/c.las";
  convert(dir, base + ".laz", las);
  expectSameRecords(las, base + ".las");
  convert(dir, base + ".las", laz);
  EXPECT_FALSE(cc::test::readHeaderFacts(laz).lazVlr.empty());
  convert(dir, laz, back);
  expectSameRecords(back, base + ".las");
  // The twin went once through our LAZ writer and reader; the original LAZ went through our reader: same file.
  EXPECT_EQ(cc::test::slurpFile(back), cc::test::slurpFile(las)) << base;
}

class CliLazCopy : public ::testing::TestWithParam<const char*> {};

TEST_P(CliLazCopy, ConvertReproducesTwinRecords) {
  CC_REQUIRE_SHARED(dir, "laz");
  expectPairConverts(dir + "/" + GetParam(), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Oracles, CliLazCopy,
                         ::testing::Values("pf0_point10", "pf0_pointwise_v1", "pf1_1815", "pf1_extrabytes_mixedconifer_c10k",
                                           "pf2_point_color", "pf3_point_color_time", "pf3_autzen_trim",
                                           "pf3_extrabytes", "pf3_extrabytes_las14", "pf6_1_4_w_evlr",
                                           "pf6_rand_c20k", "pf7_autzen_trim", "pf7_simple_copc",
                                           "pf8_terrascan", "pf8_terrascan_c10k"));

class CliRealLazCopy : public ::testing::TestWithParam<const char*> {};

TEST_P(CliRealLazCopy, ConvertReproducesTwinRecords) {
  CC_REQUIRE_SHARED(dir, "real");
  std::string tag = GetParam();
  tag = tag.substr(tag.find('/') + 1);
  expectPairConverts(dir + "/" + GetParam(), "real_" + tag);
}

INSTANTIATE_TEST_SUITE_P(Real, CliRealLazCopy,
                         ::testing::Values("chablais3-forest-inventory/las_chablais3", "lidr-megaplot/Megaplot",
                                           "lidr-mixedconifer/MixedConifer", "lidr-topography/Topography"));

// Random bytes in every record field (flags, scan angle, user data, point source, extra bytes) must survive
// LAS -> LAZ -> LAS, with the VLRs, the LAS 1.0 start signature and a 1.4 EVLR.
cc::test::LasSpec randomSpec(int minor, int pf, int rl, uint64_t n, unsigned seed) {
  cc::test::LasSpec s;
  s.minor = minor;
  s.pointFormat = pf;
  s.recordLength = rl;
  s.count = n;
  s.ccddGap = minor == 0;
  s.vlrs.push_back({"LASF_Projection", 2112, {'W', 'K', 'T', 0}});
  s.vlrs.push_back({"someone", 7, std::vector<uint8_t>(300, 0x5A)});
  if (minor >= 4) s.evlrs.push_back({"someone else", 9, std::vector<uint8_t>(1000, 0xA5)});
  std::mt19937 rng(seed);
  s.points.resize(n * size_t(rl));
  for (auto& b : s.points) b = uint8_t(rng());
  return s;
}

TEST(CliLazCopy, RandomRecordsSurviveLasLazLas) {
  const std::string dir = cc::test::scratchDir("cli_laz_copy_random");
  struct Case {
    int minor, pf, rl;
  };
  for (const Case c : {Case{0, 0, 20}, Case{2, 3, 40}, Case{4, 6, 30}, Case{4, 8, 45}}) {
    const std::string tag = std::to_string(c.minor) + "_" + std::to_string(c.pf);
    const std::string src = dir + "/src" + tag + ".las", laz = dir + "/" + tag + ".laz",
                      back = dir + "/" + tag + ".las", direct = dir + "/direct" + tag + ".las";
    const auto bytes = cc::test::buildLas(randomSpec(c.minor, c.pf, c.rl, 70001, unsigned(c.pf)));
    std::ofstream(src, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), long(bytes.size()));
    convert(dir, src, laz);
    convert(dir, laz, back);
    convert(dir, src, direct);
    expectSameRecords(back, src);
    expectSameRecords(direct, src);
    EXPECT_EQ(cc::test::slurpFile(back), cc::test::slurpFile(direct)) << tag;
    const std::string out = cc::test::slurpFile(back);
    EXPECT_NE(out.find(std::string(300, char(0x5A))), std::string::npos) << tag << ": a VLR was lost";
    if (c.minor >= 4) EXPECT_NE(out.find(std::string(1000, char(0xA5))), std::string::npos) << tag << ": EVLR lost";
    if (c.minor == 0) {
      const LasHeaderFacts h = cc::test::readHeaderFacts(back);
      EXPECT_EQ(uint8_t(out[h.pointOffset - 2]), 0xCC);
      EXPECT_EQ(uint8_t(out[h.pointOffset - 1]), 0xDD);
    }
  }
}

}  // namespace
