// Damaged LAZ input must end in cc::Error (kind Input) naming the problem: never a crash, a hang or a huge
// allocation. Each test damages one thing in a real oracle file (skipped without ../shared).
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/laz_twin_util.h"
#include "core/test_util.h"
#include "cropcloud/error.h"
#include "io_laz/byte_order.h"
#include "io_laz/laz_decoder.h"

namespace cc {
namespace {

struct Damaged {
  test::LasHeaderFacts h;
  LazInfo info;
  LazPointLayout layout;
};

Damaged loadOracle(const std::string& path) {
  Damaged d;
  d.h = test::readHeaderFacts(path);
  d.info = parseLazVlr(d.h.lazVlr.data(), d.h.lazVlr.size(), path);
  d.layout = {d.h.pointOffset, d.h.pointCount, d.h.recordLength};
  return d;
}

// Decodes bytes; returns the error's problem text, or "" when decoding succeeded.
std::string decodeProblem(const std::vector<uint8_t>& bytes, const LazInfo& info, const LazPointLayout& layout,
                          unsigned threads = 2) {
  LazMemorySource src(bytes.data(), bytes.size(), "damaged.laz");
  LazDecodeOptions opt;
  opt.threads = threads;
  try {
    uint64_t n = 0;
    decodeLazPoints(src, info, layout, [&](const uint8_t*, size_t c) { n += c; }, noProgress(), opt);
    EXPECT_EQ(n, layout.pointCount);
    return "";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input) << e.problem();
    EXPECT_EQ(e.file(), "damaged.laz");
    return e.problem().empty() ? "(empty problem)" : e.problem();
  }
}

TEST(LazCorrupt, TruncatedChunkDataIsAnError) {
  CC_REQUIRE_SHARED(dir, "laz");
  for (const char* name : {"pf3_autzen_trim", "pf7_autzen_trim"}) {
    const Damaged d = loadOracle(dir + "/" + name + ".laz");
    for (double keep : {0.3, 0.7, 0.99}) {
      std::vector<uint8_t> cut(d.h.bytes.begin(), d.h.bytes.begin() + long(double(d.h.bytes.size()) * keep));
      EXPECT_NE(decodeProblem(cut, d.info, d.layout), "") << name << " cut to " << keep;
    }
  }
}

TEST(LazCorrupt, ChunkTablePointerPastTheEndIsAnError) {
  CC_REQUIRE_SHARED(dir, "laz");
  const Damaged d = loadOracle(dir + "/pf1_1815.laz");
  for (uint64_t bad : {uint64_t(1) << 40, uint64_t(d.h.bytes.size()), uint64_t(d.h.pointOffset) + 2}) {
    std::vector<uint8_t> b = d.h.bytes;
    laz::storeU64(&b[d.h.pointOffset], bad);
    const std::string p = decodeProblem(b, d.info, d.layout);
    EXPECT_NE(p.find("chunk"), std::string::npos) << bad << ": " << p;
  }
}

TEST(LazCorrupt, ChunkSizesPastTheTableAreAnError) {
  CC_REQUIRE_SHARED(dir, "laz");
  const Damaged d = loadOracle(dir + "/pf8_terrascan_c10k.laz");
  // Rewrite the coded chunk table with garbage: chunk byte counts then point anywhere.
  std::vector<uint8_t> b = d.h.bytes;
  const uint64_t table = laz::loadU64(&b[d.h.pointOffset]);
  std::mt19937 rng(3);
  for (size_t i = table + 8; i < b.size(); ++i) b[i] = uint8_t(rng());
  EXPECT_NE(decodeProblem(b, d.info, d.layout), "");
}

TEST(LazCorrupt, LyingPointCountIsAnErrorWithoutAGiantAllocation) {
  CC_REQUIRE_SHARED(dir, "laz");
  for (const char* name : {"pf0_point10", "pf7_simple_copc", "pf6_rand_c20k"}) {
    const Damaged d = loadOracle(dir + "/" + name + ".laz");
    for (uint64_t claimed : {d.layout.pointCount + 1, d.layout.pointCount * 3, uint64_t(1) << 40}) {
      LazPointLayout lie = d.layout;
      lie.pointCount = claimed;
      const std::string p = decodeProblem(d.h.bytes, d.info, lie);
      EXPECT_NE(p, "") << name << " claiming " << claimed;
    }
  }
}

TEST(LazCorrupt, FewerPointsThanTheChunksHoldDecodesThatMany) {
  CC_REQUIRE_SHARED(dir, "laz");
  const Damaged d = loadOracle(dir + "/pf3_autzen_trim.laz");
  LazPointLayout fewer = d.layout;
  fewer.pointCount = 60001;  // into the second chunk of 50000
  EXPECT_EQ(decodeProblem(d.h.bytes, d.info, fewer), "");
}

TEST(LazCorrupt, RecordLengthMismatchIsAnError) {
  CC_REQUIRE_SHARED(dir, "laz");
  const Damaged d = loadOracle(dir + "/pf2_point_color.laz");
  LazPointLayout wrong = d.layout;
  wrong.recordLength = uint16_t(d.layout.recordLength + 2);
  EXPECT_NE(decodeProblem(d.h.bytes, d.info, wrong).find("bytes per point"), std::string::npos);
}

TEST(LazCorrupt, GarbageInsideChunksNeverCrashes) {
  CC_REQUIRE_SHARED(dir, "laz");
  for (const char* name : {"pf3_extrabytes", "pf8_terrascan", "pf7_simple_copc", "pf1_1815"}) {
    const Damaged d = loadOracle(dir + "/" + name + ".laz");
    const uint64_t table = laz::loadU64(&d.h.bytes[d.h.pointOffset]);
    std::mt19937 rng(11);
    int errors = 0;
    for (int trial = 0; trial < 16; ++trial) {
      std::vector<uint8_t> b = d.h.bytes;
      // Damage a few bytes of compressed data, sometimes a whole run.
      const size_t span = size_t(table - d.h.pointOffset - 8);
      const size_t at = d.h.pointOffset + 8 + rng() % span;
      const size_t len = (trial % 4 == 0) ? std::min<size_t>(200, size_t(table) - at) : 3;
      for (size_t i = 0; i < len; ++i) b[at + i] = uint8_t(rng());
      if (decodeProblem(b, d.info, d.layout) != "") ++errors;
    }
    // Damaged points may still decode (to wrong values); the point is that nothing crashed or hung.
    SUCCEED() << name << ": " << errors << " of 16 damaged files were rejected";
  }
}

std::vector<uint8_t> vlrWith(const std::vector<uint8_t>& vlr, size_t at, uint16_t value) {
  std::vector<uint8_t> v = vlr;
  laz::storeU16(&v[at], value);
  return v;
}

TEST(LazVlr, UnknownOrUnsupportedFieldsAreClearErrors) {
  CC_REQUIRE_SHARED(dir, "laz");
  const test::LasHeaderFacts h = test::readHeaderFacts(dir + "/pf3_point_color_time.laz");
  const auto& vlr = h.lazVlr;
  const auto problem = [](const std::vector<uint8_t>& v) {
    try {
      parseLazVlr(v.data(), v.size(), "x.laz");
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Input);
      return e.problem();
    }
    return std::string();
  };
  EXPECT_EQ(problem(vlr), "");
  EXPECT_NE(problem(vlrWith(vlr, 0, 7)).find("compressor"), std::string::npos);
  EXPECT_NE(problem(vlrWith(vlr, 2, 1)).find("coder"), std::string::npos);
  EXPECT_NE(problem(vlrWith(vlr, 34, 3)).find("item type 3"), std::string::npos);     // LONG: never used
  EXPECT_NE(problem(vlrWith(vlr, 34, 99)).find("item type 99"), std::string::npos);
  EXPECT_NE(problem(vlrWith(vlr, 34 + 4, 9)).find("version"), std::string::npos);    // POINT10 v9
  EXPECT_NE(problem(vlrWith(vlr, 34 + 2, 21)).find("size"), std::string::npos);      // POINT10 of 21 bytes
  EXPECT_NE(problem(vlrWith(vlr, 32, 200)).find("items"), std::string::npos);        // more items than bytes
  EXPECT_NE(problem(vlrWith(vlrWith(vlr, 34 + 6, 10), 34 + 8, 30)).find("compressor"), std::string::npos);
  EXPECT_NE(problem(std::vector<uint8_t>(vlr.begin(), vlr.begin() + 20)).find("34"), std::string::npos);
  std::vector<uint8_t> zeroChunk = vlr;
  laz::storeU32(&zeroChunk[12], 0);
  EXPECT_NE(problem(zeroChunk).find("chunk size"), std::string::npos);
}

}  // namespace
}  // namespace cc
