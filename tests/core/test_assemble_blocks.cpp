// Seed 001's blocks: a long lettuce strip cut into blocks 190 cm apart with 30 % overlap, each acquired in its own
// frame (shifted back by its nominal position) with a small pose error; coarse shift + ICP must put every point
// back within 1 cm of the known map.
#include <gtest/gtest.h>

#include "core/assemble_util.h"
#include "cropcloud/assemble.h"
#include "cropcloud/error.h"
#include "cropcloud/synth.h"

namespace cc {
namespace {

using test::apply;

struct Blocks {
  std::vector<Map> maps;
  std::vector<Eigen::Vector3d> truth;  // block by block, as stitchBlocks outputs them
};

Blocks cutBlocks(const std::vector<Eigen::Vector3d>& world, double x0, double spacing, double length, int count,
                 const std::vector<Eigen::Matrix4d>& errors) {
  Blocks b;
  for (int k = 0; k < count; ++k) {
    const double lo = x0 + k * spacing, hi = lo + length;
    std::vector<Eigen::Vector3d> pts;
    for (const auto& p : world)
      if (p.x() >= lo && p.x() < hi) {
        b.truth.push_back(p);
        pts.push_back(apply(errors[size_t(k)], p - Eigen::Vector3d(k * spacing, 0, 0)));
      }
    b.maps.push_back(mapFromOriginal(pts));
    b.maps.back().sourcePath = "block" + std::to_string(k + 1) + ".las";
  }
  return b;
}

TEST(StitchBlocks, LettuceBlocksOneNinetyApartWithThirtyPercentOverlapComeBackWithinOneCentimetre) {
  LettucePotsParams lp;
  lp.strips = 2;
  lp.potsPerStrip = 20;
  lp.common.points = 150000;
  const LettucePotsScene scene = makeLettucePots(lp);
  const auto world = test::originalPoints(scene.map);
  const Bounds bb = originalBounds(scene.map);
  const double spacing = 1.90, length = spacing / 0.7;  // 30 % of a block overlaps the next
  const Eigen::Vector3d mid = 0.5 * (bb.min + bb.max);
  // Pose errors of the UGV at each stop: a few centimetres and a fraction of a degree (block 1 is the frame).
  const std::vector<Eigen::Matrix4d> errors = {Eigen::Matrix4d::Identity(),
                                               test::motionAbout(mid, test::handRotation(0.2, -0.1, 0.6), {0.03, -0.02, 0.01}),
                                               test::motionAbout(mid, test::handRotation(-0.1, 0.2, -0.5), {-0.025, 0.03, -0.015})};
  const Blocks b = cutBlocks(world, bb.min.x(), spacing, length, 3, errors);
  BlockStitchParams p;
  p.spacingM = spacing;
  const BlockStitchResult r = stitchBlocks(b.maps, p);
  ASSERT_EQ(r.icp.size(), 2u);
  EXPECT_LT(test::worstError(r.map, b.truth), 0.01);
  for (double f : r.overlapFractions) EXPECT_NEAR(f, 0.3, 0.05);
  // Without ICP (the coarse shift alone) the pose errors remain: the test has something to catch.
  std::vector<Eigen::Vector3d> coarse;
  for (size_t k = 0; k < b.maps.size(); ++k)
    for (const auto& q : b.maps[k].points) coarse.push_back(b.maps[k].toOriginal(q) + Eigen::Vector3d(k * spacing, 0, 0));
  double worstCoarse = 0;
  for (size_t i = 0; i < coarse.size(); ++i) worstCoarse = std::max(worstCoarse, (coarse[i] - b.truth[i]).norm());
  EXPECT_GT(worstCoarse, 0.03);
}

TEST(StitchBlocks, RefusesASpacingThatContradictsTheOverlap) {
  std::vector<Eigen::Vector3d> world;
  for (int i = 0; i < 600; ++i)
    for (int j = 0; j < 20; ++j) world.emplace_back(500000 + i * 0.01, 5000000 + j * 0.02, 100 + 0.01 * std::sin(i * 0.1));
  const std::vector<Eigen::Matrix4d> none(2, Eigen::Matrix4d::Identity());
  const Blocks b = cutBlocks(world, 500000, 1.9, 1.9 / 0.7, 2, none);
  BlockStitchParams p;
  p.spacingM = 2.5;  // blocks would overlap by 8 %, not 30 %
  try {
    stitchBlocks(b.maps, p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("block2.las"), std::string::npos) << e.what();
  }
  EXPECT_THROW(stitchBlocks({b.maps[0]}, p), Error);
}

}  // namespace
}  // namespace cc
