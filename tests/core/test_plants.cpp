// The single-plant pipeline (cropcloud/plants.h) as `cropcloud-cli plants` runs it with its defaults, on generated
// potted plants (one pot of seed 001's lettuce scene on a floor: random seeds, point counts, plant and pot sizes;
// seeds other than those the defaults were chosen on) with 1 % of the points scattered around the scene as
// outliers, at three jitters, and the same pots clean; the real cos lettuce when ../shared/data/real is there.
// Truth from the generator (core/noisy_pot.h) or computed here by brute force. Also the outlier step's switch,
// the warning for a tolerance below the point spacing, and the spacing measure by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/noisy_pot.h"
#include "cropcloud/ground.h"
#include "cropcloud/io.h"
#include "cropcloud/plants.h"
#include "cropcloud/synth.h"
#include "test_util.h"

namespace cc {
namespace {

// `cropcloud-cli plants MAP` with its defaults: outliers defaultPlantOutliers() (k 3, 4 x the median spacing),
// auto ground on the kept points, Euclidean 0.075.
PlantDetection plantsWithDefaults(const Map& m, const StatisticalOutlierParams& outliers = defaultPlantOutliers()) {
  const Indices kept = removePlantOutliers(m, allIndices(m), outliers);
  const GroundModel g = fitGroundByName(m, kept, "auto");
  return detectPlants(m, kept, g, PlantDetectionParams{});
}

struct KeptShares {
  double floor = 0, plant = 0, stray = 0;  // share of each kind of point the outlier step keeps
};
KeptShares keptShares(const test::NoisyPot& pot, const Indices& kept) {
  double n[3] = {0, 0, 0}, k[3] = {0, 0, 0};
  for (uint8_t c : pot.kind) ++n[c];
  for (uint32_t i : kept) ++k[pot.kind[i]];
  return {k[test::kFloor] / n[test::kFloor], k[test::kPlant] / n[test::kPlant],
          n[test::kStray] > 0 ? k[test::kStray] / n[test::kStray] : 0.0};
}

// One plant, as high as its highest generated point within 1 cm (no outlier left above it, its top kept), and
// within 1 cm + 3 jitter sd of the noiseless top (the highest of thousands of jittered points stands about 3 sd
// above the surface: that much is the height statistic's, seed 001's Zmax, not the outlier step's).
TEST(Plants, NoisyPottedPlantsGiveOnePlantWithinOneCentimetre) {
  for (double jitter : {0.004, 0.001, -1.0})  // seed 001's 4 mm, a close-range 1 mm, 1 % of the plant's size
    for (uint64_t seed = 41; seed <= 46; ++seed) {
      const test::NoisyPot pot = test::noisyPot(seed, jitter);
      const PlantDetection d = plantsWithDefaults(pot.map);
      // The strays go, the floor the ground is fitted on stays.
      const KeptShares kept = keptShares(pot, removePlantOutliers(pot.map, allIndices(pot.map), defaultPlantOutliers()));
      EXPECT_GT(kept.floor, 0.99) << "seed " << seed << " jitter " << pot.jitterM;
      EXPECT_GT(kept.plant, 0.99) << "seed " << seed << " jitter " << pot.jitterM;
      EXPECT_LT(kept.stray, 0.15) << "seed " << seed << " jitter " << pot.jitterM;
      ASSERT_EQ(d.traits.size(), 1u) << "seed " << seed << " jitter " << pot.jitterM;
      EXPECT_NEAR(d.traits[0].heightM, pot.pointsHeightM, 0.01) << "seed " << seed << " jitter " << pot.jitterM;
      EXPECT_NEAR(d.traits[0].heightM, pot.heightM, 0.01 + 3 * pot.jitterM) << "seed " << seed;
      EXPECT_NEAR(d.traits[0].crownWidthM, pot.crownWidthM, 0.02) << "seed " << seed << " jitter " << pot.jitterM;
    }
}

// Clean scans (jitter only, no strays; seeds not swept for the default): the step keeps the soil the ground is
// fitted on and the plant's top. Seed 001's rule, mean + 1.5 sd of 6 neighbours, drops the tail of the floor's
// distances even there (sd is small on clean data): about a tenth of the floor.
TEST(Plants, CleanPottedPlantsKeepTheirSoil) {
  for (double jitter : {0.004, 0.001})
    for (uint64_t seed = 61; seed <= 63; ++seed) {
      const test::NoisyPot pot = test::noisyPot(seed, jitter, 0);
      const KeptShares kept = keptShares(pot, removePlantOutliers(pot.map, allIndices(pot.map), defaultPlantOutliers()));
      EXPECT_GT(kept.floor, 0.98) << "seed " << seed << " jitter " << jitter;
      EXPECT_GT(kept.plant, 0.98) << "seed " << seed << " jitter " << jitter;
      const KeptShares seed001 = keptShares(pot, removePlantOutliers(pot.map, allIndices(pot.map), {6, 1.5}));
      EXPECT_LT(seed001.floor, 0.95) << "seed " << seed << " jitter " << jitter;
      const PlantDetection d = plantsWithDefaults(pot.map);
      ASSERT_EQ(d.traits.size(), 1u) << "seed " << seed << " jitter " << jitter;
      EXPECT_NEAR(d.traits[0].heightM, pot.pointsHeightM, 0.005) << "seed " << seed << " jitter " << jitter;
    }
}

TEST(Plants, WithoutTheOutlierStepTheNoiseGivesFragmentsAndAWiderPlant) {
  // Issue 14, item 9: scattered points become "plants" of their own and join the plant, widening it by more than
  // 10 cm; with the step the same pots give one plant within 2 cm of the width (test above).
  for (uint64_t seed = 41; seed <= 43; ++seed) {
    const test::NoisyPot pot = test::noisyPot(seed, 0.004);
    const PlantDetection d = plantsWithDefaults(pot.map, {0, 0.0});
    size_t largest = 0;
    for (size_t k = 1; k < d.traits.size(); ++k)
      if (d.traits[k].points > d.traits[largest].points) largest = k;
    EXPECT_GT(d.traits.size(), 10u) << "seed " << seed;
    EXPECT_GT(d.traits[largest].crownWidthM, pot.crownWidthM + 0.1) << "seed " << seed;
  }
}

TEST(Plants, OutlierStepOffKeepsEveryPoint) {
  const test::NoisyPot pot = test::noisyPot(2, 0.004);
  EXPECT_EQ(removePlantOutliers(pot.map, allIndices(pot.map), {0, 2.0}), allIndices(pot.map));
  const Indices kept = removePlantOutliers(pot.map, allIndices(pot.map), defaultPlantOutliers());
  EXPECT_LT(kept.size(), pot.map.size());
  EXPECT_EQ(kept, statisticalOutlierRemoval(pot.map, allIndices(pot.map), defaultPlantOutliers()));
}

// A 1 cm grid of 40 x 40 points: at 0.5 cm no point has a neighbour, at 1.05 cm every point has.
TEST(Plants, ShareWithNeighbourWithinByHand) {
  Map m;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) m.points.emplace_back(0.01f * float(i), 0.01f * float(j), 1.f);
  EXPECT_DOUBLE_EQ(shareWithNeighbourWithin(m, allIndices(m), 0.005), 0.0);
  EXPECT_DOUBLE_EQ(shareWithNeighbourWithin(m, allIndices(m), 0.0105), 1.0);
  m.points.push_back(m.points[0]);  // a duplicate is a neighbour at distance 0
  EXPECT_GT(shareWithNeighbourWithin(m, allIndices(m), 0.005), 0.0);
}

TEST(Plants, ToleranceBelowThePointSpacingIsNoted) {
  const test::NoisyPot pot = test::noisyPot(3, 0.004);
  const Indices kept = removePlantOutliers(pot.map, allIndices(pot.map), defaultPlantOutliers());
  const GroundModel g = fitGroundByName(pot.map, kept, "auto");
  PlantDetectionParams p;
  EXPECT_TRUE(detectPlants(pot.map, kept, g, p).notes.empty());
  p.euclidean.toleranceM = 0.0002;  // the pot's points lie ~1-3 mm apart
  const PlantDetection d = detectPlants(pot.map, kept, g, p);
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].find("below the point spacing"), std::string::npos) << d.notes[0];
}

// Seed 001's touching lettuces split with K known, on scenes other than the CLI test's (seeds 8-11): with the
// lowest inertia of the default seedings every plant is found within 3 cm of its centre, one estimate per plant.
// From one k-means++ seeding (kmeansSeedings = 1) these scenes give estimates 5-19 cm off, two plants merged.
TEST(Plants, KMeansWithKKnownFindsEveryTouchingLettuce) {
  for (uint64_t seed = 8; seed <= 11; ++seed) {
    LettucePotsParams lp;
    lp.common.seed = seed;
    lp.common.points = 100000;
    const LettucePotsScene scene = makeLettucePots(lp);
    const Map& m = scene.map;
    const Indices kept = removePlantOutliers(m, allIndices(m), defaultPlantOutliers());
    const GroundModel g = fitGroundByName(m, kept, "local");
    PlantDetectionParams p;
    p.clustering = PlantClustering::KMeans;
    p.kmeans.k = int(scene.plants.size());
    p.potHeightM = scene.potHeightM;
    const PlantDetection d = detectPlants(m, kept, g, p);
    ASSERT_EQ(d.traits.size(), scene.plants.size());
    std::vector<int> claimed(d.traits.size(), 0);
    for (const LettuceTruth& t : scene.plants) {
      size_t best = 0;
      double bestD = INFINITY;
      for (size_t k = 0; k < d.traits.size(); ++k) {
        const double dd = (d.traits[k].position.head<2>() - t.centre).norm();
        if (dd < bestD) bestD = dd, best = k;
      }
      EXPECT_LT(bestD, 0.03) << "seed " << seed << " plant " << t.id;
      ++claimed[best];
    }
    for (size_t k = 0; k < claimed.size(); ++k) EXPECT_EQ(claimed[k], 1) << "seed " << seed << " estimate " << k;
  }
}

TEST(Plants, Validation) {
  const test::NoisyPot pot = test::noisyPot(4, 0.004);
  const GroundModel g = fitGroundByName(pot.map, allIndices(pot.map), "ransac-plane");
  PlantDetectionParams p;
  p.potHeightM = -1;
  EXPECT_EQ(test::errorKindOf([&] { detectPlants(pot.map, allIndices(pot.map), g, p); }), ErrorKind::Usage);
  p = {};
  p.canopyMinHeightM = 5;
  EXPECT_EQ(test::errorKindOf([&] { detectPlants(pot.map, allIndices(pot.map), g, p); }), ErrorKind::Processing);
  p = {};
  p.clustering = PlantClustering::StemPeaks;
  EXPECT_EQ(test::errorKindOf([&] { detectPlants(pot.map, allIndices(pot.map), g, p); }), ErrorKind::Usage);
  p = {};
  p.clustering = PlantClustering::KMeans;
  p.kmeans.k = int(pot.map.size()) + 1;
  EXPECT_EQ(test::errorKindOf([&] { detectPlants(pot.map, allIndices(pot.map), g, p); }), ErrorKind::Usage);
  p.kmeans.k = 2;
  p.kmeansSeedings = 0;
  EXPECT_EQ(test::errorKindOf([&] { detectPlants(pot.map, allIndices(pot.map), g, p); }), ErrorKind::Usage);
  EXPECT_EQ(test::errorKindOf([&] { removePlantOutliers(pot.map, {1, 2, 3}, {20, 2.0}); }), ErrorKind::Usage);
}

// The real cos lettuce (lettuce-cos: one field plant, segmented, no soil) above a level z-ref at its lowest
// point: its height is that of its highest point that is not a stray, within 1 %. A stray here: fewer than 3 other
// points within 5 mm (the scan's median spacing is about 1 mm), counted by brute force. Seed 001's rule (k 6,
// 1.5 sd) reads it 4.6 % short: the sparsely sampled leaf tips of its upper centimetre go.
TEST(PlantsReal, CosLettuceKeepsItsLeafTips) {
  CC_REQUIRE_SHARED(dir, "real/lettuce-cos");
  const Map m = readMap(dir + "/pc-plant.pcd");
  Indices byZ = allIndices(m);
  std::sort(byZ.begin(), byZ.end(), [&](uint32_t a, uint32_t b) { return m.points[a].z() > m.points[b].z(); });
  const double zLow = m.points[byZ.back()].z();
  double zTop = NAN;
  for (uint32_t i : byZ) {
    int near = 0;
    for (const Eigen::Vector3f& q : m.points) near += (q - m.points[i]).squaredNorm() <= 0.005f * 0.005f;
    if (near - 1 >= 3) {
      zTop = m.points[i].z();
      break;
    }
  }
  ASSERT_TRUE(std::isfinite(zTop));
  const double truth = zTop - zLow;
  ASSERT_GT(truth, 0.15);  // the file's README: z 0.039..0.239 m
  const GroundModel g = groundFromLevel(m, allIndices(m), zLow);
  auto largestHeight = [&](const StatisticalOutlierParams& outliers) {
    const Indices kept = removePlantOutliers(m, allIndices(m), outliers);
    const PlantDetection d = detectPlants(m, kept, g, PlantDetectionParams{});
    size_t big = 0;
    for (size_t k = 1; k < d.traits.size(); ++k)
      if (d.traits[k].points > d.traits[big].points) big = k;
    EXPECT_GT(double(d.traits.at(big).points), 0.9 * double(d.canopyPoints));
    return d.traits[big].heightM;
  };
  EXPECT_GT(removePlantOutliers(m, allIndices(m), defaultPlantOutliers()).size(), 0.99 * double(m.size()));
  EXPECT_NEAR(largestHeight(defaultPlantOutliers()), truth, 0.01 * truth);
  EXPECT_LT(largestHeight({6, 1.5}), 0.97 * truth);
}

}  // namespace
}  // namespace cc
