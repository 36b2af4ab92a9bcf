// Ground models on the synthetic scenes of synth.h (issue 3's bar: cabbage-strip soil/plant labelling >= 95 %
// correct with weighted-sum or local, where a single plane scores clearly worse; the test shows both).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cropcloud/ground.h"
#include "cropcloud/synth.h"

namespace cc {
namespace {

double soilAgreement(const CabbageStripScene& s, const GroundModel& g) {
  size_t ok = 0;
  for (size_t i = 0; i < s.map.size(); ++i) ok += (g.isGround[i] != 0) == (s.isPlant[i] == 0);
  return double(ok) / s.map.size();
}

TEST(GroundOnScenes, CabbageStripWeightedSumAndLocalBeatOnePlane) {
  CabbageStripParams p;
  p.ridgeHeightM = 0.15;  // potato-like ridges: the soil's relief is larger than RANSAC's 5 cm band
  const CabbageStripScene s = makeCabbageStrip(p);
  const Indices all = allIndices(s.map);
  const double ws = soilAgreement(s, fitWeightedSum(s.map, all));
  const double local = soilAgreement(s, fitLocalGround(s.map, all));
  const double plane = soilAgreement(s, fitRansacPlane(s.map, all));
  RecordProperty("weighted_sum", std::to_string(ws));
  RecordProperty("local", std::to_string(local));
  RecordProperty("plane", std::to_string(plane));
  EXPECT_GE(std::max(ws, local), 0.95) << "weighted-sum " << ws << ", local " << local << ", plane " << plane;
  EXPECT_LT(plane, std::max(ws, local) - 0.05) << "weighted-sum " << ws << ", local " << local << ", plane " << plane;
}

TEST(GroundOnScenes, CabbageStripDefaultRidges) {
  const CabbageStripScene s = makeCabbageStrip();
  const Indices all = allIndices(s.map);
  const double ws = soilAgreement(s, fitWeightedSum(s.map, all));
  const double local = soilAgreement(s, fitLocalGround(s.map, all));
  EXPECT_GE(std::max(ws, local), 0.95) << "weighted-sum " << ws << ", local " << local;
}

TEST(GroundOnScenes, WheatPlotsRansacRecoversTheGeneratedPlane) {
  const WheatPlotsScene s = makeWheatPlots();
  const GroundModel g = fitRansacPlane(s.map, allIndices(s.map));
  const Eigen::Vector3d truthN = s.groundPlane.head<3>().normalized();
  EXPECT_GT(g.normal.dot(truthN), std::cos(0.003));
  const Eigen::Vector3f c = s.map.points[s.map.size() / 2];
  const double truthZ = -(s.groundPlane.x() * c.x() + s.groundPlane.y() * c.y() + s.groundPlane.w()) / s.groundPlane.z();
  EXPECT_NEAR(g.groundZAt(c.x(), c.y()), truthZ, 0.01);
}

}  // namespace
}  // namespace cc

namespace cc {
// Seed 001's pots hide most of the floor: the local terrain model has to bridge them. On seed 1 a node whose
// candidate points lay along a pot rim took an extrapolated plane value 9 m off the floor, and a plant 0.1 m tall
// came out 9.1 m tall. The truth is the generator's flat floor.
TEST(GroundOnScenes, LocalGroundBridgesLettucePotsAtTheFloor) {
  for (uint64_t seed : {1, 2, 3}) {
    LettucePotsParams p;
    p.common.seed = seed;
    const LettucePotsScene s = makeLettucePots(p);
    const GroundModel g = fitLocalGround(s.map, allIndices(s.map));
    const double floorLocal = s.floorZ - s.map.offset.z();
    double worst = 0;
    for (float z : g.gridZ) worst = std::max(worst, std::abs(double(z) - floorLocal));
    EXPECT_LT(worst, 0.05) << "seed " << seed << ": a terrain node is " << worst << " m off the floor";
    for (const LettuceTruth& t : s.plants) {
      const Eigen::Vector2d c = t.centre - s.map.offset.head<2>();
      EXPECT_NEAR(g.groundZAt(c.x(), c.y()), floorLocal, 0.02) << "seed " << seed << " under a pot";
    }
  }
}

}  // namespace cc
