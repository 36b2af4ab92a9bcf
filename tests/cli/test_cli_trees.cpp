// End-to-end: cropcloud-cli trees on the generated orchard (seed 002) with the true centres and crown radii:
// canopy heights against the truth (issue 3: RMSE under 10 cm) with each kind of z_ref, tree-to-tree distances
// against the centres' own spacing, the furrow distance against the generator's 8 m; bad input exits 1 or 2.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/test_util.h"
#include "cropcloud/eval.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;

struct Orchard {
  std::string dir, map;
  cc::CsvTable truth;
};

Orchard makeOrchard(const std::string& name) {
  Orchard o;
  o.dir = cc::test::scratchDir(name) + "/";
  o.map = o.dir + "orchard.las";
  std::string out;
  EXPECT_EQ(runCli(o.dir, "synth orchard --out " + o.map + " --truth " + o.dir + "truth.csv", out), 0);
  o.truth = cc::readCsvTable(o.dir + "truth.csv");
  std::ofstream c(o.dir + "centres.csv");
  c << "furrow,tree,x,y,radius\n";
  const size_t f = o.truth.column("furrow"), t = o.truth.column("tree"), x = o.truth.column("x"),
               y = o.truth.column("y"), dia = o.truth.column("crown_diameter");
  for (const auto& r : o.truth.rows)
    c << r[f] << "," << r[t] << "," << r[x] << "," << r[y] << "," << std::stod(r[dia]) / 2 << "\n";
  return o;
}

double heightRmse(const Orchard& o, const cc::CsvTable& est) {
  const cc::JoinedValues j = cc::joinByKey(o.truth, est, "furrow,tree", "height", "canopy_height");
  EXPECT_EQ(j.keys.size(), o.truth.rows.size());
  double s = 0;
  for (size_t i = 0; i < j.keys.size(); ++i) s += std::pow(j.estimate[i] - j.truth[i], 2);
  return std::sqrt(s / double(j.keys.size()));
}

TEST(CliTrees, OrchardHeightsSpacingsAndFurrowsAgainstTheTruth) {
  const Orchard o = makeOrchard("cli_trees");
  std::string out;
  ASSERT_EQ(runCli(o.dir, "trees " + o.map + " --centres " + o.dir + "centres.csv --ground local --table " + o.dir +
                              "trees.csv --furrows " + o.dir + "furrows.csv", out), 0)
      << slurpFile(o.dir + "err.txt");
  const cc::CsvTable est = cc::readCsvTable(o.dir + "trees.csv");
  EXPECT_LT(heightRmse(o, est), 0.10);

  // Tree-to-tree: the distance between consecutive true centres of a furrow; empty for a furrow's first tree.
  const size_t tf = o.truth.column("furrow"), tx = o.truth.column("x"), ty = o.truth.column("y");
  const size_t ef = est.column("furrow"), ed = est.column("tree_to_tree");
  ASSERT_EQ(est.rows.size(), o.truth.rows.size());
  for (size_t r = 0; r < est.rows.size(); ++r) {
    const bool first = r == 0 || o.truth.rows[r - 1][tf] != o.truth.rows[r][tf];
    if (first) {
      EXPECT_TRUE(est.rows[r][ed].empty()) << r;
      continue;
    }
    const double want = std::hypot(std::stod(o.truth.rows[r][tx]) - std::stod(o.truth.rows[r - 1][tx]),
                                   std::stod(o.truth.rows[r][ty]) - std::stod(o.truth.rows[r - 1][ty]));
    EXPECT_NEAR(std::stod(est.rows[r][ed]), want, 0.002) << "row " << r << " furrow " << est.rows[r][ef];
  }
  const cc::CsvTable furrows = cc::readCsvTable(o.dir + "furrows.csv");
  ASSERT_EQ(furrows.rows.size(), 2u);
  EXPECT_EQ(furrows.rows[0][furrows.column("n_trees")], "6");
  // 8 m apart as generated; each tree sits up to 15 cm off its furrow's line.
  EXPECT_NEAR(std::stod(furrows.rows[0][furrows.column("furrow_to_next")]), 8.0, 0.15);
}

TEST(CliTrees, ZrefAsALevelOrPickedPointsGivesTheSameHeights) {
  const Orchard o = makeOrchard("cli_trees_zref");
  std::string out;
  // The generated ground is flat at the scene origin's z = 100 m: a level, or three picks on it.
  std::ofstream(o.dir + "picks.csv") << "x,y,z\n500000.5,5000000.5,100\n500030,5000000.5,100\n500015,5000012,100\n";
  ASSERT_EQ(runCli(o.dir, "trees " + o.map + " --centres " + o.dir + "centres.csv --zref 100 --table " + o.dir +
                              "level.csv", out), 0)
      << slurpFile(o.dir + "err.txt");
  ASSERT_EQ(runCli(o.dir, "trees " + o.map + " --centres " + o.dir + "centres.csv --zref-points " + o.dir +
                              "picks.csv --table " + o.dir + "picks_out.csv", out), 0)
      << slurpFile(o.dir + "err.txt");
  EXPECT_LT(heightRmse(o, cc::readCsvTable(o.dir + "level.csv")), 0.10);
  EXPECT_EQ(slurpFile(o.dir + "level.csv"), slurpFile(o.dir + "picks_out.csv"));  // the same plane z = 100
}

TEST(CliTrees, BadCentresAndConflictingZrefsExit) {
  const Orchard o = makeOrchard("cli_trees_bad");
  std::string out;
  std::ofstream(o.dir + "nox.csv") << "furrow,tree,y,radius\n1,1,5000000,1\n";
  const std::string base = "trees " + o.map + " --table " + o.dir + "t.csv ";
  EXPECT_EQ(runCli(o.dir, base + "--centres " + o.dir + "nox.csv --zref 100", out), 2);
  EXPECT_NE(slurpFile(o.dir + "err.txt").find("nox.csv"), std::string::npos) << slurpFile(o.dir + "err.txt");
  EXPECT_EQ(runCli(o.dir, base + "--centres " + o.dir + "none.csv --zref 100", out), 2);
  EXPECT_EQ(runCli(o.dir, base + "--centres " + o.dir + "centres.csv --zref 100 --ground local", out), 1);
}

}  // namespace
