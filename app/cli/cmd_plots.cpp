// cropcloud-cli plots MAP ...: detect the plots of a row-crop trial (seed 000 3.3), write the grid and the per-plot
// table; and the helpers `heights --grid` shares (plot_table.h).
#include <iostream>
#include <memory>

#include "cli/common.h"
#include "cli/plot_table.h"
#include "cropcloud/error.h"
#include "cropcloud/ground.h"
#include "cropcloud/io.h"
#include "cropcloud/plots.h"
#include "cropcloud/project.h"
#include "cropcloud/project_tables.h"

namespace cc::cli {

void addPlotGroundOptions(CLI::App& cmd, PlotTableOptions& o) {
  cmd.add_option("--plot-ground", o.plotGround,
                 "plot-plane: a plane per plot through the ground between the plots within 0.5 m of it (its own "
                 "points at ground level where plots touch; seed 000); "
                 "field: the field model itself (default with --zref/--zref-points: heights above the z-ref)")
      ->check(CLI::IsMember({"plot-plane", "field"}));
  cmd.add_option("--ground-ring", o.groundRing,
                 "plot-plane: width of the ground between plots around each box the plane is fitted to, m; 0 = the "
                 "box's own points at ground level (plots on raised beds, whose alleys lie lower)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

void addPlotTableOptions(CLI::App& cmd, PlotTableOptions& o) {
  addGroundArgs(cmd, o.ground, "Field ground model (no z-ref given)");
  addPlotGroundOptions(cmd, o);
  cmd.add_option("--percentiles", o.percentiles, "Height percentiles, comma separated")->delimiter(',');
  cmd.add_option("--design", o.design, "Trial design CSV (plot_id, or row and col, then any columns)");
  cmd.add_option("--long", o.longTable, "Long CSV: plot_id,trait,value,unit,method");
  cmd.add_option("--geojson", o.geojson, "GeoJSON polygons with the table's keys (original frame, map CRS)");
}

PlotMeasureParams measureParams(const PlotTableOptions& o) {
  PlotMeasureParams p;
  p.percentiles = o.percentiles;
  const std::string mode = o.plotGround.empty() ? (o.ground.zrefGiven() ? "field" : "plot-plane") : o.plotGround;
  p.groundMode = mode == "field" ? PlotGroundMode::FieldModel : PlotGroundMode::PlotPlane;
  p.groundRingM = o.groundRing;
  return p;
}

PlotMeasureParams measureParams(const PlotTableOptions& o, const ProjectGround& ground, const PlotGrid& grid) {
  // A project's plots table (project_tables.h) unless a flag says otherwise.
  PlotMeasureParams p = plotMeasureParams(ground, grid);
  p.percentiles = o.percentiles;
  p.groundRingM = o.groundRing;
  if (!o.plotGround.empty())
    p.groundMode = o.plotGround == "field" ? PlotGroundMode::FieldModel : PlotGroundMode::PlotPlane;
  return p;
}

void writePlotTables(PlotTable& table, const PlotTableOptions& o) {
  for (const std::string& n : table.notes) std::cerr << "note: " << n << "\n";
  if (!o.design.empty()) {
    const DesignJoinReport rep = joinDesign(table, readTrialDesign(o.design));
    std::cerr << "design: " << rep.matched << " plots matched";
    if (!rep.unmatchedDesignKeys.empty()) {
      std::cerr << "; design keys without a plot:";
      for (const auto& k : rep.unmatchedDesignKeys) std::cerr << ' ' << k;
    }
    if (!rep.plotsWithoutDesign.empty()) {
      std::cerr << "; plots without a design row:";
      for (const auto& k : rep.plotsWithoutDesign) std::cerr << ' ' << k;
    }
    std::cerr << '\n';
  }
  // With the annotation columns of a project's table (empty here): this table and `run`'s have one schema.
  writeTextFile(o.table, plotsCsv(table, Project{}));
  if (!o.longTable.empty()) writeTextFile(o.longTable, plotTableLongCsv(table));
  if (!o.geojson.empty()) writeTextFile(o.geojson, plotTableGeoJson(table));
}

ProjectGround plotFieldGround(const Map& map, const PlotTableOptions& o, const std::string& context,
                              Progress& progress) {
  ProjectGround g;
  g.model = groundForHeights(map, o.ground, context, progress);
  g.userLevel = o.ground.zrefGiven();
  g.name = o.ground.level() ? "z-ref level" : o.ground.picks() ? "z-ref points" : o.ground.method;
  return g;
}

int runHeightsFromGrid(const std::string& mapPath, const std::string& gridPath, const PlotTableOptions& o) {
  StderrProgress progress;
  const PlotGrid grid = readPlotGrid(gridPath);
  const Map map = readMapIn(mapPath, o.units, progress);
  const ProjectGround ground = plotFieldGround(map, o, "plot heights", progress);
  PlotTable table = plotsTable(map, grid, ground, measureParams(o, ground, grid), progress);
  writePlotTables(table, o);
  std::cerr << "wrote " << table.plots.size() << " plots to " << o.table << "\n";
  return kOk;
}

void addPlots(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("plots", "Detect the plots of a row-crop trial and measure their heights (seed 000)");
  struct Opts {
    std::string map, gridOut, corners;
    int count = 0, rows = 0, cols = 0;
    double minHeight = 0;
    std::string numbering = "serpentine", startCorner = "first-row-first-col";
    uint64_t seed = 1;
    bool json = false;
    PlotTableOptions table;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("MAP", o->map, "Field map")->required();
  cmd->add_option("--count", o->count, "Expected number of plots (k of the k-means); estimated when omitted")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--min-height", o->minHeight,
                  "Canopy threshold above ground, m (default: read locally, 0.4 x the canopy top of each 0.5 m cell and "
                  "its neighbours, never below 0.15 m)");
  cmd->add_option("--rows", o->rows, "Number of plot rows (with --cols)")->check(CLI::PositiveNumber);
  cmd->add_option("--cols", o->cols, "Number of plots per row (with --rows)")->check(CLI::PositiveNumber);
  cmd->add_option("--numbering", o->numbering, "Plot numbering: row-major or serpentine")
      ->check(CLI::IsMember({"row-major", "serpentine"}))
      ->capture_default_str();
  cmd->add_option("--start-corner", o->startCorner,
                  "Corner of plot 1: first-row-first-col, first-row-last-col, last-row-first-col, last-row-last-col")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "k-means seed")->capture_default_str();
  cmd->add_option("--grid-out", o->gridOut, "Write the fitted grid (JSON; edit it and rerun heights --grid)")
      ->required();
  cmd->add_option("--corners", o->corners, "CSV of each plot's four corners (original frame)");
  cmd->add_option("--table", o->table.table, "Per-plot CSV")->required();
  cmd->add_flag("--json", o->json, "Print the detection summary as JSON");
  addPlotTableOptions(*cmd, o->table);
  addUnitsOption(*cmd, o->table.units);
  cmd->callback([&run, o] {
    run = [o] {
      if ((o->rows > 0) != (o->cols > 0)) throwUsage("--rows/--cols", "give both --rows and --cols, or neither");
      PlotDetectParams dp;
      dp.expectedCount = o->count;
      dp.minHeightM = o->minHeight;
      dp.rows = o->rows, dp.cols = o->cols;
      dp.numbering = parseNumbering(o->numbering);
      dp.startCorner = parseStartCorner(o->startCorner);
      dp.kmeansSeed = o->seed;
      StderrProgress progress;
      const Map map = readMapIn(o->map, o->table.units, progress);
      const ProjectGround ground = plotFieldGround(map, o->table, "plot detection", progress);
      const PlotDetection det = detectPlots(map, ground.model, dp, progress);
      writePlotGrid(det.grid, o->gridOut);
      if (!o->corners.empty()) writeTextFile(o->corners, plotCornersCsv(det.grid));
      // The grid carries the detection's threshold and confidence: `heights --grid` on the saved grid and a
      // project holding it measure this same table.
      PlotMeasureParams mp = measureParams(o->table, ground, det.grid);
      mp.canopySplit = &det.canopySplit;
      PlotTable table = plotsTable(map, det.grid, ground, mp, progress);
      writePlotTables(table, o->table);
      for (const auto& n : det.notes) std::cerr << "note: " << n << "\n";
      if (o->json) {
        std::cout << detectionSummaryJson(det) << "\n";
      } else {
        std::cout << det.occupiedCells << " plots in a " << det.grid.rows << " x " << det.grid.cols << " grid at "
                  << det.grid.angleRad * 180 / M_PI << " deg, " << det.grid.plotLengthM << " x "
                  << det.grid.plotWidthM << " m; votes: angle " << det.angleVotes << ", length " << det.lengthVotes
                  << ", width " << det.widthVotes << " of " << det.clusterBoxes.size() << " clusters\n";
      }
      return kOk;
    };
  });
}

}  // namespace cc::cli
