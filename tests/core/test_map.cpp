#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cropcloud/error.h"
#include "cropcloud/map.h"

using namespace cc;

TEST(Map, OffsetKeepsMillimetresAtUtmScale) {
  const std::vector<Eigen::Vector3d> pts = {{500123.456, 5000321.987, 212.345}, {500200.001, 5000400.999, 215.5}};
  const Map m = mapFromOriginal(pts);
  EXPECT_EQ(m.offset, Eigen::Vector3d(500123.0, 5000321.0, 212.0));
  for (size_t i = 0; i < pts.size(); ++i) EXPECT_LT((m.toOriginal(m.points[i]) - pts[i]).norm(), 1e-3);
}

TEST(Map, NonFinitePointsAreDroppedAndCounted) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Map m = mapFromOriginal({{1, 2, 3}, {nan, 0, 0}, {0, inf, 0}, {4, 5, 6}});
  EXPECT_EQ(m.size(), 2u);
  EXPECT_EQ(m.droppedInvalid, 2u);
  EXPECT_EQ(m.offset, Eigen::Vector3d(1, 2, 3));
}

TEST(Map, SubsetCarriesAttributes) {
  Map m = mapFromOriginal({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}});
  m.classification = {1, 2, 3};
  m.extra.push_back({"treeID", {10, 20, 30}});
  const Map s = m.subset({2, 0});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.classification, (std::vector<uint8_t>{3, 1}));
  EXPECT_EQ(s.extra[0].values, (std::vector<double>{30, 10}));
  EXPECT_THROW(m.subset({3}), Error);
}

TEST(Map, ValidateRejectsMismatchedAttributes) {
  Map m = mapFromOriginal({{0, 0, 0}, {1, 1, 1}});
  m.intensity = {1};
  EXPECT_THROW(m.validate(), Error);
}

TEST(Map, BoundsInOriginalFrame) {
  const Map m = mapFromOriginal({{500000.5, 5000000.25, 10}, {500010.5, 5000020.25, 12}});
  const Bounds b = originalBounds(m);
  ASSERT_TRUE(b.valid);
  EXPECT_NEAR(b.min.x(), 500000.5, 1e-6);
  EXPECT_NEAR(b.max.y(), 5000020.25, 1e-6);
}
