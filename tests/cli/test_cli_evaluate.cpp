// End-to-end: cropcloud-cli evaluate against hand computations: agreement of values joined by one or two key
// columns (seed 002's RMSE, bias, R², MAPD, Ee) and one-to-one position matching (seed 004); bad input exits 1
// (usage) or 2 (input) with a message naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/test_util.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(CliEvaluate, TreesJoinedByFurrowAndTreeAgainstAHandComputation) {
  const std::string d = cc::test::scratchDir("cli_evaluate") + "/";
  // Matched pairs (truth, estimate): (1, 1.5) (2, 1.5) (3, 3.5) (4, 4.5); errors 0.5 -0.5 0.5 0.5.
  write(d + "hand.csv", "furrow,tree,height\n1,1,1\n1,2,2\n2,1,3\n2,2,4\n3,1,5\n");
  write(d + "trees.csv", "tree,furrow,canopy_height\n1,1,1.5\n2,1,1.5\n1,2,3.5\n02,2,4.5\n1,9,7\n");
  std::string out;
  ASSERT_EQ(runCli(d, "evaluate --truth " + d + "hand.csv --estimate " + d + "trees.csv --key furrow,tree " +
                          "--truth-column height --estimate-column canopy_height --json", out), 0)
      << slurpFile(d + "err.txt");
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["n"], 4);
  EXPECT_NEAR(j["rmse"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(j["bias"].get<double>(), 0.25, 1e-12);
  EXPECT_NEAR(j["r2_determination"].get<double>(), 1 - 1.0 / 5.0, 1e-12);  // SS_res 1, SS_tot 5
  EXPECT_NEAR(j["mean_abs_percent_diff"].get<double>(), 100 * (0.5 / 1 + 0.5 / 2 + 0.5 / 3 + 0.5 / 4) / 4, 1e-9);
  EXPECT_NEAR(j["ee_percent"].get<double>(), 100 * 0.25 / 2.5, 1e-9);
  EXPECT_EQ(j["unmatched_truth"], nlohmann::json({"3,1"}));
  EXPECT_EQ(j["unmatched_estimate"], nlohmann::json({"9,1"}));

  // The text report carries the same numbers.
  ASSERT_EQ(runCli(d, "evaluate --truth " + d + "hand.csv --estimate " + d + "trees.csv --key furrow,tree " +
                          "--truth-column height --estimate-column canopy_height", out), 0);
  EXPECT_NE(out.find("matched keys:        4"), std::string::npos) << out;
  EXPECT_NE(out.find("unmatched truth keys (1): 3,1"), std::string::npos) << out;
}

TEST(CliEvaluate, PositionsMatchedOneToOneWithinTheDistance) {
  const std::string d = cc::test::scratchDir("cli_evaluate_pos") + "/";
  write(d + "stems.csv", "x,y\n500000,5000000\n500001,5000000\n500002,5000000\n");
  // 5 cm and 6 cm from the first two stems; the third estimate is far from everything.
  write(d + "plants.csv", "plant_id,x,y\n1,500000.03,5000000.04\n2,500001.00,5000000.06\n3,500005,5000005\n");
  std::string out;
  ASSERT_EQ(runCli(d, "evaluate --positions --truth " + d + "stems.csv --estimate " + d +
                          "plants.csv --max-distance 0.1 --json", out), 0)
      << slurpFile(d + "err.txt");
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["matched"], 2);
  EXPECT_NEAR(j["detection_rate"].get<double>(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(j["false_positive_rate_per_estimate"].get<double>(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(j["mean_distance_m"].get<double>(), 0.055, 1e-6);
  EXPECT_NEAR(j["rmse_m"].get<double>(), std::sqrt((0.05 * 0.05 + 0.06 * 0.06) / 2), 1e-6);
}

TEST(CliEvaluate, BadInputNamesTheFileAndExits) {
  const std::string d = cc::test::scratchDir("cli_evaluate_bad") + "/";
  write(d + "a.csv", "plot_id,h\nP1,1\nP2,2\nP1,3\n");
  write(d + "b.csv", "plot_id,h_p99\nP1,1\nP2,2\n");
  std::string out;
  const std::string base = "evaluate --truth " + d + "a.csv --estimate " + d + "b.csv ";
  EXPECT_EQ(runCli(d, base + "--key plot_id --truth-column h --estimate-column h_p99", out), 2);
  EXPECT_NE(slurpFile(d + "err.txt").find("a.csv"), std::string::npos) << slurpFile(d + "err.txt");
  EXPECT_NE(slurpFile(d + "err.txt").find("appears twice"), std::string::npos) << slurpFile(d + "err.txt");
  EXPECT_EQ(runCli(d, base + "--key plot_id --truth-column h --estimate-column height", out), 2);
  EXPECT_NE(slurpFile(d + "err.txt").find("b.csv"), std::string::npos) << slurpFile(d + "err.txt");
  EXPECT_EQ(runCli(d, base + "--truth-column h --estimate-column h_p99", out), 1);  // no key
  EXPECT_EQ(runCli(d, "evaluate --truth " + d + "none.csv --estimate " + d + "b.csv --key plot_id "
                      "--truth-column h --estimate-column h_p99", out), 2);
  EXPECT_NE(slurpFile(d + "err.txt").find("none.csv"), std::string::npos) << slurpFile(d + "err.txt");
}

}  // namespace
