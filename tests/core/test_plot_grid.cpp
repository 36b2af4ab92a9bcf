// PlotGrid: polygons in the original frame (hand-computed), numbering, nudges, ids, JSON round trip and errors.
#include <gtest/gtest.h>

#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/plot_grid.h"

namespace cc {
namespace {

PlotGrid smallGrid() {
  PlotGrid g;
  g.origin = {500000.123, 5000000.456};
  g.angleRad = M_PI / 2;  // plot length along +y, rows advance along -x
  g.plotLengthM = 4, g.plotWidthM = 1.5, g.colPitchM = 5, g.rowPitchM = 2;
  g.rows = 2, g.cols = 3;
  return g;
}

TEST(PlotGrid, PolygonsInOriginalFrame) {
  const std::vector<PlotCell> cells = plotCells(smallGrid());
  ASSERT_EQ(cells.size(), 6u);
  // Cell R02C03: u from 10 to 14 (along +y), v from 2 to 3.5 (along -x).
  const PlotCell& c = cells[5];
  EXPECT_EQ(c.id, "R02C03");
  EXPECT_NEAR(c.corners[0].x(), 500000.123 - 2.0, 1e-6);
  EXPECT_NEAR(c.corners[0].y(), 5000000.456 + 10.0, 1e-6);
  EXPECT_NEAR(c.corners[2].x(), 500000.123 - 3.5, 1e-6);
  EXPECT_NEAR(c.corners[2].y(), 5000000.456 + 14.0, 1e-6);
  EXPECT_NEAR(c.centre.x(), 500000.123 - 2.75, 1e-6);
  EXPECT_NEAR(c.centre.y(), 5000000.456 + 12.0, 1e-6);
  // Counter-clockwise: positive shoelace area equal to length * width.
  double a = 0;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d p = c.corners[k] - c.centre, q = c.corners[(k + 1) % 4] - c.centre;
    a += p.x() * q.y() - q.x() * p.y();
  }
  EXPECT_NEAR(0.5 * a, 6.0, 1e-6);
}

TEST(PlotGrid, SerpentineAndRowMajorNumbering) {
  PlotGrid g = smallGrid();
  auto numbers = [&] {
    std::vector<int> n;
    for (const PlotCell& c : plotCells(g)) n.push_back(c.plotNumber);
    return n;
  };
  g.numbering = PlotNumbering::RowMajor;
  EXPECT_EQ(numbers(), (std::vector<int>{1, 2, 3, 4, 5, 6}));
  g.numbering = PlotNumbering::Serpentine;
  EXPECT_EQ(numbers(), (std::vector<int>{1, 2, 3, 6, 5, 4}));
  g.startCorner = StartCorner::LastRowLastCol;
  EXPECT_EQ(numbers(), (std::vector<int>{4, 5, 6, 3, 2, 1}));
  g.numbering = PlotNumbering::RowMajor;
  g.startCorner = StartCorner::FirstRowLastCol;
  EXPECT_EQ(numbers(), (std::vector<int>{3, 2, 1, 6, 5, 4}));
  // A disabled cell gets no number and the others close up.
  g.startCorner = StartCorner::FirstRowFirstCol;
  g.normalise();
  g.enabled[1] = 0;
  EXPECT_EQ(numbers(), (std::vector<int>{1, 0, 2, 3, 4, 5}));
  const std::vector<PlotCell> en = enabledPlots(g);
  ASSERT_EQ(en.size(), 5u);
  EXPECT_EQ(en[1].id, "R01C03");
}

TEST(PlotGrid, NudgeMovesOnlyItsBox) {
  PlotGrid g = smallGrid();
  g.normalise();
  g.nudges[4] = {0.25, -0.5};
  const std::vector<PlotCell> moved = plotCells(g), plain = plotCells(smallGrid());
  for (size_t i = 0; i < moved.size(); ++i)
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d expect = plain[i].corners[k] + (i == 4 ? Eigen::Vector2d(0.25, -0.5) : Eigen::Vector2d::Zero());
      EXPECT_NEAR((moved[i].corners[k] - expect).norm(), 0, 1e-9);
    }
}

TEST(PlotGrid, IdsPadForLargeGrids) {
  EXPECT_EQ(plotId(3, 7, 14, 8), "R03C07");
  EXPECT_EQ(plotId(3, 7, 120, 8), "R003C007");
}

TEST(PlotGrid, JsonRoundTripKeepsEverythingExactly) {
  PlotGrid g = smallGrid();
  g.angleRad = 0.0698131700797732;
  g.numbering = PlotNumbering::RowMajor;
  g.startCorner = StartCorner::LastRowFirstCol;
  g.crs = "EPSG:32617";
  g.normalise();
  g.enabled[2] = 0;
  g.nudges[3] = {0.1, -0.0375};
  const PlotGrid h = plotGridFromJson(plotGridToJson(g));
  EXPECT_EQ(h.origin, g.origin);  // bit for bit: UTM-sized origins keep their millimetres
  EXPECT_EQ(h.angleRad, g.angleRad);
  EXPECT_EQ(h.plotLengthM, g.plotLengthM);
  EXPECT_EQ(h.rowPitchM, g.rowPitchM);
  EXPECT_EQ(h.rows, 2);
  EXPECT_EQ(h.cols, 3);
  EXPECT_EQ(h.numbering, PlotNumbering::RowMajor);
  EXPECT_EQ(h.startCorner, StartCorner::LastRowFirstCol);
  EXPECT_EQ(h.crs, "EPSG:32617");
  EXPECT_EQ(h.enabled, g.enabled);
  EXPECT_EQ(h.nudges, g.nudges);
}

TEST(PlotGrid, JsonErrorsNameTheProblem) {
  auto kindOf = [](const std::string& text) {
    try {
      plotGridFromJson(text, "g.json");
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), "g.json");
      return e.kind();
    }
    return ErrorKind::Cancelled;
  };
  EXPECT_EQ(kindOf("{"), ErrorKind::Input);
  EXPECT_EQ(kindOf("{\"type\": \"something\"}"), ErrorKind::Input);
  std::string good = plotGridToJson(smallGrid());
  std::string noRows = good;
  noRows.replace(noRows.find("\"rows\""), 6, "\"rowz\"");
  EXPECT_EQ(kindOf(noRows), ErrorKind::Input);
  std::string badId = good;
  badId.replace(badId.find("\"disabled\": []"), 14, "\"disabled\": [\"R09C01\"]");
  EXPECT_EQ(kindOf(badId), ErrorKind::Input);
  std::string negative = good;
  negative.replace(negative.find("\"plot_width_m\": 1.5"), 19, "\"plot_width_m\": -1.5");
  EXPECT_EQ(kindOf(negative), ErrorKind::Input);
}

TEST(PlotGrid, ValidationRejectsBadGrids) {
  PlotGrid g = smallGrid();
  g.rowPitchM = 0;
  EXPECT_THROW(validatePlotGrid(g), Error);
  g = smallGrid();
  g.origin.x() = NAN;
  EXPECT_THROW(validatePlotGrid(g), Error);
  g = smallGrid();
  g.enabled = {1, 1};
  EXPECT_THROW(validatePlotGrid(g), Error);
  EXPECT_THROW(parseNumbering("zigzag"), Error);
}

TEST(PlotGrid, CornersCsv) {
  const std::string csv = plotCornersCsv(smallGrid());
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "plot_id,row,col,plot_number,enabled,x1,y1,x2,y2,x3,y3,x4,y4");
  EXPECT_NE(csv.find("R01C01,1,1,1,1,500000.1230,5000000.4560,500000.1230,5000004.4560"), std::string::npos);
}

}  // namespace
}  // namespace cc
