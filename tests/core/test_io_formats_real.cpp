// Real PCD, PLY and text files written by other tools (../shared/data/real): point counts, bounds and attributes
// checked against what each folder's README states. Skipped when ../shared is absent (a user's clone).
#include <gtest/gtest.h>

#include <map>

#include "core/test_util.h"
#include "cropcloud/io.h"

using namespace cc;

namespace {
std::map<int, size_t> histogram(const std::vector<uint16_t>& v) {
  std::map<int, size_t> h;
  for (auto x : v) ++h[x];
  return h;
}
std::map<int, size_t> histogram(const std::vector<uint8_t>& v) {
  std::map<int, size_t> h;
  for (auto x : v) ++h[x];
  return h;
}
}  // namespace

TEST(RealFormats, LettucePcdBinaryWithPackedRgbAndNormals) {
  CC_REQUIRE_SHARED(dir, "real/lettuce-cos");
  const Map m = readMap(dir + "/pc-plant.pcd");
  EXPECT_EQ(m.size(), 109818u);
  EXPECT_EQ(m.format, "pcd");
  EXPECT_TRUE(m.hasRgb());
  const Bounds b = originalBounds(m);
  // README: x -0.171..0.184, y -0.164..0.183, z 0.039..0.239 (three decimals).
  EXPECT_NEAR(b.min.x(), -0.171, 6e-4);
  EXPECT_NEAR(b.max.x(), 0.184, 6e-4);
  EXPECT_NEAR(b.min.y(), -0.164, 6e-4);
  EXPECT_NEAR(b.max.y(), 0.183, 6e-4);
  EXPECT_NEAR(b.min.z(), 0.039, 6e-4);
  EXPECT_NEAR(b.max.z(), 0.239, 6e-4);
  std::vector<std::string> extras;
  for (const auto& e : m.extra) extras.push_back(e.name);
  EXPECT_EQ(extras, (std::vector<std::string>{"normal_x", "normal_y", "normal_z", "curvature"}));
}

TEST(RealFormats, PolycamRawScanDoublePly) {
  CC_REQUIRE_SHARED(dir, "real/maize-potted-polycam");
  const Map m = readMap(dir + "/15.2.23_19.ply");
  EXPECT_EQ(m.size(), 25340u);
  EXPECT_TRUE(m.hasRgb());
  const Map big = readMap(dir + "/15.2.23_20.ply");
  EXPECT_EQ(big.size(), 80300u);
  const Bounds b = originalBounds(big);
  EXPECT_NEAR(b.min.z(), -0.046, 1e-3);  // README: z -0.046..0.301
  EXPECT_NEAR(b.max.z(), 0.301, 1e-3);
}

TEST(RealFormats, PolycamLabelledPlyCarriesClassification) {
  CC_REQUIRE_SHARED(dir, "real/maize-potted-polycam");
  const Map m = readMap(dir + "/15.2.23_19_labeled.ply");
  EXPECT_EQ(m.size(), 8744u);
  EXPECT_EQ(histogram(m.classification), (std::map<int, size_t>{{1, 7634}, {2, 1110}}));
  const Map m20 = readMap(dir + "/15.2.23_20_labeled.ply");
  EXPECT_EQ(m20.size(), 3775u);
  EXPECT_EQ(histogram(m20.classification), (std::map<int, size_t>{{1, 3176}, {2, 599}}));
  const size_t leaves[4] = {603, 2338, 3446, 1247};
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(readMap(dir + "/15.2.23_19_leaf_" + std::to_string(i + 1) + ".ply").size(), leaves[i]);
}

TEST(RealFormats, PolycamTextExports) {
  CC_REQUIRE_SHARED(dir, "real/maize-potted-polycam");
  const Map xyz = readMap(dir + "/15.2.23_19.xyz");
  EXPECT_EQ(xyz.size(), 25340u);  // the same raw scan as the .ply, xyz only
  EXPECT_TRUE(xyz.attributeNames().empty());
  const Map rgb = readMap(dir + "/15.2.23_20_edited.txt");
  EXPECT_EQ(rgb.size(), 3778u);
  EXPECT_TRUE(rgb.hasRgb());
  EXPECT_EQ(readMap(dir + "/28.2.23_3_edited.txt").size(), 7666u);
  // "x y z label" without a header: four columns are read as x y z intensity, so the organ labels land there.
  const Map labelled = readMap(dir + "/28.2.23_3_edited_no_rgb_labeled.txt");
  EXPECT_EQ(histogram(labelled.intensity),
            (std::map<int, size_t>{{1, 755}, {2, 808}, {3, 1460}, {4, 1479}, {5, 1487}, {6, 958}, {7, 719}}));
}

TEST(RealFormats, MaizeFieldTlsText) {
  CC_REQUIRE_SHARED(dir, "real/maize-field-tls");
  const Map m = readMap(dir + "/pointcnn_test.txt");
  EXPECT_EQ(m.size(), 96882u);
  EXPECT_EQ(m.droppedInvalid, 0u);
  EXPECT_EQ(histogram(m.intensity), (std::map<int, size_t>{{0, 83550}, {1, 13332}}));
  const Bounds b = originalBounds(m);
  // README: x -5.2465..-1.0689, y -2.5558..10.373, z 0.0..2.8966.
  EXPECT_NEAR(b.min.x(), -5.2465, 1e-4);
  EXPECT_NEAR(b.max.x(), -1.0689, 1e-4);
  EXPECT_NEAR(b.min.y(), -2.5558, 1e-4);
  EXPECT_NEAR(b.max.y(), 10.373, 1e-3);
  EXPECT_NEAR(b.min.z(), 0.0, 1e-4);
  EXPECT_NEAR(b.max.z(), 2.8966, 1e-4);
}
