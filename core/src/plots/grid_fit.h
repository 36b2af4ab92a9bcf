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
// Throws Processing when the profile has no periodicity.
AxisFit fitAxis(const std::vector<double>& coords, double binM, const char* axisName);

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
  std::vector<uint8_t> occupied;   // rows*cols row-major
  std::vector<size_t> counts;      // sampled canopy points in each cell's box
};
// The lattice and its occupied cells; rows/cols > 0 fix the window (the one with the most canopy is chosen).
// plotsPerUnsplitAxis > 1: when one axis has no gap that repeats (plots touching along it, or a single plot), its
// canopy is divided evenly into that many touching plots (what the caller's count says is there).
GridFit fitGrid(const std::vector<Eigen::Vector2d>& pts, double angleRad, double binM, double occupancyFraction,
                int rowsFixed, int colsFixed, int plotsPerUnsplitAxis = 1);
// A non-periodic axis divided evenly into n touching plots over its extent.
void splitAxis(AxisFit& axis, int n);
// Whether the grid's box size is doubtful: more than 15 % of the canopy points fall outside every box. k-means
// clusters cannot judge it: on 4 x 1.5 m plots with 0.4 m alleys their SSE optimum is squarish blobs spanning two
// rows, so their voted size is off by more than 25 % on correct fits.
bool boxSizeDoubtful(const GridFit& fit, const std::vector<Eigen::Vector2d>& canopy);

// Lattice cell of a point in the fit's frame, -1 when it lies outside every box.
int cellOfPoint(const GridFit& g, const Eigen::Vector2d& p);

}  // namespace cc::plots_detail
