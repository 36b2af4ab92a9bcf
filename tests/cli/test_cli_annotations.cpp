// End-to-end: a project with annotations, plot notes and tree notes -> `cropcloud-cli run` writes the annotation
// columns of plots.csv and trees.csv (which plot or tree each annotation falls on is known from where the test put
// it) and a valid annotations.geojson in the original frame.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/test_util.h"
#include "cropcloud/io.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/project.h"
#include "cropcloud/synth.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;

// A CSV with quoted fields (labels are joined with "; ", notes may hold commas) as rows of name -> value.
std::vector<std::map<std::string, std::string>> readTable(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurpFile(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') cells.back() += '"', ++i;
      else if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) cells.emplace_back();
      else cells.back() += c;
    }
    rows.push_back(cells);
  }
  std::vector<std::map<std::string, std::string>> out;
  for (size_t r = 1; r < rows.size(); ++r) {
    std::map<std::string, std::string> m;
    for (size_t c = 0; c < rows[0].size() && c < rows[r].size(); ++c) m[rows[0][c]] = rows[r][c];
    out.push_back(m);
  }
  return out;
}

cc::Annotation marker(const Eigen::Vector2d& at, const std::string& label) {
  cc::Annotation a;
  a.label = label;
  a.vertices = {at};
  return a;
}

TEST(CliAnnotations, RunWritesTheColumnsAndGeoJson) {
  const std::string dir = cc::test::scratchDir("cli_annotations");
  cc::WheatPlotsParams wp;
  wp.rows = 2, wp.cols = 3;
  wp.common.points = 20000;
  const cc::WheatPlotsScene scene = cc::makeWheatPlots(wp);
  cc::writeMap(scene.map, dir + "/field.las");
  // The grid laid by hand on the generator's layout (plot R01C01's first corner is the trial's origin corner).
  cc::PlotGrid grid;
  for (const cc::PlotTruth& t : scene.plots)
    if (t.id == "R01C01") grid.origin = t.corners[0];
  grid.angleRad = wp.angleDeg * M_PI / 180;
  grid.plotLengthM = wp.plotLengthM, grid.plotWidthM = wp.plotWidthM;
  grid.colPitchM = wp.plotLengthM + wp.gapLengthM, grid.rowPitchM = wp.plotWidthM + wp.gapWidthM;
  grid.rows = wp.rows, grid.cols = wp.cols;
  std::map<std::string, cc::PlotCell> cells;
  for (const cc::PlotCell& c : cc::enabledPlots(grid)) cells[c.id] = c;
  ASSERT_EQ(cells.size(), 6u);

  cc::Project p;
  p.mapPaths = {dir + "/field.las"};
  p.plotGridJson = cc::plotGridToJson(grid);
  p.zref.mode = cc::ZRef::Mode::Level;
  p.zref.levelZ = scene.map.offset.z();
  // A marker at R01C01's centre; a polygon that is R02C03's box shrunk to 80 % about its centre (inside it only).
  p.annotations.push_back(marker(cells.at("R01C01").centre, "lodging"));
  cc::Annotation poly;
  poly.kind = "polygon";
  poly.label = "missing plants";
  poly.note = "rows 3-5, see photo";
  for (const auto& c : cells.at("R02C03").corners)
    poly.vertices.push_back(cells.at("R02C03").centre + 0.8 * (c - cells.at("R02C03").centre));
  p.annotations.push_back(poly);
  p.plotNotes["R01C02"] = cc::ItemNote{"resown, late", true};
  // One tree (its canopy numbers do not matter here) with a marker on it and its own note.
  cc::TreeMark t;
  t.centre = cells.at("R01C03").centre;
  t.radiusM = 0.6;
  t.note = "check";
  p.trees = {t};
  p.annotations.push_back(marker(t.centre + Eigen::Vector2d(0.3, 0.2), "flooded"));
  cc::saveProject(p, dir + "/field.cropcloud");

  std::string out;
  ASSERT_EQ(runCli(dir, "run " + dir + "/field.cropcloud --out " + dir + "/tables --json", out), 0)
      << slurpFile(dir + "/err.txt");
  const auto written = nlohmann::json::parse(out)["written"];
  bool sawGeoJson = false;
  for (const auto& w : written) sawGeoJson = sawGeoJson || w["table"] == "annotations";
  EXPECT_TRUE(sawGeoJson) << out;

  const auto plots = readTable(dir + "/tables/plots.csv");
  ASSERT_EQ(plots.size(), 6u);
  for (const auto& row : plots) {
    const std::string& id = row.at("plot_id");
    const std::string want = id == "R01C01"   ? "lodging"
                             : id == "R02C03" ? "missing plants"
                             : id == "R01C03" ? "flooded"
                                              : "";
    EXPECT_EQ(row.at("annotations"), want) << id;
    EXPECT_EQ(row.at("note"), id == "R01C02" ? "resown, late" : "") << id;
    EXPECT_EQ(row.at("flag"), id == "R01C02" ? "1" : "0") << id;
  }
  const auto trees = readTable(dir + "/tables/trees.csv");
  ASSERT_EQ(trees.size(), 1u);
  EXPECT_EQ(trees[0].at("annotations"), "flooded");
  EXPECT_EQ(trees[0].at("note"), "check");
  EXPECT_EQ(trees[0].at("flag"), "0");

  const auto gj = nlohmann::json::parse(slurpFile(dir + "/tables/annotations.geojson"));
  EXPECT_EQ(gj["type"], "FeatureCollection");
  ASSERT_EQ(gj["features"].size(), 3u);
  const auto& m = gj["features"][0];
  EXPECT_EQ(m["geometry"]["type"], "Point");
  EXPECT_NEAR(m["geometry"]["coordinates"][0].get<double>(), cells.at("R01C01").centre.x(), 1e-6);
  EXPECT_NEAR(m["geometry"]["coordinates"][1].get<double>(), cells.at("R01C01").centre.y(), 1e-6);
  const auto& ring = gj["features"][1]["geometry"]["coordinates"][0];
  ASSERT_EQ(ring.size(), 5u);
  EXPECT_EQ(ring[0], ring[4]);
  EXPECT_NEAR(ring[2][0].get<double>(), poly.vertices[2].x(), 1e-6);
  EXPECT_EQ(gj["features"][1]["properties"]["note"], "rows 3-5, see photo");
}

TEST(CliAnnotations, ProjectWithOnlyAnnotationsWritesTheGeoJson) {
  const std::string dir = cc::test::scratchDir("cli_annotations_only");
  cc::WheatPlotsParams wp;
  wp.rows = 1, wp.cols = 2;
  wp.common.points = 5000;
  const cc::WheatPlotsScene scene = cc::makeWheatPlots(wp);
  cc::writeMap(scene.map, dir + "/field.las");
  cc::Project p;
  p.mapPaths = {dir + "/field.las"};
  p.annotations.push_back(marker(scene.plots[0].centre, "flooded"));
  cc::saveProject(p, dir + "/a.cropcloud");
  std::string out;
  ASSERT_EQ(runCli(dir, "run " + dir + "/a.cropcloud --out " + dir + "/tables", out), 0) << slurpFile(dir + "/err.txt");
  const auto gj = nlohmann::json::parse(slurpFile(dir + "/tables/annotations.geojson"));
  ASSERT_EQ(gj["features"].size(), 1u);
  EXPECT_EQ(gj["features"][0]["properties"]["label"], "flooded");
}

}  // namespace
