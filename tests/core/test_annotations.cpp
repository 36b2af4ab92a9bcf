// Annotations: the overlap rule, which plots and trees each annotation falls on (hand-placed shapes on a hand-made
// grid, truth worked out on paper), the table columns, the project file and the GeoJSON export.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cropcloud/annotations.h"
#include "cropcloud/error.h"
#include "cropcloud/plots.h"

namespace {

const Eigen::Vector2d kUtm(500000.0, 5000000.0);

cc::Ring box(double x0, double y0, double x1, double y1) {
  return {kUtm + Eigen::Vector2d(x0, y0), kUtm + Eigen::Vector2d(x1, y0), kUtm + Eigen::Vector2d(x1, y1),
          kUtm + Eigen::Vector2d(x0, y1)};
}
cc::Annotation marker(double x, double y, const std::string& label) {
  cc::Annotation a;
  a.kind = "marker";
  a.label = label;
  a.vertices = {kUtm + Eigen::Vector2d(x, y)};
  return a;
}
cc::Annotation polygon(const cc::Ring& r, const std::string& label) {
  cc::Annotation a;
  a.kind = "polygon";
  a.label = label;
  a.vertices = r;
  return a;
}

// 2 rows x 3 cols of 4 m x 2 m plots at pitches 5 m (along x) and 3 m (along y): cell (r, c) spans
// x in [5c, 5c + 4], y in [3r, 3r + 2] from the origin.
cc::PlotGrid grid() {
  cc::PlotGrid g;
  g.origin = kUtm;
  g.plotLengthM = 4, g.plotWidthM = 2, g.colPitchM = 5, g.rowPitchM = 3;
  g.rows = 2, g.cols = 3;
  g.numbering = cc::PlotNumbering::RowMajor;
  return g;
}

TEST(Annotations, OverlapAreaOfSquaresAndOfAConcaveShape) {
  EXPECT_NEAR(cc::overlapArea(box(0, 0, 2, 2), box(1, 1, 3, 3)), 1.0, 1e-6);
  EXPECT_NEAR(cc::overlapArea(box(0, 0, 2, 2), box(5, 5, 6, 6)), 0.0, 1e-9);
  // An L (area 7) clipped by [0.5, 2]^2: the clip's 2.25 m^2 less the unit square [1, 2]^2 outside the L.
  cc::Ring l;
  for (auto [x, y] : {std::pair{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}}) l.push_back(kUtm + Eigen::Vector2d(x, y));
  EXPECT_NEAR(std::abs(cc::ringArea(l)), 7.0, 1e-6);
  EXPECT_NEAR(cc::overlapArea(l, box(0.5, 0.5, 2, 2)), 1.25, 1e-6);
  // Orientation of either ring does not matter.
  cc::Ring cw(l.rbegin(), l.rend());
  cc::Ring clipCw = box(0.5, 0.5, 2, 2);
  std::reverse(clipCw.begin(), clipCw.end());
  EXPECT_NEAR(cc::overlapArea(cw, clipCw), 1.25, 1e-6);
}

TEST(Annotations, MarkersAndPolygonsFallOnThePlotsWorkedOutByHand) {
  cc::PlotGrid g = grid();
  g.normalise();
  g.nudges[1 * 3 + 2] = Eigen::Vector2d(0, 0.5);  // R02C03 moved 0.5 m up: y in [3.5, 5.5]
  const std::vector<cc::PlotCell> cells = cc::plotCells(g);
  ASSERT_EQ(cells.size(), 6u);
  const std::vector<cc::Annotation> a{
      marker(1, 1, "lodging"),              // 0: in R01C01
      marker(6, 4, "flooded"),              // 1: in R02C02
      marker(4.5, 1, "stray"),              // 2: in the alley between R01C01 and R01C02
      polygon(box(0, 0, 6.5, 2), "weeds"),  // 3: covers R01C01 (8 of 8 m^2); 3 of R01C02's 8 m^2 < half
      polygon(box(13, 3.7, 14.5, 4.7), "missing plants"),  // 4: 1.5 m^2, 1 m^2 inside nudged R02C03 >= half
      polygon(box(13, 5.2, 15, 7.2), "gap"),               // 5: 4 m^2, 0.3 m^2 inside R02C03 < half
      marker(12, 3.2, "before nudge"),      // 6: in R02C03's un-nudged box only
  };
  const auto on = cc::annotationsOnPlots(a, cells);
  auto at = [&](const std::string& id) {
    for (size_t c = 0; c < cells.size(); ++c)
      if (cells[c].id == id) return on[c];
    ADD_FAILURE() << id;
    return std::vector<int>{};
  };
  EXPECT_EQ(at("R01C01"), (std::vector<int>{0, 3}));
  EXPECT_EQ(at("R01C02"), (std::vector<int>{}));
  EXPECT_EQ(at("R01C03"), (std::vector<int>{}));
  EXPECT_EQ(at("R02C01"), (std::vector<int>{}));
  EXPECT_EQ(at("R02C02"), (std::vector<int>{1}));
  EXPECT_EQ(at("R02C03"), (std::vector<int>{4}));
}

TEST(Annotations, RotatedGridCellsFollowTheirBoxes) {
  cc::PlotGrid g = grid();
  g.angleRad = M_PI / 2;  // u along +y, v along -x: cell (r, c) spans y in [5c, 5c+4], x in [-3r-2, -3r]
  const auto cells = cc::plotCells(g);
  const auto on = cc::annotationsOnPlots({marker(-1, 6, "a"), marker(1, 6, "b"), marker(-4, 11, "c")}, cells);
  for (size_t c = 0; c < cells.size(); ++c) {
    const std::vector<int> want = cells[c].id == "R01C02" ? std::vector<int>{0}
                                  : cells[c].id == "R02C03" ? std::vector<int>{2}
                                                            : std::vector<int>{};
    EXPECT_EQ(on[c], want) << cells[c].id;
  }
}

TEST(Annotations, TreesGetWhatFallsOnTheirCanopyDisc) {
  cc::TreeMark t;
  t.centre = kUtm;
  t.radiusM = 2;
  const std::vector<cc::Annotation> a{
      marker(1.9, 0, "near rim"), marker(2.1, 0, "outside"),
      polygon(box(-1, -1, 1, 1), "inside"),    // 4 m^2, all inside the disc
      polygon(box(1.5, -0.5, 5, 0.5), "edge"),  // 3.5 m^2, under 0.5 m^2 inside the disc
  };
  const auto on = cc::annotationsOnTrees(a, {t});
  ASSERT_EQ(on.size(), 1u);
  EXPECT_EQ(on[0], (std::vector<int>{0, 2}));
}

TEST(Annotations, ColumnsListDistinctLabelsAndTheItemsOwnNote) {
  const std::vector<cc::Annotation> a{marker(0, 0, "lodging"), marker(0, 0, ""), marker(0, 0, "flooded"),
                                      marker(0, 0, "lodging")};
  const cc::AnnotationColumns c = cc::annotationColumns(a, {0, 1, 2, 3}, cc::ItemNote{"check, again", true});
  EXPECT_EQ(c.labels, "lodging; flooded");
  EXPECT_EQ(c.note, "check, again");
  EXPECT_EQ(c.flag, "1");
  EXPECT_EQ(cc::annotationColumns(a, {}, {}).flag, "0");
}

TEST(Annotations, JoinedIntoThePlotTableAndItsWideCsv) {
  cc::Project p;
  p.annotations = {marker(1, 1, "lodging"), marker(6, 4, "flooded")};
  p.plotNotes["R02C02"] = cc::ItemNote{"reseeded", true};
  cc::PlotTable t;
  for (const cc::PlotCell& c : cc::enabledPlots(grid())) {
    cc::PlotMeasurement m;
    m.cell = c;
    t.plots.push_back(m);
  }
  cc::joinAnnotations(t, p);
  ASSERT_EQ(t.designColumns, (std::vector<std::string>{"annotations", "note", "flag"}));
  const std::string csv = cc::plotTableWideCsv(t);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.substr(header.size() - 22), ",annotations,note,flag");
  EXPECT_NE(csv.find("R01C01,1,1,1,"), std::string::npos);
  for (const cc::PlotMeasurement& m : t.plots) {
    const std::vector<std::string> want = m.cell.id == "R01C01"   ? std::vector<std::string>{"lodging", "", "0"}
                                          : m.cell.id == "R02C02" ? std::vector<std::string>{"flooded", "reseeded", "1"}
                                                                  : std::vector<std::string>{"", "", "0"};
    EXPECT_EQ(m.design, want) << m.cell.id;
  }
}

TEST(Annotations, ProjectFileKeepsThemAndOldFilesStillLoad) {
  cc::Project p;
  p.mapPaths = {"/data/field.las"};
  p.annotations = {marker(1.0015, 2.0025, "lodging"), polygon(box(0, 0, 3, 2), "flooded")};
  p.annotations[1].note = "after the storm";
  p.plotNotes["R01C02"] = cc::ItemNote{"resown", false};
  p.plotNotes["R01C03"] = cc::ItemNote{};  // empty: not kept
  cc::TreeMark t;
  t.centre = kUtm;
  t.note = "dead branch";
  t.flagged = true;
  p.trees = {t};
  const cc::Project q = cc::projectFromJson(cc::projectToJson(p), "test");
  ASSERT_EQ(q.annotations.size(), 2u);
  EXPECT_EQ(q.annotations[0].label, "lodging");
  EXPECT_NEAR(q.annotations[0].vertices[0].x(), 500001.0015, 1e-6);
  EXPECT_EQ(q.annotations[1].note, "after the storm");
  EXPECT_EQ(q.annotations[1].vertices.size(), 4u);
  EXPECT_EQ(q.plotNotes.size(), 1u);
  EXPECT_EQ(q.plotNotes.at("R01C02").note, "resown");
  EXPECT_EQ(q.trees.at(0).note, "dead branch");
  EXPECT_TRUE(q.trees.at(0).flagged);

  const cc::Project old = cc::projectFromJson(
      R"({"schema_version": 1, "maps": ["a.las"], "trees": [{"furrow": 1, "centre": [1, 2], "radius_m": 1.5}]})",
      "old");
  EXPECT_TRUE(old.plotNotes.empty());
  EXPECT_EQ(old.trees.at(0).note, "");
  EXPECT_FALSE(old.trees.at(0).flagged);

  EXPECT_THROW(cc::projectFromJson(R"({"schema_version": 1, "annotations": [{"kind": "polygon", "vertices": [[0, 0]]}]})",
                                   "bad"),
               cc::Error);
  EXPECT_THROW(cc::projectFromJson(R"({"schema_version": 1, "plot_notes": {"R01C01": {"flagged": "yes"}}})", "bad"),
               cc::Error);
}

TEST(Annotations, GeoJsonHasPointsAndClosedPolygonsInTheOriginalFrame) {
  std::vector<cc::Annotation> a{marker(1.0015, 2.0025, "lodging"), polygon(box(0, 0, 3, 2), "flooded")};
  a[1].note = "after the storm";
  const auto j = nlohmann::json::parse(cc::annotationsGeoJson(a, "EPSG:32633"));
  EXPECT_EQ(j["type"], "FeatureCollection");
  EXPECT_EQ(j["crs"]["properties"]["name"], "EPSG:32633");
  ASSERT_EQ(j["features"].size(), 2u);
  const auto& m = j["features"][0];
  EXPECT_EQ(m["geometry"]["type"], "Point");
  EXPECT_NEAR(m["geometry"]["coordinates"][0].get<double>(), 500001.0015, 1e-6);
  EXPECT_NEAR(m["geometry"]["coordinates"][1].get<double>(), 5000002.0025, 1e-6);
  EXPECT_EQ(m["properties"]["label"], "lodging");
  EXPECT_EQ(m["properties"]["id"], 1);
  const auto& poly = j["features"][1];
  EXPECT_EQ(poly["geometry"]["type"], "Polygon");
  const auto& ring = poly["geometry"]["coordinates"][0];
  ASSERT_EQ(ring.size(), 5u);
  EXPECT_EQ(ring[0], ring[4]);
  EXPECT_EQ(poly["properties"]["note"], "after the storm");
}

TEST(Annotations, UnusableAnnotationsAreRefused) {
  cc::Annotation a = marker(0, 0, "x");
  a.vertices.push_back(a.vertices[0]);
  EXPECT_THROW(cc::validateAnnotation(a), cc::Error);
  EXPECT_THROW(cc::validateAnnotation(polygon({kUtm, kUtm + Eigen::Vector2d(1, 0)}, "x")), cc::Error);
  EXPECT_THROW(cc::validateAnnotation(polygon({kUtm, kUtm + Eigen::Vector2d(1, 0), kUtm + Eigen::Vector2d(2, 0)}, "x")),
               cc::Error);
  cc::Annotation n = marker(0, 0, "x");
  n.vertices[0].x() = std::nan("");
  EXPECT_THROW(cc::validateAnnotation(n), cc::Error);
  cc::Annotation k = marker(0, 0, "x");
  k.kind = "line";
  EXPECT_THROW(cc::validateAnnotation(k), cc::Error);
  EXPECT_NO_THROW(cc::validateAnnotation(polygon(box(0, 0, 1, 1), "x")));
}

}  // namespace
