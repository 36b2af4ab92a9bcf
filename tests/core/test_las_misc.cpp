// LAS details not covered elsewhere: non-finite coordinates dropped and counted, the 1.4 header the writer makes
// (checked byte by byte against the specification), cancellation through Progress.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "core/las_builder.h"
#include "core/test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"

namespace cc {
namespace {

std::vector<uint8_t> fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <class T>
T at(const std::vector<uint8_t>& b, size_t offset) {
  T v;
  std::memcpy(&v, &b[offset], sizeof v);
  return v;
}

TEST(LasInvalidPoints, OverflowingCoordinatesAreDroppedAndCounted) {
  // A finite but enormous scale makes X * scale overflow to infinity for |X| >= 2: those points are dropped.
  test::LasSpec s = test::smallPf1(5);  // x integers 0, 1000, 2000, 3000, 4000
  s.scale[0] = 1e306;
  s.offset = {0, 5000000, 0};
  s.min = {0, 5000000, 0};
  s.max = {1e306, 5000008, 0.04};
  const std::string path = test::scratchDir("las_inf") + "/i.las";
  test::writeBytes(path, test::buildLas(s));
  const Map m = readLas(path);
  EXPECT_EQ(m.size(), 1u);
  EXPECT_EQ(m.droppedInvalid, 4u);
  EXPECT_EQ(m.intensity.size(), 1u);
  EXPECT_EQ(m.gpsTime.size(), 1u);
}

TEST(LasWriter14, HeaderFieldsFollowTheSpecification) {
  Map m = mapFromOriginal({{500000.5, 5000000.25, 12.0}, {500010.5, 5000020.25, 14.5}});
  m.classification = {2, 40};
  m.crs = "PROJCS[\"WGS 84 / UTM zone 33N\"]";
  const std::string path = test::scratchDir("las_w14") + "/w.las";
  writeLas(m, path);  // class 40 does not fit LAS 1.2: 1.4 is chosen
  const auto b = fileBytes(path);
  ASSERT_GE(b.size(), 375u);
  EXPECT_EQ(b[24], 1);
  EXPECT_EQ(b[25], 4);
  EXPECT_EQ(at<uint16_t>(b, 94), 375);
  EXPECT_EQ(b[104], 6);
  EXPECT_EQ(at<uint16_t>(b, 105), 30);
  EXPECT_EQ(at<uint32_t>(b, 107), 0u) << "legacy count is 0 for point formats 6-10";
  EXPECT_EQ(at<uint64_t>(b, 247), 2u);
  EXPECT_TRUE(at<uint16_t>(b, 6) & (1u << 4)) << "WKT global-encoding bit";
  EXPECT_DOUBLE_EQ(at<double>(b, 179), 500010.5);  // max x
  EXPECT_DOUBLE_EQ(at<double>(b, 187), 500000.5);  // min x
  EXPECT_DOUBLE_EQ(at<double>(b, 219), 12.0);      // min z
  EXPECT_DOUBLE_EQ(at<double>(b, 155), m.offset.x()) << "LAS offset = map offset";
  const uint32_t pointData = at<uint32_t>(b, 96);
  ASSERT_EQ(b.size(), pointData + 2 * 30u);
  EXPECT_EQ(b[pointData + 16], 2) << "class byte of point format 6";
  EXPECT_EQ(b[pointData + 30 + 16], 40);
  EXPECT_EQ(readLas(path).crs, m.crs);
}

class CancelAtOnce : public Progress {
 public:
  bool cancelled() const override { return true; }
};

TEST(LasProgress, CancellationStopsReadingAndWriting) {
  const std::string path = test::scratchDir("las_cancel") + "/c.las";
  test::writeBytes(path, test::buildLas(test::smallPf1(10)));
  CancelAtOnce cancel;
  try {
    readLas(path, cancel);
    ADD_FAILURE() << "not cancelled";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Cancelled);
  }
  const Map m = readLas(path);
  EXPECT_THROW(writeLas(m, path + ".out.las", {}, cancel), Error);
}

}  // namespace
}  // namespace cc
