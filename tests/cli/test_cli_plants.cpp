// End-to-end: cropcloud-cli plants on generated scenes whose plants are known: lettuce pots (seed 001: heights
// above the pot rim, crown widths) with k-means for touching neighbours, early maize rows (seed 004: stem positions
// by stem peaks), a potted plant with 1 % scattered outliers measured with the defaults (the outlier step first),
// compared with the scenes' truth through the real binary; a tolerance below the point spacing is noted; bad
// parameters exit 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "core/noisy_pot.h"
#include "core/test_util.h"
#include "cropcloud/eval.h"
#include "cropcloud/io.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;

TEST(CliPlants, LettucePotsHeightsAndCrownWidthsAgainstTheTruth) {
  const std::string d = cc::test::scratchDir("cli_plants_lettuce") + "/";
  std::string out;
  ASSERT_EQ(runCli(d, "synth lettuce-pots --seed 4 --out " + d + "pots.las --truth " + d + "truth.csv", out), 0);
  ASSERT_EQ(runCli(d, "plants " + d + "pots.las --ground local --tolerance 0.02 --min-points 50 --pot-height 0.12 "
                          "--kmeans 18 --table " + d + "plants.csv", out), 0)
      << slurpFile(d + "err.txt");
  const cc::CsvTable truth = cc::readCsvTable(d + "truth.csv"), est = cc::readCsvTable(d + "plants.csv");
  ASSERT_EQ(est.rows.size(), 18u);
  const size_t tx = truth.column("x"), ty = truth.column("y"), th = truth.column("height"),
               tw = truth.column("crown_width");
  const size_t ex = est.column("x"), ey = est.column("y"), eh = est.column("height"), ew = est.column("crown_width");
  double sh = 0, sw = 0;
  std::set<size_t> used;
  for (const auto& t : truth.rows) {
    size_t best = 0;
    double bestD = INFINITY;
    for (size_t r = 0; r < est.rows.size(); ++r) {
      const double dd = std::hypot(std::stod(est.rows[r][ex]) - std::stod(t[tx]), std::stod(est.rows[r][ey]) - std::stod(t[ty]));
      if (dd < bestD) bestD = dd, best = r;
    }
    EXPECT_LT(bestD, 0.05) << "plant at " << t[tx] << " " << t[ty];  // original-frame coordinates
    // Numbered as planted: strip by strip, along each strip.
    EXPECT_EQ(est.rows[best][est.column("plant_id")], t[truth.column("plant_id")]);
    used.insert(best);
    sh += std::pow(std::stod(est.rows[best][eh]) - std::stod(t[th]), 2);
    sw += std::pow(std::stod(est.rows[best][ew]) - std::stod(t[tw]), 2);
  }
  EXPECT_EQ(used.size(), truth.rows.size()) << "one estimate per plant";
  EXPECT_LT(std::sqrt(sh / double(truth.rows.size())), 0.015);  // issue 3: heights RMSE under 1.5 cm
  EXPECT_LT(std::sqrt(sw / double(truth.rows.size())), 0.03);   // crown width RMSE under 3 cm
}

TEST(CliPlants, MaizeStemPeaksFindThePlantsOfTheRows) {
  const std::string d = cc::test::scratchDir("cli_plants_maize") + "/";
  std::string out;
  ASSERT_EQ(runCli(d, "synth maize-rows --out " + d + "maize.las --truth " + d + "truth.csv", out), 0);
  ASSERT_EQ(runCli(d, "plants " + d + "maize.las --stem-peaks --planting-distance 0.15 --table " + d + "plants.csv",
                   out), 0)
      << slurpFile(d + "err.txt");
  ASSERT_EQ(runCli(d, "evaluate --positions --truth " + d + "truth.csv --estimate " + d +
                          "plants.csv --max-distance 0.05 --json", out), 0);
  const auto j = nlohmann::json::parse(out);
  EXPECT_GE(j["detection_rate"].get<double>(), 0.9);  // issue 3: maize detected at 90 % or more
  EXPECT_LT(j["rmse_m"].get<double>(), 0.03);         // with RMSE under 3 cm
  // Numbered along the rows as the plants were sown (seed 004): the plant ids of the truth's plants, in the
  // truth's order (row 1 along +x, then row 2), only grow.
  const cc::CsvTable truth = cc::readCsvTable(d + "truth.csv"), est = cc::readCsvTable(d + "plants.csv");
  const size_t tx = truth.column("x"), ty = truth.column("y"), ex = est.column("x"), ey = est.column("y");
  long previous = 0;
  size_t matched = 0;
  for (const auto& t : truth.rows) {
    long id = 0;
    for (const auto& e : est.rows)
      if (std::hypot(std::stod(e[ex]) - std::stod(t[tx]), std::stod(e[ey]) - std::stod(t[ty])) < 0.05)
        id = std::stol(e[est.column("plant_id")]);
    if (id == 0) continue;
    ++matched;
    EXPECT_GT(id, previous) << "truth plant " << t[truth.column("plant_id")];
    previous = id;
  }
  EXPECT_GE(matched, size_t(0.9 * double(truth.rows.size())));
}

TEST(CliPlants, NoisyPottedPlantWithTheDefaultsIsOnePlantWithinOneCentimetre) {
  const std::string d = cc::test::scratchDir("cli_plants_noisy") + "/";
  std::string out;
  for (uint64_t seed : {51u, 52u}) {
    const cc::test::NoisyPot pot = cc::test::noisyPot(seed, seed == 51 ? 0.004 : -1.0);
    cc::writeMap(pot.map, d + "pot.las");
    ASSERT_EQ(runCli(d, "plants " + d + "pot.las --table " + d + "plants.csv", out), 0) << slurpFile(d + "err.txt");
    const std::string err = slurpFile(d + "err.txt");
    EXPECT_NE(err.find("outliers (k 3, 4 x the median spacing): removed"), std::string::npos) << err;
    const cc::CsvTable t = cc::readCsvTable(d + "plants.csv");
    ASSERT_EQ(t.rows.size(), 1u) << "seed " << seed;
    // Within 1 cm of the highest generated point (the outliers above it gone, its top kept; see test_plants.cpp).
    EXPECT_NEAR(std::stod(t.rows[0][t.column("height")]), pot.pointsHeightM, 0.01) << "seed " << seed;
    EXPECT_NEAR(std::stod(t.rows[0][t.column("crown_width")]), pot.crownWidthM, 0.02) << "seed " << seed;
    // Switched off, the step is not run (and the scattered points change what the clustering sees).
    ASSERT_EQ(runCli(d, "plants " + d + "pot.las --outliers none --table " + d + "raw.csv", out), 0);
    EXPECT_EQ(slurpFile(d + "err.txt").find("outliers (k"), std::string::npos);
    EXPECT_NE(slurpFile(d + "raw.csv"), slurpFile(d + "plants.csv"));
  }
}

// The real cos lettuce (no soil) above a z-ref at its lowest point: with the default outlier step as high as with
// every point (its highest points are leaf tips, not strays; core test PlantsReal checks them by hand); seed 001's
// rule, still available as --outliers 6,1.5, reads it more than 3 % short.
TEST(CliPlantsReal, CosLettuceHeightKeepsItsLeafTips) {
  CC_REQUIRE_SHARED(dir, "real/lettuce-cos");
  const std::string d = cc::test::scratchDir("cli_plants_lettuce_real") + "/";
  const cc::Map m = cc::readMap(dir + "/pc-plant.pcd");
  double zLow = INFINITY;
  for (const auto& p : m.points) zLow = std::min(zLow, m.toOriginal(p).z());
  char zref[64];
  std::snprintf(zref, sizeof zref, "%.9g", zLow);
  std::string out;
  auto height = [&](const std::string& outliers) {
    const std::string args = "plants " + dir + "/pc-plant.pcd --zref " + zref + outliers + " --table " + d + "p.csv";
    EXPECT_EQ(runCli(d, args, out), 0) << args << ": " << slurpFile(d + "err.txt");
    const cc::CsvTable t = cc::readCsvTable(d + "p.csv");
    double best = 0, points = 0;
    for (const auto& r : t.rows)
      if (std::stod(r[t.column("n_points")]) > points)
        points = std::stod(r[t.column("n_points")]), best = std::stod(r[t.column("height")]);
    return best;
  };
  const double all = height(" --outliers none");
  ASSERT_GT(all, 0.15);
  EXPECT_NEAR(height(""), all, 0.005 * all);
  EXPECT_NE(slurpFile(d + "err.txt").find("outliers (k 3, 4 x the median spacing)"), std::string::npos);
  EXPECT_LT(height(" --outliers 6,1.5"), 0.97 * all);
  EXPECT_NE(slurpFile(d + "err.txt").find("outliers (k 6, 1.5 sd)"), std::string::npos);
}

TEST(CliPlants, ToleranceBelowThePointSpacingIsNoted) {
  const std::string d = cc::test::scratchDir("cli_plants_spacing") + "/";
  std::string out;
  cc::writeMap(cc::test::noisyPot(53, 0.004).map, d + "pot.las");
  ASSERT_EQ(runCli(d, "plants " + d + "pot.las --table " + d + "p.csv", out), 0);
  EXPECT_EQ(slurpFile(d + "err.txt").find("note:"), std::string::npos) << slurpFile(d + "err.txt");
  ASSERT_EQ(runCli(d, "plants " + d + "pot.las --tolerance 0.0002 --table " + d + "p.csv", out), 0);
  const std::string err = slurpFile(d + "err.txt");
  EXPECT_NE(err.find("note: the cluster tolerance 0.0002 m is below the point spacing"), std::string::npos) << err;
}

TEST(CliPlants, BadParametersAreUsageErrors) {
  const std::string d = cc::test::scratchDir("cli_plants_bad") + "/";
  std::string out;
  ASSERT_EQ(runCli(d, "synth lettuce-pots --points 3000 --out " + d + "pots.las", out), 0);
  const std::string base = "plants " + d + "pots.las --table " + d + "p.csv ";
  for (const char* bad : {"--tolerance 0", "--tolerance nan", "--kmeans -2", "--pot-height inf", "--min-height nan",
                          "--planting-distance -1", "--stem-peaks", "--kmeans 100000", "--outliers 20",
                          "--outliers 20,x", "--outliers 0.5,2", "--outliers 4000,2", "--outliers 3,0x"}) {
    EXPECT_EQ(runCli(d, base + bad, out), 1) << bad << ": " << slurpFile(d + "err.txt");
    EXPECT_FALSE(slurpFile(d + "err.txt").empty()) << bad;
  }
  EXPECT_EQ(runCli(d, "plants " + d + "none.las --table " + d + "p.csv", out), 2);
}

}  // namespace
