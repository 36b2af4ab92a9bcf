// End-to-end through the real binary (issue 14): a heterogeneous trial (plot heights 0.4-1.2 m, the trial where
// the shortest 20 of 120 plots went missing) keeps every plot, with and without --count, boxes on the true plots
// (IoU >= 0.8 against the truth file's corners) and the p99 bar; --count 1 on one plot writes one plot; the grid's
// plots written as polygons (plots --geojson) measure with heights --regions as with heights --grid, value for
// value; a grid laid off the map, or rows and columns the canopy cannot fill, are refused; a sward measured with
// --all-points.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/plots_test_util.h"
#include "core/test_util.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/plots.h"

namespace {

using cc::test::readCsvFile;
using cc::test::runCli;
using cc::test::slurpFile;

using Table = std::vector<std::vector<std::string>>;

size_t column(const Table& t, const std::string& name) {
  for (size_t c = 0; c < t.front().size(); ++c)
    if (t.front()[c] == name) return c;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

std::array<Eigen::Vector2d, 4> corners(const std::vector<std::string>& row, size_t x1) {
  std::array<Eigen::Vector2d, 4> q;
  for (int k = 0; k < 4; ++k) q[size_t(k)] = {std::stod(row[x1 + 2 * k]), std::stod(row[x1 + 2 * k + 1])};
  return q;
}

// Worst over true plots of the best IoU with a box of corners.csv; mean abs % diff of h_p99 against the truth.
void expectTruth(const std::string& dir, const std::string& plotsCsv, size_t plots) {
  const Table truth = readCsvFile(dir + "/truth.csv"), boxes = readCsvFile(dir + "/corners.csv");
  const Table table = readCsvFile(dir + "/" + plotsCsv);
  ASSERT_EQ(table.size(), plots + 1) << "one row per plot";
  ASSERT_EQ(boxes.size(), plots + 1);
  const size_t tx1 = column(truth, "x1"), bx1 = column(boxes, "x1"), tid = column(truth, "plot_id");
  const size_t tp99 = column(truth, "p99_points_height"), ep99 = column(table, "h_p99");
  std::map<std::string, double> estimate;
  for (size_t r = 1; r < table.size(); ++r) estimate[table[r][0]] = table[r][ep99].empty() ? NAN : std::stod(table[r][ep99]);
  double worst = 1, mapd = 0;
  for (size_t r = 1; r < truth.size(); ++r) {
    double best = 0;
    std::string id;
    for (size_t b = 1; b < boxes.size(); ++b) {
      const double iou = cc::test::quadIoU(corners(truth[r], tx1), corners(boxes[b], bx1));
      if (iou > best) best = iou, id = boxes[b][0];
    }
    worst = std::min(worst, best);
    const double t = std::stod(truth[r][tp99]);
    const double e = estimate.count(id) && std::isfinite(estimate[id]) ? std::abs(estimate[id] - t) / t : 1.0;
    mapd += 100 * e / double(truth.size() - 1);
    EXPECT_EQ(id, truth[r][tid]) << "the grid counts rows and columns from the truth's corner";
  }
  EXPECT_GE(worst, 0.8);
  EXPECT_LT(mapd, 3.0);
}

TEST(CliPlotsHetero, EveryPlotOfA120PlotTrialWithPlotsOf040To120Metres) {
  const std::string dir = cc::test::scratchDir("cli_plots_hetero");
  std::string out;
  ASSERT_EQ(runCli(dir, "synth wheat-plots --rows 10 --cols 12 --angle 6 --min-height 0.4 --max-height 1.2 "
                        "--points 100000 --seed 21 --out " + dir + "/field.las --truth " + dir + "/truth.csv",
                   out),
            0)
      << slurpFile(dir + "/err.txt");
  for (const std::string& count : {" --count 120", ""}) {
    SCOPED_TRACE(count);
    ASSERT_EQ(runCli(dir, "plots " + dir + "/field.las" + count + " --grid-out " + dir + "/grid.json --corners " + dir +
                              "/corners.csv --table " + dir + "/plots.csv",
                     out),
              0)
        << slurpFile(dir + "/err.txt");
    EXPECT_NE(out.find("120 plots in a 10 x 12 grid"), std::string::npos) << out;
    expectTruth(dir, "plots.csv", 120);
  }
}

TEST(CliPlotsHetero, CountOneOnASinglePlotWritesOnePlot) {
  const std::string dir = cc::test::scratchDir("cli_plots_one");
  std::string out;
  ASSERT_EQ(runCli(dir, "synth wheat-plots --rows 1 --cols 1 --angle -35 --min-height 0.3 --max-height 1.3 "
                        "--points 5000 --seed 8 --out " + dir + "/field.las --truth " + dir + "/truth.csv",
                   out),
            0);
  for (const std::string& count : {" --count 1", ""}) {
    SCOPED_TRACE(count);
    ASSERT_EQ(runCli(dir, "plots " + dir + "/field.las" + count + " --grid-out " + dir + "/grid.json --corners " + dir +
                              "/corners.csv --table " + dir + "/plots.csv",
                     out),
              0)
        << slurpFile(dir + "/err.txt");
    expectTruth(dir, "plots.csv", 1);
  }
}

TEST(CliPlotsHetero, PolygonsFromTheGridMeasureAsTheGrid) {
  const std::string dir = cc::test::scratchDir("cli_plots_polygons");
  std::string out;
  ASSERT_EQ(runCli(dir, "synth wheat-plots --rows 5 --cols 6 --angle -20 --min-height 0.3 --max-height 1.3 "
                        "--points 40000 --seed 33 --out " + dir + "/field.las --truth " + dir + "/truth.csv",
                   out),
            0);
  ASSERT_EQ(runCli(dir, "plots " + dir + "/field.las --count 30 --grid-out " + dir + "/grid.json --corners " + dir +
                            "/corners.csv --geojson " + dir + "/plots.geojson --table " + dir + "/plots.csv",
                   out),
            0)
      << slurpFile(dir + "/err.txt");
  for (const std::string& ring : {"", " --ground-ring 0"}) {
    SCOPED_TRACE(ring);
    const std::string common = "heights " + dir + "/field.las --ground local" + ring;
    ASSERT_EQ(runCli(dir, common + " --grid " + dir + "/grid.json --table " + dir + "/grid.csv", out), 0)
        << slurpFile(dir + "/err.txt");
    ASSERT_EQ(runCli(dir, common + " --regions " + dir + "/plots.geojson --table " + dir + "/regions.csv", out), 0)
        << slurpFile(dir + "/err.txt");
    const Table grid = readCsvFile(dir + "/grid.csv"), regions = readCsvFile(dir + "/regions.csv");
    ASSERT_EQ(regions.size(), 31u);
    ASSERT_EQ(grid.size(), 31u);
    std::map<std::string, const std::vector<std::string>*> byId;
    for (size_t r = 1; r < grid.size(); ++r) byId[grid[r][0]] = &grid[r];
    for (const std::string& col : {"n_points", "ground_z", "h_max", "h_mean", "h_p50", "h_p95", "h_p99"}) {
      const size_t g = column(grid, col), p = column(regions, col);
      for (size_t r = 1; r < regions.size(); ++r) {
        ASSERT_TRUE(byId.count(regions[r][0])) << regions[r][0];
        // ground_z: the grid table writes mm, heights --regions 0.1 mm.
        if (col == "ground_z")
          EXPECT_NEAR(std::stod(regions[r][p]), std::stod((*byId[regions[r][0]])[g]), 0.00051) << regions[r][0];
        else
          EXPECT_EQ(regions[r][p], (*byId[regions[r][0]])[g]) << col << " of " << regions[r][0];
      }
    }
    if (ring.empty()) expectTruth(dir, "regions.csv", 30);
  }
  // --per-region still fits the ground inside each polygon.
  ASSERT_EQ(runCli(dir, "heights " + dir + "/field.las --ground ransac-plane --per-region --regions " + dir +
                            "/plots.geojson --table " + dir + "/per.csv",
                   out),
            0)
      << slurpFile(dir + "/err.txt");
  EXPECT_EQ(readCsvFile(dir + "/per.csv").size(), 31u);
}

TEST(CliPlotsHetero, AGridOffTheMapOrLargerThanTheCanopyIsRefused) {
  const std::string dir = cc::test::scratchDir("cli_plots_off");
  std::string out;
  ASSERT_EQ(runCli(dir, "synth wheat-plots --rows 3 --cols 4 --points 15000 --seed 4 --out " + dir + "/field.las",
                   out),
            0);
  ASSERT_EQ(runCli(dir, "plots " + dir + "/field.las --count 12 --grid-out " + dir + "/grid.json --table " + dir +
                            "/plots.csv",
                   out),
            0);
  cc::PlotGrid g = cc::readPlotGrid(dir + "/grid.json");
  g.origin.x() += 10000;
  cc::writePlotGrid(g, dir + "/far.json");
  EXPECT_EQ(runCli(dir, "heights " + dir + "/field.las --grid " + dir + "/far.json --table " + dir + "/t.csv", out), 3);
  EXPECT_NE(slurpFile(dir + "/err.txt").find("lies on the map"), std::string::npos) << slurpFile(dir + "/err.txt");
  g.origin.x() -= 10000 + 2 * g.colPitchM;  // two columns off the map's west edge
  cc::writePlotGrid(g, dir + "/shifted.json");
  EXPECT_EQ(runCli(dir, "heights " + dir + "/field.las --grid " + dir + "/shifted.json --table " + dir + "/t.csv", out), 0);
  EXPECT_NE(slurpFile(dir + "/err.txt").find("lie off the map"), std::string::npos) << slurpFile(dir + "/err.txt");
  EXPECT_EQ(runCli(dir, "plots " + dir + "/field.las --rows 8 --cols 9 --grid-out " + dir + "/g.json --table " + dir +
                            "/t.csv",
                   out),
            1);
  EXPECT_NE(slurpFile(dir + "/err.txt").find("would hold no canopy"), std::string::npos) << slurpFile(dir + "/err.txt");
}

}  // namespace

namespace {

// A sward measured as a polygon over the ground around it: its low points are grass, so --all-points keeps them
// (the plot rule leaves out the 8 cm band and reads the mean of a 0.25 m sward 3 cm high).
TEST(CliHeightsRegions, ASwardOverItsMowedBandWithAllPoints) {
  const std::string dir = cc::test::scratchDir("cli_heights_sward");
  std::string out;
  ASSERT_EQ(runCli(dir, "synth pasture --seed 5 --week 6 --out " + dir + "/p.las --truth " + dir + "/truth.csv", out), 0);
  const Table truth = readCsvFile(dir + "/truth.csv");
  const size_t x1 = column(truth, "x1");
  std::string ring;
  for (int k = 0; k <= 4; ++k)
    ring += std::string(k ? "," : "") + "[" + truth[1][x1 + 2 * (k % 4)] + "," + truth[1][x1 + 2 * (k % 4) + 1] + "]";
  cc::writeTextFile(dir + "/sward.geojson", "{\"type\": \"FeatureCollection\", \"features\": [{\"type\": \"Feature\", "
                                            "\"properties\": {\"id\": \"sward\"}, \"geometry\": {\"type\": \"Polygon\", "
                                            "\"coordinates\": [[" + ring + "]]}}]}");
  const double mean = std::stod(truth[1][column(truth, "mean_height")]);
  const double p99 = std::stod(truth[1][column(truth, "p99_height")]);
  ASSERT_EQ(runCli(dir, "heights " + dir + "/p.las --regions " + dir + "/sward.geojson --ground local --all-points "
                        "--table " + dir + "/all.csv", out), 0)
      << slurpFile(dir + "/err.txt");
  const Table all = readCsvFile(dir + "/all.csv");
  EXPECT_NEAR(std::stod(all[1][column(all, "h_mean")]), mean, 0.015);
  EXPECT_NEAR(std::stod(all[1][column(all, "h_p99")]), p99, 0.03 * p99);
  ASSERT_EQ(runCli(dir, "heights " + dir + "/p.las --regions " + dir + "/sward.geojson --ground local --table " + dir +
                        "/plot.csv", out), 0);
  const Table plot = readCsvFile(dir + "/plot.csv");
  EXPECT_GT(std::stod(plot[1][column(plot, "h_mean")]), mean + 0.02) << "the plot rule drops the sward's low grass";
  EXPECT_EQ(runCli(dir, "heights " + dir + "/p.las --grid " + dir + "/none.json --all-points --table " + dir + "/x.csv",
                   out), 1);
}

}  // namespace
