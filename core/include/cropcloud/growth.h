// Growth over time: several dated maps of one field, the same regions measured on each, and the change between
// consecutive dates. Seed 000's pasture method (section 3.5-3.7, tables 4.3-4.5): per date a least-squares plane
// through the mowed perimeter band around the sward, the percentiles of the sward's heights above it, growth =
// the difference between consecutive flights, compared with hand measurements by percent difference. The same
// plot grid (per-plot heights) or tree set (per-tree canopy height) applied to every date gives their series.
#pragma once
#include <string>
#include <vector>

#include "cropcloud/geo.h"
#include "cropcloud/ground.h"
#include "cropcloud/map.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/progress.h"
#include "cropcloud/project.h"
#include "cropcloud/trees.h"

namespace cc {

// ---- dates ------------------------------------------------------------------------------------------------------
// "2024-05-15" (ISO 8601 calendar date, also "2024-5-15" and a trailing "T..." time, which is dropped) -> the
// normalised "YYYY-MM-DD". Throws Usage naming `what` when the text is not a real date (2024-02-30).
std::string parseIsoDate(const std::string& text, const std::string& what = "--dates");
// Days from 1970-01-01 of a normalised ISO date (for chart axes and ordering).
long daysSinceEpoch(const std::string& isoDate);
// The LAS/LAZ header's creation day of year and year as an ISO date; "" when the file is not LAS/LAZ or the
// header leaves the date 0 (the specification's "not set"). Throws Input on an unreadable file or a day > 366.
std::string lasCreationDate(const std::string& path);

// ---- per-date heights -------------------------------------------------------------------------------------------
struct PastureGrowthParams {
  double perimeterWidthM = 1.5;    // the mowed band outside the region (seed 000's perimeter; synth pasture's 1.5 m)
  double groundToleranceM = 0.05;  // band points within this of the plane count as ground (reported only)
  std::vector<double> percentiles = {50, 75, 90, 95, 97.5, 99, 99.5};  // seed 000's table 4.3
};

// Statistic names in table order: "max", "mean", then "p50", "p97_5" ... for each percentile.
std::vector<std::string> growthStatisticNames(const std::vector<double>& percentiles);

// One map (one date) measured over every region: values[r][s] in the order of growthStatisticNames; NaN where a
// region has no point (plots and trees only: a pasture region without points is an error).
struct DateHeights {
  std::vector<size_t> counts;               // points measured per region
  std::vector<std::vector<double>> values;  // metres
  std::vector<GroundModel> grounds;         // pasture: each region's perimeter plane (isGround cleared)
};

// Seed 000's pasture on one map: each region's perimeter plane, then its points' height statistics. mapName names
// the map in errors. Throws Input when a region lies outside the map or holds no point of it, or when its band holds
// fewer than 3 points; Usage for a region of several polygons or a bad width. zref (optional: the user's level or
// picked plane in this map's local frame) replaces the perimeter planes, for maps whose band holds no soil.
DateHeights pastureHeightsOnMap(const Map& map, const std::vector<Region>& regions, const PastureGrowthParams& params,
                                const std::string& mapName, Progress& progress = noProgress(),
                                const GroundModel* zref = nullptr);

// The plot grid on one map: measurePlots with the field ground of that map (groundForHeights: zref when it is a level
// or picked points, heights then above it; else the named model, refused when it cannot be the soil); one region per
// enabled plot in plot-number order. mapName names the map in a refusal.
DateHeights plotHeightsOnMap(const Map& map, const PlotGrid& grid, const std::string& groundMethod,
                             const std::vector<double>& percentiles, Progress& progress = noProgress(),
                             const ZRef& zref = {}, const std::string& mapName = "the map");

// The tree set on one map above that map's z-ref: one statistic, "max" (seed 002's canopy height, max above z_ref);
// NaN for a tree whose cylinder holds no point on this date.
DateHeights treeHeightsOnMap(const Map& map, const std::vector<TreeInput>& trees, const GroundModel& zref,
                             Progress& progress = noProgress());

// ---- the series ---------------------------------------------------------------------------------------------------
struct GrowthTable {
  std::vector<std::string> regionIds;   // pasture: the GeoJSON ids; plots: R01C01 ...; trees: F1T2 ...
  std::vector<std::string> statistics;  // growthStatisticNames, or {"max"} for trees
  std::vector<std::string> maps;        // one per date, in the order given (the name the user gave)
  std::vector<std::string> dates;       // normalised ISO dates, parallel to maps
  // heights[d][r][s]: metres, NaN when the region had no point on date d.
  std::vector<std::vector<std::vector<double>>> heights;
  std::vector<std::vector<size_t>> counts;  // [d][r]

  double height(size_t date, size_t region, size_t stat) const { return heights[date][region][stat]; }
  // heights[d] - heights[d-1]; NaN for d = 0 or when either is NaN.
  double growth(size_t date, size_t region, size_t stat) const;
  size_t statisticIndex(const std::string& name) const;  // throws Usage for an unknown name
};

// Checks that maps and dates pair up (one date per map, at least two maps, dates parseable and not decreasing) and
// returns the normalised dates. Throws Usage with the offending map named.
std::vector<std::string> validateGrowthDates(const std::vector<std::string>& maps, const std::vector<std::string>& dates);

// Long CSV: region_id,map,date,statistic,height,growth; one row per region, map (in order) and statistic; growth is
// empty for the first date, height and growth empty where NaN. Metres, 4 decimals.
std::string growthTableCsv(const GrowthTable& table);

// ---- against hand measurements (seed 000 table 4.5) --------------------------------------------------------------
// Seed 000's percent difference: 100 |e - h| / ((e + h) / 2) (it reproduces table 4.5 from table 4.4, including the
// negative sign when both growths are negative); NaN when e + h = 0.
double percentDifference(double estimate, double hand);

struct HandComparison {
  std::string regionId, statistic;
  std::vector<double> handGrowthM, growthM, percentDifference;  // one per interval (date d-1 -> d, d >= 1)
  double meanAbsPercentDifference = 0;  // seed 000: 7.91 % at the 99th percentile
};
// handHeightsM: the hand-measured mean height at each date (table 4.3's first row). One comparison per statistic of
// the region. Throws Usage when the count differs from the dates or a value is not finite.
std::vector<HandComparison> compareWithHand(const GrowthTable& table, size_t region,
                                            const std::vector<double>& handHeightsM);
// CSV: region_id,statistic,row,from_date,to_date,hand_growth,growth,percent_difference; row "interval" for each
// pair of consecutive dates, then "mean_abs" per statistic over the whole series (first to last date) with the mean
// absolute percent difference and empty growths.
std::string handComparisonCsv(const GrowthTable& table, const std::vector<HandComparison>& rows);

// ---- the whole computation over files -----------------------------------------------------------------------------
// What a growth run measures on each map: pasture regions, a plot grid, or a tree set (exactly one).
struct GrowthRequest {
  std::vector<std::string> mapPaths;  // read one at a time, in this order
  std::vector<std::string> mapNames;  // names in the table (default: the paths)
  std::vector<std::string> dates;     // one per map; empty = each map's LAS creation date
  std::vector<Eigen::Matrix4d> mapTransforms;  // one per map, applied after reading (alignment); empty = none
  std::vector<std::string> mapUnits;  // one declared unit per map (units.h, "" = none); empty = none declared
  std::vector<Region> regions;        // pasture
  PastureGrowthParams pasture;
  std::string gridJson;               // plots (PlotGrid JSON); groundMethod fits each map's field model
  std::string groundMethod = "auto";
  std::vector<TreeMark> trees;        // trees, measured above each map's z-ref
  // The z-ref: Level/Points as a plane on every map (trees, plots and pasture regions are then measured above it,
  // for maps without soil); Ground: that model on each map (trees); None: groundMethod (plots, trees) or the
  // perimeter planes (pasture). Fitted models are refused when they cannot be the soil.
  ZRef zref;
  std::vector<double> plotPercentiles = {50, 75, 90, 95, 97.5, 99, 99.5};
};
// Validates the request (before reading any points), then reads and measures each map in turn.
GrowthTable computeGrowth(const GrowthRequest& request, Progress& progress = noProgress());
// The dates computeGrowth would use: request.dates normalised, or each map's LAS creation date (Input error naming
// the map when a file has none).
std::vector<std::string> resolveGrowthDates(const GrowthRequest& request);

// ---- a project's growth ------------------------------------------------------------------------------------------
enum class GrowthSubject { Region, Plots, Trees };
// What a project can follow over time: it needs two or more maps, every one dated (Project::mapDates), and then
// its growth region, plot grid and trees, in that order, each when present.
std::vector<GrowthSubject> projectGrowthSubjects(const Project& project);
// The request `cropcloud-cli run` and the desktop app both compute for a subject. mapPaths: the project's maps
// resolved to readable paths (the table names them as the project does). Parameters: "growth_perimeter_width_m";
// the ground of plots and trees is the z-ref's ground method when the z-ref is a fitted ground, else "auto".
GrowthRequest projectGrowthRequest(const Project& project, GrowthSubject subject,
                                   const std::vector<std::string>& mapPaths);
// File name stem run writes: growth (region), growth_plots, growth_trees.
std::string growthSubjectName(GrowthSubject subject);
// The project's hand-measured mean heights (Project::mapHandHeightsM) when every map has one, as compareWithHand
// needs one per date; empty when any map has none.
std::vector<double> projectHandHeights(const Project& project);
// compareWithHand on every region of the table, in region order: the rows `growth --hand`, `run` and the desktop
// app's comparison table write through handComparisonCsv.
std::vector<HandComparison> compareAllWithHand(const GrowthTable& table, const std::vector<double>& handHeightsM);

// Assembles per-date heights into the table (all DateHeights must have regionIds.size() regions).
GrowthTable assembleGrowth(const std::vector<std::string>& regionIds, const std::vector<std::string>& statistics,
                           const std::vector<std::string>& maps, const std::vector<std::string>& dates,
                           const std::vector<DateHeights>& perDate);

}  // namespace cc
