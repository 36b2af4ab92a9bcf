// project_tables.h: the one ground policy of a project's tables, checked against a generated trial whose soil the
// test knows; the field ground and the detection's grid facts as saved; map paths relative to the project file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cropcloud/csv_format.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/project.h"
#include "cropcloud/project_tables.h"
#include "cropcloud/synth.h"
#include "test_paths.h"
#include "test_util.h"

namespace {

using cc::ZRef;

struct Trial {
  cc::WheatPlotsParams params;
  cc::WheatPlotsScene scene;
  cc::PlotGrid grid;
  double soilZ = 0;  // original frame: the flat generated soil
};

const Trial& trial() {
  static const Trial t = [] {
    Trial s;
    s.params.rows = 3, s.params.cols = 4;
    s.params.slopeX = s.params.slopeY = 0;
    s.params.common.seed = 23;
    s.params.common.points = 40000;
    s.scene = cc::makeWheatPlots(s.params);
    const Eigen::Vector4d g = s.scene.groundPlane;
    s.soilZ = s.scene.map.offset.z() - g[3] / g[2];
    for (const cc::PlotTruth& p : s.scene.plots)
      if (p.id == "R01C01") s.grid.origin = p.corners[0];
    s.grid.angleRad = s.params.angleDeg * M_PI / 180;
    s.grid.plotLengthM = s.params.plotLengthM, s.grid.plotWidthM = s.params.plotWidthM;
    s.grid.colPitchM = s.params.plotLengthM + s.params.gapLengthM;
    s.grid.rowPitchM = s.params.plotWidthM + s.params.gapWidthM;
    s.grid.rows = s.params.rows, s.grid.cols = s.params.cols;
    s.grid.numbering = cc::PlotNumbering::RowMajor;
    return s;
  }();
  return t;
}

// Worst |p99 - truth - lift| over the plots of the project's table, metres.
double worstP99Error(const cc::PlotTable& t, const Trial& s, double lift) {
  const size_t k = 5;  // 99 in the default percentiles {50, 75, 90, 95, 97.5, 99, 99.5}
  EXPECT_EQ(t.percentiles.at(k), 99.0);
  EXPECT_EQ(t.plots.size(), s.scene.plots.size());
  double worst = 0;
  for (const cc::PlotMeasurement& m : t.plots)
    for (const cc::PlotTruth& p : s.scene.plots)
      if (p.id == m.cell.id) worst = std::max(worst, std::abs(m.hPercentiles.at(k) - p.p99PointsHeightM - lift));
  return worst;
}

TEST(ProjectTables, EveryZRefModeMeasuresPlotsFromTheSoil) {
  const Trial& s = trial();
  const cc::Map& map = s.scene.map;
  cc::Project p;
  // No z-ref: the field ground (auto), plot planes above it.
  cc::ProjectGround g = cc::projectGround(p, map);
  EXPECT_EQ(g.name, "auto");
  EXPECT_FALSE(g.userLevel);
  EXPECT_LT(worstP99Error(cc::projectPlots(s.grid, map, g), s, 0), 0.03);
  // A named model.
  p.zref.mode = ZRef::Mode::Ground, p.zref.groundMethod = "local";
  g = cc::projectGround(p, map);
  EXPECT_EQ(g.name, "local");
  EXPECT_EQ(cc::projectPlots(s.grid, map, g).groundMethod, "local+plot-plane");
  EXPECT_LT(worstP99Error(cc::projectPlots(s.grid, map, g), s, 0), 0.03);
  // The user's level at the soil: heights straight above it.
  p.zref = {};
  p.zref.mode = ZRef::Mode::Level, p.zref.levelZ = s.soilZ;
  g = cc::projectGround(p, map);
  EXPECT_TRUE(g.userLevel);
  EXPECT_NEAR(g.model.groundZAt(0, 0) + map.offset.z(), s.soilZ, 1e-9);
  EXPECT_LT(worstP99Error(cc::projectPlots(s.grid, map, g), s, 0), 0.03);
  // A level 0.3 m under the soil lifts every plot by 0.3 m: the user's word is the soil, no plane through the
  // points between the plots replaces it.
  p.zref.levelZ = s.soilZ - 0.3;
  EXPECT_LT(worstP99Error(cc::projectPlots(s.grid, map, cc::projectGround(p, map)), s, 0.3), 0.03);
  // Picked soil points 0.1 m high: 0.1 m lower plots.
  p.zref = {};
  p.zref.mode = ZRef::Mode::Points;
  const cc::Bounds b = cc::localBounds(map);
  for (const Eigen::Vector2d& xy : {Eigen::Vector2d(b.min.x(), b.min.y()), Eigen::Vector2d(b.max.x(), b.min.y()),
                                    Eigen::Vector2d(b.min.x(), b.max.y())})
    p.zref.points.push_back({xy.x() + map.offset.x(), xy.y() + map.offset.y(), s.soilZ + 0.1});
  g = cc::projectGround(p, map);
  EXPECT_EQ(g.name, "z-ref points");
  EXPECT_LT(worstP99Error(cc::projectPlots(s.grid, map, g), s, -0.1), 0.03);
}

TEST(ProjectTables, TheFieldGroundIsTheProjectsChoice) {
  const Trial& s = trial();
  cc::Project p;
  EXPECT_EQ(cc::projectGroundMethod(p), "auto");
  p.fieldGround = "ransac-plane";
  EXPECT_EQ(cc::projectGroundMethod(p), "ransac-plane");
  EXPECT_EQ(cc::projectGround(p, s.scene.map).name, "ransac-plane");
  p.zref.mode = ZRef::Mode::Ground, p.zref.groundMethod = "local";
  EXPECT_EQ(cc::projectGroundMethod(p), "local");  // the z-ref's model wins
  p.zref.mode = ZRef::Mode::Level;
  EXPECT_EQ(cc::projectGroundMethod(p), "");  // nothing to fit
}

TEST(ProjectTables, FieldGroundIsSavedOnlyWhenChosen) {
  cc::Project p;
  p.mapPaths = {"field.las"};
  nlohmann::json j = nlohmann::json::parse(cc::projectToJson(p));
  EXPECT_EQ(j["schema_version"], 1);
  EXPECT_FALSE(j.contains("field_ground"));
  p.fieldGround = "local";
  j = nlohmann::json::parse(cc::projectToJson(p));
  // A version-2 reader would measure above another ground: the file says it needs version 3.
  EXPECT_EQ(j["schema_version"], 3);
  EXPECT_EQ(j["field_ground"], "local");
  EXPECT_EQ(cc::projectFromJson(cc::projectToJson(p), "p").fieldGround, "local");
  EXPECT_EQ(cc::projectFromJson(R"({"schema_version": 1, "maps": ["a"]})", "p").fieldGround, "auto");
  cc::test::expectProjectRejected(R"({"schema_version": 3, "maps": ["a"], "field_ground": 2})");
  cc::test::expectProjectRejected(R"({"schema_version": 3, "maps": ["a"], "field_ground": ""})");
  cc::test::expectProjectRejected(R"({"schema_version": 3, "maps": ["a"], "field_ground": "tin"})");
}

TEST(ProjectTables, TheGridKeepsWhatItsDetectionFound) {
  cc::PlotGrid g = trial().grid;
  EXPECT_EQ(nlohmann::json::parse(cc::plotGridToJson(g))["version"], 1);
  g.canopyThresholdM = 0.25;
  g.confidence.assign(g.cellCount(), 0.5);
  g.confidence[3] = NAN;
  const std::string text = cc::plotGridToJson(g);
  EXPECT_EQ(nlohmann::json::parse(text)["version"], 2);
  const cc::PlotGrid back = cc::plotGridFromJson(text);
  EXPECT_EQ(back.canopyThresholdM, 0.25);
  ASSERT_EQ(back.confidence.size(), g.cellCount());
  EXPECT_TRUE(std::isnan(back.confidence[3]));
  EXPECT_EQ(back.confidence[4], 0.5);
  // The table measured from the saved grid carries them.
  cc::Project p;
  const cc::PlotTable t = cc::projectPlots(back, trial().scene.map, cc::projectGround(p, trial().scene.map));
  EXPECT_EQ(t.canopyThresholdM, 0.25);
  EXPECT_EQ(t.plots.at(1).confidence, 0.5);
  EXPECT_TRUE(std::isnan(t.plots.at(3).confidence));
  // A confidence list of another size is refused, naming the file.
  nlohmann::json j = nlohmann::json::parse(text);
  j["confidence"].erase(0);
  EXPECT_EQ(cc::test::errorKindOf([&] { cc::plotGridFromJson(j.dump(), "g.json"); }), cc::ErrorKind::Input);
  j = nlohmann::json::parse(text);
  j["version"] = 3;
  EXPECT_EQ(cc::test::errorKindOf([&] { cc::plotGridFromJson(j.dump(), "g.json"); }), cc::ErrorKind::Input);
}

TEST(ProjectTables, TreeNotesFollowTheirTreeIntoCoresOrder) {
  cc::OrchardParams op;
  op.common.points = 40000;
  op.treesPerFurrow = 3;
  const cc::OrchardScene o = cc::makeOrchard(op);
  cc::Project p;
  // Created furrow 2 first: core's table lists furrow 1 first, and each row keeps its own tree's note.
  for (int f : {2, 1})
    for (const cc::TreeTruth& t : o.trees)
      if (t.furrow == f) {
        cc::TreeMark m;
        m.furrow = f, m.centre = t.centre, m.radiusM = t.crownDiameterM / 2;
        m.note = "F" + std::to_string(f) + "T" + std::to_string(t.tree);
        p.trees.push_back(m);
      }
  p.zref.mode = ZRef::Mode::Level, p.zref.levelZ = o.groundZ;
  const cc::TreesTable t =
      cc::projectTrees(p, o.map, cc::XYGridIndex(o.map), cc::projectGround(p, o.map).model);
  ASSERT_EQ(t.result.trees.size(), 6u);
  for (size_t r = 0; r < t.result.trees.size(); ++r) {
    const cc::TreeResult& tr = t.result.trees[r];
    EXPECT_EQ(t.notes[r].note, "F" + std::to_string(tr.furrow) + "T" + std::to_string(tr.tree));
    EXPECT_EQ(p.trees[size_t(t.projectIndex[r])].note, t.notes[r].note);
    for (const cc::TreeTruth& truth : o.trees)
      if (truth.furrow == tr.furrow && truth.tree == tr.tree) EXPECT_NEAR(tr.canopyHeightM, truth.heightM, 0.1);
  }
  EXPECT_EQ(t.result.trees.front().furrow, 1);
  const std::string csv = cc::treesCsv(t, cc::TableDigits{});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "furrow,tree,x,y,radius,canopy_height,crown_diameter,crown_diameter_points,tree_to_tree,annotations,note,"
            "flag");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
}

TEST(CsvFormat, FieldsAreQuotedOnlyWhenTheyMustBe) {
  EXPECT_EQ(cc::csvField("lodging"), "lodging");
  EXPECT_EQ(cc::csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(cc::csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(cc::csvField("line\rbreak"), "\"line\rbreak\"");  // a lone CR ends a line for many readers
  EXPECT_EQ(cc::csvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(cc::csvNumber(1.23456, 3), "1.235");
  EXPECT_EQ(cc::csvNumber(-0.5, 0), "-0");  // printf's rounding, as every table always wrote it
  EXPECT_EQ(cc::csvNumber(NAN, 4), "");
  EXPECT_EQ(cc::csvNumber(INFINITY, 4), "");
  EXPECT_EQ(cc::csvTable({"a", "b,c"}, {{"1", ""}, {"x\"y", "2"}}), "a,\"b,c\"\n1,\n\"x\"\"y\",2\n");
}

// Files saved by earlier versions (tests/data, written by hand from the schema of the time) keep opening with every
// field as it was, and saving them again writes the same version.
TEST(ProjectFiles, SchemaOneAndTwoFilesStillOpen) {
  for (int version : {1, 2}) {
    SCOPED_TRACE(version);
    const cc::Project p =
        cc::loadProject(std::string(CC_TEST_DATA_DIR) + "/project_schema" + std::to_string(version) + ".cropcloud");
    EXPECT_EQ(p.mapPaths, (std::vector<std::string>{"maps/week1.las", "/data/week3.las"}));
    const std::vector<std::string> units = version == 2 ? std::vector<std::string>{"mm", "mm"} : std::vector<std::string>{};
    EXPECT_EQ(p.mapUnits, units);
    EXPECT_EQ(p.offset, Eigen::Vector3d(500000, 5000000, 100));
    ASSERT_EQ(p.zref.mode, ZRef::Mode::Points);
    ASSERT_EQ(p.zref.points.size(), 3u);
    EXPECT_EQ(p.zref.points[2], Eigen::Vector3d(500004, 5000009.5, 100.0625));
    EXPECT_EQ(p.fieldGround, "auto");
    ASSERT_EQ(p.trees.size(), 3u);
    EXPECT_EQ(p.trees[1].note, "dead branch");
    EXPECT_TRUE(p.trees[1].flagged);
    EXPECT_EQ(p.trees[2].furrow, 2);
    EXPECT_EQ(p.trees[2].radiusM, 1.5);
    EXPECT_EQ(p.activeFurrow, 2);
    const cc::PlotGrid g = cc::plotGridFromJson(p.plotGridJson);
    EXPECT_EQ(g.rows * g.cols, 6);
    EXPECT_FALSE(g.isEnabled(1, 2));
    EXPECT_EQ(g.nudge(0, 1), Eigen::Vector2d(0.25, -0.125));
    EXPECT_EQ(g.numbering, cc::PlotNumbering::RowMajor);
    EXPECT_TRUE(g.confidence.empty());
    ASSERT_EQ(p.selections.size(), 2u);
    EXPECT_TRUE(p.selections[0].routine.heights);
    EXPECT_EQ(p.selections[0].routine.clustering, cc::SelectionClustering::Euclidean);
    EXPECT_EQ(p.selections[0].routine.percentiles, (std::vector<double>{50, 99}));
    EXPECT_FALSE(p.selections[1].routine.any());
    ASSERT_EQ(p.annotations.size(), 1u);
    EXPECT_EQ(p.annotations[0].label, "lodging");
    EXPECT_TRUE(p.plotNotes.at("R02C02").flagged);
    EXPECT_EQ(p.parameters.at("canopy_min_height_m"), 0.5);
    EXPECT_EQ(p.mapDates, (std::vector<std::string>{"2024-05-15", "2024-05-29"}));
    EXPECT_EQ(p.growthRegion.size(), 3u);
    ASSERT_EQ(p.mapHandHeightsM.size(), 2u);
    EXPECT_EQ(p.mapHandHeightsM[0], 0.48);
    EXPECT_TRUE(std::isnan(p.mapHandHeightsM[1]));
    ASSERT_EQ(p.mapTransforms.size(), 2u);
    EXPECT_TRUE(p.mapTransforms[0].isIdentity());
    EXPECT_EQ(p.mapTransforms[1](1, 3), -0.25);
    const std::string again = cc::projectToJson(p);
    EXPECT_EQ(nlohmann::json::parse(again)["schema_version"], version);
    EXPECT_EQ(cc::projectToJson(cc::projectFromJson(again, "again")), again);
  }
}

TEST(ProjectTables, MapPathsAreReadFromTheProjectFolder) {
  EXPECT_EQ(cc::resolveProjectPath("maps/a.las", "/data/trial/p.cropcloud"), "/data/trial/maps/a.las");
  EXPECT_EQ(cc::resolveProjectPath("../a.las", "/data/trial/p.cropcloud"), "/data/a.las");
  EXPECT_EQ(cc::resolveProjectPath("/elsewhere/a.las", "/data/trial/p.cropcloud"), "/elsewhere/a.las");
  EXPECT_EQ(cc::resolveProjectPath("a.las", ""), (std::filesystem::current_path() / "a.las").string());
}

}  // namespace
