// PCD, PLY and CSV: round trips at UTM sizes checked to 1 mm against the coordinates the test generated, every
// attribute, the PCD/PLY variants other tools write (hand-made here byte by byte), and one test per error rule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "core/test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"

using namespace cc;

namespace {

std::string dirForTest() {
  // One folder per test: ctest runs tests as parallel processes and scratchDir() empties its folder.
  static std::string dir;
  static std::string forTest;
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  if (forTest != name) dir = test::scratchDir("io_formats_bin_" + name), forTest = name;
  return dir;
}

std::string writeBytes(const std::string& name, const std::string& bytes) {
  const std::string path = dirForTest() + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

template <class T>
void append(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <class T>
void appendBigEndian(std::string& s, T v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  for (size_t i = 0; i < sizeof v; ++i) s.push_back(b[sizeof v - 1 - i]);
}

// The truth: n points on a UTM-sized patch, with millimetre fractions that a float alone could not hold.
std::vector<Eigen::Vector3d> utmTruth(size_t n) {
  std::vector<Eigen::Vector3d> p;
  for (size_t i = 0; i < n; ++i)
    p.emplace_back(500000.0 + 0.137 * i + 0.001 * (i % 7), 5000000.0 + 0.291 * (i % 97) + 0.003 * i,
                   210.0 + 0.0173 * (i % 31));
  return p;
}

Map utmMap(size_t n, bool colour16) {
  Map m = mapFromOriginal(utmTruth(n));
  for (size_t i = 0; i < n; ++i) {
    m.intensity.push_back(static_cast<uint16_t>(i * 37 % 65536));
    m.classification.push_back(static_cast<uint8_t>(i % 3 ? 1 : 2));
    m.returnNumber.push_back(static_cast<uint8_t>(1 + i % 2));
    m.numberOfReturns.push_back(2);
    const uint16_t c = static_cast<uint16_t>(i % 256);
    if (colour16)
      m.rgb.push_back({static_cast<uint16_t>(i * 101 % 65536), static_cast<uint16_t>(i), 1});
    else
      m.rgb.push_back({static_cast<uint16_t>(c * 257), static_cast<uint16_t>((255 - c) * 257), 0});
    m.gpsTime.push_back(3.0e8 + 0.000123 * i);
  }
  std::vector<double> tree(n);
  for (size_t i = 0; i < n; ++i) tree[i] = static_cast<double>(i / 10) + 0.5;
  m.extra.push_back({"treeID", tree});
  return m;
}

void expectSameMap(const Map& got, const Map& want, const std::vector<Eigen::Vector3d>& truth) {
  ASSERT_EQ(got.size(), truth.size());
  for (size_t i = 0; i < truth.size(); ++i)
    ASSERT_LT((got.toOriginal(got.points[i]) - truth[i]).cwiseAbs().maxCoeff(), 1e-3) << "point " << i;
  EXPECT_EQ(got.intensity, want.intensity);
  EXPECT_EQ(got.classification, want.classification);
  EXPECT_EQ(got.returnNumber, want.returnNumber);
  EXPECT_EQ(got.numberOfReturns, want.numberOfReturns);
  EXPECT_EQ(got.rgb, want.rgb);
  EXPECT_EQ(got.gpsTime, want.gpsTime);
  ASSERT_EQ(got.extra.size(), 1u);
  EXPECT_EQ(got.extra[0].name, "treeID");
  EXPECT_EQ(got.extra[0].values, want.extra[0].values);
  EXPECT_EQ(got.droppedInvalid, 0u);
}

std::string headerOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text(4096, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  const size_t end =
      text.find("DATA binary\n") != std::string::npos ? text.find("DATA binary\n") : text.find("end_header\n");
  return text.substr(0, end);
}

std::string pcdHeader(const std::string& fields, const std::string& sizes, const std::string& types,
                      const std::string& count, size_t points, const std::string& data) {
  std::string counts = "1";
  for (char c : types)
    if (c == ' ') counts += " 1";
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " + types + "\nCOUNT " + counts +
         "\nWIDTH " + count + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) + "\nDATA " +
         data + "\n";
}

std::string floatXyzPcd(size_t claimed, size_t written) {
  std::string s = pcdHeader("x y z", "4 4 4", "F F F", std::to_string(claimed), claimed, "binary");
  for (size_t i = 0; i < written; ++i) append(s, float(i)), append(s, float(i) * 2), append(s, 0.5f);
  return s;
}

std::string plyHeader(const std::string& format, size_t vertices, const std::string& props) {
  return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(vertices) + "\n" + props + "end_header\n";
}

}  // namespace

TEST(PcdFormat, RoundTripAtUtmScaleKeepsMillimetresAndAttributes) {
  const Map m = utmMap(1000, false);
  const std::string path = dirForTest() + "/utm.pcd";
  writePcd(m, path);
  const std::string header = headerOf(path);
  EXPECT_NE(header.find("FIELDS x y z intensity classification return_number number_of_returns rgb gps_time treeID"),
            std::string::npos)
      << header;
  EXPECT_NE(header.find("SIZE 8 8 8 2 1 1 1 4 8 8"), std::string::npos) << header;
  const Map back = readPcd(path);
  EXPECT_EQ(back.format, "pcd");
  expectSameMap(back, m, utmTruth(1000));
}

TEST(PcdFormat, SixteenBitColourSurvives) {
  const Map m = utmMap(300, true);
  const std::string path = dirForTest() + "/rgb16.pcd";
  writePcd(m, path);
  EXPECT_NE(headerOf(path).find("red green blue"), std::string::npos);
  expectSameMap(readPcd(path), m, utmTruth(300));
}

TEST(PcdFormat, SmallLocalCloudIsWrittenAsFloat) {
  const Map m = mapFromOriginal({{0.5, -0.25, 1.0}, {10.125, 20.5, -3.0}});
  const std::string path = dirForTest() + "/small.pcd";
  writePcd(m, path);
  EXPECT_NE(headerOf(path).find("SIZE 4 4 4\n"), std::string::npos);
  const Map back = readPcd(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back.toOriginal(back.points[1]), Eigen::Vector3d(10.125, 20.5, -3.0));
}

TEST(PcdFormat, ReadsAsciiPcdWithLabelAndIntensity) {
  const std::string text = pcdHeader("x y z intensity label", "4 4 4 4 4", "F F F F U", "3", 3, "ascii") +
                           "1 2 3 10 2\n4 5 6 20 1\n7.5 8 9 30 2\n";
  const Map m = readPcd(writeBytes("ascii.pcd", text));
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m.toOriginal(m.points[2]), Eigen::Vector3d(7.5, 8, 9));
  EXPECT_EQ(m.intensity, (std::vector<uint16_t>{10, 20, 30}));
  EXPECT_EQ(m.classification, (std::vector<uint8_t>{2, 1, 2}));
}

TEST(PcdFormat, ReadsBinaryCompressed) {
  // binary_compressed stores the fields one after another (all x, then all y, ...) through LZF. An LZF stream made
  // only of literal runs (a control byte 0-31 = run length - 1, then the bytes) is valid, so it can be built here.
  std::string raw;
  const float xs[4] = {1, 2, 3, 4}, ys[4] = {10, 20, 30, 40}, zs[4] = {-1, -2, -3, -4};
  for (float v : xs) append(raw, v);
  for (float v : ys) append(raw, v);
  for (float v : zs) append(raw, v);
  std::string lzf;
  for (size_t i = 0; i < raw.size(); i += 32) {
    const size_t len = std::min<size_t>(32, raw.size() - i);
    lzf.push_back(static_cast<char>(len - 1));
    lzf += raw.substr(i, len);
  }
  std::string s = pcdHeader("x y z", "4 4 4", "F F F", "4", 4, "binary_compressed");
  append(s, static_cast<uint32_t>(lzf.size()));
  append(s, static_cast<uint32_t>(raw.size()));
  s += lzf;
  const Map m = readPcd(writeBytes("compressed.pcd", s));
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m.toOriginal(m.points[3]), Eigen::Vector3d(4, 40, -4));
}

TEST(PcdFormat, NanPointsAreDroppedAndCounted) {
  std::string s = pcdHeader("x y z", "4 4 4", "F F F", "3", 3, "binary");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (float v : {1.f, 2.f, 3.f, nan, nan, nan, 4.f, 5.f, 6.f}) append(s, v);
  const Map m = readPcd(writeBytes("nan.pcd", s));
  EXPECT_EQ(m.size(), 2u);
  EXPECT_EQ(m.droppedInvalid, 1u);
}

TEST(PcdFormatErrors, HeaderClaimsMorePointsThanTheFileHolds) {
  EXPECT_THROW(readPcd(writeBytes("lying.pcd", floatXyzPcd(100, 50))), Error);
}

TEST(PcdFormatErrors, HugePointCountIsRefusedBeforeAllocating) {
  EXPECT_THROW(readPcd(writeBytes("huge.pcd", floatXyzPcd(100000000000ull, 5))), Error);
}

TEST(PcdFormatErrors, AsciiBodyShorterThanDeclared) {
  const std::string text = pcdHeader("x y z", "4 4 4", "F F F", "5", 5, "ascii") + "1 2 3\n4 5 6\n";
  EXPECT_THROW(readPcd(writeBytes("short.pcd", text)), Error);
}

TEST(PcdFormatErrors, PointsDisagreesWithWidthTimesHeight) {
  std::string s = pcdHeader("x y z", "4 4 4", "F F F", "4", 5, "binary");
  for (int i = 0; i < 15; ++i) append(s, 1.0f);
  EXPECT_THROW(readPcd(writeBytes("wh.pcd", s)), Error);
}

TEST(PcdFormatErrors, NotAPcdFile) {
  EXPECT_THROW(readPcd(writeBytes("junk.pcd", "hello world\n")), Error);
}

TEST(PcdFormatErrors, NoCoordinateFields) {
  std::string s = pcdHeader("a b c", "4 4 4", "F F F", "1", 1, "binary");
  for (int i = 0; i < 3; ++i) append(s, 1.0f);
  EXPECT_THROW(readPcd(writeBytes("abc.pcd", s)), Error);
}

TEST(PlyFormat, RoundTripAtUtmScaleKeepsMillimetresAndAttributes) {
  const Map m = utmMap(1000, false);
  const std::string path = dirForTest() + "/utm.ply";
  writePly(m, path);
  const std::string header = headerOf(path);
  EXPECT_NE(header.find("property double x\n"), std::string::npos) << header;
  EXPECT_NE(header.find("property uchar red\n"), std::string::npos) << header;
  const Map back = readPly(path);
  EXPECT_EQ(back.format, "ply");
  expectSameMap(back, m, utmTruth(1000));
}

TEST(PlyFormat, SixteenBitColourSurvives) {
  const Map m = utmMap(300, true);
  const std::string path = dirForTest() + "/rgb16.ply";
  writePly(m, path);
  EXPECT_NE(headerOf(path).find("property ushort red\n"), std::string::npos);
  expectSameMap(readPly(path), m, utmTruth(300));
}

TEST(PlyFormat, ReadsAscii) {
  const std::string text = plyHeader("ascii", 2,
                                     "property float x\nproperty float y\nproperty float z\n"
                                     "property uchar red\nproperty uchar green\nproperty uchar blue\n") +
                           "1 2 3 255 0 10\n4 5 6 0 255 20\n";
  const Map m = readPly(writeBytes("ascii.ply", text));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.toOriginal(m.points[1]), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(m.rgb[0], (std::array<uint16_t, 3>{65535, 0, 2570}));
}

TEST(PlyFormat, ReadsBigEndianDoublesWithClassification) {
  std::string s = plyHeader("binary_big_endian", 2,
                            "property double x\nproperty double y\nproperty double z\n"
                            "property float scalar_Classification\n");
  for (double v : {500000.123, 5000000.456, 100.789}) appendBigEndian(s, v);
  appendBigEndian(s, 2.0f);
  for (double v : {500001.001, 5000001.002, 101.003}) appendBigEndian(s, v);
  appendBigEndian(s, 5.0f);
  const Map m = readPly(writeBytes("be.ply", s));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_LT((m.toOriginal(m.points[0]) - Eigen::Vector3d(500000.123, 5000000.456, 100.789)).norm(), 1e-3);
  EXPECT_LT((m.toOriginal(m.points[1]) - Eigen::Vector3d(500001.001, 5000001.002, 101.003)).norm(), 1e-3);
  EXPECT_EQ(m.classification, (std::vector<uint8_t>{2, 5}));
}

TEST(PlyFormat, VerticesFollowedByFacesAreRead) {
  const std::string text = plyHeader("ascii", 3,
                                     "property float x\nproperty float y\nproperty float z\n"
                                     "element face 1\nproperty list uchar int vertex_indices\n") +
                           "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_EQ(readPly(writeBytes("mesh.ply", text)).size(), 3u);
}

TEST(PlyFormatErrors, TruncatedBinary) {
  std::string s = plyHeader("binary_little_endian", 100, "property float x\nproperty float y\nproperty float z\n");
  for (int i = 0; i < 150; ++i) append(s, 1.0f);
  EXPECT_THROW(readPly(writeBytes("truncated.ply", s)), Error);
}

TEST(PlyFormatErrors, HugeVertexCountIsRefusedBeforeAllocating) {
  std::string s =
      plyHeader("binary_little_endian", 100000000000ull, "property float x\nproperty float y\nproperty float z\n");
  for (int i = 0; i < 15; ++i) append(s, 1.0f);
  EXPECT_THROW(readPly(writeBytes("huge.ply", s)), Error);
}

TEST(PlyFormatErrors, AsciiWithFewerVerticesThanDeclared) {
  const std::string text = plyHeader("ascii", 4, "property float x\nproperty float y\nproperty float z\n") +
                           "0 0 0\n1 0 0\n1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1\n";
  EXPECT_THROW(readPly(writeBytes("short.ply", text)), Error);
}

TEST(PlyFormatErrors, NotAPlyFile) {
  EXPECT_THROW(readPly(writeBytes("junk.ply", "solid stl\n")), Error);
}

TEST(PlyFormatErrors, NoVertexElement) {
  EXPECT_THROW(readPly(writeBytes("novertex.ply", "ply\nformat ascii 1.0\nelement face 0\nend_header\n")), Error);
}

TEST(CsvFormat, RoundTripAtUtmScaleKeepsMillimetresAndAttributes) {
  const Map m = utmMap(1000, false);
  const std::string path = dirForTest() + "/utm.csv";
  writeCsv(m, path);
  std::ifstream in(path);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header, "x,y,z,intensity,classification,return_number,number_of_returns,red,green,blue,gps_time,treeID");
  EXPECT_EQ(first.substr(0, first.find(',', first.find(',') + 1)), "500000.000,5000000.000") << first;
  expectSameMap(readAscii(path), m, utmTruth(1000));
}

TEST(CsvFormat, SixteenBitColourSurvives) {
  const Map m = utmMap(300, true);
  const std::string path = dirForTest() + "/rgb16.csv";
  writeCsv(m, path);
  expectSameMap(readAscii(path), m, utmTruth(300));
}

TEST(CsvFormat, PrintsTheDecimalsTheDataHas) {
  const Map m = mapFromOriginal({{500123.456, 5000321.987, 212.345}});
  const std::string path = dirForTest() + "/mm.csv";
  writeCsv(m, path);
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(row, "500123.456,5000321.987,212.345");
}

TEST(Writers, NothingIsLeftBehindWhenTheFolderDoesNotExist) {
  const Map m = utmMap(10, false);
  const std::string dir = dirForTest();
  for (const std::string ext : {"pcd", "ply", "csv"})
    EXPECT_THROW(writeMap(m, dir + "/absent/out." + ext), Error) << ext;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(Writers, NoTemporaryFilesRemainAfterSuccess) {
  const Map m = utmMap(10, false);
  const std::string dir = dirForTest();
  writePcd(m, dir + "/a.pcd");
  writePly(m, dir + "/a.ply");
  writeCsv(m, dir + "/a.csv");
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
    ++files;
  }
  EXPECT_EQ(files, 3u);
}
