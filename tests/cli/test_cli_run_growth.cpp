// End-to-end: `cropcloud-cli run` on a project whose dated pasture maps carry hand-measured mean heights (seed 000
// table 4.3's first row) writes growth_comparison.csv: the same bytes as `growth --hand --comparison` on the same
// maps, hand growth as typed, LiDAR growth within 1 cm of the generator's p99 truth and the percent difference of
// seed 000 consistent with both. A map without a hand height gives no comparison. A flight displaced by a known
// motion, saved with its alignment, gives the growth of the undisplaced flight.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/register_util.h"
#include "core/test_util.h"
#include "cropcloud/io.h"
#include "cropcloud/project.h"
#include "cropcloud/synth.h"

namespace {

using cc::test::readCsvFile;
using cc::test::runCli;
using cc::test::slurpFile;

// Seed 000's own hand measurements of its first three flights, metres.
const std::vector<double> kHand = {0.4800, 0.6817, 0.7411};
const std::vector<std::string> kDates = {"2024-05-15", "2024-05-22", "2024-05-29"};

struct Weeks {
  std::string dir;
  std::vector<cc::PastureScene> scenes;
  cc::Project project;
};

Weeks weeks(const std::string& name) {
  Weeks w;
  w.dir = cc::test::scratchDir(name);
  for (int k = 1; k <= 3; ++k) {
    cc::PastureParams p;
    p.week = k;
    p.common.points = 120000;
    w.scenes.push_back(cc::makePasture(p));
    const std::string file = "week" + std::to_string(k) + ".las";
    cc::writeMap(w.scenes.back().map, w.dir + "/" + file);
    w.project.mapPaths.push_back(file);  // relative to the project file
  }
  w.project.mapDates = kDates;
  w.project.growthRegion.assign(w.scenes[0].region.begin(), w.scenes[0].region.end());
  return w;
}

// Seed 000's percent difference, written out here rather than taken from the core.
double pd(double e, double h) { return 100.0 * std::abs(e - h) / ((e + h) / 2); }

}  // namespace

TEST(CliRunGrowth, HandComparisonEqualsGrowthCommandAndTruth) {
  Weeks w = weeks("cli_run_growth_hand");
  w.project.mapHandHeightsM = kHand;
  cc::saveProject(w.project, w.dir + "/pasture.cropcloud");
  std::string out;
  ASSERT_EQ(runCli(w.dir, "run " + w.dir + "/pasture.cropcloud --out " + w.dir + "/tables --json", out), 0)
      << slurpFile(w.dir + "/err.txt");
  const auto j = nlohmann::json::parse(out);
  bool listed = false;
  for (const auto& e : j["written"])
    if (e["table"] == "growth comparison") {
      listed = true;
      EXPECT_EQ(e["rows"], 9u * 3u);
    }
  EXPECT_TRUE(listed) << out;
  const std::string runCsv = slurpFile(w.dir + "/tables/growth_comparison.csv");
  ASSERT_FALSE(runCsv.empty());

  // The same maps through `growth --hand`: the region named as run names the project's region.
  std::ostringstream g;
  g.precision(17);
  g << R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{"id":"region"},)"
    << R"("geometry":{"type":"Polygon","coordinates":[[)";
  for (int k = 0; k < 5; ++k) g << (k ? "," : "") << "[" << w.project.growthRegion[k % 4].x() << ","
                                << w.project.growthRegion[k % 4].y() << "]";
  g << "]]}}]}";
  std::ofstream(w.dir + "/region.geojson") << g.str();
  ASSERT_EQ(runCli(w.dir, "growth --region " + w.dir + "/region.geojson " + w.dir + "/week1.las " + w.dir +
                              "/week2.las " + w.dir + "/week3.las --dates 2024-05-15,2024-05-22,2024-05-29 --table " +
                              w.dir + "/g.csv --hand 0.48,0.6817,0.7411 --comparison " + w.dir + "/cmp.csv",
                   out),
            0)
      << slurpFile(w.dir + "/err.txt");
  EXPECT_EQ(runCsv, slurpFile(w.dir + "/cmp.csv"));

  const auto rows = readCsvFile(w.dir + "/tables/growth_comparison.csv");
  ASSERT_EQ(rows.size(), 1u + 9 * 3);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"region_id", "statistic", "row", "from_date", "to_date",
                                               "hand_growth", "growth", "percent_difference"}));
  std::vector<std::vector<std::string>> p99;
  for (const auto& r : rows)
    if (r.at(1) == "p99") p99.push_back(r);
  ASSERT_EQ(p99.size(), 3u);
  double sumAbs = 0;
  for (size_t d = 0; d < 2; ++d) {
    const auto& r = p99[d];
    EXPECT_EQ(r[0], "region");
    EXPECT_EQ(r[2], "interval");
    EXPECT_EQ(r[3], kDates[d]);
    EXPECT_EQ(r[4], kDates[d + 1]);
    char hand[32];
    std::snprintf(hand, sizeof hand, "%.4f", kHand[d + 1] - kHand[d]);
    EXPECT_EQ(r[5], hand);
    const double truth = w.scenes[d + 1].p99HeightM - w.scenes[d].p99HeightM;
    const double growth = std::stod(r[6]);
    EXPECT_NEAR(growth, truth, 0.01) << "weeks " << d + 1 << "-" << d + 2;
    // Against the truth: the difference of a growth anywhere within 1 cm of the truth's.
    const double h = kHand[d + 1] - kHand[d], got = std::stod(r[7]);
    const double a = pd(truth - 0.01, h), b = pd(truth + 0.01, h);
    EXPECT_GE(got, std::min(a, b) - 0.01);
    EXPECT_LE(got, std::max(a, b) + 0.01);
    // Against the printed columns (4 decimals each way: 0.1 mm of rounding).
    EXPECT_NEAR(got, pd(growth, h), 0.05);
    sumAbs += std::abs(got);
  }
  EXPECT_EQ(p99[2][2], "mean_abs");
  EXPECT_EQ(p99[2][3], kDates[0]);
  EXPECT_EQ(p99[2][4], kDates[2]);
  EXPECT_EQ(p99[2][5], "");
  EXPECT_NEAR(std::stod(p99[2][7]), sumAbs / 2, 0.011);
}

TEST(CliRunGrowth, AMapWithoutHandHeightGivesNoComparison) {
  Weeks w = weeks("cli_run_growth_gap");
  w.project.mapHandHeightsM = {0.48, std::numeric_limits<double>::quiet_NaN(), 0.7411};
  cc::saveProject(w.project, w.dir + "/pasture.cropcloud");
  std::string out;
  ASSERT_EQ(runCli(w.dir, "run " + w.dir + "/pasture.cropcloud --out " + w.dir + "/tables", out), 0)
      << slurpFile(w.dir + "/err.txt");
  EXPECT_FALSE(slurpFile(w.dir + "/tables/growth.csv").empty());
  EXPECT_TRUE(slurpFile(w.dir + "/tables/growth_comparison.csv").empty());
  EXPECT_EQ(out.find("comparison"), std::string::npos) << out;
}

TEST(CliRunGrowth, StoredAlignmentMovesTheFlightBack) {
  Weeks w = weeks("cli_run_growth_aligned");
  cc::saveProject(w.project, w.dir + "/straight.cropcloud");
  const cc::Bounds box = cc::originalBounds(w.scenes[1].map);
  const Eigen::Matrix4d motion =
      cc::test::motionAbout(0.5 * (box.min + box.max), cc::test::handRotation(0.0, 0.3, -3.0), {1.8, 0.7, -0.25});
  cc::writeMap(cc::test::movedMap(cc::test::originalPoints(w.scenes[1].map), motion), w.dir + "/week2_moved.las");
  w.project.mapPaths[1] = "week2_moved.las";
  w.project.mapTransforms = {Eigen::Matrix4d::Identity(), motion.inverse(), Eigen::Matrix4d::Identity()};
  cc::saveProject(w.project, w.dir + "/aligned.cropcloud");
  std::string out;
  for (const char* name : {"straight", "aligned"})
    ASSERT_EQ(runCli(w.dir, "run " + w.dir + "/" + name + ".cropcloud --out " + w.dir + "/" + name, out), 0)
        << slurpFile(w.dir + "/err.txt");
  const auto a = readCsvFile(w.dir + "/straight/growth.csv"), b = readCsvFile(w.dir + "/aligned/growth.csv");
  ASSERT_EQ(a.size(), 1u + 3 * 9);
  ASSERT_EQ(b.size(), a.size());
  for (size_t i = 1; i < a.size(); ++i) {
    EXPECT_EQ(b[i][3], a[i][3]);
    EXPECT_NEAR(std::stod(b[i][4]), std::stod(a[i][4]), 2e-4) << b[i][1] << " " << b[i][3];
    if (b[i][3] == "p99" && i > 9) {
      const size_t d = (i - 1) / 9;
      EXPECT_NEAR(std::stod(b[i][5]), w.scenes[d].p99HeightM - w.scenes[d - 1].p99HeightM, 0.01);
    }
  }
}
