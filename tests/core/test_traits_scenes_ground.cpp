// Seed 004's maize pipeline end to end on the maize-rows scene: ground model, canopy, plant positions (stem peaks,
// since seed 004's Euclidean clusters fail here), one-to-one matching against the true stem positions.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "cropcloud/cluster.h"
#include "cropcloud/eval.h"
#include "cropcloud/ground.h"
#include "cropcloud/synth.h"

using namespace cc;

// Seed 004's Euclidean clusters over-segment leaves and merge neighbours on this scene (detection 0.72-0.98 with
// 0.4-2 false positives per plant across tolerances 0.015-0.04 m); the stem-peak detector replaces them here.
TEST(TraitsScenes, MaizePositions) {
  for (uint64_t seed : {1, 2, 7}) {
    MaizeRowsParams p;
    p.common.seed = seed;
    const MaizeRowsScene s = makeMaizeRows(p);
    const GroundModel g = fitGroundByName(s.map, allIndices(s.map), "local");
    Indices canopy;
    for (uint32_t i = 0; i < s.map.size(); ++i)
      if (g.heightOf(s.map.points[i]) > 0.04) canopy.push_back(i);
    StemPeakParams sp;
    sp.plantingDistanceM = p.plantSpacingM;  // the grower knows the sowing distance; the jitter stays unknown
    const StemPeaks peaks = detectStemPeaks(s.map, canopy, sp);
    // "Where plants are separated": true plants whose neighbours stand at least 0.12 m away; estimates near the
    // others are left out of the count rather than called false.
    std::vector<Eigen::Vector2d> truth, est;
    std::vector<Eigen::Vector2d> crowded;
    for (size_t i = 0; i < s.plants.size(); ++i) {
      double nn = HUGE_VAL;
      for (size_t j = 0; j < s.plants.size(); ++j)
        if (j != i) nn = std::min(nn, (s.plants[i].head<2>() - s.plants[j].head<2>()).norm());
      (nn >= 0.12 ? truth : crowded).push_back(s.plants[i].head<2>());
    }
    for (const auto& c : peaks.positions) {
      bool nearCrowded = false;
      for (const auto& q : crowded) nearCrowded = nearCrowded || (c.head<2>() - q).norm() < 0.06;
      if (!nearCrowded) est.push_back(c.head<2>());
    }
    ASSERT_GT(truth.size(), s.plants.size() / 2);
    const PositionMatch m = matchPositions(truth, est, 0.06);
    std::cout << "maize seed " << seed << ": " << truth.size() << " separated plants, detection " << m.detectionRate
              << ", false positives " << m.falsePositiveRate << ", rmse " << m.rmseM << " m\n";
    EXPECT_GE(m.detectionRate, 0.90) << "seed " << seed;
    EXPECT_LT(m.falsePositiveRate, 0.10) << "seed " << seed;
    EXPECT_LT(m.rmseM, 0.03) << "seed " << seed;
  }
}
