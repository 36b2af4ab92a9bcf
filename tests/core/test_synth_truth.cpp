// Truth CSV files of the synthetic scenes: header, one row per object, original-frame values to 0.1 mm.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/synth.h"

using namespace cc;

namespace {
std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}
}  // namespace

TEST(SynthTruth, WheatPlotsCsvHoldsEveryPlotInTheOriginalFrame) {
  WheatPlotsParams p;
  p.common.points = 20'000;
  p.rows = 3;
  p.cols = 4;
  const WheatPlotsScene s = makeWheatPlots(p);
  const std::string path = test::scratchDir("synth_truth") + "/wheat.csv";
  writeSynthTruthCsv(s, path);
  const auto rows = readCsv(path);
  ASSERT_EQ(rows.size(), 13u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"plot_id", "row", "col", "center_x", "center_y", "height", "p99_height",
                                               "x1", "y1", "x2", "y2", "x3", "y3", "x4", "y4",
                                               "p99_points_height"}));
  EXPECT_EQ(rows[1][0], "R01C01");
  EXPECT_EQ(rows[12][0], "R03C04");
  EXPECT_EQ(rows[12][1], "3");
  EXPECT_EQ(rows[12][2], "4");
  EXPECT_NEAR(std::stod(rows[5][3]), s.plots[4].centre.x(), 1e-4);
  EXPECT_NEAR(std::stod(rows[5][4]), s.plots[4].centre.y(), 1e-4);
  EXPECT_NEAR(std::stod(rows[5][6]), s.plots[4].p99HeightM, 1e-4);
  EXPECT_NEAR(std::stod(rows[5][13]), s.plots[4].corners[3].x(), 1e-4);
  EXPECT_NEAR(std::stod(rows[5][15]), s.plots[4].p99PointsHeightM, 1e-4);
}

TEST(SynthTruth, EverySceneWritesItsColumns) {
  const std::string dir = test::scratchDir("synth_truth_all");
  OrchardParams o;
  o.common.points = 5'000;
  writeSynthTruthCsv(makeOrchard(o), dir + "/orchard.csv");
  LettucePotsParams l;
  l.common.points = 5'000;
  writeSynthTruthCsv(makeLettucePots(l), dir + "/lettuce.csv");
  PastureParams pa;
  pa.common.points = 5'000;
  pa.week = 3;
  writeSynthTruthCsv(makePasture(pa), dir + "/pasture.csv");
  CabbageStripParams c;
  c.common.points = 5'000;
  const CabbageStripScene cs = makeCabbageStrip(c);
  writeSynthTruthCsv(cs, dir + "/cabbage.csv");
  MaizeRowsParams m;
  m.common.points = 5'000;
  writeSynthTruthCsv(makeMaizeRows(m), dir + "/maize.csv");

  auto rows = readCsv(dir + "/orchard.csv");
  EXPECT_EQ(rows[0], (std::vector<std::string>{"furrow", "tree", "x", "y", "height", "crown_diameter"}));
  EXPECT_EQ(rows.size(), 13u);
  rows = readCsv(dir + "/lettuce.csv");
  EXPECT_EQ(rows[0], (std::vector<std::string>{"plant_id", "x", "y", "height", "crown_width"}));
  EXPECT_EQ(rows.size(), 19u);
  rows = readCsv(dir + "/pasture.csv");
  EXPECT_EQ(rows[0], (std::vector<std::string>{"week", "mean_height", "p99_height", "x1", "y1", "x2", "y2", "x3", "y3",
                                               "x4", "y4"}));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][0], "3");
  rows = readCsv(dir + "/cabbage.csv");
  EXPECT_EQ(rows[0], (std::vector<std::string>{"plant_id", "row", "x", "y"}));
  EXPECT_EQ(rows.size(), cs.plants.size() + 1);
  rows = readCsv(dir + "/maize.csv");
  EXPECT_EQ(rows[0], (std::vector<std::string>{"plant_id", "row", "x", "y", "z", "height"}));
  EXPECT_EQ(rows.size(), 83u);
  // Written through a temporary beside the target: nothing else is left in the folder.
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 5u);
}

TEST(SynthTruth, UnwritableTargetIsAnError) {
  OrchardParams o;
  o.common.points = 2'000;
  EXPECT_THROW(writeSynthTruthCsv(makeOrchard(o), "/nonexistent-folder/x/truth.csv"), Error);
}

TEST(SynthTruth, SceneNamesAreTheSixScenes) {
  EXPECT_EQ(synthSceneNames(), (std::vector<std::string>{"wheat-plots", "orchard", "lettuce-pots", "pasture",
                                                         "cabbage-strip", "maize-rows"}));
}
