// The only place where a Project and its maps become tables (issue 15): the desktop app's panels and exports,
// `cropcloud-cli run` and the subcommands that compute one of these tables (`trees`, `heights --grid`) all call the
// functions below, so a saved project gives one set of numbers wherever it is recomputed.
//
// One ground policy: the z-ref when one is set (a level or picked points: the user's word for the soil, plots then
// measured straight above it; a named model: fitted on the map and checked), else the field ground the project
// names (Project::fieldGround, default "auto"). One schema and one CSV writer per table.
#pragma once
#include <string>
#include <vector>

#include "cropcloud/annotations.h"
#include "cropcloud/geo.h"
#include "cropcloud/ground.h"
#include "cropcloud/growth.h"
#include "cropcloud/plots.h"
#include "cropcloud/progress.h"
#include "cropcloud/project.h"
#include "cropcloud/selection.h"
#include "cropcloud/trees.h"
#include "cropcloud/units.h"

namespace cc {

// ---- paths ------------------------------------------------------------------------------------------------------
// A map path as saved in a project: relative paths are taken from the project file's folder (projectFile "" = an
// unsaved project: from the working directory).
std::string resolveProjectPath(const std::string& mapPath, const std::string& projectFile);
std::vector<std::string> projectMapPaths(const Project& project, const std::string& projectFile);

// ---- the ground -------------------------------------------------------------------------------------------------
struct ProjectGround {
  GroundModel model;                  // the map's local frame
  std::string name;                   // "z-ref level", "z-ref points", or the fitted method
  bool userLevel = false;             // a level or picked points: plots are measured straight above it
  std::vector<std::string> notes;     // about the z-ref (most points below it, far from the map); never a refusal
};
// The method fitted when the project has no level or picks: the z-ref's model, else the field ground; "" for a
// level or picks (nothing to fit).
std::string projectGroundMethod(const Project& project);
// The policy above on map. A fitted model that cannot be the soil is refused (Processing, naming the method and
// what to give instead); collinear picks are refused too.
ProjectGround projectGround(const Project& project, const Map& map, Progress& progress = noProgress());
// The ground of a z-ref given as flags (`--zref`, `--zref-points`, `--ground`), by the same policy.
ProjectGround groundFromZRef(const ZRef& zref, const std::string& fallbackMethod, const Map& map,
                             const std::string& context, Progress& progress = noProgress());

// ---- digits -----------------------------------------------------------------------------------------------------
// The tables' digits for this map: tableDigits of its median point spacing (units.h).
TableDigits mapTableDigits(const Map& map);

// ---- trees and furrows (seed 002) ---------------------------------------------------------------------------------
TreeParams projectTreeParams(const Project& project);  // canopy_min_height_m, else TreeParams' default
// The project's tree marks as core's input (numbers within each furrow in creation order, local frame of map).
std::vector<TreeInput> projectTreeInputs(const Project& project, const Map& map);

struct TreesTable {
  OrchardResult result;                  // sorted by (furrow, tree)
  std::vector<AnnotationColumns> notes;  // per result.trees row; empty columns (flag "0") without a project
  std::vector<int> projectIndex;         // per result.trees row: its index in Project::trees, -1 without a project
};
// index: an XYGridIndex of map (or of the points near the trees: core's circle test decides membership).
TreesTable treesTable(const Map& map, const XYGridIndex& index, const std::vector<TreeInput>& trees,
                      const GroundModel& ground, const TreeParams& params, Progress& progress = noProgress());
TreesTable projectTrees(const Project& project, const Map& map, const XYGridIndex& index, const GroundModel& ground,
                        Progress& progress = noProgress());
// trees.csv: furrow,tree,x,y,radius,canopy_height,crown_diameter,crown_diameter_points,tree_to_tree,annotations,
// note,flag; furrows.csv: furrow,n_trees,mean_canopy_height,mean_crown_diameter,mean_tree_to_tree,furrow_to_next.
std::string treesCsv(const TreesTable& table, const TableDigits& digits);
std::string furrowsCsv(const TreesTable& table, const TableDigits& digits);

// ---- plots (seed 000) ---------------------------------------------------------------------------------------------
// The measurement the plots table uses above ground: plot planes above a fitted model, straight above a level or
// picks; the grid's own canopy threshold and detection confidence.
PlotMeasureParams plotMeasureParams(const ProjectGround& ground, const PlotGrid& grid);
PlotTable plotsTable(const Map& map, const PlotGrid& grid, const ProjectGround& ground,
                     const PlotMeasureParams& params, Progress& progress = noProgress());
// A grid measured as a project's plots table measures it: plotsTable with plotMeasureParams.
PlotTable projectPlots(const PlotGrid& grid, const Map& map, const ProjectGround& ground,
                       Progress& progress = noProgress());
// plots.csv: the wide table (plotTableWideCsv) with the project's annotation columns joined (empty columns and
// flag 0 without a project's annotations).
std::string plotsCsv(const PlotTable& measured, const Project& project);

// ---- selections ---------------------------------------------------------------------------------------------------
struct SelectionTables {
  std::vector<SelectionResult> results;  // one per selection with a routine, in project order
  std::vector<std::string> names;
  std::vector<NamedSelectionResult> named() const;
};
bool projectSelectionsNeedGround(const Project& project);  // a routine without a ground model of its own
// ground: the project's ground, needed when projectSelectionsNeedGround.
SelectionTables projectSelections(const Project& project, const Map& map, const GroundModel* ground,
                                  Progress& progress = noProgress());

// ---- growth -------------------------------------------------------------------------------------------------------
// The pasture's perimeter band width (growth_perimeter_width_m), else PastureGrowthParams' default.
PastureGrowthParams projectPastureParams(const Project& project);
struct GrowthTables {
  GrowthSubject subject;
  GrowthTable table;
  std::vector<HandComparison> comparison;  // empty unless every map has a hand height
};
std::vector<GrowthTables> projectGrowth(const Project& project, const std::string& projectFile,
                                        Progress& progress = noProgress());

// ---- the whole project ----------------------------------------------------------------------------------------------
struct TableFile {
  std::string fileName;  // "trees.csv", ...
  std::string label;     // "trees", "selection statistics", ...
  std::string text;
  size_t rows = 0;
};
struct ProjectTables {
  std::vector<TableFile> files;   // in the order `run` writes them
  std::vector<std::string> notes;  // what the user should know (z-ref notes, plot notes, selection notes)
};
// Throws Input naming projectFile when the project holds nothing to compute (checked before any map is read).
void requireProjectTables(const Project& project, const std::string& projectFile);
// Every table the project holds, computed on map (its first map, read in its declared unit): trees.csv and
// furrows.csv, plots.csv, growth*.csv with their hand comparisons, selection_stats.csv and selection_plants.csv,
// annotations.geojson (always).
ProjectTables projectTables(const Project& project, const std::string& projectFile, const Map& map,
                            Progress& progress = noProgress());

}  // namespace cc
