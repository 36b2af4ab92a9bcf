// Every file of the corrupted corpus (tests/fuzz/corrupt_corpus) must be refused with an Input error whose message
// is one line, names the file and, for LAS, names the broken rule. Also: one check per validation rule.
#include <gtest/gtest.h>

#include <cctype>

#include "core/las_builder.h"
#include "core/test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "fuzz/corrupt_corpus.h"

namespace cc {
namespace {

void expectCleanInputError(const std::string& path, const std::string& fragment) {
  try {
    const Map m = readMap(path);
    ADD_FAILURE() << path << " was read (" << m.size() << " points)";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.kind(), ErrorKind::Input) << what;
    EXPECT_EQ(e.file(), path) << what;
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
    if (!fragment.empty())
      EXPECT_NE(what.find(fragment), std::string::npos) << "expected '" << fragment << "' in " << what;
  }
}

class LasCorrupt : public ::testing::TestWithParam<test::CorruptCase> {};

TEST_P(LasCorrupt, RefusedWithOneLineInputError) {
  const auto& c = GetParam();
  const std::string path = test::scratchDir("las_corrupt_" + c.fileName) + "/" + c.fileName;
  test::writeBytes(path, c.bytes);
  expectCleanInputError(path, c.expectFragment);
}

std::string caseName(const ::testing::TestParamInfo<test::CorruptCase>& info) {
  std::string n = info.param.fileName;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Rules, LasCorrupt, ::testing::ValuesIn(test::corruptLasCases()), caseName);
INSTANTIATE_TEST_SUITE_P(Ascii, LasCorrupt, ::testing::ValuesIn(test::corruptAsciiCases()), caseName);

TEST(LasCorrupt, ValidSeedsAreRead) {
  const std::string dir = test::scratchDir("las_seeds");
  for (const auto& s : test::validSeeds()) {
    if (fileExtension(s.fileName) != "las") continue;
    test::writeBytes(dir + "/" + s.fileName, s.bytes);
    EXPECT_NO_THROW(readLas(dir + "/" + s.fileName)) << s.fileName;
  }
}

TEST(LasCorrupt, HugeClaimedCountIsRefusedBeforeAllocating) {
  // 10^12 points of 28 bytes would need 28 TB; the reader must say so instead of trying (bad_alloc or worse).
  const auto cases = test::corruptLasCases();
  for (const auto& c : cases)
    if (c.fileName == "las_huge_point_count.las") {
      EXPECT_LT(c.bytes.size(), 2048u);
      const std::string path = test::scratchDir("las_huge") + "/h.las";
      test::writeBytes(path, c.bytes);
      EXPECT_THROW(readLas(path), Error);
    }
}

}  // namespace
}  // namespace cc
