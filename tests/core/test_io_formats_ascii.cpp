// ASCII tables (readAscii): layouts, attributes by header name or column count, and one test per error rule.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"

using namespace cc;

namespace {

std::string writeText(const std::string& name, const std::string& text) {
  // One folder per test: ctest runs tests as parallel processes and scratchDir() empties its folder.
  const std::string dir = test::scratchDir(std::string("io_formats_ascii_") +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

Map readText(const std::string& name, const std::string& text) {
  return readAscii(writeText(name, text));
}

// The problem text of the cc::Error readAscii throws (empty if it does not throw).
std::string problemOf(const std::string& name, const std::string& text) {
  try {
    readText(name, text);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(e.file().find(name), std::string::npos);
    return e.problem();
  }
  return {};
}

void expectOriginal(const Map& m, size_t i, double x, double y, double z) {
  const Eigen::Vector3d p = m.toOriginal(m.points[i]);
  EXPECT_NEAR(p.x(), x, 1e-3) << "point " << i;
  EXPECT_NEAR(p.y(), y, 1e-3) << "point " << i;
  EXPECT_NEAR(p.z(), z, 1e-3) << "point " << i;
}

}  // namespace

TEST(AsciiReader, PlainXyzWithSpaces) {
  const Map m = readText("plain.xyz", "1.5 2.5 3.5\n4 5 6\n");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.offset, Eigen::Vector3d(1, 2, 3));
  expectOriginal(m, 0, 1.5, 2.5, 3.5);
  expectOriginal(m, 1, 4, 5, 6);
  EXPECT_EQ(m.format, "xyz");
  EXPECT_TRUE(m.attributeNames().empty());
}

TEST(AsciiReader, UtmCoordinatesKeepMillimetres) {
  const Map m = readText("utm.txt", "500123.456 5000321.987 212.345\n500987.001 5000999.999 230.5\n");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.offset, Eigen::Vector3d(500123, 5000321, 212));
  expectOriginal(m, 0, 500123.456, 5000321.987, 212.345);
  expectOriginal(m, 1, 500987.001, 5000999.999, 230.5);
  EXPECT_EQ(m.format, "txt");
}

TEST(AsciiReader, EverySeparatorWithHeader) {
  for (const std::string sep : {",", ";", "\t", " ", "  ", ", ", " ; "}) {
    const std::string text = "x" + sep + "y" + sep + "z" + sep + "intensity\n" + "1" + sep + "2" + sep + "3" + sep +
                             "100\n" + "4.5" + sep + "5" + sep + "6" + sep + "200\n";
    const Map m = readText("sep.csv", text);
    ASSERT_EQ(m.size(), 2u) << "separator '" << sep << "'";
    expectOriginal(m, 1, 4.5, 5, 6);
    EXPECT_EQ(m.intensity, (std::vector<uint16_t>{100, 200})) << "separator '" << sep << "'";
  }
}

TEST(AsciiReader, EverySeparatorWithoutHeader) {
  for (const std::string sep : {",", ";", "\t", " "}) {
    const Map m = readText("nohead.txt", "1" + sep + "2" + sep + "3\n-4" + sep + "5" + sep + "6.25\n");
    ASSERT_EQ(m.size(), 2u) << "separator '" << sep << "'";
    expectOriginal(m, 1, -4, 5, 6.25);
  }
}

TEST(AsciiReader, HeaderNamesAreRecognisedCaseInsensitively) {
  const Map m = readText("named.csv",
                         "X,Y,Z,Intensity,Classification,Red,Green,Blue,GPS_Time,Return_Number,treeID\n"
                         "1,2,3,10,2,255,0,128,1000.5,1,7\n"
                         "2,3,4,20,5,0,255,64,1001.25,2,8\n");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.intensity, (std::vector<uint16_t>{10, 20}));
  EXPECT_EQ(m.classification, (std::vector<uint8_t>{2, 5}));
  ASSERT_EQ(m.rgb.size(), 2u);
  EXPECT_EQ(m.rgb[0], (std::array<uint16_t, 3>{65535, 0, 128 * 257}));
  EXPECT_EQ(m.gpsTime, (std::vector<double>{1000.5, 1001.25}));
  EXPECT_EQ(m.returnNumber, (std::vector<uint8_t>{1, 2}));
  ASSERT_EQ(m.extra.size(), 1u);
  EXPECT_EQ(m.extra[0].name, "treeID");
  EXPECT_EQ(m.extra[0].values, (std::vector<double>{7, 8}));
}

TEST(AsciiReader, ShortHeaderNamesAndCloudCompareStyle) {
  const Map m = readText("cc.txt", "//X Y Z R G B scalar_Label\n0 0 0 1 2 3 4\n1 1 1 5 6 7 8\n");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.rgb[1], (std::array<uint16_t, 3>{5 * 257, 6 * 257, 7 * 257}));
  EXPECT_EQ(m.classification, (std::vector<uint8_t>{4, 8}));
}

TEST(AsciiReader, ColumnsOrderedByHeaderNotPosition) {
  const Map m = readText("order.csv", "intensity,z,y,x\n5,3,2,1\n");
  ASSERT_EQ(m.size(), 1u);
  expectOriginal(m, 0, 1, 2, 3);
  EXPECT_EQ(m.intensity, (std::vector<uint16_t>{5}));
}

TEST(AsciiReader, FourColumnsAreXyzIntensity) {
  const Map m = readText("four.txt", "1 2 3 40\n4 5 6 50\n");
  EXPECT_EQ(m.intensity, (std::vector<uint16_t>{40, 50}));
  EXPECT_FALSE(m.hasRgb());
}

TEST(AsciiReader, SixColumnsAreXyzRgbScaledTo16Bit) {
  const Map m = readText("six.txt", "1 2 3 255 0 1\n4 5 6 10 20 30\n");
  ASSERT_EQ(m.rgb.size(), 2u);
  EXPECT_EQ(m.rgb[0], (std::array<uint16_t, 3>{65535, 0, 257}));
  EXPECT_EQ(m.rgb[1], (std::array<uint16_t, 3>{2570, 5140, 7710}));
  EXPECT_FALSE(m.hasIntensity());
}

TEST(AsciiReader, SixteenBitColourIsKept) {
  const Map m = readText("rgb16.txt", "1 2 3 65535 256 0\n4 5 6 10 20 30\n");
  EXPECT_EQ(m.rgb[0], (std::array<uint16_t, 3>{65535, 256, 0}));
  EXPECT_EQ(m.rgb[1], (std::array<uint16_t, 3>{10, 20, 30}));
}

TEST(AsciiReader, SevenColumnsAreXyzIntensityRgb) {
  const Map m = readText("seven.txt", "1 2 3 7 255 255 255\n");
  EXPECT_EQ(m.intensity, (std::vector<uint16_t>{7}));
  EXPECT_EQ(m.rgb[0], (std::array<uint16_t, 3>{65535, 65535, 65535}));
}

TEST(AsciiReader, OtherColumnCountsKeepExtraColumns) {
  const Map m = readText("five.txt", "1 2 3 0.5 9\n");
  ASSERT_EQ(m.extra.size(), 2u);
  EXPECT_EQ(m.extra[0].name, "column_4");
  EXPECT_EQ(m.extra[1].values, (std::vector<double>{9}));
}

TEST(AsciiReader, FractionalIntensityIsKeptAsExtraNotRounded) {
  const Map m = readText("reflectance.txt", "1 2 3 0.25\n4 5 6 0.75\n");
  EXPECT_FALSE(m.hasIntensity());
  ASSERT_EQ(m.extra.size(), 1u);
  EXPECT_EQ(m.extra[0].name, "intensity");
  EXPECT_EQ(m.extra[0].values, (std::vector<double>{0.25, 0.75}));
}

TEST(AsciiReader, CommentsBlankLinesCrlfBomAndTrailingSeparators) {
  const Map m = readText("messy.csv",
                         "\xEF\xBB\xBF# exported by hand\r\n\r\nx,y,z\r\n1,2,3,\r\n  # mid-file note\r\n"
                         "4,5,6\r\n\r\n");
  ASSERT_EQ(m.size(), 2u);
  expectOriginal(m, 1, 4, 5, 6);
}

TEST(AsciiReader, PtsCountLineIsSkipped) {
  const Map m = readText("scan.pts", "3\n1 2 3 10 255 0 0\n2 3 4 20 0 255 0\n3 4 5 30 0 0 255\n");
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m.intensity, (std::vector<uint16_t>{10, 20, 30}));
  EXPECT_EQ(m.rgb[2], (std::array<uint16_t, 3>{0, 0, 65535}));
  EXPECT_EQ(m.format, "pts");
}

TEST(AsciiReader, ScientificNotationAndPlusSigns) {
  const Map m = readText("sci.xyz", "1e2 +2.5E1 -3.0e-1\n");
  expectOriginal(m, 0, 100, 25, -0.3);
}

TEST(AsciiReader, NonFiniteCoordinatesAreDroppedAndCounted) {
  const Map m = readText("nan.xyz", "1 2 3 4\nnan 2 3 5\n1 inf 3 6\n2 3 -inf 7\n4 5 6 8\n");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.droppedInvalid, 3u);
  EXPECT_EQ(m.intensity, (std::vector<uint16_t>{4, 8}));
  EXPECT_EQ(m.offset, Eigen::Vector3d(1, 2, 3));
}

TEST(AsciiReaderErrors, RaggedRow) {
  const std::string p = problemOf("ragged.xyz", "1 2 3\n4 5 6\n7 8\n");
  EXPECT_NE(p.find("line 3: expected 3 numbers, found 2"), std::string::npos) << p;
}

TEST(AsciiReaderErrors, RowWithTooManyNumbers) {
  const std::string p = problemOf("long.csv", "x,y,z\n1,2,3\n4,5,6,7\n");
  EXPECT_NE(p.find("line 3: expected 3 numbers, found 4"), std::string::npos) << p;
}

TEST(AsciiReaderErrors, NonNumericValue) {
  const std::string p = problemOf("word.xyz",
                                  "1 2 3\n4 5 6\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n"
                                  "1 2 3\n1 abc 3\n");
  EXPECT_NE(p.find("line 12: expected 3 numbers, found 'abc'"), std::string::npos) << p;
}

TEST(AsciiReaderErrors, NumberFollowedByGarbage) {
  const std::string p = problemOf("garbage.csv", "x,y,z\n1,2.5m,3\n");
  EXPECT_NE(p.find("line 2: expected 3 numbers, found '2.5m'"), std::string::npos) << p;
}

TEST(AsciiReaderErrors, EmptyField) {
  const std::string p = problemOf("hole.csv", "1,2,3\n1,,3\n");
  EXPECT_NE(p.find("line 2"), std::string::npos) << p;
}

TEST(AsciiReaderErrors, EmptyFile) {
  EXPECT_THROW(readText("empty.xyz", ""), Error);
}

TEST(AsciiReaderErrors, OnlyCommentsAndBlankLines) {
  EXPECT_THROW(readText("comments.xyz", "# a\n\n  \n# b\n"), Error);
}

TEST(AsciiReaderErrors, HeaderOnly) {
  const std::string p = problemOf("header.csv", "x,y,z,intensity\n");
  EXPECT_NE(p.find("header row but no points"), std::string::npos) << p;
}

TEST(AsciiReaderErrors, PtsCountWithoutPoints) {
  EXPECT_THROW(readText("count.pts", "12\n"), Error);
}

TEST(AsciiReaderErrors, FewerThanThreeColumns) {
  const std::string p = problemOf("two.xyz", "1 2\n3 4\n");
  EXPECT_NE(p.find("expected at least 3 numbers"), std::string::npos) << p;
}

TEST(AsciiReaderErrors, HeaderWithoutCoordinates) {
  const std::string p = problemOf("nocoords.csv", "a,b,c\n1,2,3\n");
  EXPECT_NE(p.find("no x, y and z"), std::string::npos) << p;
}

TEST(AsciiReaderErrors, FirstRowWithABadValueIsNotTakenForAHeader) {
  const std::string p = problemOf("badfirst.xyz", "1 2 x3\n4 5 6\n");
  EXPECT_NE(p.find("line 1: expected 3 numbers, found 'x3'"), std::string::npos) << p;
}

TEST(AsciiReaderErrors, AllCoordinatesNonFinite) {
  const std::string p = problemOf("allnan.xyz", "nan 1 2\n1 inf 2\n");
  EXPECT_NE(p.find("no valid points"), std::string::npos) << p;
}

TEST(AsciiReaderErrors, MissingFile) {
  EXPECT_THROW(readAscii(test::scratchDir("io_formats_missing") + "/absent.xyz"), Error);
}
