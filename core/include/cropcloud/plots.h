// Plot detection and per-plot measurement of a row-crop trial (seed 000 sections 3.3-3.4 and 4.2): canopy points ->
// k-means with k = plot count -> minimum-area oriented box per cluster -> voting on orientation and size -> a grid
// fitted to the canopy's periodicity (the thesis laid it by hand) -> per-plot ground and region heights, QA flags,
// a trial-design join and the exports breeding databases take (wide CSV, long CSV, GeoJSON).
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "cropcloud/geo.h"
#include "cropcloud/ground.h"
#include "cropcloud/map.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/progress.h"

namespace cc {

// ---- the soil/canopy split -------------------------------------------------------------------------------------
// Read locally, because plots of one trial differ in height (dwarf and tall lines, early and late sowings): the map
// is cut into cells, each cell's top is a high percentile of its heights above ground, and a point is canopy when
// it stands above fraction x the lowest top among its cell and the 8 around it, and above floorM. Seed 000 took one
// share of the whole map's "high percentile", which lost every plot shorter than 40 % of the tallest.
struct CanopyThresholdParams {
  double fraction = 0.4;        // share of the local top: well above ground noise, below the ear layer of a plot
  double topPercentile = 95;    // a cell's top: this percentile of its heights (a stray return is not a top)
  double floorM = 0.15;         // never lower: soil, ground-model noise and stubble; a map whose 99th-percentile
                                // height is below it has no canopy
  double cellM = 0.5;           // cell of the local tops, below an alley plus a plot edge; grown on sparse maps
};

// The threshold in effect: a field of local thresholds (localCanopyThreshold) or one height (fixed, given by the
// user). at() takes local-frame x, y; outside the map, and in cells with no canopy around, it is floorM.
class CanopyThreshold {
 public:
  static CanopyThreshold fixed(double heightM);
  double at(double x, double y) const {
    if (fixed_ > 0) return fixed_;
    const double fx = (x - x0_) * invCell_, fy = (y - y0_) * invCell_;
    if (!(fx >= 0 && fy >= 0 && fx < nx_ && fy < ny_)) return floor_;
    return thr_[size_t(fy) * size_t(nx_) + size_t(fx)];
  }
  bool isFixed() const { return fixed_ > 0; }
  double lowestM() const { return lowest_; }   // range of at() over the whole plane (the floor at its lowest)
  double highestM() const { return highest_; }
  double mapP99M() const { return mapP99_; }   // 99th percentile of the sampled heights (0 when fixed)

 private:
  friend CanopyThreshold localCanopyThreshold(const Map&, const GroundModel&, const CanopyThresholdParams&, Progress&);
  double fixed_ = 0, floor_ = 0, lowest_ = 0, highest_ = 0, mapP99_ = 0;
  double x0_ = 0, y0_ = 0, cell_ = 1, invCell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<float> thr_;  // per cell, row-major
};
// One pass over the map (at most 2 M points sampled). Throws Usage for bad parameters, Processing for an empty map.
CanopyThreshold localCanopyThreshold(const Map& map, const GroundModel& ground, const CanopyThresholdParams& params = {},
                                     Progress& progress = noProgress());

// ---- detection ------------------------------------------------------------------------------------------------
struct PlotDetectParams {
  int expectedCount = 0;       // k of the k-means = number of plots (seed 000: 112); 0 = estimate from the grid fit
  double minHeightM = 0;       // canopy threshold above ground; <= 0 = the local rule of `canopy`
  CanopyThresholdParams canopy;
  int rows = 0, cols = 0;      // fix the grid's size (both or neither); 0 = from the occupied cells
  double orientationBinRad = 0.3;   // seed 000: orientations voted in 0.3 rad ranges
  double sizeBinM = 0.25;           // bin of the length and width votes (seed 000 binned them "likewise")
  size_t kmeansSamplePoints = 60000;  // canopy points given to k-means and to the grid fit (every n-th point)
  uint64_t kmeansSeed = 1;          // k-means++ seeding is deterministic for a seed
  int kmeansMaxIterations = 60;
  double profileBinM = 0.05;        // bin of the 1-D canopy profiles the pitches and the box size are read from
  double occupancyFraction = 0.3;   // a cell holds a plot when its canopy count >= this share of a full cell's
  PlotNumbering numbering = PlotNumbering::Serpentine;
  StartCorner startCorner = StartCorner::FirstRowFirstCol;
};

// A minimum-area oriented bounding box (original frame), canonical: lengthM >= widthM, angleRad of the length axis
// in (-pi/2, pi/2].
struct OrientedBox {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double angleRad = 0, lengthM = 0, widthM = 0;
  size_t points = 0;
};

struct PlotDetection {
  PlotGrid grid;                 // the result: what measurePlots, the GUI and GRID.json use
  double canopyThresholdM = 0;   // the fixed threshold the caller gave (minHeightM); 0 = the local rule decided
  bool thresholdDerived = true;  // false when the caller gave minHeightM
  double canopyThresholdLowM = 0, canopyThresholdHighM = 0;  // range of the thresholds (the floor at the lowest)
  CanopyThreshold canopySplit;   // the split itself (PlotMeasureParams::canopySplit takes it)
  size_t canopyPoints = 0, sampledPoints = 0;
  int k = 0;                     // k-means k actually used
  bool countEstimated = false;   // true when k came from the periodicity (no expectedCount given)
  // Voting (seed 000 section 3.3.2): winners averaged; votes = clusters in the winning bin.
  std::vector<OrientedBox> clusterBoxes;
  double votedAngleRad = 0, votedLengthM = 0, votedWidthM = 0;
  int angleVotes = 0, lengthVotes = 0, widthVotes = 0;
  // Grid fit: final angle (voted, refined on the canopy profile), box size and pitches read from the profiles.
  int occupiedCells = 0;         // cells holding a plot (the enabled cells of grid)
  std::vector<double> cellConfidence;  // rows*cols: Jaccard overlap (sampled points) of the cell and its best cluster
  std::vector<std::string> notes;      // what the user should know (count mismatch, estimated k, ...)
};

// ground: the field's ground model (fitGroundByName) for heights above ground. Throws Usage for bad parameters
// (k larger than the canopy point count, rows*cols smaller than the expected count) and Processing when the map
// has no canopy or no periodic layout.
PlotDetection detectPlots(const Map& map, const GroundModel& ground, const PlotDetectParams& params = {},
                          Progress& progress = noProgress());
// The detection summary: angle (degrees), sizes, votes, pitches, rows, cols, k and whether it was estimated, the
// canopy threshold (null when the local split decided) and the split's range.
std::string detectionSummaryJson(const PlotDetection& d);

// Minimum-area oriented box of 2-D points (convex hull, then the edge-aligned rectangles: a minimum-area
// rectangle has a side on a hull edge). Throws Processing for fewer than 1 point.
OrientedBox minAreaBox(const std::vector<Eigen::Vector2d>& pts);

// ---- measurement ----------------------------------------------------------------------------------------------
enum class PlotGroundMode { PlotPlane, FieldModel };

struct PlotMeasureParams {
  std::vector<double> percentiles{50, 75, 90, 95, 97.5, 99, 99.5};  // seed 000's table
  PlotGroundMode groundMode = PlotGroundMode::PlotPlane;  // seed 000: each box's points get their own plane
  double groundBandM = 0.08;        // points within this of the field ground seed the plot plane (~3 sd of VLP-16)
  // Seed 000 extends the boxes over the ground between plots: the plot plane is fitted to the band points within
  // this of the box but in no plot (under the canopy low leaves and stems share the band and lift the plane);
  // 0 = the box's own band points only.
  double groundRingM = 0.5;
  size_t minRingGroundPoints = 30;  // a plane through the ring needs this many of its band points
  size_t minRingOffsetPoints = 8;   // fewer: the field's slope through their mean; fewer still (touching plots):
                                    // the box's own band points, as seed 000 did
  double canopyThresholdM = 0;      // n_canopy_points and cover use it; <= 0 = the local rule of `canopy`
  CanopyThresholdParams canopy;     // as detectPlots reads it, so a plot's canopy is the canopy it was found by
  // The split detectPlots read on this map with this ground (PlotDetection::canopySplit), not read again; null =
  // read it here. Must outlive the call.
  const CanopyThreshold* canopySplit = nullptr;
  double lowDensityFraction = 0.5;  // low density: points per m^2 below this share of the median plot's
  double touchToleranceM = 0.02;    // neighbours closer than this touch
  double potHeightM = 0;             // subtracted from every height (seed 001: a known pot height); 0 = none
  bool allPointHeights = false;     // statistics of every point's height, not only those above groundBandM (a
                                    // sward, whose low points are grass, not the soil under a plot's canopy)
  unsigned threads = 0;             // 0 = every core; the table never depends on it
};

// One region (a plot box or a polygon) measured over its own ground.
struct RegionMeasurement {
  size_t nPoints = 0, nCanopyPoints = 0, nHeightPoints = 0;  // box (all z); above canopy threshold; above ground band
  double groundZ = std::numeric_limits<double>::quiet_NaN();  // original-frame ground elevation at the centroid
  double hMax = std::numeric_limits<double>::quiet_NaN(), hMean = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> hPercentiles;  // as the params' percentiles; NaN when the region has no point above ground
  double canopyCover = 0;            // share of the region's points above the canopy threshold
  double groundResidualM = std::numeric_limits<double>::quiet_NaN();  // RMS of the plot plane's ground points
};

struct PlotMeasurement : RegionMeasurement {
  PlotCell cell;
  // QA
  bool empty = false, lowDensity = false, touching = false, overlapping = false;
  double densityPerM2 = 0;
  double confidence = std::numeric_limits<double>::quiet_NaN();       // from the detection, NaN when unknown
  std::vector<std::string> design;   // values of PlotTable::designColumns after joinDesign
};

struct PlotTable {
  std::vector<double> percentiles;
  std::string groundMethod;  // the field model's method, plus "+plot-plane" in PlotPlane mode
  double canopyThresholdM = 0;  // the fixed threshold in effect; 0 = the local rule (CanopyThresholdParams)
  std::vector<PlotMeasurement> plots;  // enabled plots in plot-number order
  std::vector<std::string> designColumns;
  std::string crs;
  std::vector<std::string> notes;  // what the user should know: plots off the map, larger than the map
};

// Regions (plot boxes or any polygons, original frame) measured as seed 000 measures its plot boxes: the points
// inside (all z, 3.3.3; edges included), a plane per region through the points at the field ground's level
// (within groundBandM) on the ground between the regions within groundRingM of its edges (inside no region), or
// its own such points where regions touch (PlotPlane), and the statistics of the heights above groundBandM
// (3.4.3; of every height with allPointHeights). ground_z is the plane's elevation at the region's centroid. Refuses (Processing) regions none of which
// lies on the map; notes regions off the map or larger than it. Results in the order of regions; they never
// depend on params.threads.
struct RegionHeights {
  std::vector<RegionMeasurement> regions;
  std::vector<std::string> notes;
};
RegionHeights measureRegions(const Map& map, const std::vector<Region>& regions, const GroundModel& field,
                             const PlotMeasureParams& params = {}, Progress& progress = noProgress());

// Every enabled box of the grid measured by measureRegions, then the grid's QA. confidence (optional, rows*cols)
// comes from PlotDetection::cellConfidence; without it, the grid's own (PlotGrid::confidence). A params threshold of
// 0 takes the grid's canopy threshold (that of the detection that laid it; 0 = the local rule).
PlotTable measurePlots(const Map& map, const PlotGrid& grid, const GroundModel& field,
                       const PlotMeasureParams& params = {}, Progress& progress = noProgress(),
                       const std::vector<double>& confidence = {});

// ---- trial design ---------------------------------------------------------------------------------------------
// A CSV with a header holding plot_id, or row and col (1-based), and any other columns (rep, block, entry,
// germplasm/name, check ...), kept verbatim.
struct TrialDesign {
  std::vector<std::string> columns;  // the non-key columns, in file order
  struct Row {
    std::string plotId;  // empty when keyed by row/col
    int row = 0, col = 0;
    std::vector<std::string> values;
    int line = 0;        // 1-based line in the file, for messages
  };
  std::vector<Row> rows;
  bool keyedByPlotId = true;
};
TrialDesign parseTrialDesign(const std::string& text, const std::string& source);
TrialDesign readTrialDesign(const std::string& path);

struct DesignJoinReport {
  std::vector<std::string> unmatchedDesignKeys;  // design rows no plot has
  std::vector<std::string> plotsWithoutDesign;   // plot ids with no design row
  size_t matched = 0;
};
// Joins by key (plot_id, case-insensitive, or row+col), never by row order; duplicate keys throw Input.
DesignJoinReport joinDesign(PlotTable& table, const TrialDesign& design);

// ---- exports --------------------------------------------------------------------------------------------------
// Wide: plot_id,row,col,plot_number,center_x,center_y,n_points,n_canopy_points,ground_z,h_max,h_mean,h_p50..,
// then QA (empty,low_density,density_per_m2,canopy_cover,ground_residual,touching,overlapping,confidence), then the
// design columns. Long: plot_id,trait,value,unit,method (one row per plot and numeric trait).
std::string plotTableWideCsv(const PlotTable& table);
std::string plotTableLongCsv(const PlotTable& table);
// FeatureCollection of Polygon features (original frame) carrying the wide table's keys as properties.
std::string plotTableGeoJson(const PlotTable& table);
// Writes text through writeAtomically.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace cc
