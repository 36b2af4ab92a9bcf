// The per-plot table outputs shared by `plots` and `heights --grid` (which recomputes them from an edited grid).
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cropcloud/plots.h"

namespace cc::cli {

struct PlotTableOptions {
  std::string ground = "local";  // field ground model (fitGroundByName); a single RANSAC plane can lock onto a canopy layer
  std::string plotGround = "plot-plane";  // plot-plane | field
  double groundRing = PlotMeasureParams{}.groundRingM;  // ground between plots the plot plane is fitted to, m
  std::vector<double> percentiles{50, 75, 90, 95, 97.5, 99, 99.5};
  std::string design, table, longTable, geojson;
};

// Adds --ground, --plot-ground, --ground-ring, --percentiles, --design, --long, --geojson (not --table: the caller owns it).
void addPlotTableOptions(CLI::App& cmd, PlotTableOptions& o);
// Adds only --plot-ground and --ground-ring (heights --regions: polygons get the plots' own ground).
void addPlotGroundOptions(CLI::App& cmd, PlotTableOptions& o);
PlotMeasureParams measureParams(const PlotTableOptions& o);
// Joins the design (if any; unmatched keys to stderr) and writes the table, long table and GeoJSON requested.
void writePlotTables(PlotTable& table, const PlotTableOptions& o);
// heights MAP --grid GRID.json --table PLOTS.csv: the plots table recomputed from a grid file.
int runHeightsFromGrid(const std::string& mapPath, const std::string& gridPath, const PlotTableOptions& o);

}  // namespace cc::cli
