// analyseSelection: the points inside the polygon, their ground, heights, statistics and plants, with the same
// core routines and the same canopy rule as `cropcloud-cli plants`.
#include <cmath>
#include <string>

#include "cropcloud/error.h"
#include "cropcloud/geo.h"
#include "cropcloud/ground_quality.h"
#include "cropcloud/selection.h"

namespace cc {

double SelectionRoutine::canopyThresholdM() const {
  if (canopyMinHeightM >= 0) return canopyMinHeightM;
  return potHeightM > 0 ? potHeightM + 0.02 : 0.05;
}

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
  r.canopyThresholdM = routine.canopyThresholdM();
  // `plants` compares the height above ground with the threshold before the pot is subtracted: do the same.
  Indices canopy;
  for (size_t k = 0; k < r.points.size(); ++k)
    if (r.heightsM[k] + routine.potHeightM > r.canopyThresholdM) canopy.push_back(r.points[k]);
  if (canopy.empty())
    throwUsage("min height", "no point of the selection is higher than " + std::to_string(r.canopyThresholdM) +
                                 " m above the ground", "lower the min height or check the ground");
  progress.check(0.6, "clustering");
  if (routine.clustering == SelectionClustering::KMeans) {
    const KMeansParams& kp = routine.kmeans;
    if (kp.k < 1) throwUsage("k", "k-means needs k >= 1 (the number of plants)");
    if (static_cast<size_t>(kp.k) > canopy.size())
      throwUsage("k", "k = " + std::to_string(kp.k) + " is larger than the " + std::to_string(canopy.size()) +
                          " points of the selection above the min height",
                 "lower k, lower the min height or enlarge the selection");
    const KMeansResult km = kMeans(map, canopy, kp, progress);
    r.plants.resize(static_cast<size_t>(kp.k));
    for (size_t i = 0; i < canopy.size(); ++i) r.plants[static_cast<size_t>(km.labels[i])].push_back(canopy[i]);
  } else {
    r.plants = euclideanClusters(map, canopy, routine.euclidean, progress).clusters;
  }
  progress.check(0.8, "plant traits");
  PlantTraitsParams tp;
  tp.potHeightM = routine.potHeightM;
  tp.computeVolume = routine.computeVolume;
  r.traits = plantTraitsAll(map, r.plants, *ground, tp, progress);
  // Numbered along the rows as `plants` numbers them.
  std::vector<Eigen::Vector2d> positions;
  for (const PlantTraits& t : r.traits) positions.push_back(t.position.head<2>());
  const PlantOrder order = plantsAlongRows(positions);
  std::vector<Indices> plants;
  std::vector<PlantTraits> traits;
  for (size_t k : order.order) plants.push_back(std::move(r.plants[k])), traits.push_back(r.traits[k]);
  r.plants = std::move(plants);
  r.traits = std::move(traits);
  return r;
}

}  // namespace cc
