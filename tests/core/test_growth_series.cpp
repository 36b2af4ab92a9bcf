// Per-plot and per-tree height series: the same plot grid or tree set measured on two synthetic dates whose
// generator parameters differ only in height (same seed, so the same plots, trees and sample positions); and the
// comparison with hand measurements on seed 000's own turfgrass tables.
#include <gtest/gtest.h>

#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/growth.h"
#include "cropcloud/synth.h"

using namespace cc;

namespace {
WheatPlotsScene wheat(double minH, double maxH) {
  WheatPlotsParams p;
  p.minHeightM = minH, p.maxHeightM = maxH;
  return makeWheatPlots(p);
}

// The generator's layout as a PlotGrid (row-major ids R01C01.. from the trial corner, as the truth has them).
PlotGrid truthGrid(const WheatPlotsScene& s) {
  const WheatPlotsParams p;
  PlotGrid g;
  g.origin = s.plots.front().corners[0];
  g.angleRad = s.angleDeg * M_PI / 180;
  g.plotLengthM = p.plotLengthM, g.plotWidthM = p.plotWidthM;
  g.colPitchM = s.colPitchM, g.rowPitchM = s.rowPitchM;
  g.rows = p.rows, g.cols = p.cols;
  g.numbering = PlotNumbering::RowMajor;
  return g;
}
}  // namespace

TEST(GrowthSeries, PlotGridP99GrowthFollowsEachPlotsTruth) {
  const WheatPlotsScene a = wheat(0.5, 1.1), b = wheat(0.6, 1.4);
  const PlotGrid grid = truthGrid(a);
  // The grid really is the generator's: every cell's corners sit on the truth's.
  const std::vector<PlotCell> cells = enabledPlots(grid);
  ASSERT_EQ(cells.size(), a.plots.size());
  for (size_t k = 0; k < cells.size(); ++k)
    for (int c = 0; c < 4; ++c) ASSERT_LT((cells[k].corners[c] - a.plots[k].corners[c]).norm(), 1e-6);
  const std::vector<double> pct = {50, 99};
  std::vector<std::string> ids;
  for (const auto& c : cells) ids.push_back(c.id);
  const GrowthTable t =
      assembleGrowth(ids, growthStatisticNames(pct), {"a", "b"}, {"2024-05-15", "2024-06-15"},
                     {plotHeightsOnMap(a.map, grid, "ransac-plane", pct), plotHeightsOnMap(b.map, grid, "ransac-plane", pct)});
  const size_t p99 = t.statisticIndex("p99");
  double sumAbs = 0, worst = 0;
  for (size_t k = 0; k < ids.size(); ++k) {
    ASSERT_EQ(ids[k], a.plots[k].id);
    const double truth = b.plots[k].p99PointsHeightM - a.plots[k].p99PointsHeightM;
    const double err = std::abs(t.growth(1, k, p99) - truth);
    sumAbs += err, worst = std::max(worst, err);
  }
  std::cout << "[ plots    ] p99 growth error: mean " << sumAbs / ids.size() * 100 << " cm, worst " << worst * 100
            << " cm over " << ids.size() << " plots\n";
  // Bars: the per-plot p99 of ~2,500 points moves by ~1 cm between independent noise draws.
  EXPECT_LT(sumAbs / ids.size(), 0.01);
  EXPECT_LT(worst, 0.03);
}

TEST(GrowthSeries, TreeCanopyGrowthFollowsEachTreesTruth) {
  OrchardParams pa, pb;
  pb.meanHeightM = pa.meanHeightM + 0.4;
  const OrchardScene a = makeOrchard(pa), b = makeOrchard(pb);
  ASSERT_EQ(a.trees.size(), b.trees.size());
  std::vector<TreeInput> trees;
  std::vector<std::string> ids;
  for (const TreeTruth& t : a.trees) {
    ASSERT_LT((t.centre - b.trees[trees.size()].centre).norm(), 1e-9);  // same seed, same planting
    TreeInput in;
    in.furrow = t.furrow, in.tree = t.tree;
    in.centreLocal = t.centre - a.map.offset.head<2>();
    in.radiusM = std::max(t.crownDiameterM, b.trees[trees.size()].crownDiameterM) / 2;
    trees.push_back(in);
    ids.push_back("F" + std::to_string(t.furrow) + "T" + std::to_string(t.tree));
  }
  auto heightsOn = [&](const OrchardScene& s) {
    std::vector<TreeInput> local = trees;
    for (auto& t : local) t.centreLocal += a.map.offset.head<2>() - s.map.offset.head<2>();
    const double zLocal = s.groundZ - s.map.offset.z();
    return treeHeightsOnMap(s.map, local, groundFromLevel(s.map, allIndices(s.map), zLocal));
  };
  const GrowthTable t = assembleGrowth(ids, {"max"}, {"a", "b"}, {"2024-01-10", "2024-07-10"},
                                       {heightsOn(a), heightsOn(b)});
  for (size_t k = 0; k < ids.size(); ++k) {
    const double truth = b.trees[k].heightM - a.trees[k].heightM;
    // The max of ~2 cm noisy leaf points overshoots the canopy top by about the same on both dates.
    EXPECT_NEAR(t.growth(1, k, 0), truth, 0.04) << ids[k];
  }
}

TEST(GrowthSeries, HandComparisonReproducesSeedTable45) {
  // Seed 000 table 4.3: hand measurements and the 99th and 50th percentile heights of the four flights (cm).
  const std::vector<double> hand = {0.4800, 0.6817, 0.7411, 0.6904};
  const std::vector<double> p50 = {0.0397, 0.1068, 0.1218, 0.0960}, p99 = {0.1562, 0.3643, 0.4165, 0.3617};
  std::vector<DateHeights> perDate(4);
  for (size_t d = 0; d < 4; ++d) perDate[d] = {{1}, {{p50[d], p99[d]}}, {}};
  const GrowthTable t = assembleGrowth({"turf"}, {"p50", "p99"}, {"w1", "w2", "w3", "w4"},
                                       {"2024-05-15", "2024-05-29", "2024-06-05", "2024-06-12"}, perDate);
  const std::vector<HandComparison> c = compareWithHand(t, 0, hand);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[1].statistic, "p99");
  // Table 4.5, 99th percentile: 3.10, 12.99, -7.65 %, mean |.| 7.91 % (the seed worked from unrounded heights).
  EXPECT_NEAR(c[1].percentDifference[0], 3.10, 0.1);
  EXPECT_NEAR(c[1].percentDifference[1], 12.99, 0.15);
  EXPECT_NEAR(c[1].percentDifference[2], -7.65, 0.15);
  EXPECT_NEAR(c[1].meanAbsPercentDifference, 7.91, 0.1);
  EXPECT_NEAR(c[0].percentDifference[0], 100.04, 0.2);  // the rounded p50 heights give 6.71 cm, the table 6.72
  EXPECT_NEAR(c[1].handGrowthM[0], 0.2017, 1e-9);
  EXPECT_THROW(compareWithHand(t, 0, {0.48, 0.68}), Error);
  const std::string csv = handComparisonCsv(t, c);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "region_id,statistic,row,from_date,to_date,hand_growth,growth,percent_difference");
  EXPECT_NE(csv.find("turf,p99,interval,2024-05-15,2024-05-29,0.2017,0.2081,3.12\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("turf,p99,mean_abs,2024-05-15,2024-06-12,,,"), std::string::npos) << csv;
}
