// Ground models on the synthetic scenes of synth.h (issue 3's bar: cabbage-strip soil/plant labelling >= 95 %
// correct with weighted-sum or local, where a single plane scores clearly worse; the test shows both).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "cropcloud/ground.h"
#include "cropcloud/synth.h"
#include "cropcloud/threads.h"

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

namespace cc {
// Dense, noisy close-range scans: DTM cells of about a centimetre, sensor noise of 1-3 cm, i.e. far more than
// the terrain may drop between nodes. The local ground used to stay 1.5-2 noise sds under the soil there (its
// noise estimate only looked within that drop below the surface), so every plant came out 1.5-4.5 cm too tall.
// The truth is the generator's soil under each stem (MaizeRowsScene::plants); seeds, densities and noise levels
// not used while developing the fix. Bound: max(3 mm, a quarter of the noise sd) on the mean over the stems,
// and the DTM's mean offset from the generated soil points (their mean height, with their noise averaging out).
TEST(GroundOnScenes, LocalGroundSitsOnTheSoilUnderDenseNoisyCloseRangeScans) {
  struct Case {
    uint64_t seed;
    size_t points;
    double noiseM;
  };
  for (const Case& c : {Case{23, 400000, 0.02}, Case{31, 250000, 0.03}, Case{41, 300000, 0.012}}) {
    MaizeRowsParams p;
    p.common.seed = c.seed;
    p.common.points = c.points;
    p.common.noiseM = c.noiseM;
    const MaizeRowsScene s = makeMaizeRows(p);
    const GroundModel g = fitLocalGround(s.map, allIndices(s.map));
    const double bound = std::max(0.003, 0.25 * c.noiseM);
    double atStems = 0;
    for (const Eigen::Vector3d& stem : s.plants) {
      const Eigen::Vector3d q = stem - s.map.offset;
      atStems += g.groundZAt(q.x(), q.y()) - q.z();
    }
    atStems /= double(s.plants.size());
    double soilHeights = 0;
    size_t soil = 0;
    for (size_t i = 0; i < s.map.size(); ++i)
      if (s.isGround[i]) soilHeights += g.heightOf(s.map.points[i]), ++soil;
    const std::string what = "seed " + std::to_string(c.seed) + ", noise " + std::to_string(c.noiseM);
    EXPECT_LT(std::abs(atStems), bound) << what << ": the ground under the stems is " << atStems << " m off";
    EXPECT_LT(std::abs(soilHeights / double(soil)), bound) << what << ": the soil points sit " << soilHeights / soil
                                                           << " m above the DTM on average";
  }
}

// The close-range stages (cell spread, grown noise, wide node planes, the settling passes) give the same grid and
// labels on 1, 2 and 3 threads, bit for bit, and the same labels in feet as in metres.
TEST(GroundOnScenes, CloseRangeLocalGroundSameOnAnyThreadCountAndInFeet) {
  MaizeRowsParams p;
  p.common.seed = 52;
  p.common.points = 200000;
  p.common.noiseM = 0.02;
  const MaizeRowsScene s = makeMaizeRows(p);
  std::vector<GroundModel> runs;
  for (unsigned threads : {1u, 2u, 3u}) {
    setMaxThreads(threads);
    runs.push_back(fitLocalGround(s.map, allIndices(s.map)));
  }
  setMaxThreads(0);
  for (size_t k = 1; k < runs.size(); ++k) {
    EXPECT_EQ(runs[k].gridZ, runs[0].gridZ) << "threads " << k + 1;
    EXPECT_EQ(runs[k].isGround, runs[0].isGround) << "threads " << k + 1;
  }
  Map feet = s.map;
  for (auto& q : feet.points) q *= 3.2808f;
  const GroundModel gf = fitLocalGround(feet, allIndices(feet));
  size_t same = 0;
  for (size_t i = 0; i < s.map.size(); ++i) same += gf.isGround[i] == runs[0].isGround[i];
  EXPECT_GT(same, 0.995 * s.map.size());
}

}  // namespace cc
