// Routines a user runs on a selection (issue 5, tool 4): the points inside a box or lasso polygon, less the
// statistical outliers when asked (seed 001), optionally a ground model fitted on just those points, their
// percentile heights (seed 000's set) and single plants by Euclidean clustering (seeds 001, 003, 004) or k-means
// with K known (seed 001), through the pipeline `cropcloud-cli plants` runs (plants.h). The desktop app and
// `cropcloud-cli run` both call analyseSelection and write the tables with the CSV functions below, so their
// numbers agree to the digit.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "cropcloud/cluster.h"
#include "cropcloud/ground.h"
#include "cropcloud/heights.h"
#include "cropcloud/map.h"
#include "cropcloud/plants.h"
#include "cropcloud/progress.h"
#include "cropcloud/traits.h"
#include "cropcloud/units.h"

namespace cc {

enum class SelectionClustering { None, Euclidean, KMeans };

// What was run on one selection and with which parameters (saved in the project with the selection).
struct SelectionRoutine {
  // Statistical outlier removal on the selection's points before every other step (seed 001); k = 0: off, the
  // default here because projects saved before the step existed ran without it. The Selection dock offers it on,
  // with defaultPlantOutliers() as `cropcloud-cli plants` runs it.
  StatisticalOutlierParams outliers{0, 2.0};
  bool heights = false;        // percentile heights of the selection's points
  std::string groundMethod;    // "" = heights above the project's z-ref; else fitGroundByName on the selection
  SelectionClustering clustering = SelectionClustering::None;
  EuclideanClusterParams euclidean;  // seed 003: 75 mm gaps, seed 004: min 5 points
  KMeansParams kmeans;               // k must be set (seed 001: K touching plants) when clustering is KMeans
  std::vector<double> percentiles = HeightStatsParams{}.percentiles;  // seed 000's reported set
  double potHeightM = 0;        // seed 001: known pot height, subtracted from heights and plant heights; 0 = none
  double canopyMinHeightM = -1;  // clustered points stand higher than this; < 0 = as `plants`: pot + 0.02, else 0.05
  bool computeVolume = true;     // 3D hull volume of each plant (seed 003)
  bool any() const { return heights || !groundMethod.empty() || clustering != SelectionClustering::None; }
  double canopyThresholdM() const;  // the threshold in effect (resolves the automatic value)
  PlantDetectionParams plantParams() const;  // the clustering steps as detectPlants takes them
};

struct SelectionResult {
  Indices points;              // map indices inside the polygon, ascending, less the outliers removed
  size_t outliersRemoved = 0;  // by routine.outliers
  std::string groundName;      // what heights are measured from: "z-ref" or the fitted method
  std::vector<uint8_t> isGround;  // per entry of points when a ground was fitted on the selection, else empty
  size_t groundPoints = 0;
  double groundResidualRms = 0;
  std::vector<float> heightsM;  // per entry of points: height above that ground minus potHeightM
  bool hasStats = false;
  HeightStats stats;            // of heightsM (when routine.heights)
  double canopyThresholdM = 0;
  std::vector<Indices> plants;  // map indices per plant (when clustered), numbered 1.. in this order: along the rows
  std::vector<PlantTraits> traits;  // same order; positions in the original frame
  std::vector<std::string> notes;   // warnings of the plant detection (a tolerance below the point spacing)
};

// Runs the routine on the points of map inside polygon (original frame). zref: the project's reference ground
// (local frame), required unless routine.groundMethod names a model. Throws Usage with a message a user can act
// on: no point inside, no z-ref, k larger than the points to cluster, a polygon with fewer than 3 vertices, bad
// parameters (from the core routines); Processing when no point stands above the canopy threshold; Cancelled
// through progress.
SelectionResult analyseSelection(const Map& map, const std::vector<Eigen::Vector2d>& polygon,
                                 const SelectionRoutine& routine, const GroundModel* zref,
                                 Progress& progress = noProgress());

// The routine as JSON text (the project file's "routine" member) and back; fromJson throws Input naming source
// on a malformed member, missing members take the defaults above (older files).
std::string selectionRoutineToJson(const SelectionRoutine& routine);
SelectionRoutine selectionRoutineFromJson(const std::string& text, const std::string& source);

// The tables of the desktop app's docks and of `cropcloud-cli run`, as CSV text.
//   statistics: selection,n_points,ground,h_max,h_mean,h_p50,... (union of the selections' percentiles)
//   plants:     selection,plant_id,x,y,z,n_points,height,crown_width,crown_area,hull_volume (as `plants`)
// Only selections with statistics (plants) give rows. x, y, z in the original frame.
struct NamedSelectionResult {
  std::string name;
  const SelectionResult* result = nullptr;
};
// digits: tableDigits of the map (units.h), so a seedling scan's lengths are not rounded to a field map's.
std::string selectionStatsCsv(const std::vector<NamedSelectionResult>& results, const TableDigits& digits = {});
std::string selectionPlantsCsv(const std::vector<NamedSelectionResult>& results, const TableDigits& digits = {});
// `cropcloud-cli plants`' table: the plants columns without the selection's (x, y of the stems when detected by
// stem peaks).
std::string plantsCsv(const PlantDetection& found, const TableDigits& digits = {});
// Percentiles as the statistics table's columns: sorted union over the results with statistics.
std::vector<double> selectionStatsPercentiles(const std::vector<NamedSelectionResult>& results);

}  // namespace cc
