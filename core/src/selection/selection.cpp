// analyseSelection: the points inside the polygon (less the outliers), their ground, heights, statistics and
// plants, through the single-plant pipeline `cropcloud-cli plants` runs (plants.h).
#include <cmath>
#include <string>

#include "cropcloud/error.h"
#include "cropcloud/geo.h"
#include "cropcloud/ground_quality.h"
#include "cropcloud/selection.h"

namespace cc {

PlantDetectionParams SelectionRoutine::plantParams() const {
  PlantDetectionParams p;
  p.clustering = clustering == SelectionClustering::KMeans ? PlantClustering::KMeans : PlantClustering::Euclidean;
  p.euclidean = euclidean;
  p.kmeans = kmeans;
  p.potHeightM = potHeightM;
  p.canopyMinHeightM = canopyMinHeightM;
  p.computeVolume = computeVolume;
  return p;
}

double SelectionRoutine::canopyThresholdM() const { return plantParams().canopyThresholdM(); }

SelectionResult analyseSelection(const Map& map, const std::vector<Eigen::Vector2d>& polygon,
                                 const SelectionRoutine& routine, const GroundModel* zref, Progress& progress) {
  if (polygon.size() < 3) throwUsage("selection", "a selection needs at least 3 vertices");
  if (!std::isfinite(routine.potHeightM) || routine.potHeightM < 0)
    throwUsage("pot height", "the pot height must be a finite value >= 0");
  if (!std::isfinite(routine.canopyMinHeightM)) throwUsage("min height", "the canopy threshold must be finite");
  SelectionResult r;
  progress.check(0.0, "points in the selection");
  r.points = pointsInPolygon(map, allIndices(map), Polygon{polygon, {}});
  if (r.points.empty())
    throwUsage("selection", "the selection holds no point of the map", "draw it over the points (top view)");
  if (routine.outliers.k > 0) {
    progress.check(0.02, "outliers");
    const size_t inside = r.points.size();
    r.points = removePlantOutliers(map, r.points, routine.outliers, progress);
    r.outliersRemoved = inside - r.points.size();
  }
  const bool needsGround = routine.heights || routine.clustering != SelectionClustering::None;
  GroundModel fitted;
  const GroundModel* ground = zref;
  if (!routine.groundMethod.empty()) {
    progress.check(0.05, "fitting the ground of the selection");
    fitted = fitGroundByName(map, r.points, routine.groundMethod, progress);
    // Heights above a ground that cannot be the soil would look right and be wrong; a fit alone is shown as it is.
    if (needsGround) requireSoilGround(assessGround(map, r.points, fitted, {}, progress), "the selection's heights");
    ground = &fitted;
    r.groundName = routine.groundMethod;
    r.groundResidualRms = fitted.residualRms;
    if (fitted.isGround.size() == map.size()) {
      r.isGround.resize(r.points.size());
      for (size_t k = 0; k < r.points.size(); ++k) r.isGround[k] = fitted.isGround[r.points[k]];
      for (uint8_t g : r.isGround) r.groundPoints += g;
    } else {
      r.groundPoints = fitted.groundPoints;
    }
  } else if (needsGround) {
    if (!zref)
      throwUsage("selection", "there is no z-ref to measure heights from",
                 "set the z-ref (Z-ref panel) or choose a ground model for the selection");
    r.groundName = "z-ref";
  }
  if (!ground) return r;
  r.heightsM = heightsAboveGround(map, r.points, *ground);
  for (float& h : r.heightsM) h = static_cast<float>(h - routine.potHeightM);
  if (routine.heights) {
    progress.check(0.5, "percentile heights");
    HeightStatsParams hp;
    hp.percentiles = routine.percentiles;
    std::vector<float> values = r.heightsM;
    r.stats = heightStatsOfValues(values, hp);
    r.hasStats = true;
  }
  if (routine.clustering == SelectionClustering::None) return r;
  PlantDetection plants = detectPlants(map, r.points, *ground, routine.plantParams(), progress);
  r.canopyThresholdM = plants.canopyThresholdM;
  r.plants = std::move(plants.plants);
  r.traits = std::move(plants.traits);
  r.notes = std::move(plants.notes);
  return r;
}

}  // namespace cc
