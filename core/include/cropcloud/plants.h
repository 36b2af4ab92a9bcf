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

// The outlier step's default: drop a point when its mean distance to its 3 nearest neighbours is more than 4 times
// the scan's median of the same (an isolated stray), not seed 001's mean + 1.5 sd of 6 neighbours. Measured with
// bench_plant_outliers (issue 14; generated seeds 1-10, not the tests' seeds; "all" = at least 99.95 %):
// - noisy potted plants (1 % of the points scattered around, jitter 4 mm, 1 mm, 1 % of the plant; 30 scenes): one
//   plant every time, height within 1.5 mm of the highest generated point, width within 1.3 cm, 92-100 % of the
//   strays removed, all floor points kept (6,1.5 sd did as well here: the strays inflate sd);
// - the same pots without strays: all floor points kept (6,1.5 sd: as few as 90 %, the "tail" of a clean floor,
//   sd being small on clean data; 20,2 sd: 98 %, but heights up to 2.1 cm high on the noisy pots);
// - seed 004's maize rows (1 cm noise, seeds 1-3): all ground and plant points kept, 94 % of the stems found, as
//   without the step (6,1.5 sd: as few as 94 % of the ground and 90 % of the plant points, 91.5 % of the stems);
// - seed 003's cabbage strip (seed 7, planting distance 0.4): all 113 plants found and no point removed, as without
//   the step (6,1.5 sd: 7.6 % of the points removed, 147 plants reported instead of 137);
// - the real cos lettuce (lettuce-cos): 99.8 % kept and its highest point with it, 199.3 mm above its lowest point
//   (6,1.5 sd: 94.6 % kept, 190.2 mm: the sparsely sampled leaf tips of its upper centimetre, 1.5-2 mm from 3
//   others but 4-6 mm from 6, went; 6 neighbours at 4 x: 198.5 mm, at 3 x: 190.2 mm); the real potted maize
//   scans and the field maize TLS keep 99.9-100 % and their tops (6,1.5 sd: 93 %).
// Larger multiples keep more strays near the plant (k 6 at 6 x: up to 1.9 cm high, 2.9 cm wide on the noisy pots).
// A clump of 4 or more strays within a few spacings of each other survives: scattered noise rarely forms one.
inline StatisticalOutlierParams defaultPlantOutliers() { return {3, 0.0, 4.0}; }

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
