// The grid frame (axes, extent, centre, moves and turns of a PlotGrid) and which box holds a point: the one copy of
// this maths that the plot grid tool, the Plots panel and the view's plot colouring use.
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/plot_grid.h"
#include "plots/region_members.h"

namespace cc {
namespace {

// A point this close outside a box edge is inside it (region_members.cpp's tolerance: boxes are closed).
constexpr double kEdgeM = 1e-6;

Eigen::Vector2d rotate(const Eigen::Vector2d& p, double a) {
  return {std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y()};
}

}  // namespace

Eigen::Vector2d gridAxisU(const PlotGrid& g) {
  return {std::cos(g.angleRad), std::sin(g.angleRad)};
}

Eigen::Vector2d gridAxisV(const PlotGrid& g) {
  return {-std::sin(g.angleRad), std::cos(g.angleRad)};
}

Eigen::Vector2d gridExtent(const PlotGrid& g) {
  return {(g.cols - 1) * g.colPitchM + g.plotLengthM, (g.rows - 1) * g.rowPitchM + g.plotWidthM};
}

Eigen::Vector2d gridCentre(const PlotGrid& g) {
  const Eigen::Vector2d e = gridExtent(g);
  return g.origin + 0.5 * e.x() * gridAxisU(g) + 0.5 * e.y() * gridAxisV(g);
}

Eigen::Vector2d gridCoordinates(const PlotGrid& g, const Eigen::Vector2d& xy) {
  const Eigen::Vector2d d = xy - g.origin;
  return {d.dot(gridAxisU(g)), d.dot(gridAxisV(g))};
}

PlotGrid centredGrid(PlotGrid g, const Eigen::Vector2d& centre) {
  const Eigen::Vector2d e = gridExtent(g);
  g.origin = centre - 0.5 * e.x() * gridAxisU(g) - 0.5 * e.y() * gridAxisV(g);
  return g;
}

PlotGrid rotatedGrid(PlotGrid g, double da) {
  const Eigen::Vector2d c = gridCentre(g);
  g.origin = c + rotate(g.origin - c, da);
  g.angleRad = std::remainder(g.angleRad + da, 2 * M_PI);
  for (Eigen::Vector2d& n : g.nudges) n = rotate(n, da);
  return g;
}

int cellAt(const PlotGrid& g, const Eigen::Vector2d& xy) {
  validatePlotGrid(g);
  const Eigen::Vector2d u = gridAxisU(g), v = gridAxisV(g);
  // Every box, in the grid frame: a nudge can carry a box any distance, so no cell is ruled out by its lattice place.
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const Eigen::Vector2d d = xy - g.origin - g.nudge(r, c);
      const double a = d.dot(u) - c * g.colPitchM, b = d.dot(v) - r * g.rowPitchM;
      if (a >= -kEdgeM && a <= g.plotLengthM + kEdgeM && b >= -kEdgeM && b <= g.plotWidthM + kEdgeM)
        return r * g.cols + c;
    }
  return -1;
}

std::vector<int> plotLabels(const Map& map, const PlotGrid& grid, Progress& progress) {
  const std::vector<PlotCell> plots = enabledPlots(grid);  // validates; plot-number order, so index k is number k+1
  const plots_detail::RegionMembers members =
      plots_detail::assignRegionMembers(map, plots_detail::plotRegions(plots), 0.0, 0, progress);
  std::vector<int> labels(map.size(), -1);
  // Highest plot number first, so the lowest one holding a point is written last.
  for (size_t k = plots.size(); k-- > 0;) {
    const uint32_t* idx = members.inside.of(k);
    for (size_t j = 0, n = members.inside.size(k); j < n; ++j) labels[idx[j]] = int(k);
  }
  progress.check(1.0, "points in plots");
  return labels;
}

}  // namespace cc
