// Accuracy of the traits pipelines on the synthetic scenes, against the generators' truth (issue 3's bars).
// The ground here is the scene's known floor / level, so these tests measure clustering and traits; the ground
// models are scored in the ground helper's tests (test_traits_scenes_ground.cpp chains both for maize).
#include <gtest/gtest.h>

#include <cmath>

#include "cropcloud/cluster.h"
#include "cropcloud/synth.h"
#include "cropcloud/traits.h"
#include "cropcloud/trees.h"

using namespace cc;

namespace {
double rmse(const std::vector<double>& e) {
  double s = 0;
  for (double v : e) s += v * v;
  return std::sqrt(s / double(e.size()));
}
}  // namespace

// Seed 002 with the user's inputs taken from the truth (the user clicks centres and drags radii): canopy height
// RMSE must be under 10 cm.
TEST(TraitsScenes, OrchardCanopyHeight) {
  for (uint64_t seed : {1, 2}) {
    OrchardParams p;
    p.common.seed = seed;
    const OrchardScene s = makeOrchard(p);
    const XYGridIndex index(s.map);
    const GroundModel zref = planeModel({0, 0, 1}, -(s.groundZ - s.map.offset.z()), "zref");
    std::vector<TreeInput> in;
    for (const TreeTruth& t : s.trees) {
      TreeInput ti;
      ti.furrow = t.furrow;
      ti.tree = t.tree;
      ti.centreLocal = t.centre - s.map.offset.head<2>();
      ti.radiusM = t.crownDiameterM / 2;
      in.push_back(ti);
    }
    const OrchardResult r = measureOrchard(s.map, index, in, zref);
    ASSERT_EQ(r.trees.size(), s.trees.size());
    std::vector<double> eh, ed;
    for (const TreeResult& t : r.trees)
      for (const TreeTruth& tt : s.trees)
        if (tt.furrow == t.furrow && tt.tree == t.tree) {
          eh.push_back(t.canopyHeightM - tt.heightM);
          ed.push_back(t.crownDiameterPointsM - tt.crownDiameterM);
        }
    EXPECT_LT(rmse(eh), 0.10) << "seed " << seed;
    EXPECT_LT(rmse(ed), 0.30) << "seed " << seed;  // measured crown is bounded by the user's circle
    EXPECT_NEAR(r.meanFurrowToFurrowM, p.furrowSpacingM, 0.3) << "seed " << seed;
    EXPECT_NEAR(r.meanTreeToTreeM, p.inRowSpacingM, 0.3) << "seed " << seed;
  }
}

// Seed 001: canopy above the pot rim, Euclidean clusters, clusters spanning two nominal pot positions cut
// (seed 003's rule with the pot spacing), h = Zmax - Zfloor - h_pot and the maximum crown width.
TEST(TraitsScenes, LettuceHeightAndCrownWidth) {
  std::vector<double> eh, ew;
  for (uint64_t seed : {1, 2, 3}) {
    LettucePotsParams p;
    p.common.seed = seed;
    const LettucePotsScene s = makeLettucePots(p);
    const GroundModel floor = planeModel({0, 0, 1}, -(s.floorZ - s.map.offset.z()), "floor");
    Indices canopy;
    for (uint32_t i = 0; i < s.map.size(); ++i)
      if (floor.heightOf(s.map.points[i]) > s.potHeightM + 0.015) canopy.push_back(i);
    EuclideanClusterParams ep;
    ep.toleranceM = 0.015;
    ep.minPoints = 20;
    std::vector<Indices> plants = euclideanClusters(s.map, canopy, ep).clusters;
    PlantingSplitParams sp;
    sp.rowDirection = Eigen::Vector2d::UnitX();
    sp.plantingDistanceM = p.potSpacingM;
    sp.minPiecePoints = 20;
    plants = splitByPlantingDistance(s.map, plants, sp);
    PlantTraitsParams tp;
    tp.potHeightM = s.potHeightM;
    tp.computeVolume = false;
    const auto traits = plantTraitsAll(s.map, plants, floor, tp);
    size_t matched = 0;
    for (const LettuceTruth& t : s.plants) {
      const PlantTraits* best = nullptr;
      double bd = 0.1;
      for (const auto& e : traits)
        if ((e.position.head<2>() - t.centre).norm() < bd) bd = (e.position.head<2>() - t.centre).norm(), best = &e;
      if (!best) continue;
      ++matched;
      eh.push_back(best->heightM - t.heightM);
      ew.push_back(best->crownWidthM - t.crownWidthM);
    }
    EXPECT_EQ(matched, s.plants.size()) << "seed " << seed;
  }
  EXPECT_LT(rmse(eh), 0.015);
  EXPECT_LT(rmse(ew), 0.03);
}
