// End-to-end: cropcloud-cli growth on the synthetic pasture at weeks 1-4 (seed 000's method, truth from the
// generator's truth CSV), on a plot grid written by `plots`, and bad input giving exit codes and clear messages.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/test_util.h"
#include "cropcloud/io.h"
#include "cropcloud/synth.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) rows.push_back(split(line));
  return rows;
}

// Weeks 1-4 of the pasture through `synth`, and the sward polygon (from week 1's truth corners) as GeoJSON.
struct Pasture {
  std::string dir, maps, region;
  std::vector<double> truthP99;
};

const Pasture& pasture() {
  static const Pasture p = [] {
    Pasture out;
    // One folder per process: ctest runs the tests sharing this fixture at the same time, in separate processes.
    out.dir = cc::test::scratchDir("cli_growth_pasture_" + std::to_string(getpid()));
    std::string ignored;
    for (int w = 1; w <= 4; ++w) {
      const std::string m = out.dir + "/week" + std::to_string(w) + ".las";
      const std::string t = out.dir + "/truth" + std::to_string(w) + ".csv";
      EXPECT_EQ(runCli(out.dir, "synth pasture --week " + std::to_string(w) + " --out " + m + " --truth " + t, ignored),
                0);
      const auto rows = csvRows(slurpFile(t));
      out.truthP99.push_back(std::stod(rows.at(1).at(2)));
      out.maps += " " + m;
      if (w == 1) {
        const auto& r = rows.at(1);
        std::ostringstream g;
        g.precision(12);
        g << R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{"id":"sward"},)"
          << R"("geometry":{"type":"Polygon","coordinates":[[)";
        for (int k = 0; k < 5; ++k)
          g << (k ? "," : "") << "[" << r.at(3 + 2 * (k % 4)) << "," << r.at(4 + 2 * (k % 4)) << "]";
        g << "]]}}]}";
        out.region = out.dir + "/sward.geojson";
        std::ofstream(out.region) << g.str();
      }
    }
    return out;
  }();
  return p;
}

const char* kDates = "2024-05-15,2024-05-22,2024-05-29,2024-06-05";

}  // namespace

TEST(CliGrowth, PastureP99GrowthWithinOneCentimetreOfTruth) {
  const Pasture& p = pasture();
  const std::string table = p.dir + "/growth.csv";
  std::string out;
  ASSERT_EQ(runCli(p.dir, "growth --region " + p.region + p.maps + " --dates " + kDates + " --table " + table, out), 0)
      << slurpFile(p.dir + "/err.txt");
  const auto rows = csvRows(slurpFile(table));
  ASSERT_EQ(rows.size(), 1u + 4 * 9);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"region_id", "map", "date", "statistic", "height", "growth"}));
  std::vector<std::string> stats;
  for (size_t i = 1; i <= 9; ++i) stats.push_back(rows[i][3]);
  EXPECT_EQ(stats, (std::vector<std::string>{"max", "mean", "p50", "p75", "p90", "p95", "p97_5", "p99", "p99_5"}));
  std::vector<double> p99Growth;
  for (size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 6u);
    EXPECT_EQ(rows[i][0], "sward");
    const size_t week = (i - 1) / 9;
    EXPECT_NE(rows[i][1].find("week" + std::to_string(week + 1) + ".las"), std::string::npos);  // maps in order
    EXPECT_EQ(rows[i][2], split(kDates)[week]);
    EXPECT_EQ(rows[i][5].empty(), week == 0) << "growth is empty exactly on the first date";
    if (rows[i][3] == "p99" && week > 0) p99Growth.push_back(std::stod(rows[i][5]));
  }
  ASSERT_EQ(p99Growth.size(), 3u);
  for (size_t d = 0; d < 3; ++d)
    EXPECT_NEAR(p99Growth[d], p.truthP99[d + 1] - p.truthP99[d], 0.01) << "weeks " << d + 1 << "-" << d + 2;
}

TEST(CliGrowth, HandMeasurementsGiveTheSeedsPercentDifferences) {
  const Pasture& p = pasture();
  // Hand heights that grow exactly as the truth p99 does: the comparison must then be within a few percent.
  std::ostringstream hand;
  for (size_t d = 0; d < 4; ++d) hand << (d ? "," : "") << p.truthP99[d] + 0.3;
  std::string out;
  ASSERT_EQ(runCli(p.dir, "growth --region " + p.region + p.maps + " --dates " + kDates + " --table " + p.dir +
                              "/g2.csv --hand " + hand.str() + " --comparison " + p.dir + "/cmp.csv",
                   out),
            0)
      << slurpFile(p.dir + "/err.txt");
  const auto rows = csvRows(slurpFile(p.dir + "/cmp.csv"));
  EXPECT_EQ(rows[0], (std::vector<std::string>{"region_id", "statistic", "row", "from_date", "to_date",
                                               "hand_growth", "growth", "percent_difference"}));
  ASSERT_EQ(rows.size(), 1u + 9 * 4);
  bool seen = false;
  for (const auto& r : rows)
    if (r[1] == "p99" && r[2] == "mean_abs") {
      seen = true;
      EXPECT_LT(std::stod(r[7]), 8.0);  // 1 cm on weekly growths of ~13 cm
    }
  EXPECT_TRUE(seen);
  EXPECT_NE(out.find("sward: p99 growth differs from the hand measurements by"), std::string::npos) << out;
}

TEST(CliGrowth, PlotGridFromPlotsGivesPerPlotSeries) {
  const std::string dir = cc::test::scratchDir("cli_growth_grid");
  cc::WheatPlotsParams a, b;
  a.rows = b.rows = 4, a.cols = b.cols = 5;
  a.common.points = b.common.points = 60000;
  b.minHeightM = a.minHeightM + 0.2, b.maxHeightM = a.maxHeightM + 0.3;
  const cc::WheatPlotsScene sa = cc::makeWheatPlots(a), sb = cc::makeWheatPlots(b);
  cc::writeMap(sa.map, dir + "/a.las");
  cc::writeMap(sb.map, dir + "/b.las");
  double truth = 0;
  for (size_t k = 0; k < sa.plots.size(); ++k) truth += (sb.plots[k].p99PointsHeightM - sa.plots[k].p99PointsHeightM);
  truth /= double(sa.plots.size());
  std::string out;
  ASSERT_EQ(runCli(dir, "plots " + dir + "/a.las --count 20 --grid-out " + dir + "/grid.json --table " + dir + "/p.csv",
                   out),
            0)
      << slurpFile(dir + "/err.txt");
  ASSERT_EQ(runCli(dir, "growth --grid " + dir + "/grid.json " + dir + "/a.las " + dir +
                            "/b.las --dates 2024-05-01,2024-06-01 --table " + dir + "/g.csv",
                   out),
            0)
      << slurpFile(dir + "/err.txt");
  const auto rows = csvRows(slurpFile(dir + "/g.csv"));
  ASSERT_EQ(rows.size(), 1u + 20 * 2 * 9);
  std::map<std::string, int> perPlot;
  double sum = 0;
  size_t n = 0;
  for (size_t i = 1; i < rows.size(); ++i) {
    ++perPlot[rows[i][0]];
    if (rows[i][3] == "p99" && !rows[i][5].empty()) sum += std::stod(rows[i][5]), ++n;
  }
  EXPECT_EQ(perPlot.size(), 20u);
  for (const auto& [id, count] : perPlot) EXPECT_EQ(count, 18) << id;
  ASSERT_EQ(n, 20u);
  EXPECT_NEAR(sum / n, truth, 0.01) << "mean per-plot p99 growth against the generator's";
}

TEST(CliGrowth, BadInputGivesExitCodesAndClearMessages) {
  const Pasture& p = pasture();
  const std::string table = p.dir + "/bad.csv";
  const std::string week1 = p.dir + "/week1.las", week2 = p.dir + "/week2.las";
  std::string out;
  struct Case {
    std::string args, message;
    int code;
  };
  const std::string far = p.dir + "/far.geojson";
  std::ofstream(far) << R"({"type":"Polygon","coordinates":[[[0,0],[5,0],[5,5],[0,5],[0,0]]]})";
  // A region with no point: week 1 with the sward (1.5 m in from the band's outer edge, 9.144 m wide) cut out.
  cc::Map cut = cc::readMap(week1);
  cc::Indices keep;
  const cc::Bounds b = cc::originalBounds(cut);
  for (uint32_t i = 0; i < cut.size(); ++i) {
    const Eigen::Vector3d q = cut.toOriginal(cut.points[i]) - b.min;
    const bool inSward = q.x() > 1.4 && q.x() < 10.75 && q.y() > 1.4 && q.y() < 10.75;
    if (!inSward) keep.push_back(i);
  }
  cc::writeMap(cut.subset(keep), p.dir + "/cut.las");
  const std::string pcd = p.dir + "/week1.pcd";
  cc::writeMap(cut, pcd);
  const std::vector<Case> cases = {
      {"--region " + p.region + " " + week1 + " --dates 2024-05-15", "at least two maps", 1},
      {"--region " + p.region + " " + week1 + " " + week2 + " --dates 2024-05-15", "1 dates for 2 maps", 1},
      {"--region " + p.region + " " + week1 + " " + week2 + " --dates 2024-05-15,2024-05-22,2024-05-29",
       "3 dates for 2 maps", 1},
      {"--region " + p.region + " " + week1 + " " + week2 + " --dates 2024-05-15,22/05/2024", "is not a date", 1},
      {"--region " + p.region + " " + week1 + " " + week2 + " --dates 2024-05-22,2024-05-15", "dated before", 1},
      {"--region " + far + " " + week1 + " " + week2 + " --dates 2024-05-15,2024-05-22", "lies outside the map", 2},
      {"--region " + p.region + " " + p.dir + "/cut.las " + week2 + " --dates 2024-05-15,2024-05-22",
       "holds no point of this map", 2},
      {"--region " + p.region + " " + pcd + " " + week2, "carries no date", 2},
      {week1 + " " + week2 + " --dates 2024-05-15,2024-05-22", "--region", 1},
      {"--region " + p.region + " " + week1 + " " + week2 + " --dates 2024-05-15,2024-05-22 --perimeter-width -1",
       "band width", 1},
  };
  for (const Case& c : cases) {
    std::remove(table.c_str());
    EXPECT_EQ(runCli(p.dir, "growth " + c.args + " --table " + table, out), c.code) << c.args;
    const std::string err = slurpFile(p.dir + "/err.txt");
    EXPECT_NE(err.find(c.message), std::string::npos) << c.args << "\n" << err;
    EXPECT_TRUE(slurpFile(table).empty()) << "no table is written on failure: " << c.args;
  }
}

TEST(CliGrowth, RunWritesTheGrowthTableOfADatedProject) {
  const Pasture& p = pasture();
  const std::string direct = p.dir + "/direct.csv";
  std::string out;
  ASSERT_EQ(runCli(p.dir, "growth --region " + p.region + p.maps + " --dates " + kDates + " --table " + direct, out), 0);
  // The project names the maps relative to its own folder, as the desktop app may save them.
  std::ostringstream proj;
  proj << R"({"schema_version": 1, "maps": ["week1.las", "week2.las", "week3.las", "week4.las"], "map_dates": [)";
  for (size_t d = 0; d < 4; ++d) proj << (d ? "," : "") << '"' << split(kDates)[d] << '"';
  proj << R"(], "growth_region": )";
  const std::string geo = slurpFile(p.region);
  const size_t ring = geo.find("[[[") + 1;
  proj << geo.substr(ring, geo.find("]]]") + 2 - ring) << "}";
  const std::string project = p.dir + "/pasture.cropcloud";
  std::ofstream(project) << proj.str();
  ASSERT_EQ(runCli(p.dir, "run " + project + " --out " + p.dir + "/run", out), 0) << slurpFile(p.dir + "/err.txt");
  EXPECT_NE(out.find("wrote 36 growth to"), std::string::npos) << out;
  const auto a = csvRows(slurpFile(direct)), b = csvRows(slurpFile(p.dir + "/run/growth.csv"));
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 1; i < a.size(); ++i) {
    EXPECT_EQ(b[i][0], "region");
    EXPECT_EQ(b[i][1], "week" + std::to_string((i - 1) / 9 + 1) + ".las");
    EXPECT_EQ(std::vector<std::string>(a[i].begin() + 2, a[i].end()), std::vector<std::string>(b[i].begin() + 2, b[i].end()))
        << "row " << i;
  }
}
