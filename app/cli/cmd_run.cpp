// cropcloud-cli run PROJECT.cropcloud --out DIR [--json]
// Recomputes headless every table a desktop project holds (issues 5, 15) through core's projectTables, the functions
// the desktop app's panels call: the trees and furrows tables of seed 002, and, when the project has a plot grid,
// the plots table (as `heights --grid` computes it); both carry the annotation columns (labels of the
// annotations on each tree or plot, its note and flag), and the annotations go to annotations.geojson. Map paths
// relative to the project file are taken from the project file's folder. Tables are computed on the first map (the
// one the GUI shows), except the growth tables (issue 6), written when every one of two or more maps has a date:
// growth.csv (growth region), growth_plots.csv and growth_trees.csv, through the request the GUI's growth panel
// computes, each with its comparison against the hand-measured heights (growth_comparison.csv ...) when every map
// has one. Selections with a routine give selection_stats.csv and selection_plants.csv through analyseSelection, as
// the GUI's Selection dock.
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/common.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "cropcloud/project.h"
#include "cropcloud/project_tables.h"

namespace cc::cli {

void addRun(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("run", "Recompute every table of a .cropcloud project (trees, furrows, plots)");
  struct Opts {
    std::string project, out;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("PROJECT", o->project, "Project file saved by the desktop app (.cropcloud)")->required();
  cmd->add_option("--out", o->out, "Output folder (created if missing)")->required();
  cmd->add_flag("--json", o->json, "Print what was written as JSON on stdout");
  cmd->callback([&run, o] {
    run = [o]() -> int {
      namespace fs = std::filesystem;
      StderrProgress progress;
      const Project p = loadProject(o->project);
      if (p.mapPaths.empty()) throwInput(o->project, "the project names no map");
      requireProjectTables(p, o->project);
      const std::string mapPath = resolveProjectPath(p.mapPaths.front(), o->project);
      const Map m = readMapIn(mapPath, p.mapUnits.empty() ? std::string() : p.mapUnits.front(), progress);
      if (m.empty()) throwInput(mapPath, "the map holds no points");
      const ProjectTables tables = projectTables(p, o->project, m, progress);
      for (const std::string& n : tables.notes) std::cerr << "note: " << n << "\n";
      std::error_code ec;
      fs::create_directories(o->out, ec);
      if (ec) throwInput(o->out, "cannot create the output folder: " + ec.message());
      nlohmann::json written = nlohmann::json::array();
      for (const TableFile& f : tables.files) {
        const std::string path = (fs::path(o->out) / f.fileName).string();
        writeTextFile(path, f.text);
        written.push_back({{"table", f.label}, {"path", path}, {"rows", f.rows}});
        if (!o->json) std::cout << "wrote " << f.rows << " " << f.label << " to " << path << "\n";
      }
      if (o->json)
        std::cout << nlohmann::json{{"project", o->project}, {"map", mapPath}, {"written", written}}.dump(2) << "\n";
      return kOk;
    };
  });
}

}  // namespace cc::cli
