// Plane ground models against the parameters of generated planes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cropcloud/error.h"
#include "cropcloud/ground.h"

namespace cc {
namespace {

// Ground z = a x + b y + c (+ noise) on a 20 x 20 m field, with boxes of "plants" standing up to 0.8 m on it.
struct PlaneScene {
  Map map;
  std::vector<uint8_t> truthGround;
  double a = 0.02, b = -0.01, c = 1.5;
};
PlaneScene planeScene(double noise = 0.01, uint64_t seed = 3) {
  PlaneScene s;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 20);
  std::normal_distribution<double> n(0, noise);
  for (int k = 0; k < 40000; ++k) {
    const double x = u(rng), y = u(rng);
    const bool plant = std::fmod(x, 2.0) < 0.6 && std::fmod(y, 2.0) < 0.6;
    const double z = s.a * x + s.b * y + s.c + (plant ? 0.1 + 0.7 * u(rng) / 20 : n(rng));
    s.map.points.emplace_back(float(x), float(y), float(z));
    s.truthGround.push_back(!plant);
  }
  return s;
}

TEST(RansacPlane, RecoversThePlaneAndItsInliers) {
  const PlaneScene s = planeScene();
  const GroundModel g = fitRansacPlane(s.map, allIndices(s.map), {});
  const Eigen::Vector3d truthN = Eigen::Vector3d(-s.a, -s.b, 1).normalized();
  EXPECT_GT(g.normal.dot(truthN), std::cos(0.002));
  EXPECT_NEAR(g.groundZAt(10, 10), s.a * 10 + s.b * 10 + s.c, 0.003);
  size_t truth = 0, agree = 0;
  for (size_t i = 0; i < s.map.size(); ++i) truth += s.truthGround[i], agree += g.isGround[i] == s.truthGround[i];
  // 5 cm threshold on 1 cm noise: every ground point is an inlier; plants start 10 cm up.
  EXPECT_NEAR(double(g.groundPoints), double(truth), 0.001 * truth);
  EXPECT_GT(agree, 0.999 * s.map.size());
  EXPECT_NEAR(g.residualRms, 0.01, 0.002);
  EXPECT_GT(g.normal.z(), 0);
}

TEST(RansacPlane, SameSeedSamePlane) {
  const PlaneScene s = planeScene(0.02);
  RansacPlaneParams p;
  p.scoringSample = 5000;
  const GroundModel g1 = fitRansacPlane(s.map, allIndices(s.map), p);
  const GroundModel g2 = fitRansacPlane(s.map, allIndices(s.map), p);
  EXPECT_EQ(g1.normal, g2.normal);
  EXPECT_EQ(g1.d, g2.d);
}

TEST(RansacPlane, Validation) {
  const PlaneScene s = planeScene();
  EXPECT_THROW(fitRansacPlane(s.map, {}, {}), Error);
  RansacPlaneParams p;
  p.distanceThresholdM = 0;
  EXPECT_THROW(fitRansacPlane(s.map, allIndices(s.map), p), Error);
  p.distanceThresholdM = -1;
  EXPECT_THROW(fitRansacPlane(s.map, allIndices(s.map), p), Error);
  p = {};
  p.iterations = 0;
  EXPECT_THROW(fitRansacPlane(s.map, allIndices(s.map), p), Error);
  Map line;
  for (int i = 0; i < 100; ++i) line.points.emplace_back(i * 0.1f, i * 0.2f, 0.f);
  EXPECT_THROW(fitRansacPlane(line, allIndices(line), {}), Error);  // degenerate: collinear
}

TEST(GroundByName, KnownAndUnknownNames) {
  const PlaneScene s = planeScene();
  for (const auto& name : groundMethodNames()) {
    const GroundModel g = fitGroundByName(s.map, allIndices(s.map), name);
    if (name == "auto")
      EXPECT_TRUE(g.method == "local" || g.method == "ransac-plane") << g.method;
    else
      EXPECT_EQ(g.method, name);
    EXPECT_EQ(g.isGround.size(), s.map.size());
  }
  try {
    fitGroundByName(s.map, allIndices(s.map), "flat-earth");
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
    EXPECT_NE(e.hint().find("ransac-plane"), std::string::npos);
  }
}

}  // namespace
}  // namespace cc
