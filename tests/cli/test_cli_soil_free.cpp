// End-to-end (issue 14): scans without soil. A segmented plant, an orchard whose soil was removed and a pasture series
// cropped to its sward (as phenotyping platforms export them) are refused by every subcommand that measures heights over a fitted ground
// (exit 3, naming what to give instead), and measured right when told where the soil is (--zref, --zref-points).
// Truth: the generators' heights and soil planes.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/ground_scenes.h"
#include "core/test_util.h"
#include "cropcloud/eval.h"
#include "cropcloud/io.h"
#include "cropcloud/synth.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;

cc::Map withoutSoil(const cc::Map& m) {
  cc::Indices keep;
  for (uint32_t i = 0; i < m.size(); ++i)
    if (m.classification[i] != 2) keep.push_back(i);
  return m.subset(keep);
}

double column(const cc::CsvTable& t, size_t row, const std::string& name) {
  return std::stod(t.rows.at(row).at(t.column(name)));
}

// The refusal names what the heights were for and the options that say where the soil is.
void expectRefused(const std::string& dir, const std::string& args, const std::string& context) {
  std::string out;
  EXPECT_EQ(runCli(dir, args, out), 3) << args;
  const std::string err = slurpFile(dir + "err.txt");
  EXPECT_NE(err.find(context), std::string::npos) << err;
  EXPECT_NE(err.find("--zref"), std::string::npos) << err;
}

TEST(CliSoilFree, ASegmentedPlantIsRefusedThenMeasuredAboveItsZRef) {
  const std::string d = cc::test::scratchDir("cli_soilfree_plant") + "/";
  // Seed 11: leaf tips lying flat on the floor, whose local ground followed the leaves up (0.133 m for 0.224 m,
  // exit 0) until the outline rule: its leaves leave most of the scan's outline empty.
  for (uint64_t seed : {2u, 7u, 11u}) {
    const cc::test::SegmentedPlant plant = cc::test::segmentedMaizePlant(seed);
    const std::string map = d + "plant" + std::to_string(seed) + ".ply";
    cc::writeMap(plant.map, map);
    for (const char* method : {"auto", "local", "ransac-plane", "weighted-sum"})
      expectRefused(d, "plants " + map + " --ground " + method + " --table " + d + "p.csv", "plant heights");
    std::string out;
    ASSERT_EQ(runCli(d, "plants " + map + " --zref 0 --table " + d + "p.csv", out), 0) << slurpFile(d + "err.txt");
    cc::CsvTable t = cc::readCsvTable(d + "p.csv");
    ASSERT_EQ(t.rows.size(), 1u) << "seed " << seed;
    EXPECT_NEAR(column(t, 0, "height"), plant.heightM, 0.03 * plant.heightM);
    // The same soil as three picked points around the stem.
    std::ofstream(d + "picks.csv") << "x,y,z\n0.2,0,0\n-0.1,0.17,0\n-0.1,-0.17,0\n";
    ASSERT_EQ(runCli(d, "plants " + map + " --zref-points " + d + "picks.csv --table " + d + "q.csv", out), 0)
        << slurpFile(d + "err.txt");
    t = cc::readCsvTable(d + "q.csv");
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_NEAR(column(t, 0, "height"), plant.heightM, 0.03 * plant.heightM);
  }
}

TEST(CliSoilFree, BadZRefsAreRefusedAsInput) {
  const std::string d = cc::test::scratchDir("cli_soilfree_badzref") + "/";
  cc::writeMap(cc::test::segmentedMaizePlant(1).map, d + "plant.ply");
  std::string out;
  std::ofstream(d + "line.csv") << "x,y,z\n0,0,0\n1,1,0\n2,2,0\n";
  EXPECT_EQ(runCli(d, "plants " + d + "plant.ply --zref-points " + d + "line.csv --table " + d + "p.csv", out), 2);
  EXPECT_NE(slurpFile(d + "err.txt").find("line.csv"), std::string::npos);
  std::ofstream(d + "text.csv") << "x,y,z\n0,0,low\n";
  EXPECT_EQ(runCli(d, "plants " + d + "plant.ply --zref-points " + d + "text.csv --table " + d + "p.csv", out), 2);
  EXPECT_NE(slurpFile(d + "err.txt").find("row 2"), std::string::npos);
  EXPECT_EQ(runCli(d, "plants " + d + "plant.ply --zref 0 --ground local --table " + d + "p.csv", out), 1);
  EXPECT_FALSE(std::ifstream(d + "p.csv").good()) << "no table from a refused run";
}

TEST(CliSoilFree, AnOrchardWithoutSoilGetsItsTreeAndRegionHeightsFromALevel) {
  const std::string d = cc::test::scratchDir("cli_soilfree_orchard") + "/";
  cc::OrchardParams p;
  p.common.seed = 12;
  const cc::OrchardScene scene = cc::makeOrchard(p);
  cc::writeMap(withoutSoil(scene.map), d + "orchard.las");
  std::ofstream c(d + "centres.csv");
  c.precision(12);
  c << "furrow,tree,x,y,radius\n";
  for (const cc::TreeTruth& t : scene.trees)
    c << t.furrow << "," << t.tree << "," << t.centre.x() << "," << t.centre.y() << "," << t.crownDiameterM / 2 << "\n";
  c.close();
  expectRefused(d, "trees " + d + "orchard.las --centres " + d + "centres.csv --table " + d + "t.csv",
                "tree canopy heights");
  std::string out;
  const std::string level = std::to_string(scene.groundZ);
  ASSERT_EQ(runCli(d, "trees " + d + "orchard.las --centres " + d + "centres.csv --zref " + level + " --table " + d +
                          "t.csv", out), 0)
      << slurpFile(d + "err.txt");
  const cc::CsvTable t = cc::readCsvTable(d + "t.csv");
  ASSERT_EQ(t.rows.size(), scene.trees.size());
  double s = 0;
  for (size_t k = 0; k < scene.trees.size(); ++k) s += std::pow(column(t, k, "canopy_height") - scene.trees[k].heightM, 2);
  EXPECT_LT(std::sqrt(s / double(scene.trees.size())), 0.10);  // the bar of the orchard with its soil

  // One square region around the first tree, measured above the same level: its max is that tree's height.
  const cc::TreeTruth& t0 = scene.trees.front();
  std::ofstream g(d + "region.geojson");
  g.precision(12);
  const double r = 0.5 * t0.crownDiameterM;
  g << R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{"id":"T1"},"geometry":)"
    << R"({"type":"Polygon","coordinates":[[)" << "[" << t0.centre.x() - r << "," << t0.centre.y() - r << "],["
    << t0.centre.x() + r << "," << t0.centre.y() - r << "],[" << t0.centre.x() + r << "," << t0.centre.y() + r
    << "],[" << t0.centre.x() - r << "," << t0.centre.y() + r << "],[" << t0.centre.x() - r << ","
    << t0.centre.y() - r << "]]]}}]}";
  g.close();
  expectRefused(d, "heights " + d + "orchard.las --regions " + d + "region.geojson --table " + d + "h.csv",
                "region heights");
  ASSERT_EQ(runCli(d, "heights " + d + "orchard.las --regions " + d + "region.geojson --zref " + level + " --table " +
                          d + "h.csv", out), 0)
      << slurpFile(d + "err.txt");
  const cc::CsvTable h = cc::readCsvTable(d + "h.csv");
  EXPECT_NEAR(column(h, 0, "h_max"), t0.heightM, 0.1);
}

TEST(CliSoilFree, APastureSeriesWithoutSoilFollowsGrowthAboveItsPickedPlane) {
  const std::string d = cc::test::scratchDir("cli_soilfree_pasture") + "/";
  std::vector<double> truthP99;
  Eigen::Vector4d plane;
  Eigen::Vector3d offset;
  std::string maps, region;
  for (int week = 1; week <= 2; ++week) {
    cc::PastureParams p;
    p.week = week;
    const cc::PastureScene s = cc::makePasture(p);
    // The mowed band is the soil of seed 000's method: cropped away (the map holds the sward square only), the
    // perimeter planes have nothing to stand on.
    Eigen::Vector2d lo = s.region[0], hi = s.region[0];
    for (const auto& v : s.region) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    cc::Indices sward;
    for (uint32_t i = 0; i < s.map.size(); ++i) {
      const Eigen::Vector2d q = s.map.toOriginal(s.map.points[i]).head<2>();
      if (q.x() > lo.x() && q.y() > lo.y() && q.x() < hi.x() && q.y() < hi.y()) sward.push_back(i);
    }
    const std::string path = d + "week" + std::to_string(week) + ".las";
    cc::writeMap(s.map.subset(sward), path);
    maps += " " + path;
    truthP99.push_back(s.p99HeightM);
    plane = s.groundPlane;
    offset = s.map.offset;
    if (region.empty()) {
      std::ostringstream r;
      r.precision(12);
      r << R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{"id":"sward"},)"
        << R"("geometry":{"type":"Polygon","coordinates":[[)";
      for (size_t k = 0; k <= s.region.size(); ++k) {
        const Eigen::Vector2d& v = s.region[k % s.region.size()];
        r << (k ? "," : "") << "[" << v.x() << "," << v.y() << "]";
      }
      r << "]]}}]}";
      region = r.str();
    }
  }
  std::ofstream(d + "sward.geojson") << region;
  std::string out;
  const std::string args = "growth" + maps + " --region " + d + "sward.geojson --dates 2024-05-15,2024-05-22 --table " +
                           d + "g.csv";
  EXPECT_EQ(runCli(d, args, out), 2) << "no soil in the band, yet the perimeter method measured";
  EXPECT_NE(slurpFile(d + "err.txt").find("--zref"), std::string::npos) << slurpFile(d + "err.txt");
  // Three points of the true soil plane (n.p + d = 0 in the scenes' local frame), in the original frame.
  std::ofstream picks(d + "picks.csv");
  picks.precision(12);
  picks << "x,y,z\n";
  for (const auto& xy : {Eigen::Vector2d(0, 0), Eigen::Vector2d(12, 0), Eigen::Vector2d(0, 12)}) {
    const double z = -(plane.x() * xy.x() + plane.y() * xy.y() + plane.w()) / plane.z();
    picks << xy.x() + offset.x() << "," << xy.y() + offset.y() << "," << z + offset.z() << "\n";
  }
  picks.close();
  ASSERT_EQ(runCli(d, args + " --zref-points " + d + "picks.csv", out), 0) << slurpFile(d + "err.txt");
  // Growth between the weeks as the generator grew the sward (the sensor noise cancels in the difference, as in
  // CliGrowth's bar of 1 cm).
  const cc::CsvTable g = cc::readCsvTable(d + "g.csv");
  int checked = 0;
  for (size_t r = 0; r < g.rows.size(); ++r) {
    if (g.rows[r][g.column("statistic")] != "p99" || g.rows[r][g.column("growth")].empty()) continue;
    EXPECT_NEAR(column(g, r, "growth"), truthP99[1] - truthP99[0], 0.01);
    ++checked;
  }
  EXPECT_EQ(checked, 1);
}

TEST(CliSoilFree, GroundJsonReportsTheQualityOfTheFit) {
  const std::string d = cc::test::scratchDir("cli_soilfree_json") + "/";
  std::string out;
  ASSERT_EQ(runCli(d, "synth lettuce-pots --out " + d + "pots.las", out), 0);
  ASSERT_EQ(runCli(d, "ground " + d + "pots.las --method ransac-plane --out " + d + "g.las --json", out), 0);
  const auto j = nlohmann::json::parse(out);
  for (const char* k : {"tilt_deg", "ground_share", "residual_rms", "footprint_share", "lowest_surface_steep_share"})
    EXPECT_TRUE(j["quality"].contains(k)) << k;
  EXPECT_LT(j["quality"]["tilt_deg"].get<double>(), 1);  // the generator's floor is level
  EXPECT_EQ(j["problem"], "");
  cc::writeMap(cc::test::segmentedMaizePlant(3).map, d + "plant.ply");
  // ground itself does not refuse (a fit can be looked at); it says what is wrong.
  ASSERT_EQ(runCli(d, "ground " + d + "plant.ply --method auto --out " + d + "g2.las --json", out), 0);
  EXPECT_NE(nlohmann::json::parse(out)["problem"].get<std::string>(), "");
}

TEST(CliSoilFree, AMillimetreScanWithoutSoilIsMeasuredWithUnitsAndAZRef) {
  // Issue 14's two traps at once: a segmented plant (no soil) written in millimetres to a PLY, which cannot say its
  // unit. Read as metres it is a metre-tall object sampled every few "cm": the CLI warns that it looks like
  // millimetres; declared with --units mm and given the soil level (0, in metres after the conversion) it measures
  // as the plant the generator made.
  const std::string d = cc::test::scratchDir("cli_soilfree_mm") + "/";
  // Seed 7: the plant the metre test refuses without a z-ref, so the refusal below checks the units, not the rule.
  const cc::test::SegmentedPlant plant = cc::test::segmentedMaizePlant(7, 1000);
  cc::writeMap(plant.map, d + "plant_mm.ply");
  std::string out;
  ASSERT_EQ(runCli(d, "plants " + d + "plant_mm.ply --units mm --zref 0 --table " + d + "p.csv", out), 0)
      << slurpFile(d + "err.txt");
  const cc::CsvTable t = cc::readCsvTable(d + "p.csv");
  ASSERT_EQ(t.rows.size(), 1u);
  const double heightM = plant.heightM / 1000;  // the generator's top, in the file's millimetres
  EXPECT_NEAR(column(t, 0, "height"), heightM, 0.03 * heightM);
  // The same without the soil level: refused, as the scan in metres is.
  expectRefused(d, "plants " + d + "plant_mm.ply --units mm --table " + d + "p.csv", "plant heights");
  // Without --units: a warning that names the file and the option.
  runCli(d, "plants " + d + "plant_mm.ply --zref 0 --table " + d + "raw.csv", out);
  const std::string err = slurpFile(d + "err.txt");
  EXPECT_NE(err.find("plant_mm.ply"), std::string::npos) << err;
  EXPECT_NE(err.find("--units mm"), std::string::npos) << err;
}

}  // namespace
