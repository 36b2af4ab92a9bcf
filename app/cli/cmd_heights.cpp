// cropcloud-cli heights MAP --regions REGIONS.geojson [--ground METHOD | --zref Z | --zref-points CSV] [--per-region]
//   [--percentiles ...]
//   [--pot-height H] --table OUT.csv
// One row per polygon: id, point count, ground elevation at the polygon's centroid (original frame) and the height
// statistics of seed 000. Polygons are measured as the plots of a grid are (measureRegions): a plane per polygon
// through the field ground's level on the ground between the polygons (--ground-ring, --plot-ground), heights of
// the points above the ground band, so a grid's boxes give the same heights as polygons or as `heights --grid`.
// --per-region fits METHOD inside each polygon instead and takes every point's height above it.
#include <iostream>

#include "cli/common.h"
#include "cli/csv_out.h"
#include "cli/ground_args.h"
#include "cli/plot_table.h"
#include "cropcloud/geo.h"
#include "cropcloud/ground.h"
#include "cropcloud/ground_quality.h"
#include "cropcloud/heights.h"
#include "cropcloud/io.h"
#include "cropcloud/project_tables.h"

namespace cc::cli {

void addHeights(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("heights", "Height statistics above ground per polygon of a GeoJSON file");
  struct Opts {
    std::string map, regions, grid, table, percentiles = "50,75,90,95,97.5,99,99.5", units;
    GroundArgs ground{"auto"};
    double potHeight = 0;
    bool perRegion = false, allPoints = false;
    PlotTableOptions plot;  // --plot-ground, --ground-ring: the polygons' own ground, as the grid's plots have
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("MAP", o->map, "Point-cloud file")->required();
  auto* regionsOpt =
      cmd->add_option("--regions", o->regions, "GeoJSON FeatureCollection of Polygon/MultiPolygon (original frame)");
  // The plots table (see `plots`) recomputed from an edited grid file; a different table shape, same columns as plots.
  auto* gridOpt = cmd->add_option("--grid", o->grid, "Plot grid JSON (from plots --grid-out): one row per plot");
  regionsOpt->excludes(gridOpt);
  addGroundArgs(*cmd, o->ground, "Ground model (--grid: the field model the plot planes start from)");
  cmd->add_flag("--per-region", o->perRegion, "Fit the ground inside each polygon instead of once on the map");
  addPlotGroundOptions(*cmd, o->plot);
  cmd->add_flag("--all-points", o->allPoints,
                "Heights of every point above the polygon's ground, not only those above the 8 cm ground band "
                "(a sward's low points are grass; a plot's are the soil under its canopy)");
  cmd->add_option("--percentiles", o->percentiles, "Comma-separated percentiles in [0, 100]")->capture_default_str();
  cmd->add_option("--pot-height", o->potHeight, "Subtract a known pot height from every height (seed 001), m");
  cmd->add_option("--table", o->table, "Output CSV")->required();
  addUnitsOption(*cmd, o->units);
  cmd->callback([&run, o] {
    run = [o]() -> int {
      if (!o->grid.empty()) {
        if (o->allPoints) throwUsage("--all-points", "applies to --regions (a grid's plots keep the plots' rule)");
        PlotTableOptions t = o->plot;
        t.ground = o->ground;
        if (o->perRegion) throwUsage("--per-region", "applies to --regions, not --grid");
        t.percentiles = parseNumberList(o->percentiles, "--percentiles");
        t.table = o->table;
        t.units = o->units;
        return runHeightsFromGrid(o->map, o->grid, t);
      }
      if (o->regions.empty()) throwUsage("--regions", "give --regions REGIONS.geojson or --grid GRID.json");
      if (o->perRegion && o->ground.zrefGiven())
        throwUsage("--per-region", "fits a ground model inside each polygon: give --ground METHOD, not a z-ref");
      StderrProgress progress;
      HeightStatsParams hp;
      hp.percentiles = parseNumberList(o->percentiles, "--percentiles");
      hp.potHeightM = o->potHeight;
      const std::vector<Region> regions = readGeoJsonRegions(o->regions);
      const Map m = readMapIn(o->map, o->units, progress);
      if (m.empty()) throwInput(o->map, "the map holds no points");
      GroundModel whole;
      if (!o->perRegion) whole = groundForHeights(m, o->ground, "region heights", progress);
      std::vector<std::string> header = {"id", "n_points", "ground_z", "h_max", "h_mean"};
      for (double p : hp.percentiles) header.push_back(percentileColumnName(p));
      std::vector<std::vector<std::string>> rows;
      size_t empty = 0;
      const TableDigits d = mapTableDigits(m);
      auto row = [&](const Region& region, const HeightStats& s, const GroundModel* g) {
        std::vector<std::string> out = {region.id, std::to_string(s.count)};
        const Eigen::Vector2d c = regionCentroid(region) - m.offset.head<2>();
        out.push_back(g ? num(g->groundZAt(c.x(), c.y()) + m.offset.z(), d.length) : "");
        if (s.count == 0) {
          ++empty;
          out.resize(header.size());
          return out;
        }
        out.push_back(num(s.maxM, d.length));
        out.push_back(num(s.meanM, d.length));
        for (double v : s.valuesM) out.push_back(num(v, d.length));
        return out;
      };
      if (!o->perRegion) {
        // Every polygon over its own ground, as the plots of a grid (the same function measures both).
        PlotTableOptions plot = o->plot;
        plot.ground = o->ground;  // a z-ref: heights above it (plot-plane would look for soil between the polygons)
        PlotMeasureParams mp = measureParams(plot);
        mp.percentiles = hp.percentiles, mp.potHeightM = hp.potHeightM, mp.allPointHeights = o->allPoints;
        const RegionHeights heights = measureRegions(m, regions, whole, mp, progress);
        for (const std::string& n : heights.notes) std::cerr << "note: " << n << "\n";
        for (size_t r = 0; r < regions.size(); ++r) {
          const RegionMeasurement& h = heights.regions[r];
          std::vector<std::string> out = {regions[r].id, std::to_string(h.nPoints), num(h.groundZ, d.length),
                                          num(h.hMax, d.length), num(h.hMean, d.length)};
          for (double v : h.hPercentiles) out.push_back(num(v, d.length));
          empty += h.nHeightPoints == 0;
          rows.push_back(std::move(out));
        }
      } else {
        const XYGridIndex index(m);
        for (size_t r = 0; r < regions.size(); ++r) {
          progress.check(double(r) / double(regions.size()), "heights per region");
          // The grid index's order of the points, as the per-region ground fit has always been given them.
          const Indices idx = index.inRegion(regions[r]);
          if (idx.empty()) {
            rows.push_back(row(regions[r], HeightStats{}, nullptr));
            continue;
          }
          GroundModel g;
          try {
            // A plot polygon under a closed canopy shows its soil only through gaps (8 % of the footprint's cells
            // on a wheat plot): the footprint rule, made for one plane across a hilly map, does not apply inside
            // one polygon; the tilt, share, below and lowest-surface checks do.
            GroundSanityParams sp;
            sp.minFootprintShare = 0;
            g = fitSoilGround(m, idx, o->ground.method, "region " + regions[r].id, noProgress(), sp);
          } catch (const Error& e) {
            if (e.kind() == ErrorKind::Cancelled) throw;
            throwProcessing("region " + regions[r].id, e.problem(),
                            "try without --per-region, or give the soil level with --zref");
          }
          rows.push_back(row(regions[r], regionHeights(m, idx, g, hp), &g));
        }
      }
      writeCsvRows(o->table, header, rows);
      std::cerr << "wrote " << rows.size() << " regions to " << o->table;
      if (empty) std::cerr << " (" << empty << " hold no points above their ground: their heights are empty)";
      std::cerr << "\n";
      return kOk;
    };
  });
}

}  // namespace cc::cli
