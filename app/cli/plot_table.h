// The per-plot table outputs shared by `plots` and `heights --grid` (which recomputes them from an edited grid).
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli/ground_args.h"
#include "cropcloud/plots.h"
#include "cropcloud/project_tables.h"

namespace cc::cli {

struct PlotTableOptions {
  // Field ground model (a single RANSAC plane can lock onto a canopy layer), or the user's z-ref.
  GroundArgs ground{"local"};
  std::string plotGround;  // plot-plane | field; empty = plot-plane above a fitted model, field above a z-ref
  double groundRing = PlotMeasureParams{}.groundRingM;  // ground between plots the plot plane is fitted to, m
  std::vector<double> percentiles{50, 75, 90, 95, 97.5, 99, 99.5};
  std::string design, table, longTable, geojson;
  std::string units;  // --units of the map (cli/common.h)
};

// Adds --ground, --zref, --zref-points, --plot-ground, --ground-ring, --percentiles, --design, --long, --geojson (not --table: the caller owns it).
void addPlotTableOptions(CLI::App& cmd, PlotTableOptions& o);
// Adds only --plot-ground and --ground-ring (heights --regions: polygons get the plots' own ground).
void addPlotGroundOptions(CLI::App& cmd, PlotTableOptions& o);
// Polygons (heights --regions): plot planes, or straight above a z-ref, as the flags say.
PlotMeasureParams measureParams(const PlotTableOptions& o);
// A grid: the project's plots table (plotMeasureParams of project_tables.h), overridden by the flags given.
PlotMeasureParams measureParams(const PlotTableOptions& o, const ProjectGround& ground, const PlotGrid& grid);
// The field ground of the table (groundForHeights of ground_args.h), as a project's ground.
ProjectGround plotFieldGround(const Map& map, const PlotTableOptions& o, const std::string& context,
                              Progress& progress);
// Joins the design (if any; unmatched keys to stderr) and the (empty) annotation columns, and writes the table, long table and GeoJSON requested.
void writePlotTables(PlotTable& table, const PlotTableOptions& o);
// heights MAP --grid GRID.json --table PLOTS.csv: the plots table recomputed from a grid file.
int runHeightsFromGrid(const std::string& mapPath, const std::string& gridPath, const PlotTableOptions& o);

}  // namespace cc::cli
