// Fitting the plot grid to the canopy (the automation seed 000 section 3.3.3 asks for): the pitches, phases and box
// size along and across the rows are read from 1-D profiles of canopy points projected on the grid axes.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace cc::plots_detail {

// One axis: plot centres at centre0 + k * pitch; plots extentM long (half-maximum width of the folded profile).
struct AxisFit {
  double pitchM = 0, centre0 = 0, extentM = 0;
  double lo = 0, hi = 0;  // range of the projected points
  bool periodic = true;   // false: one plot along this axis, pitchM is a stand-in (1.5 x the extent)
};
// Throws Processing when there are too few points. mayRepeat false: one plot (or touching plots) along the axis,
// whatever the profile (the caller's count or rows/cols say so).
AxisFit fitAxis(const std::vector<double>& coords, double binM, const char* axisName, bool mayRepeat = true);

// Profile sharpness (sum of squared bin shares) of the points projected on both axes of a frame at angle.
double gridSharpness(const std::vector<Eigen::Vector2d>& pts, double angleRad, double binM);
// Best angle in [a0 - halfRange, a0 + halfRange]: a coarse scan then finer scans around the best.
double refineAngle(const std::vector<Eigen::Vector2d>& pts, double a0, double halfRangeRad, double stepRad,
                   double binM);

struct GridFit {
  double angleRad = 0;       // u axis = plot length
  AxisFit u, v;
  int rows = 0, cols = 0;    // along v, along u
  int firstRow = 0, firstCol = 0;  // lattice index of row 1 / col 1
  std::vector<uint8_t> occupied;   // rows*cols row-major: the cells kept as plots
  std::vector<uint8_t> hasCanopy;  // rows*cols: the cells holding canopy enough for a plot (occupancyFraction)
  std::vector<size_t> counts;      // sampled canopy points in each cell's box
};
struct GridFitOptions {
  double binM = 0.05;              // profile bin
  double occupancyFraction = 0.3;  // a cell holds a plot with at least this share of a full cell's canopy
  int rows = 0, cols = 0;          // > 0 (both): the window of the lattice, the one with the most canopy
  int expectedCount = 0;           // > 0: exactly this many cells are kept (see fitGrid)
  // > 1: an axis with no gap that repeats (plots touching along it, or a single plot) has its canopy divided evenly
  // into that many touching plots (what the caller's count or rows/cols say is there).
  int splitU = 1, splitV = 1;
};
// The lattice and its kept cells (`occupied`). Without rows/cols and count: the cells holding a plot, in the window
// spanning them. rows/cols given: every cell of that window (a cell with little canopy is a plot the user said is
// there). A count: the window spanning the plots, grown line by line towards the most canopy while it has fewer
// cells than the count (along axes with a pitch: periodic or split), then the count cells with the most canopy.
// rows = 1 or cols = 1, or a count of 1, make that axis (both, for a count of 1) one plot long.
GridFit fitGrid(const std::vector<Eigen::Vector2d>& pts, double angleRad, const GridFitOptions& options);
// A non-periodic axis divided evenly into n touching plots over its extent.
void splitAxis(AxisFit& axis, int n);
// Whether the grid's box size is doubtful: more than 15 % of the canopy points fall outside every box. k-means
// clusters cannot judge it: on 4 x 1.5 m plots with 0.4 m alleys their SSE optimum is squarish blobs spanning two
// rows, so their voted size is off by more than 25 % on correct fits.
bool boxSizeDoubtful(const GridFit& fit, const std::vector<Eigen::Vector2d>& canopy);

// Lattice cell of a point in the fit's frame, -1 when it lies outside every box.
int cellOfPoint(const GridFit& g, const Eigen::Vector2d& p);

}  // namespace cc::plots_detail
