// ICP alignment against planted motions: one half of a synthetic scene's points is the reference, the other half
// (different samples of the same surfaces, with their own noise) is moved by a known rigid motion at UTM
// coordinates, and the alignment must undo it within the 1 cm and 0.05 degrees.
#include <gtest/gtest.h>

#include <cstring>

#include "core/register_util.h"
#include "cropcloud/error.h"
#include "cropcloud/register.h"
#include "cropcloud/synth.h"
#include "cropcloud/threads.h"

namespace cc {
namespace {

using test::handRotation;
using test::motionAbout;

// Largest displacement the residual motion E gives to the corners of the map's bounding box (metres).
double worstCornerError(const Eigen::Matrix4d& e, const Map& m) {
  const Bounds b = originalBounds(m);
  double worst = 0;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d x((c & 1) ? b.max.x() : b.min.x(), (c & 2) ? b.max.y() : b.min.y(),
                            (c & 4) ? b.max.z() : b.min.z());
    worst = std::max(worst, (e.topLeftCorner<3, 3>() * x + e.topRightCorner<3, 1>() - x).norm());
  }
  return worst;
}

struct Case {
  Map reference, moving;
  Eigen::Matrix4d truth;  // what was applied to the moving half
};

Case splitAndMove(const Map& scene, const Eigen::Matrix4d& motion) {
  Case c;
  c.reference = mapFromOriginal(test::originalPoints(scene, 0, 2));
  c.moving = test::movedMap(test::originalPoints(scene, 1, 2), motion);
  c.truth = motion;
  return c;
}

Eigen::Vector3d centreOf(const Map& m) {
  const Bounds b = originalBounds(m);
  return 0.5 * (b.min + b.max);
}

TEST(Icp, OrchardShiftedAndRotatedIsAlignedBackWithinOneCentimetreAndFiveHundredthsOfADegree) {
  OrchardParams op;
  op.common.points = 120000;
  const OrchardScene scene = makeOrchard(op);
  const Eigen::Matrix4d motion =
      motionAbout(centreOf(scene.map), handRotation(0.4, -0.3, 2.0), Eigen::Vector3d(0.35, -0.25, 0.15));
  const Case c = splitAndMove(scene.map, motion);
  IcpParams p;
  p.maxCorrespondenceM = 1.0;
  const IcpResult r = alignIcp(c.reference, allIndices(c.reference), c.moving, allIndices(c.moving), p);
  EXPECT_TRUE(r.converged);
  const Eigen::Matrix4d residual = r.transform * c.truth;
  EXPECT_LT(rotationAngleDeg(residual), 0.05);
  EXPECT_LT(worstCornerError(residual, scene.map), 0.01);
  EXPECT_GT(r.inlierFraction, 0.8);
  EXPECT_LT(r.rmsM, 0.03);  // about the scene's 2 cm noise
  EXPECT_GT(r.initialRmsM, r.rmsM);
  EXPECT_GT(r.constraint, 1e-3);
}

// A growing crop is no stable structure: flights of a wheat trial are aligned on the ground between the plots (the
// generator's ground label), which fixes the height and the tilt; x, y and the heading stay where they were.
// The normal equations are summed per fixed chunk of samples and the chunks added in order; on one thread they
// once were one sum over every sample, so the transform changed in its last bits between one thread and several.
TEST(Icp, TheSameBitsOnOneTwoAndThreeThreads) {
  OrchardParams op;
  op.common.points = 80000;
  const OrchardScene scene = makeOrchard(op);
  const Case c = splitAndMove(scene.map, motionAbout(centreOf(scene.map), handRotation(0.3, -0.2, 1.0),
                                                       Eigen::Vector3d(0.2, -0.1, 0.05)));
  IcpParams p;
  p.maxCorrespondenceM = 1.0;
  p.sampleSpacingM = 0.02;
  std::vector<IcpResult> runs;
  for (unsigned threads : {1u, 2u, 3u}) {
    setMaxThreads(threads);
    runs.push_back(alignIcp(c.reference, allIndices(c.reference), c.moving, allIndices(c.moving), p));
  }
  setMaxThreads(0);
  ASSERT_GT(runs[0].samples, 3u * 8192u);  // several chunks of icp.cpp's 8192 samples
  for (size_t t = 1; t < runs.size(); ++t) {
    EXPECT_EQ(std::memcmp(runs[t].transform.data(), runs[0].transform.data(), sizeof(double) * 16), 0) << t + 1;
    EXPECT_EQ(runs[t].rmsM, runs[0].rmsM) << t + 1;
    EXPECT_EQ(runs[t].constraint, runs[0].constraint) << t + 1;
    EXPECT_EQ(runs[t].iterations, runs[0].iterations) << t + 1;
    EXPECT_EQ(runs[t].inliers, runs[0].inliers) << t + 1;
  }
}

TEST(Icp, WheatTrialGroundAtUtmFixesHeightAndTiltWithinOneCentimetre) {
  WheatPlotsParams wp;
  wp.rows = 5, wp.cols = 4;
  wp.common.points = 120000;
  wp.common.noiseM = 0.015;
  const WheatPlotsScene scene = makeWheatPlots(wp);
  const Eigen::Matrix4d motion =
      motionAbout(centreOf(scene.map), handRotation(-0.2, 0.25, 0), Eigen::Vector3d(0, 0, -0.1));
  Indices g;
  for (uint32_t i = 0; i < scene.map.size(); ++i) if (scene.isGround[i]) g.push_back(i);
  const Map ground = scene.map.subset(g);
  const Case c = splitAndMove(ground, motion);
  IcpParams p;
  p.maxCorrespondenceM = 0.6;
  const IcpResult r = alignIcp(c.reference, allIndices(c.reference), c.moving, allIndices(c.moving), p);
  const Eigen::Matrix4d residual = r.transform * c.truth;
  EXPECT_LT(rotationAngleDeg(residual), 0.05);
  EXPECT_LT(worstCornerError(residual, scene.map), 0.01);
  EXPECT_LT(r.constraint, 1e-3);  // reported as free, not invented
}

TEST(Icp, CentroidCoarseAlignmentBringsAFarMapWithinReach) {
  LettucePotsParams lp;
  lp.common.points = 60000;
  const LettucePotsScene scene = makeLettucePots(lp);
  const Eigen::Matrix4d motion = motionAbout(centreOf(scene.map), handRotation(0, 0, 1.5), Eigen::Vector3d(3, -2, 0.5));
  const Case c = splitAndMove(scene.map, motion);
  IcpParams p;
  p.maxCorrespondenceM = 0.1;
  p.sampleSpacingM = 0.01;
  p.coarse = CoarseAlignment::Centroid;
  const IcpResult r = alignIcp(c.reference, allIndices(c.reference), c.moving, allIndices(c.moving), p);
  const Eigen::Matrix4d residual = r.transform * c.truth;
  EXPECT_LT(rotationAngleDeg(residual), 0.05);
  EXPECT_LT(worstCornerError(residual, scene.map), 0.01);
  // Without the coarse step nothing lies within 10 cm.
  p.coarse = CoarseAlignment::None;
  EXPECT_THROW(alignIcp(c.reference, allIndices(c.reference), c.moving, allIndices(c.moving), p), Error);
}

TEST(Icp, AFlatFieldFixesHeightAndTiltButReportsTheFreeDirections) {
  std::vector<Eigen::Vector3d> ref, mov;
  for (int i = 0; i < 120; ++i)
    for (int j = 0; j < 120; ++j) {
      ref.emplace_back(500000.0 + i * 0.1, 5000000.0 + j * 0.1, 100.0);
      mov.emplace_back(500000.05 + i * 0.1, 5000000.05 + j * 0.1, 100.08);
    }
  const Map a = mapFromOriginal(ref), b = mapFromOriginal(mov);
  IcpParams p;
  p.sampleSpacingM = 0;
  const IcpResult r = alignIcp(a, allIndices(a), b, allIndices(b), p);
  EXPECT_NEAR(r.transform(2, 3), -0.08, 1e-4);
  EXPECT_LT(rotationAngleDeg(r.transform), 1e-3);
  // x and y are free: no motion is invented along them.
  EXPECT_NEAR(r.transform(0, 3), 0, 1e-4);
  EXPECT_NEAR(r.transform(1, 3), 0, 1e-4);
  EXPECT_LT(r.constraint, 1e-6);
}

TEST(Icp, RefusesBadParametersAndEmptyInput) {
  const Map a = mapFromOriginal({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  IcpParams p;
  p.maxCorrespondenceM = 0;
  try {
    alignIcp(a, allIndices(a), a, allIndices(a), p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
  }
  p = {};
  try {
    alignIcp(a, {}, a, allIndices(a), p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
  }
}

TEST(RigidTransforms, SeedZeroMountByHand) {
  // Seed 000's lidar: roll 0, pitch 90, yaw 90. By hand: Ry(90) takes x to -z, Rz(90) keeps it; y stays y under
  // Ry and Rz(90) turns it to -x; z goes to x under Ry(90), then to y.
  const Eigen::Matrix3d r = rotationFromRpyDeg(0, 90, 90);
  EXPECT_LT((r * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_LT((r * Eigen::Vector3d::UnitY() - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((r * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);
  EXPECT_LT((rotationFromRpyDeg(10, -20, 30) - handRotation(10, -20, 30)).norm(), 1e-12);
  const Eigen::Vector3d rpy = rpyDegFromRotation(handRotation(10, -20, 170));
  EXPECT_NEAR(rpy.x(), 10, 1e-9);
  EXPECT_NEAR(rpy.y(), -20, 1e-9);
  EXPECT_NEAR(rpy.z(), 170, 1e-9);
}

TEST(RigidTransforms, TransformMapKeepsMillimetresAtUtm) {
  std::vector<Eigen::Vector3d> pts = {{500123.456, 5000321.987, 101.234}, {500140.001, 5000300.5, 99.9}};
  const Map m = mapFromOriginal(pts);
  const Eigen::Matrix4d t = motionAbout(pts[0], handRotation(0.5, 0, 3), Eigen::Vector3d(1.5, -2.25, 0.125));
  const Map moved = transformMap(m, t);
  for (size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d want = t.topLeftCorner<3, 3>() * pts[i] + t.topRightCorner<3, 1>();
    EXPECT_LT((moved.toOriginal(moved.points[i]) - want).norm(), 1e-3);
  }
  Eigen::Matrix4d bad = t;
  bad(0, 0) = 2;
  EXPECT_THROW(transformMap(m, bad), Error);
}

}  // namespace
}  // namespace cc
