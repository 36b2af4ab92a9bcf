// Per-plot extraction on hand-made maps (every expected number computed by hand), QA flags, design join, exports.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cropcloud/error.h"
#include "cropcloud/plots.h"

namespace cc {
namespace {

// Two cells, 2 m x 1 m, 3 m apart along x, at (1000, 2000); ground at z = 50. Cell 1 holds 10 plant points at
// 0.1 ... 1.0 m and ground points; cell 2 only ground; one plant point lies between the boxes.
struct Fixture {
  Map map;
  PlotGrid grid;
  GroundModel ground;
  size_t groundInCell1 = 0;
};

Fixture fixture(double fieldGroundError = 0) {
  std::vector<Eigen::Vector3d> pts;
  Fixture f;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j) {
      pts.emplace_back(1000.05 + 0.1 * i, 2000.05 + 0.1 * j, 50.0);
      pts.emplace_back(1003.05 + 0.1 * i, 2000.05 + 0.1 * j, 50.0);
      ++f.groundInCell1;
    }
  for (int k = 1; k <= 10; ++k) pts.emplace_back(1000.1 + 0.15 * k, 2000.5, 50.0 + 0.1 * k);
  pts.emplace_back(1002.5, 2000.5, 53.0);
  f.map = mapFromOriginal(pts);
  f.ground = planeModel({0, 0, 1}, -(50.0 + fieldGroundError - f.map.offset.z()), "zref");
  f.grid.origin = {1000, 2000};
  f.grid.plotLengthM = 2, f.grid.plotWidthM = 1, f.grid.colPitchM = 3, f.grid.rowPitchM = 2;
  f.grid.rows = 1, f.grid.cols = 2;
  return f;
}

PlotMeasureParams params() {
  PlotMeasureParams p;
  p.canopyThresholdM = 0.35;
  return p;
}

TEST(PlotsMeasure, HeightsOfABoxByHand) {
  const Fixture f = fixture();
  const PlotTable t = measurePlots(f.map, f.grid, f.ground, params());
  ASSERT_EQ(t.plots.size(), 2u);
  const PlotMeasurement& a = t.plots[0];
  EXPECT_EQ(a.cell.id, "R01C01");
  EXPECT_EQ(a.nPoints, f.groundInCell1 + 10);
  EXPECT_EQ(a.nCanopyPoints, 7u);  // 0.4 ... 1.0
  EXPECT_NEAR(a.groundZ, 50.0, 1e-4);
  EXPECT_NEAR(a.hMax, 1.0, 1e-4);
  EXPECT_NEAR(a.hMean, 0.55, 1e-4);
  ASSERT_EQ(a.hPercentiles.size(), 7u);
  EXPECT_NEAR(a.hPercentiles[0], 0.55, 1e-4);  // p50: rank 4.5 of 10 -> between 0.5 and 0.6
  EXPECT_NEAR(a.hPercentiles[2], 0.91, 1e-4);  // p90: rank 8.1 -> 0.9 + 0.1 * 0.1
  EXPECT_NEAR(a.groundResidualM, 0.0, 1e-4);
  EXPECT_FALSE(a.empty);
  const PlotMeasurement& b = t.plots[1];
  EXPECT_TRUE(b.empty);
  EXPECT_TRUE(std::isnan(b.hMax));
  EXPECT_EQ(b.nPoints, f.groundInCell1);
  EXPECT_NEAR(a.canopyCover, 7.0 / double(a.nPoints), 1e-12);
  EXPECT_FALSE(a.touching || a.overlapping || b.touching || b.overlapping);
}

TEST(PlotsMeasure, PlotPlaneCorrectsAFieldModelOffByFiveCentimetres) {
  const Fixture f = fixture(-0.05);
  PlotMeasureParams p = params();
  const PlotTable own = measurePlots(f.map, f.grid, f.ground, p);
  EXPECT_NEAR(own.plots[0].hMax, 1.0, 1e-4);
  EXPECT_NEAR(own.plots[0].groundZ, 50.0, 1e-4);
  p.groundMode = PlotGroundMode::FieldModel;
  const PlotTable field = measurePlots(f.map, f.grid, f.ground, p);
  EXPECT_NEAR(field.plots[0].hMax, 1.05, 1e-4);
  EXPECT_NEAR(field.plots[0].groundZ, 49.95, 1e-4);
}

TEST(PlotsMeasure, NudgedBoxTakesItsNewPoints) {
  Fixture f = fixture();
  f.grid.normalise();
  f.grid.nudges[1] = {-2.5, 0};  // cell 2 now spans x 1000.5 .. 1002.5 and overlaps cell 1
  const PlotTable t = measurePlots(f.map, f.grid, f.ground, params());
  EXPECT_NEAR(t.plots[1].hMax, 3.0, 1e-4);  // the point at x 1002.5 sits on its edge
  EXPECT_TRUE(t.plots[0].overlapping);
  EXPECT_TRUE(t.plots[1].overlapping);
}

TEST(PlotsMeasure, TouchingNeighbours) {
  Fixture f = fixture();
  f.grid.colPitchM = 2.01;
  const PlotTable t = measurePlots(f.map, f.grid, f.ground, params());
  EXPECT_TRUE(t.plots[0].touching);
  EXPECT_FALSE(t.plots[0].overlapping);
}

TEST(PlotsMeasure, BadPercentileIsAUsageError) {
  const Fixture f = fixture();
  PlotMeasureParams p = params();
  p.percentiles = {50, 101};
  EXPECT_THROW(measurePlots(f.map, f.grid, f.ground, p), Error);
}

TEST(PlotsDesign, JoinByPlotIdNotByOrder) {
  const Fixture f = fixture();
  PlotTable t = measurePlots(f.map, f.grid, f.ground, params());
  const TrialDesign d = parseTrialDesign(
      "rep,entry,plot_id,germplasm,check\n1,7,r01c02,\"Jaypee, sel.\",0\n2,9,R05C05,Other,1\n1,3,R01C01,Massey,1\n",
      "design.csv");
  const DesignJoinReport rep = joinDesign(t, d);
  EXPECT_EQ(rep.matched, 2u);
  EXPECT_EQ(rep.unmatchedDesignKeys, std::vector<std::string>{"R05C05"});
  EXPECT_TRUE(rep.plotsWithoutDesign.empty());
  EXPECT_EQ(t.designColumns, (std::vector<std::string>{"rep", "entry", "germplasm", "check"}));
  EXPECT_EQ(t.plots[0].design, (std::vector<std::string>{"1", "3", "Massey", "1"}));
  EXPECT_EQ(t.plots[1].design, (std::vector<std::string>{"1", "7", "Jaypee, sel.", "0"}));
  const std::string wide = plotTableWideCsv(t);
  EXPECT_NE(wide.find(",1,7,\"Jaypee, sel.\",0\n"), std::string::npos);
}

TEST(PlotsDesign, JoinByRowAndColReportsUnmatchedPlots) {
  const Fixture f = fixture();
  PlotTable t = measurePlots(f.map, f.grid, f.ground, params());
  const DesignJoinReport rep = joinDesign(t, parseTrialDesign("col,row,name\n2,1,B\n", "d.csv"));
  EXPECT_EQ(rep.matched, 1u);
  EXPECT_EQ(rep.plotsWithoutDesign, std::vector<std::string>{"R01C01"});
  EXPECT_EQ(t.plots[1].design, std::vector<std::string>{"B"});
  EXPECT_EQ(t.plots[0].design, std::vector<std::string>{""});
}

TEST(PlotsDesign, BadDesignsAreInputErrors) {
  PlotTable t;
  EXPECT_THROW(parseTrialDesign("rep,entry\n1,2\n", "d.csv"), Error);         // no key
  EXPECT_THROW(parseTrialDesign("plot_id,rep\nR01C01,1,9\n", "d.csv"), Error);  // ragged
  EXPECT_THROW(parseTrialDesign("row,col,rep\nx,1,1\n", "d.csv"), Error);       // not a number
  EXPECT_THROW(joinDesign(t, parseTrialDesign("plot_id,rep\nR01C01,1\nr01c01,2\n", "d.csv")), Error);  // dup
}

TEST(PlotsExport, WideLongAndGeoJson) {
  const Fixture f = fixture();
  PlotTable t = measurePlots(f.map, f.grid, f.ground, params());
  const std::string wide = plotTableWideCsv(t);
  EXPECT_EQ(wide.substr(0, wide.find('\n')),
            "plot_id,row,col,plot_number,center_x,center_y,n_points,n_canopy_points,ground_z,h_max,h_mean,h_p50,"
            "h_p75,h_p90,h_p95,h_p97_5,h_p99,h_p99_5,empty,low_density,density_per_m2,canopy_cover,"
            "ground_residual,touching,overlapping,confidence");
  EXPECT_NE(wide.find("R01C01,1,1,1,1001.000,2000.500,"), std::string::npos);
  const std::string lng = plotTableLongCsv(t);
  EXPECT_EQ(lng.substr(0, lng.find('\n')), "plot_id,trait,value,unit,method");
  EXPECT_NE(lng.find("R01C01,h_p50,0.5500,m,"), std::string::npos);
  EXPECT_EQ(lng.find("R01C02,h_p50"), std::string::npos) << "an empty plot has no height observation";
  const auto gj = nlohmann::json::parse(plotTableGeoJson(t));
  ASSERT_EQ(gj["features"].size(), 2u);
  const auto& f0 = gj["features"][0];
  EXPECT_EQ(f0["properties"]["plot_id"], "R01C01");
  EXPECT_EQ(f0["properties"]["plot_number"], 1);
  const auto& ring = f0["geometry"]["coordinates"][0];
  ASSERT_EQ(ring.size(), 5u);
  EXPECT_EQ(ring[0], ring[4]);
  EXPECT_NEAR(ring[2][0].get<double>(), 1002.0, 1e-9);
  EXPECT_NEAR(ring[2][1].get<double>(), 2001.0, 1e-9);
}

}  // namespace
}  // namespace cc
