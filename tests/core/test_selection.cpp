// analyseSelection and the routine's JSON form (cropcloud/selection.h). A hand-built UTM-sized map: a 1 m
// square of flat ground points at z = 100 with two 0.3 m tall, 5 x 5 point "plants" 0.5 m apart; every expected
// value is counted or computed by hand from that construction. One EXPECT_THROW per validation rule.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/selection.h"

namespace {
using namespace cc;

const Eigen::Vector2d kOrigin(500000.0, 5000000.0);

// Ground: 11 x 11 points 0.1 m apart at z = 100; plants: 5 x 5 points 1 cm apart at z = 100.3 around
// (0.25, 0.5) and (0.75, 0.5) of the square (local to kOrigin).
Map handMap() {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) pts.emplace_back(kOrigin.x() + 0.1 * i, kOrigin.y() + 0.1 * j, 100.0);
  for (double cx : {0.25, 0.75})
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j) pts.emplace_back(kOrigin.x() + cx + 0.01 * i, kOrigin.y() + 0.5 + 0.01 * j, 100.3);
  return mapFromOriginal(pts);
}

std::vector<Eigen::Vector2d> square(double x0, double y0, double x1, double y1) {
  return {kOrigin + Eigen::Vector2d(x0, y0), kOrigin + Eigen::Vector2d(x1, y0), kOrigin + Eigen::Vector2d(x1, y1),
          kOrigin + Eigen::Vector2d(x0, y1)};
}

GroundModel floorOf(const Map& m) { return planeModel({0, 0, 1}, -(100.0 - m.offset.z()), "zref"); }

ErrorKind kindOf(const std::function<void()>& f) { return test::errorKindOf(f); }

TEST(Selection, StatisticsAndPlantsOfAHandBuiltMap) {
  const Map m = handMap();
  const GroundModel g = floorOf(m);
  SelectionRoutine r;
  r.heights = true;
  r.percentiles = {0, 50, 100};
  r.clustering = SelectionClustering::Euclidean;
  r.euclidean.toleranceM = 0.02;
  // The square's inner part: ground points at 0.1..0.9 (9 x 9 = 81) and both plants (50).
  const SelectionResult s = analyseSelection(m, square(0.05, 0.05, 0.95, 0.95), r, &g);
  EXPECT_EQ(s.points.size(), 81u + 50u);
  EXPECT_EQ(s.groundName, "z-ref");
  ASSERT_TRUE(s.hasStats);
  EXPECT_NEAR(s.stats.maxM, 0.3, 1e-5);
  EXPECT_NEAR(s.stats.meanM, 0.3 * 50 / 131, 1e-5);
  EXPECT_NEAR(s.stats.valuesM[0], 0.0, 1e-5);
  EXPECT_NEAR(s.stats.valuesM[1], 0.0, 1e-5);  // 81 of 131 points are ground: the median is ground
  EXPECT_NEAR(s.stats.valuesM[2], 0.3, 1e-5);
  ASSERT_EQ(s.traits.size(), 2u);
  EXPECT_NEAR(s.canopyThresholdM, 0.05, 1e-12);
  for (const PlantTraits& t : s.traits) {
    EXPECT_EQ(t.points, 25u);
    EXPECT_NEAR(t.heightM, 0.3, 1e-5);
    EXPECT_NEAR(t.crownWidthM, std::sqrt(2.0) * 0.04, 1e-5);  // the 5 x 5 square's diagonal
    EXPECT_NEAR(t.position.y(), kOrigin.y() + 0.5, 1e-4);
  }
  EXPECT_NEAR(std::abs(s.traits[0].position.x() - s.traits[1].position.x()), 0.5, 1e-4);

  // k-means with k = 2 finds the same two plants; a pot height comes off every height.
  r.clustering = SelectionClustering::KMeans;
  r.kmeans.k = 2;
  r.potHeightM = 0.1;
  const SelectionResult k = analyseSelection(m, square(0.05, 0.05, 0.95, 0.95), r, &g);
  ASSERT_EQ(k.traits.size(), 2u);
  for (const PlantTraits& t : k.traits) {
    EXPECT_EQ(t.points, 25u);
    EXPECT_NEAR(t.heightM, 0.2, 1e-5);
  }
  EXPECT_NEAR(k.stats.maxM, 0.2, 1e-5);
  EXPECT_NEAR(k.canopyThresholdM, 0.12, 1e-12);  // automatic: pot + 0.02, as `cropcloud-cli plants`
}

TEST(Selection, OutliersAreRemovedBeforeEveryStep) {
  // A stray point 1.7 m above the plants: its 5 nearest neighbours lie ~1.72 m away, every other point's within
  // 0.15 m (ground corners); the limit mean + 2 sd over the 132 points is ~0.39 m, so it alone goes.
  std::vector<Eigen::Vector3d> pts;
  const Map base = handMap();
  for (const Eigen::Vector3f& p : base.points) pts.push_back(base.toOriginal(p));
  pts.emplace_back(kOrigin.x() + 0.5, kOrigin.y() + 0.5, 102.0);
  const Map m = mapFromOriginal(pts);
  const GroundModel g = floorOf(m);
  SelectionRoutine r;
  r.heights = true;
  r.clustering = SelectionClustering::Euclidean;
  r.euclidean.toleranceM = 0.02;
  const SelectionResult raw = analyseSelection(m, square(0.05, 0.05, 0.95, 0.95), r, &g);
  EXPECT_EQ(raw.points.size(), 132u);
  EXPECT_NEAR(raw.stats.maxM, 2.0, 1e-4);
  r.outliers = {5, 2.0};
  const SelectionResult s = analyseSelection(m, square(0.05, 0.05, 0.95, 0.95), r, &g);
  EXPECT_EQ(s.outliersRemoved, 1u);
  EXPECT_EQ(s.points.size(), 131u);
  EXPECT_NEAR(s.stats.maxM, 0.3, 1e-5);
  ASSERT_EQ(s.traits.size(), 2u);
  for (const PlantTraits& t : s.traits) EXPECT_EQ(t.points, 25u);
}

TEST(Selection, CsvTablesHoldTheRowsOfAnalysedSelections) {
  const Map m = handMap();
  const GroundModel g = floorOf(m);
  SelectionRoutine r;
  r.heights = true;
  r.percentiles = {50};
  r.clustering = SelectionClustering::Euclidean;
  r.euclidean.toleranceM = 0.02;
  const SelectionResult s = analyseSelection(m, square(0.05, 0.05, 0.95, 0.95), r, &g);
  const std::string stats = selectionStatsCsv({{"A, left", &s}});
  EXPECT_EQ(stats, "selection,n_points,ground,h_max,h_mean,h_p50\n\"A, left\",131,z-ref,0.3000,0.1145,0.0000\n");
  const std::string plants = selectionPlantsCsv({{"A, left", &s}});
  EXPECT_EQ(std::count(plants.begin(), plants.end(), '\n'), 3);
  EXPECT_NE(plants.find("\"A, left\",1,500000.250,5000000.500,100.300,25,0.3000,0.0566,"), std::string::npos) << plants;
}

TEST(Selection, ValidationRules) {
  const Map m = handMap();
  const GroundModel g = floorOf(m);
  SelectionRoutine heights;
  heights.heights = true;
  const auto all = square(0.05, 0.05, 0.95, 0.95);
  EXPECT_EQ(kindOf([&] { analyseSelection(m, {kOrigin, kOrigin + Eigen::Vector2d(1, 0)}, heights, &g); }),
            ErrorKind::Usage);
  EXPECT_EQ(kindOf([&] { analyseSelection(m, square(5, 5, 6, 6), heights, &g); }), ErrorKind::Usage);
  EXPECT_EQ(kindOf([&] { analyseSelection(m, all, heights, nullptr); }), ErrorKind::Usage);
  SelectionRoutine pot = heights;
  pot.potHeightM = -0.1;
  EXPECT_EQ(kindOf([&] { analyseSelection(m, all, pot, &g); }), ErrorKind::Usage);
  SelectionRoutine nan = heights;
  nan.canopyMinHeightM = std::nan("");
  EXPECT_EQ(kindOf([&] { analyseSelection(m, all, nan, &g); }), ErrorKind::Usage);
  SelectionRoutine km;
  km.clustering = SelectionClustering::KMeans;
  km.kmeans.k = 51;  // 50 points stand above the threshold
  EXPECT_EQ(kindOf([&] { analyseSelection(m, all, km, &g); }), ErrorKind::Usage);
  km.kmeans.k = 0;
  EXPECT_EQ(kindOf([&] { analyseSelection(m, all, km, &g); }), ErrorKind::Usage);
  SelectionRoutine high;
  high.clustering = SelectionClustering::Euclidean;
  high.canopyMinHeightM = 1.0;
  // No canopy above the threshold: the data cannot give plants (as `cropcloud-cli plants` says, exit 3).
  EXPECT_EQ(kindOf([&] { analyseSelection(m, all, high, &g); }), ErrorKind::Processing);
  SelectionRoutine fewPoints = heights;
  fewPoints.outliers = {200, 2.0};  // more neighbours than the 131 points
  EXPECT_EQ(kindOf([&] { analyseSelection(m, all, fewPoints, &g); }), ErrorKind::Usage);
  // Without a z-ref, a routine that only collects the points needs none.
  EXPECT_EQ(analyseSelection(m, all, SelectionRoutine{}, nullptr).points.size(), 131u);
}

TEST(Selection, RoutineJsonRoundTripsAndOldFormsLoad) {
  SelectionRoutine r;
  r.heights = true;
  r.groundMethod = "local";
  r.clustering = SelectionClustering::KMeans;
  r.euclidean = {0.02, 7, 900};
  r.kmeans.k = 12;
  r.kmeans.useZ = true;
  r.kmeans.seed = 99;
  r.percentiles = {10, 99.5};
  r.potHeightM = 0.12;
  r.canopyMinHeightM = 0.2;
  r.computeVolume = false;
  r.outliers = {12, 1.5};
  const SelectionRoutine b = selectionRoutineFromJson(selectionRoutineToJson(r), "t");
  EXPECT_EQ(b.outliers.k, 12);
  EXPECT_EQ(b.outliers.stdMultiplier, 1.5);
  EXPECT_EQ(b.outliers.spacingMultiple, 0.0);
  r.outliers = {3, 0.0, 4.5};
  const SelectionRoutine sp = selectionRoutineFromJson(selectionRoutineToJson(r), "t");
  EXPECT_EQ(sp.outliers.k, 3);
  EXPECT_EQ(sp.outliers.spacingMultiple, 4.5);
  r.outliers = {12, 1.5};
  EXPECT_EQ(selectionRoutineToJson(b), selectionRoutineToJson(r));
  EXPECT_EQ(b.euclidean.maxPoints, 900u);
  EXPECT_EQ(b.kmeans.seed, 99u);
  const SelectionRoutine d = selectionRoutineFromJson("{}", "t");
  EXPECT_EQ(selectionRoutineToJson(d), selectionRoutineToJson(SelectionRoutine{}));
  EXPECT_FALSE(d.any());
  EXPECT_EQ(d.outliers.k, 0);  // files from before the outlier step ran without it
  EXPECT_EQ(kindOf([] { selectionRoutineFromJson("{\"outliers_k\": -1}", "t"); }), ErrorKind::Input);
  EXPECT_EQ(kindOf([] { selectionRoutineFromJson("{\"outliers_std\": -2}", "t"); }), ErrorKind::Input);
  EXPECT_EQ(kindOf([] { selectionRoutineFromJson("{\"outliers_spacing\": -1}", "t"); }), ErrorKind::Input);
  EXPECT_EQ(kindOf([] { selectionRoutineFromJson("{\"clustering\": \"dbscan\"}", "t"); }), ErrorKind::Input);
  EXPECT_EQ(kindOf([] { selectionRoutineFromJson("{\"k\": -3}", "t"); }), ErrorKind::Input);
  EXPECT_EQ(kindOf([] { selectionRoutineFromJson("{\"percentiles\": [120]}", "t"); }), ErrorKind::Input);
  EXPECT_EQ(kindOf([] { selectionRoutineFromJson("[1]", "t"); }), ErrorKind::Input);
}

}  // namespace
