// cc::PlotGrid: the plot layout of a row-crop trial as a plain, serialisable value (seed 000 section 3.3.3: a grid
// of equal oriented boxes laid over the field; the thesis set it by hand, cropcloud fits it and lets the user edit
// it). All coordinates are in the map's ORIGINAL frame (doubles, UTM-sized values keep millimetres).
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "cropcloud/progress.h"

namespace cc {
struct Map;

enum class PlotNumbering { RowMajor, Serpentine };
// Where plot number 1 is, in grid terms: the corner at (row 1 | row R, col 1 | col C).
enum class StartCorner { FirstRowFirstCol, FirstRowLastCol, LastRowFirstCol, LastRowLastCol };

// Geometry: the grid frame has its u axis along the plot length (angleRad from +x, counter-clockwise) and its v axis
// 90° counter-clockwise from u. Cell (row r, col c), 0-based, spans u in [c*colPitchM, c*colPitchM + plotLengthM]
// and v in [r*rowPitchM, r*rowPitchM + plotWidthM] measured from origin; its box is then moved by its nudge.
// Rows are therefore lines of plots along u; columns advance along u. Row/column labels (R03C07) always count from
// the origin corner; the numbering and start corner only decide the running plot_number.
struct PlotGrid {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // original frame: corner (u=0, v=0) of cell R01C01's box
  double angleRad = 0;       // direction of the plot length axis, counter-clockwise from +x
  double plotLengthM = 0;    // box size along u
  double plotWidthM = 0;     // box size along v
  double colPitchM = 0;      // centre-to-centre distance of consecutive plots along u (length + alley)
  double rowPitchM = 0;      // centre-to-centre distance of consecutive rows along v (width + gap)
  int rows = 0, cols = 0;
  PlotNumbering numbering = PlotNumbering::Serpentine;  // field trials usually snake; row-major on request
  StartCorner startCorner = StartCorner::FirstRowFirstCol;
  std::vector<uint8_t> enabled;          // rows*cols, row-major (index r*cols+c); empty = every cell enabled
  std::vector<Eigen::Vector2d> nudges;   // rows*cols offsets in metres (original frame x, y); empty = none
  std::string crs;                       // the map's CRS (WKT/EPSG text) when known, for GeoJSON
  // What the detection that laid the grid found (seed 000 3.3), kept with it so the table measured from a saved grid
  // is the detection's own: its fixed canopy threshold (0 = the local rule decided) and each cell's confidence
  // (rows*cols, NaN = unknown; empty = none). A grid edited by hand has neither.
  double canopyThresholdM = 0;
  std::vector<double> confidence;

  size_t cellCount() const { return size_t(rows) * size_t(cols); }
  bool isEnabled(int row, int col) const;  // 0-based
  Eigen::Vector2d nudge(int row, int col) const;
  // Fills enabled/nudges to rows*cols (all enabled, zero nudges) when they are empty; throws Usage on a mismatch.
  void normalise();
};

// One plot of the grid: id "R03C07" (1-based row and column), running plot number (1.. over enabled cells in the
// grid's numbering; 0 for disabled cells), box corners counter-clockwise in the original frame.
struct PlotCell {
  std::string id;
  int row = 0, col = 0;  // 1-based
  int plotNumber = 0;
  bool enabled = true;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  std::array<Eigen::Vector2d, 4> corners;
};

// Throws Usage when the grid is not usable (non-finite values, sizes <= 0, rows or cols < 1, vectors of the wrong
// size). Plots larger than their pitch are allowed (they are reported as overlapping by the QA).
void validatePlotGrid(const PlotGrid& grid);
// "R03C07": zero-padded to two digits (three when the grid has more than 99 rows or columns).
std::string plotId(int row, int col, int rows, int cols);
// Every cell (enabled or not), row-major. Plot numbers follow grid.numbering and grid.startCorner.
std::vector<PlotCell> plotCells(const PlotGrid& grid);
// Only the enabled cells, in plot-number order.
std::vector<PlotCell> enabledPlots(const PlotGrid& grid);

// The grid frame, in the original frame (the geometry above). The lattice is the un-nudged boxes: its extent and
// centre ignore nudges, so a nudged box neither moves the grid's centre nor its rotation pivot.
Eigen::Vector2d gridAxisU(const PlotGrid& grid);    // (cos angle, sin angle): along the plot length
Eigen::Vector2d gridAxisV(const PlotGrid& grid);    // u turned 90 degrees counter-clockwise: across the rows
Eigen::Vector2d gridExtent(const PlotGrid& grid);   // ((cols-1)*colPitch + length, (rows-1)*rowPitch + width)
Eigen::Vector2d gridCentre(const PlotGrid& grid);   // origin + half the extent along u and v
// (u, v) of an original-frame point measured from the grid's origin along its axes.
Eigen::Vector2d gridCoordinates(const PlotGrid& grid, const Eigen::Vector2d& xy);
// The grid moved so that its centre is at centre (angle, sizes and nudges kept): what Lay grid does on a map.
PlotGrid centredGrid(PlotGrid grid, const Eigen::Vector2d& centre);
// The grid turned by deltaRad (counter-clockwise) about gridCentre; the angle stays in [-pi, pi]. Nudges are offsets
// in the map frame and turn with it, so each box keeps its place within the grid.
PlotGrid rotatedGrid(PlotGrid grid, double deltaRad);
// r*cols+c of the box (nudged; enabled or not) holding the original-frame point xy, -1 when none does. Boxes are
// closed, edges included to 1 um as core's plot membership; where boxes overlap the lowest r*cols+c wins.
int cellAt(const PlotGrid& grid, const Eigen::Vector2d& xy);
// Per map point: plotNumber - 1 of the enabled plot holding it, -1 outside every enabled plot. The membership is
// measurePlots' own (closed boxes, 1 um), so a label's points are exactly the points its table row counts, wherever
// a nudge put the box; a point in overlapping plots (which measurePlots counts in each) takes the lowest plot
// number. Independent of the thread count; throws Usage on an invalid grid, Cancelled through progress.
std::vector<int> plotLabels(const Map& map, const PlotGrid& grid, Progress& progress = noProgress());

// JSON (a self-describing object, "type": "cropcloud.plot_grid"; version 1, or 2 when it holds the detection's
// threshold or confidence, which a version-1 reader would drop) for the CLI's GRID.json and for the project file
// to embed verbatim. fromJson throws Input (naming source) on malformed or inconsistent documents.
std::string plotGridToJson(const PlotGrid& grid, int indent = 2);
PlotGrid plotGridFromJson(const std::string& text, const std::string& source = "plot grid");
PlotGrid readPlotGrid(const std::string& path);
void writePlotGrid(const PlotGrid& grid, const std::string& path);  // atomic

// CSV of the corners: plot_id,row,col,plot_number,enabled,x1,y1,...,x4,y4 (original frame, mm precision or better).
std::string plotCornersCsv(const PlotGrid& grid);
std::string_view numberingName(PlotNumbering n);
PlotNumbering parseNumbering(const std::string& name);  // "row-major" | "serpentine"; throws Usage
std::string_view startCornerName(StartCorner c);
StartCorner parseStartCorner(const std::string& name);  // "first-row-first-col" ...; throws Usage

}  // namespace cc
