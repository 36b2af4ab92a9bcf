// The single-plant pipeline (seeds 001, 003, 004) that `cropcloud-cli plants`, the GUI's Selection dock and
// `cropcloud-cli run` share: statistical outlier removal first (seed 001: "the ground must be detected after noise
// removal"), then a ground the caller chooses (fitted on the kept points, or a z-ref), then detectPlants: canopy
// points above a height, Euclidean clusters / k-means with K known / stem peaks, clusters spanning several
// planting positions cut (seed 003), traits, plants numbered along the rows. Both front ends call these two
// functions, so their plants agree to the digit.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "cropcloud/cluster.h"
#include "cropcloud/filters.h"
#include "cropcloud/ground.h"
#include "cropcloud/map.h"
#include "cropcloud/progress.h"
#include "cropcloud/traits.h"

namespace cc {

// The outlier step's defaults, k = 6 neighbours and 1.5 sd, chosen on generated scenes: on 90 potted plants with
// 1 % of the points scattered around them (seeds 1-40, jitter 1 mm, 4 mm or 1 % of the plant's size) `plants`
// finds the one plant every time, as high as its highest generated point within 8 mm and as wide within 2 cm
// (k 20 at 2 sd: 12 of 30 off, scattered points 1-2 cm above the top surviving; k 20 at 1 sd: none off, but it
// strips the thin stems of seed 004's maize: 79 % of the plants found instead of 99 %). With 6 and 1.5 the
// maize rows keep 95-98 % (98-99 % without the step) and the cabbage strip all of its plants.
inline StatisticalOutlierParams defaultPlantOutliers() { return {6, 1.5}; }

// The points of idx the outlier step keeps, in idx order: all of them when params.k == 0 (the step switched off).
// Throws what statisticalOutlierRemoval throws (k not below the point count, a bad multiplier, NaN).
Indices removePlantOutliers(const Map& map, const Indices& idx, const StatisticalOutlierParams& params,
                            Progress& progress = noProgress());

enum class PlantClustering { Euclidean, KMeans, StemPeaks };

struct PlantDetectionParams {
  PlantClustering clustering = PlantClustering::Euclidean;
  EuclideanClusterParams euclidean;  // seed 003: 75 mm gaps, seed 004: min 5 points
  KMeansParams kmeans;               // k must be set (seed 001: K touching plants) for KMeans
  int kmeansSeedings = 10;           // k-means runs from seeds kmeans.seed, +1, ...; the lowest inertia is kept
  double plantingDistanceM = 0;      // > 0: cut clusters spanning several positions this far apart (seed 003);
                                     //   for StemPeaks the in-row distance (required)
  double potHeightM = 0;             // seed 001: known pot height, subtracted from plant heights; 0 = none
  double canopyMinHeightM = -1;      // canopy = height above ground > this; < 0: pot + 0.02, else 0.05
  bool computeVolume = true;         // 3D hull volume of each plant (seed 003)
  double canopyThresholdM() const {
    return canopyMinHeightM >= 0 ? canopyMinHeightM : (potHeightM > 0 ? potHeightM + 0.02 : 0.05);
  }
};

struct PlantDetection {
  double canopyThresholdM = 0;
  size_t canopyPoints = 0;
  std::vector<Indices> plants;         // map indices per plant, numbered 1.. in this order: along the rows
  std::vector<PlantTraits> traits;     // same order; positions in the original frame
  std::vector<Eigen::Vector3d> stems;  // StemPeaks only: the stem positions (original frame), same order
  std::vector<std::string> notes;      // warnings for the user (a tolerance below the point spacing)
};

// Plants among the points idx above the ground g. Throws Usage on bad parameters (non-finite or negative pot
// height or threshold, k < 1 or above the canopy's point count, StemPeaks without a planting distance) and
// Processing when no point stands above the canopy threshold; Cancelled through progress.
PlantDetection detectPlants(const Map& map, const Indices& idx, const GroundModel& g,
                            const PlantDetectionParams& params, Progress& progress = noProgress());

// The share (0..1) of up to maxSamples evenly spread points of idx that have another point of idx within
// distanceM (3D): below one half, the median nearest-neighbour spacing exceeds distanceM. One linear pass and
// a sort of the points' cells; for the "tolerance below the point spacing" warning.
double shareWithNeighbourWithin(const Map& map, const Indices& idx, double distanceM, size_t maxSamples = 4096);

}  // namespace cc
