// End-to-end: cropcloud-cli plots on a generated wheat-plots map: exit codes, the summary JSON, the grid file and
// the table (20 plots, one row each, the brief's columns first), and bad parameters as usage errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/test_util.h"
#include "cropcloud/io.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/synth.h"
#include "test_paths.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;

std::string writeScene(const std::string& dir) {
  cc::WheatPlotsParams p;
  p.rows = 4, p.cols = 5, p.angleDeg = 7;
  p.common.points = 40000;
  const std::string path = dir + "/field.las";
  cc::writeMap(cc::makeWheatPlots(p).map, path);
  return path;
}

TEST(CliPlots, DetectsTwentyPlotsAndWritesEveryOutput) {
  const std::string dir = cc::test::scratchDir("cli_plots_detect");
  const std::string map = writeScene(dir);
  std::string out;
  ASSERT_EQ(runCli(dir, "plots " + map + " --count 20 --grid-out " + dir + "/grid.json --table " + dir +
                            "/plots.csv --long " + dir + "/long.csv --geojson " + dir + "/plots.geojson --corners " + dir +
                            "/corners.csv --json",
                   out),
            0)
      << slurpFile(dir + "/err.txt");
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["rows"], 4);
  EXPECT_EQ(j["cols"], 5);
  EXPECT_EQ(j["k"], 20);
  EXPECT_EQ(j["count_estimated"], false);
  EXPECT_NEAR(j["angle_deg"].get<double>(), 7.0, 1.0);
  EXPECT_TRUE(j["voting"].contains("angle_votes"));
  const cc::PlotGrid g = cc::readPlotGrid(dir + "/grid.json");
  EXPECT_EQ(g.rows * g.cols, 20);
  const std::string table = slurpFile(dir + "/plots.csv");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 21);
  EXPECT_EQ(table.rfind("plot_id,row,col,plot_number,center_x,center_y,n_points,n_canopy_points,ground_z,h_max,"
                        "h_mean,h_p50,h_p75,h_p90,h_p95,h_p97_5,h_p99,h_p99_5,",
                        0),
            0u);
  EXPECT_EQ(nlohmann::json::parse(slurpFile(dir + "/plots.geojson"))["features"].size(), 20u);
  const std::string corners = slurpFile(dir + "/corners.csv");
  EXPECT_EQ(corners.rfind("plot_id,row,col,plot_number,enabled,x1,y1,x2,y2,x3,y3,x4,y4\n", 0), 0u);
  EXPECT_EQ(std::count(corners.begin(), corners.end(), '\n'), 21);
  EXPECT_EQ(slurpFile(dir + "/long.csv").rfind("plot_id,trait,value,unit,method\n", 0), 0u);

  // heights --grid recomputes the same table from the grid file (here unedited: the same plots and heights).
  ASSERT_EQ(runCli(dir, "heights " + map + " --ground local --grid " + dir + "/grid.json --table " + dir + "/again.csv",
                   out),
            0)
      << slurpFile(dir + "/err.txt");
  const std::string again = slurpFile(dir + "/again.csv");
  EXPECT_EQ(again.substr(0, again.find('\n')), table.substr(0, table.find('\n')));
  auto firstFields = [](const std::string& csv, int n) {  // the row of R01C01 up to h_p99_5
    std::string line = csv.substr(csv.find("\nR01C01") + 1);
    size_t pos = 0;
    for (int i = 0; i < n; ++i) pos = line.find(',', pos) + 1;
    return line.substr(0, pos);
  };
  EXPECT_EQ(firstFields(again, 18), firstFields(table, 18));
}

// Issue 3's wheat bar through the real binary on the two layouts where a plot plane through the box's own points
// once missed it (the low stems under the canopy lifted the ground): p99 mean abs % diff under 3 % against the
// truth of what the p99 of the map's points estimates (p99_points_height).
TEST(CliPlots, P99WithinThreePercentOnOneRowAndBetweenWideGaps) {
  const std::string dir = cc::test::scratchDir("cli_plots_bar");
  struct Layout {
    std::string options;
    int count;
  };
  for (const Layout& l : {Layout{"--rows 1 --cols 3 --plot-length 3 --plot-width 1 --points 40000", 3},
                          Layout{"--rows 4 --cols 6 --plot-width 1 --row-gap 2 --angle 10 --points 60000", 24}}) {
    const std::string& layout = l.options;
    const int count = l.count;
    SCOPED_TRACE(layout);
    std::string out;
    ASSERT_EQ(runCli(dir, "synth wheat-plots " + layout + " --out " + dir + "/field.las --truth " + dir + "/truth.csv",
                     out),
              0)
        << slurpFile(dir + "/err.txt");
    ASSERT_EQ(runCli(dir, "plots " + dir + "/field.las --count " + std::to_string(count) + " --grid-out " + dir +
                              "/grid.json --table " + dir + "/plots.csv",
                     out),
              0)
        << slurpFile(dir + "/err.txt");
    // Both trials lie within (-90, 90] degrees, so the grid counts rows and columns from the truth's corner and
    // plot_id joins the same plots; a mix-up would pair unrelated heights and miss the bar by far.
    ASSERT_EQ(runCli(dir, "evaluate --truth " + dir + "/truth.csv --estimate " + dir +
                              "/plots.csv --key plot_id --truth-column p99_points_height --estimate-column h_p99 --json",
                     out),
              0)
        << slurpFile(dir + "/err.txt");
    const auto j = nlohmann::json::parse(out);
    EXPECT_EQ(j["n"].get<int>(), count);
    EXPECT_LT(j["mean_abs_percent_diff"].get<double>(), 3.0);
    // --ground-ring 0: the plane through the box's own points at ground level, which the low stems lift.
    ASSERT_EQ(runCli(dir, "plots " + dir + "/field.las --count " + std::to_string(count) + " --ground-ring 0 " +
                              "--grid-out " + dir + "/grid0.json --table " + dir + "/plots0.csv",
                     out),
              0)
        << slurpFile(dir + "/err.txt");
    ASSERT_EQ(runCli(dir, "evaluate --truth " + dir + "/truth.csv --estimate " + dir +
                              "/plots0.csv --key plot_id --truth-column p99_points_height --estimate-column h_p99 --json",
                     out),
              0);
    const auto j0 = nlohmann::json::parse(out);
    EXPECT_LT(j0["bias"].get<double>(), -0.015) << "the box's own low points stand above the soil";
    EXPECT_GT(j0["mean_abs_percent_diff"].get<double>(), 3.0);
  }
  std::string out;
  EXPECT_EQ(runCli(dir, "plots " + dir + "/field.las --ground-ring -1 --grid-out " + dir + "/g.json --table " + dir +
                            "/t.csv",
                   out),
            1);
}

TEST(CliPlots, TooSmallGridIsAUsageError) {
  const std::string dir = cc::test::scratchDir("cli_plots_usage");
  const std::string map = writeScene(dir);
  std::string out;
  EXPECT_EQ(runCli(dir, "plots " + map + " --count 20 --rows 3 --cols 4 --grid-out " + dir + "/g.json --table " +
                            dir + "/t.csv",
                   out),
            1);
  EXPECT_NE(slurpFile(dir + "/err.txt").find("cannot hold"), std::string::npos);
  EXPECT_EQ(runCli(dir, "plots " + map + " --rows 3 --grid-out " + dir + "/g.json --table " + dir + "/t.csv", out), 1);
}

}  // namespace
