// cropcloud-cli trees MAP --centres CENTRES.csv [--zref Z | --zref-points PTS.csv | --ground METHOD]
//   --table OUT.csv [--furrows FURROWS.csv]
// Seed 002's orchard measurements from tree centres and canopy radii the user placed (columns furrow,tree,x,y,
// radius in the original frame). z_ref is a level (--zref, original z), a plane through picked ground points
// (--zref-points x,y,z: least squares through 3 or more, horizontal through the mean of 1 or 2), or a ground
// model fitted on the map (default: auto). The table is the one `run` and the desktop app write for a project
// (project_tables.h), its annotation columns empty.
#include <iostream>

#include "cli/common.h"
#include "cli/ground_args.h"
#include "cropcloud/error.h"
#include "cropcloud/eval.h"
#include "cropcloud/ground.h"
#include "cropcloud/io.h"
#include "cropcloud/plots.h"
#include "cropcloud/project_tables.h"
#include "cropcloud/trees.h"

namespace cc::cli {

namespace {

double cell(const CsvTable& t, size_t row, const std::string& col) {
  double v;
  const std::string& s = t.rows[row][t.column(col)];
  if (!parseNumber(s, v))
    throwInput(t.path, "row " + std::to_string(row + 2) + ": " + col + " '" + s + "' is not a number");
  return v;
}

}  // namespace

void addTrees(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("trees", "Orchard canopy height, crown diameter, tree and furrow spacing (seed 002)");
  struct Opts {
    std::string map, centres, table, furrows, units;
    GroundArgs ground{"auto"};
    double canopyMin = TreeParams{}.canopyMinHeightM;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("MAP", o->map, "Point-cloud file")->required();
  cmd->add_option("--centres", o->centres, "CSV with furrow,tree,x,y,radius (original frame, metres)")->required();
  addGroundArgs(*cmd, o->ground, "Ground model as z_ref when no z-ref is given");
  cmd->add_option("--canopy-min-height", o->canopyMin,
                  "Points this far above z_ref count as canopy for the measured crown diameter, m")
      ->capture_default_str();
  cmd->add_option("--table", o->table, "Output CSV, one row per tree")->required();
  cmd->add_option("--furrows", o->furrows, "Output CSV, one row per furrow");
  addUnitsOption(*cmd, o->units);
  cmd->callback([&run, o] {
    run = [o] {
      StderrProgress progress;
      const CsvTable centres = readCsvTable(o->centres);
      const Map m = readMapIn(o->map, o->units, progress);
      if (m.empty()) throwInput(o->map, "the map holds no points");
      std::vector<TreeInput> in;
      for (size_t r = 0; r < centres.rows.size(); ++r) {
        TreeInput t;
        const double f = cell(centres, r, "furrow"), k = cell(centres, r, "tree");
        if (f != std::floor(f) || k != std::floor(k))
          throwInput(centres.path, "row " + std::to_string(r + 2) + ": furrow and tree must be whole numbers");
        t.furrow = int(f);
        t.tree = int(k);
        t.centreLocal = Eigen::Vector2d(cell(centres, r, "x"), cell(centres, r, "y")) - m.offset.head<2>();
        t.radiusM = cell(centres, r, "radius");
        in.push_back(t);
      }
      const GroundModel zref = groundForHeights(m, o->ground, "tree canopy heights", progress);
      TreeParams tp;
      tp.canopyMinHeightM = o->canopyMin;
      // The project's trees table (project_tables.h): run and the desktop app write these same columns.
      const TreesTable table = treesTable(m, XYGridIndex(m), in, zref, tp, progress);
      const OrchardResult& res = table.result;
      const TableDigits d = mapTableDigits(m);
      writeTextFile(o->table, treesCsv(table, d));
      if (!o->furrows.empty()) writeTextFile(o->furrows, furrowsCsv(table, d));
      std::cerr << "wrote " << res.trees.size() << " trees to " << o->table;
      if (res.treesWithoutPoints)
        std::cerr << " (" << res.treesWithoutPoints << " cylinders hold no point above z_ref: heights empty)";
      std::cerr << "\n";
      return kOk;
    };
  });
}

}  // namespace cc::cli
