// Real data (issue 3): `trees` on the Chablais 3 mountain forest (ALS 2009, RIEGL LMS-Q560, ~14 points/m²)
// against its field inventory of 110 trees measured by hand in 2010 (lidaRtRee; see the folder's README). Each
// inventoried stem becomes a tree centre with a 1.5 m cylinder; heights above the `local` terrain model are
// compared with the measured heights through `evaluate`. Dominant trees (>= 20 m) are what airborne lidar sees
// from above: their heights must agree within the usual ALS accuracy; suppressed trees under the canopy take the
// height of the crown above them, so over all trees only the correlation is checked. Skips without the data.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/test_util.h"
#include "cropcloud/eval.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;

TEST(CliTreesReal, ChablaisDominantTreeHeightsAgreeWithTheFieldInventory) {
  CC_REQUIRE_SHARED(dir, "real/chablais3-forest-inventory");
  const std::string d = cc::test::scratchDir("cli_trees_real") + "/";
  const cc::CsvTable inv = cc::readCsvTable(dir + "/tree_inventory_chablais3.csv");
  ASSERT_EQ(inv.rows.size(), 110u);
  const size_t cx = inv.column("x"), cy = inv.column("y"), ch = inv.column("h"), cn = inv.column("n");
  {
    std::ofstream centres(d + "centres.csv"), hand(d + "hand.csv"), tall(d + "hand_tall.csv");
    centres << "furrow,tree,x,y,radius\n";
    hand << "furrow,tree,height\n";
    tall << "furrow,tree,height\n";
    for (const auto& r : inv.rows) {
      centres << "1," << r[cn] << "," << r[cx] << "," << r[cy] << ",1.5\n";
      hand << "1," << r[cn] << "," << r[ch] << "\n";
      if (std::stod(r[ch]) >= 20) tall << "1," << r[cn] << "," << r[ch] << "\n";
    }
  }
  std::string out;
  ASSERT_EQ(runCli(d, "trees " + dir + "/las_chablais3.las --centres " + d + "centres.csv --ground local --table " +
                          d + "trees.csv", out), 0)
      << slurpFile(d + "err.txt");
  const auto table = cc::test::readCsvFile(d + "trees.csv");
  ASSERT_EQ(table.size(), 111u);  // header + every inventoried tree

  const std::string eval = "evaluate --estimate " + d + "trees.csv --key furrow,tree --truth-column height " +
                           "--estimate-column canopy_height --json --truth ";
  ASSERT_EQ(runCli(d, eval + d + "hand_tall.csv", out), 0) << slurpFile(d + "err.txt");
  const auto tall = nlohmann::json::parse(out);
  EXPECT_GE(tall["n"].get<int>(), 20);
  EXPECT_LT(tall["rmse"].get<double>(), 2.0) << out;         // measured here: 1.3 m
  EXPECT_LT(std::abs(tall["bias"].get<double>()), 1.0) << out;  // measured here: -0.3 m (ALS misses apices)

  ASSERT_EQ(runCli(d, eval + d + "hand.csv", out), 0) << slurpFile(d + "err.txt");
  const auto all = nlohmann::json::parse(out);
  EXPECT_EQ(all["n"].get<int>(), 110);
  EXPECT_GT(all["r2_pearson"].get<double>(), 0.5) << out;  // measured here: 0.62
}

}  // namespace
