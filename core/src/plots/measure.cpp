// The per-plot table of a grid (seed 000 sections 3.3.3 and 3.4): the enabled boxes measured as regions over their
// own ground (measureRegions, as `heights --regions` measures polygons), then the QA only a grid has.
#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/plots.h"
#include "plots/plot_geometry.h"
#include "plots/region_members.h"

namespace cc {
namespace {

void neighbourQa(const PlotGrid& g, double tol, std::vector<PlotMeasurement>& plots) {
  using plots_detail::convexIntersectionArea;
  auto box = [&](const PlotCell& c, double grow) {
    const Eigen::Vector2d u = gridAxisU(g), v = gridAxisV(g);
    const Eigen::Vector2d a = u * (0.5 * g.plotLengthM + grow), b = v * (0.5 * g.plotWidthM + grow);
    return std::vector<Eigen::Vector2d>{c.centre - a - b, c.centre + a - b, c.centre + a + b, c.centre - a + b};
  };
  for (size_t i = 0; i < plots.size(); ++i)
    for (size_t j = i + 1; j < plots.size(); ++j) {
      const PlotCell &a = plots[i].cell, &b = plots[j].cell;
      if (std::abs(a.row - b.row) > 1 && std::abs(a.col - b.col) > 1) {
        const double reach = g.plotLengthM + g.plotWidthM + 2 * tol;
        if ((a.centre - b.centre).norm() > reach) continue;
      }
      if (convexIntersectionArea(box(a, 0), box(b, 0)) > 1e-6) {
        plots[i].overlapping = plots[j].overlapping = true;
      } else if (convexIntersectionArea(box(a, 0.5 * tol), box(b, 0.5 * tol)) > 0) {
        plots[i].touching = plots[j].touching = true;
      }
    }
}

}  // namespace

PlotTable measurePlots(const Map& map, const PlotGrid& gridIn, const GroundModel& field,
                       const PlotMeasureParams& params, Progress& progress, const std::vector<double>& confidenceIn) {
  PlotGrid grid = gridIn;
  validatePlotGrid(grid);
  grid.normalise();
  // The detection's own canopy threshold and confidence when the grid carries them and the caller gives none.
  PlotMeasureParams p = params;
  if (!(p.canopyThresholdM > 0)) p.canopyThresholdM = grid.canopyThresholdM;
  const std::vector<double>& confidence = confidenceIn.empty() ? grid.confidence : confidenceIn;
  if (!confidence.empty() && confidence.size() != grid.cellCount())
    throwUsage("plot heights", "confidence must have rows*cols entries");
  PlotTable t;
  t.percentiles = p.percentiles;
  t.groundMethod = field.method + (p.groundMode == PlotGroundMode::PlotPlane ? "+plot-plane" : "");
  t.crs = grid.crs.empty() ? map.crs : grid.crs;
  t.canopyThresholdM = p.canopyThresholdM > 0 ? p.canopyThresholdM : 0.0;
  const std::vector<PlotCell> cells = enabledPlots(grid);
  RegionHeights heights = measureRegions(map, plots_detail::plotRegions(cells), field, p, progress);
  t.notes = std::move(heights.notes);
  t.plots.resize(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    PlotMeasurement& m = t.plots[i];
    static_cast<RegionMeasurement&>(m) = std::move(heights.regions[i]);
    m.cell = cells[i];
    m.densityPerM2 = double(m.nPoints) / (grid.plotLengthM * grid.plotWidthM);
    m.empty = m.nCanopyPoints == 0;
    const size_t k = size_t(m.cell.row - 1) * grid.cols + size_t(m.cell.col - 1);
    if (!confidence.empty()) m.confidence = confidence[k];
  }
  std::vector<double> dens;
  for (const auto& m : t.plots)
    if (!m.empty) dens.push_back(m.densityPerM2);
  if (!dens.empty()) {
    std::nth_element(dens.begin(), dens.begin() + long(dens.size() / 2), dens.end());
    const double median = dens[dens.size() / 2];
    for (auto& m : t.plots) m.lowDensity = m.densityPerM2 < p.lowDensityFraction * median;
  }
  neighbourQa(grid, p.touchToleranceM, t.plots);
  return t;
}

}  // namespace cc
