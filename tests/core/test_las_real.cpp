// The LAS reader on files written by other tools (../shared/data, skipped when absent): point counts and bounds
// must equal what each file's own header says, and the attributes the READMEs document must be there.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "core/test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"

namespace cc {
namespace {

// The few header fields the test needs, read here with plain fread so the check does not trust the reader.
struct RawHeader {
  int minor = 0;
  uint64_t count = 0;
  double scale[3]{}, min[3]{}, max[3]{};
};

RawHeader rawHeader(const std::string& path) {
  uint8_t b[375] = {};
  std::FILE* f = std::fopen(path.c_str(), "rb");
  EXPECT_NE(f, nullptr);
  if (!f) return {};
  const size_t got = std::fread(b, 1, sizeof b, f);
  std::fclose(f);
  EXPECT_GE(got, 227u);
  RawHeader h;
  h.minor = b[25];
  uint32_t legacy;
  std::memcpy(&legacy, b + 107, 4);
  h.count = legacy;
  if (h.minor >= 4) std::memcpy(&h.count, b + 247, 8);
  for (int k = 0; k < 3; ++k) {
    std::memcpy(&h.scale[k], b + 131 + 8 * k, 8);
    std::memcpy(&h.max[k], b + 179 + 16 * k, 8);
    std::memcpy(&h.min[k], b + 187 + 16 * k, 8);
  }
  return h;
}

std::vector<std::string> filesWithExtension(const std::string& dir, const std::string& ext) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

void expectMatchesHeader(const std::string& path) {
  SCOPED_TRACE(path);
  const RawHeader h = rawHeader(path);
  const Map m = readLas(path);
  EXPECT_EQ(m.size(), h.count);
  EXPECT_EQ(m.droppedInvalid, 0u);
  const Bounds b = originalBounds(m);
  ASSERT_TRUE(b.valid);
  for (int k = 0; k < 3; ++k) {
    // Within one scale step, plus the rounding of a float local coordinate (relative 2^-24 of its distance from
    // the offset: it matters only in pf6_rand_c20k, whose random integers span the whole int32 range).
    const double reach = std::max(std::fabs(b.max[k] - m.offset[k]), std::fabs(b.min[k] - m.offset[k]));
    const double tol = h.scale[k] + 1e-6 + reach * std::ldexp(1.0, -23);
    EXPECT_NEAR(b.min[k], h.min[k], tol) << "axis " << k;
    EXPECT_NEAR(b.max[k], h.max[k], tol) << "axis " << k;
  }
}

TEST(LasReal, EveryRealLasMatchesItsHeader) {
  CC_REQUIRE_SHARED(dir, "real");
  const auto files = filesWithExtension(dir, ".las");
  EXPECT_GE(files.size(), 7u);
  for (const auto& f : files) expectMatchesHeader(f);
}

TEST(LasReal, EveryLazTwinLasMatchesItsHeader) {
  CC_REQUIRE_SHARED(dir, "laz");
  const auto files = filesWithExtension(dir, ".las");
  EXPECT_EQ(files.size(), 15u);
  for (const auto& f : files) expectMatchesHeader(f);
}

TEST(LasReal, LazFilesAreRefusedWithHowToDecompress) {
  CC_REQUIRE_SHARED(real, "real");
  CC_REQUIRE_SHARED(laz, "laz");
  auto files = filesWithExtension(laz, ".laz");
  for (const auto& f : filesWithExtension(real, ".laz")) files.push_back(f);
  EXPECT_GE(files.size(), 19u);
  for (const auto& f : files) {
    try {
      readLas(f);
      ADD_FAILURE() << f << " was read";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Input) << f;
      EXPECT_NE(std::string(e.what()).find("LAZ-compressed"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("laszip -i"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
  }
}

TEST(LasReal, MixedConiferTreeIdExtraBytes) {
  CC_REQUIRE_SHARED(dir, "real/lidr-mixedconifer");
  const Map m = readLas(dir + "/MixedConifer.las");
  ASSERT_EQ(m.extra.size(), 1u);
  EXPECT_EQ(m.extra[0].name, "treeID");
  std::map<long, size_t> perTree;
  for (double v : m.extra[0].values) {
    ASSERT_EQ(v, std::round(v)) << "tree ids are integers";
    ++perTree[static_cast<long>(v)];
  }
  // README: 205 trees; points outside any tree carry no id (0 or a no-data value), so allow one more key.
  EXPECT_GE(perTree.size(), 205u);
  EXPECT_LE(perTree.size(), 206u);
}

TEST(LasReal, TopographyHasGroundAndWaterClasses) {
  CC_REQUIRE_SHARED(dir, "real/lidr-topography");
  const Map m = readLas(dir + "/Topography.las");
  std::map<int, size_t> counts;
  for (uint8_t c : m.classification) ++counts[c];
  EXPECT_GT(counts[2], 0u);
  EXPECT_GT(counts[9], 0u);
  EXPECT_EQ(m.size(), 73403u);
  EXPECT_EQ(m.lasPointFormat, 1);
  EXPECT_TRUE(m.hasGpsTime());
}

TEST(LasReal, AutzenGroundCountAndColour) {
  CC_REQUIRE_SHARED(dir, "real/autzen-als");
  for (const char* name : {"autzen_trim.las", "autzen_trim_7.las"}) {
    const Map m = readLas(dir + "/" + name);
    size_t ground = 0;
    for (uint8_t c : m.classification) ground += c == 2;
    EXPECT_EQ(ground, 26107u) << name;
    EXPECT_TRUE(m.hasRgb()) << name;
  }
  EXPECT_EQ(readLas(dir + "/autzen_trim_7.las").lasPointFormat, 7);
}

TEST(LasReal, Las10WithPointDataSignature) {
  CC_REQUIRE_SHARED(dir, "laz");
  const Map m = readLas(dir + "/pf0_pointwise_v1.las");
  EXPECT_EQ(m.lasVersionMajor, 1);
  EXPECT_EQ(m.lasVersionMinor, 0);
  EXPECT_EQ(m.lasPointFormat, 0);
  EXPECT_EQ(m.size(), 11781u);
}

TEST(LasReal, Las14WithEvlr) {
  CC_REQUIRE_SHARED(dir, "laz");
  const Map m = readLas(dir + "/pf6_1_4_w_evlr.las");
  EXPECT_EQ(m.lasVersionMinor, 4);
  EXPECT_EQ(m.lasPointFormat, 6);
  EXPECT_EQ(m.size(), 1000u);
}

TEST(LasReal, ExtraBytesOfPdalAndLasToolsFiles) {
  CC_REQUIRE_SHARED(dir, "laz");
  for (const char* name : {"pf3_extrabytes.las", "pf3_extrabytes_las14.las"}) {
    const Map m = readLas(dir + "/" + name);
    EXPECT_FALSE(m.extra.empty()) << name;
    for (const auto& f : m.extra) EXPECT_EQ(f.values.size(), m.size()) << name << " " << f.name;
  }
}

}  // namespace
}  // namespace cc
