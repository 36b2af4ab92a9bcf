// End-to-end: cropcloud-cli run recomputes a saved project's tables. The trees table is checked against the
// synthetic orchard's truth (issue 5's bar: canopy height RMSE < 10 cm) and against measureOrchard run in-process
// (the routine the GUI's trees panel calls); the plots table against `heights --grid` on the same grid; a corrupted
// project is one line and exit 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/test_util.h"
#include "cropcloud/geo.h"
#include "cropcloud/io.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/project.h"
#include "cropcloud/synth.h"
#include "cropcloud/trees.h"
#include "test_paths.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;
using cc::test::readCsvFile;

std::string fmt(double v, int decimals = 4) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

TEST(CliRun, TreesTableMatchesTruthAndInProcessMeasurement) {
  const std::string dir = cc::test::scratchDir("cli_run_trees");
  cc::OrchardParams op;
  op.common.points = 80000;
  const cc::OrchardScene scene = cc::makeOrchard(op);
  cc::writeMap(scene.map, dir + "/orchard.las");

  cc::Project p;
  p.mapPaths = {"orchard.las"};  // relative: resolved against the project file's folder
  p.offset = scene.map.offset;
  p.zref.mode = cc::ZRef::Mode::Level;
  p.zref.levelZ = scene.groundZ;
  p.parameters["canopy_min_height_m"] = 0.3;
  for (const cc::TreeTruth& t : scene.trees) {
    cc::TreeMark m;
    m.furrow = t.furrow;
    m.centre = t.centre;
    m.radiusM = 0.5 * t.crownDiameterM;
    p.trees.push_back(m);
  }
  cc::saveProject(p, dir + "/orchard.cropcloud");

  std::string out;
  ASSERT_EQ(runCli(dir, "run " + dir + "/orchard.cropcloud --out " + dir + "/tables --json", out), 0)
      << slurpFile(dir + "/err.txt");
  const auto j = nlohmann::json::parse(out);
  ASSERT_EQ(j["written"].size(), 3u);  // trees, furrows, annotations
  EXPECT_EQ(j["written"][0]["table"], "trees");
  EXPECT_EQ(j["written"][0]["rows"], scene.trees.size());

  const auto rows = readCsvFile(dir + "/tables/trees.csv");
  ASSERT_EQ(rows.size(), scene.trees.size() + 1);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"furrow", "tree", "x", "y", "radius", "canopy_height",
                                               "crown_diameter", "crown_diameter_points", "tree_to_tree",
                                               "annotations", "note", "flag"}));
  const auto frows = readCsvFile(dir + "/tables/furrows.csv");
  ASSERT_EQ(frows.size(), size_t(op.furrows) + 1);
  EXPECT_EQ(frows[0], (std::vector<std::string>{"furrow", "n_trees", "mean_canopy_height", "mean_crown_diameter",
                                                "mean_tree_to_tree", "furrow_to_next"}));

  // (a) Truth: the generator's heights and planting spacing.
  std::map<std::pair<int, int>, const cc::TreeTruth*> truth;
  for (const auto& t : scene.trees) truth[{t.furrow, t.tree}] = &t;
  double se = 0;
  for (size_t r = 1; r < rows.size(); ++r) {
    const cc::TreeTruth& t = *truth.at({std::stoi(rows[r][0]), std::stoi(rows[r][1])});
    EXPECT_NEAR(std::stod(rows[r][2]), t.centre.x(), 1e-3);
    EXPECT_NEAR(std::stod(rows[r][3]), t.centre.y(), 1e-3);
    const double e = std::stod(rows[r][5]) - t.heightM;
    se += e * e;
  }
  EXPECT_LT(std::sqrt(se / double(rows.size() - 1)), 0.10);
  EXPECT_NEAR(std::stod(frows[1][5]), op.furrowSpacingM, 0.3);

  // (b) The same routine in-process, on the map as read back, to the printed precision.
  const cc::Map m = cc::readMap(dir + "/orchard.las");
  const std::vector<int> numbers = cc::treeNumbers(p.trees);
  std::vector<cc::TreeInput> in;
  for (size_t k = 0; k < p.trees.size(); ++k) {
    cc::TreeInput t;
    t.furrow = p.trees[k].furrow;
    t.tree = numbers[k];
    t.centreLocal = p.trees[k].centre - m.offset.head<2>();
    t.radiusM = p.trees[k].radiusM;
    in.push_back(t);
  }
  cc::TreeParams tp;
  tp.canopyMinHeightM = 0.3;
  const cc::OrchardResult res = cc::measureOrchard(m, cc::XYGridIndex(m), in, cc::zrefPlane(p.zref, m), tp);
  ASSERT_EQ(res.trees.size(), rows.size() - 1);
  for (size_t k = 0; k < res.trees.size(); ++k) {
    const cc::TreeResult& t = res.trees[k];
    EXPECT_EQ(rows[k + 1], (std::vector<std::string>{std::to_string(t.furrow), std::to_string(t.tree),
                                                     fmt(t.centre.x(), 3), fmt(t.centre.y(), 3), fmt(t.radiusM),
                                                     fmt(t.canopyHeightM), fmt(t.crownDiameterM),
                                                     fmt(t.crownDiameterPointsM), fmt(t.treeToTreeM), "", "",
                                                     "0"}));
  }
  for (size_t k = 0; k < res.furrows.size(); ++k) {
    const cc::FurrowResult& f = res.furrows[k];
    EXPECT_EQ(frows[k + 1], (std::vector<std::string>{std::to_string(f.furrow), std::to_string(f.trees),
                                                      fmt(f.meanCanopyHeightM), fmt(f.meanCrownDiameterM),
                                                      fmt(f.meanTreeToTreeM), fmt(f.furrowToNextM)}));
  }
}

TEST(CliRun, PlotsTableEqualsHeightsGrid) {
  const std::string dir = cc::test::scratchDir("cli_run_plots");
  cc::WheatPlotsParams wp;
  wp.rows = 2, wp.cols = 3;
  wp.common.points = 20000;
  cc::writeMap(cc::makeWheatPlots(wp).map, dir + "/field.las");
  std::string out;
  // The project's field ground is auto; the subcommands are given the same.
  ASSERT_EQ(runCli(dir, "plots " + dir + "/field.las --count 6 --ground auto --grid-out " + dir +
                            "/grid.json --table " + dir + "/detected.csv",
                   out),
            0)
      << slurpFile(dir + "/err.txt");
  ASSERT_EQ(runCli(dir, "heights " + dir + "/field.las --grid " + dir + "/grid.json --ground auto --table " + dir +
                            "/heights.csv",
                   out),
            0)
      << slurpFile(dir + "/err.txt");
  cc::Project p;
  p.mapPaths = {dir + "/field.las"};
  p.plotGridJson = slurpFile(dir + "/grid.json");
  cc::saveProject(p, dir + "/field.cropcloud");
  ASSERT_EQ(runCli(dir, "run " + dir + "/field.cropcloud --out " + dir + "/tables", out), 0)
      << slurpFile(dir + "/err.txt");
  EXPECT_NE(out.find("plots.csv"), std::string::npos) << out;
  const std::string plots = slurpFile(dir + "/tables/plots.csv");
  EXPECT_EQ(size_t(std::count(plots.begin(), plots.end(), '\n')),
            cc::enabledPlots(cc::readPlotGrid(dir + "/grid.json")).size() + 1);
  // One table, one schema: the detection's table, the saved grid's and the project's are the same bytes (the grid
  // carries the detection's confidence; the annotation columns are empty).
  EXPECT_NE(plots.find(",confidence,annotations,note,flag\n"), std::string::npos) << plots.substr(0, 400);
  EXPECT_EQ(slurpFile(dir + "/heights.csv"), plots);
  EXPECT_EQ(slurpFile(dir + "/detected.csv"), plots);
}

TEST(CliRun, CorruptedProjectIsExitTwoAndOneLine) {
  const std::string dir = cc::test::scratchDir("cli_run_corrupt");
  {
    std::ofstream f(dir + "/bad.cropcloud", std::ios::binary);
    f << "{\"schema_version\": 1, \"maps\": [\"x.las\"], \"trees\": [{\"furrow\": ";
  }
  std::string out;
  EXPECT_EQ(runCli(dir, "run " + dir + "/bad.cropcloud --out " + dir + "/tables", out), 2);
  const std::string err = slurpFile(dir + "/err.txt");
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("bad.cropcloud"), std::string::npos) << err;
  EXPECT_EQ(runCli(dir, "run " + dir + "/missing.cropcloud --out " + dir + "/tables", out), 2);
}

}  // namespace
