// cropcloud-cli run PROJECT.cropcloud --out DIR [--json]
// Recomputes headless every table a desktop project holds (issue 5): the trees and furrows tables of seed 002
// through the same core routine the GUI's trees panel uses (measureOrchard), and, when the project has a plot
// grid, the plots table through the code of `heights --grid`; both carry the annotation columns (labels of the
// annotations on each tree or plot, its note and flag), and the annotations go to annotations.geojson. Map paths
// relative to the project file are taken from the project file's folder. Tables are computed on the first map (the
// one the GUI shows), except the growth tables (issue 6), written when every one of two or more maps has a date:
// growth.csv (growth region), growth_plots.csv and growth_trees.csv, through the request the GUI's growth panel
// computes, each with its comparison against the hand-measured heights (growth_comparison.csv ...) when every map
// has one. Selections with a routine give selection_stats.csv and selection_plants.csv through analyseSelection, as
// the GUI's Selection dock.
#include <algorithm>
#include <filesystem>
#include <optional>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "cli/common.h"
#include "cli/csv_out.h"
#include "cli/plot_table.h"
#include "cropcloud/annotations.h"
#include "cropcloud/geo.h"
#include "cropcloud/ground.h"
#include "cropcloud/ground_quality.h"
#include "cropcloud/growth.h"
#include "cropcloud/io.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/plots.h"
#include "cropcloud/project.h"
#include "cropcloud/selection.h"
#include "cropcloud/trees.h"

namespace cc::cli {

namespace {
namespace fs = std::filesystem;

std::string resolveMapPath(const std::string& mapPath, const std::string& projectPath) {
  const fs::path p(mapPath);
  if (p.is_absolute()) return p.string();
  return (fs::absolute(fs::path(projectPath)).parent_path() / p).lexically_normal().string();
}

// The project's z-ref as the GUI's ProjectModel builds it: level or picks as a plane, Ground as a fitted model.
GroundModel projectZRef(const Project& p, const Map& m, const std::string& projectPath, Progress& progress) {
  switch (p.zref.mode) {
    case ZRef::Mode::Level:
    case ZRef::Mode::Points:
      return zrefPlane(p.zref, m);
    case ZRef::Mode::Ground:
      return fitSoilGround(m, allIndices(m), p.zref.groundMethod.empty() ? "auto" : p.zref.groundMethod,
                           "the project's z-ref", progress);
    case ZRef::Mode::None:
      break;
  }
  throwInput(projectPath, "the project has trees but no z-ref, so canopy heights cannot be measured",
             "set the z-ref in the desktop app (Z-ref panel) and save");
}

}  // namespace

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
      StderrProgress progress;
      const Project p = loadProject(o->project);
      if (p.mapPaths.empty()) throwInput(o->project, "the project names no map");
      const std::vector<GrowthSubject> growth = projectGrowthSubjects(p);
      const bool selectionRoutines =
          std::any_of(p.selections.begin(), p.selections.end(), [](const SelectionShape& s) { return s.routine.any(); });
      if (p.trees.empty() && p.plotGridJson.empty() && growth.empty() && !selectionRoutines && p.annotations.empty())
        throwInput(o->project, "the project holds no trees, no plot grid, no annotation, no analysed selection and no "
                               "dated maps with a growth region: there is nothing to compute");
      const std::string mapPath = resolveMapPath(p.mapPaths.front(), o->project);
      const Map m = readMapIn(mapPath, p.mapUnits.empty() ? std::string() : p.mapUnits.front(), progress);
      const TableDigits digits = tableDigitsOf(m);
      if (m.empty()) throwInput(mapPath, "the map holds no points");
      std::error_code ec;
      fs::create_directories(o->out, ec);
      if (ec) throwInput(o->out, "cannot create the output folder: " + ec.message());
      nlohmann::json written = nlohmann::json::array();
      auto report = [&](const std::string& table, const std::string& path, size_t rows) {
        written.push_back({{"table", table}, {"path", path}, {"rows", rows}});
        if (!o->json) std::cout << "wrote " << rows << " " << table << " to " << path << "\n";
      };

      if (!p.trees.empty()) {
        const GroundModel zref = projectZRef(p, m, o->project, progress);
        const std::vector<int> numbers = treeNumbers(p.trees);
        std::vector<TreeInput> in(p.trees.size());
        for (size_t k = 0; k < p.trees.size(); ++k) {
          in[k].furrow = p.trees[k].furrow;
          in[k].tree = numbers[k];
          in[k].centreLocal = p.trees[k].centre - m.offset.head<2>();
          in[k].radiusM = p.trees[k].radiusM;
        }
        TreeParams tp;
        const auto it = p.parameters.find("canopy_min_height_m");
        if (it != p.parameters.end()) tp.canopyMinHeightM = it->second;
        const XYGridIndex index(m);
        const OrchardResult res = measureOrchard(m, index, in, zref, tp, progress);
        std::vector<std::vector<std::string>> rows, frows;
        // Core sorts the trees by (furrow, tree); the annotation columns follow the project's order.
        const std::vector<AnnotationColumns> byTree = treeAnnotationColumns(p);
        std::map<std::pair<int, int>, const AnnotationColumns*> notesOf;
        for (size_t k = 0; k < in.size(); ++k) notesOf[{in[k].furrow, in[k].tree}] = &byTree[k];
        for (const TreeResult& t : res.trees) {
          const AnnotationColumns& n = *notesOf.at({t.furrow, t.tree});
          rows.push_back({std::to_string(t.furrow), std::to_string(t.tree), num(t.centre.x(), digits.coordinate),
                          num(t.centre.y(), digits.coordinate), num(t.radiusM, digits.length),
                          num(t.canopyHeightM, digits.length), num(t.crownDiameterM, digits.length),
                          num(t.crownDiameterPointsM, digits.length), num(t.treeToTreeM, digits.length), n.labels,
                          n.note, n.flag});
        }
        for (const FurrowResult& f : res.furrows)
          frows.push_back({std::to_string(f.furrow), std::to_string(f.trees), num(f.meanCanopyHeightM, digits.length),
                           num(f.meanCrownDiameterM, digits.length), num(f.meanTreeToTreeM, digits.length),
                           num(f.furrowToNextM, digits.length)});
        const std::string treesPath = (fs::path(o->out) / "trees.csv").string();
        const std::string furrowsPath = (fs::path(o->out) / "furrows.csv").string();
        writeCsvRows(treesPath,
                     {"furrow", "tree", "x", "y", "radius", "canopy_height", "crown_diameter", "crown_diameter_points",
                      "tree_to_tree", kAnnotationColumnNames[0], kAnnotationColumnNames[1], kAnnotationColumnNames[2]},
                     rows);
        writeCsvRows(furrowsPath,
                     {"furrow", "n_trees", "mean_canopy_height", "mean_crown_diameter", "mean_tree_to_tree",
                      "furrow_to_next"},
                     frows);
        report("trees", treesPath, rows.size());
        report("furrows", furrowsPath, frows.size());
      }

      if (!p.plotGridJson.empty()) {
        const PlotGrid grid = plotGridFromJson(p.plotGridJson, o->project);
        // The defaults of `heights --grid`, whose table this is; a project fitted on a named ground model keeps it.
        PlotTableOptions t;
        t.ground.method =
            p.zref.mode == ZRef::Mode::Ground && !p.zref.groundMethod.empty() ? p.zref.groundMethod : "auto";
        t.table = (fs::path(o->out) / "plots.csv").string();
        const GroundModel field = fitSoilGround(m, allIndices(m), t.ground.method, "plot heights", progress);
        PlotTable table = measurePlots(m, grid, field, measureParams(t), progress);
        joinAnnotations(table, p);
        writePlotTables(table, t);
        report("plots", t.table, table.plots.size());
      }
      // Growth over time (several dated maps): the same request the desktop app's growth panel computes.
      std::vector<std::string> paths;
      for (const std::string& mp : p.mapPaths) paths.push_back(resolveMapPath(mp, o->project));
      for (const GrowthSubject subject : growth) {
        const GrowthTable table = computeGrowth(projectGrowthRequest(p, subject, paths), progress);
        const std::string path = (fs::path(o->out) / (growthSubjectName(subject) + ".csv")).string();
        writeTextFile(path, growthTableCsv(table));
        report(growthSubjectName(subject), path, table.regionIds.size() * table.maps.size() * table.statistics.size());
        // Seed 000 table 4.5 when every map has a hand-measured height, as the GUI's Growth vs hand table exports.
        const std::vector<double> hand = projectHandHeights(p);
        if (hand.empty()) continue;
        const std::vector<HandComparison> cmp = compareAllWithHand(table, hand);
        const std::string cmpPath = (fs::path(o->out) / (growthSubjectName(subject) + "_comparison.csv")).string();
        writeTextFile(cmpPath, handComparisonCsv(table, cmp));
        report(growthSubjectName(subject) + " comparison", cmpPath, cmp.size() * table.maps.size());
      }
      if (selectionRoutines) {
        // The z-ref as the GUI holds it; a selection that needs it while the project has none fails with a message.
        std::optional<GroundModel> zref;
        if (p.zref.mode != ZRef::Mode::None) zref = projectZRef(p, m, o->project, progress);
        std::vector<SelectionResult> results;
        results.reserve(p.selections.size());
        std::vector<NamedSelectionResult> named;
        for (const SelectionShape& s : p.selections) {
          if (!s.routine.any()) continue;
          results.push_back(analyseSelection(m, s.polygon, s.routine, zref ? &*zref : nullptr, progress));
          named.push_back({s.name, &results.back()});
          for (const std::string& note : results.back().notes)
            std::cerr << "note: selection " << s.name << ": " << note << "\n";
        }
        const std::string statsPath = (fs::path(o->out) / "selection_stats.csv").string();
        const std::string plantsPath = (fs::path(o->out) / "selection_plants.csv").string();
        writeTextFile(statsPath, selectionStatsCsv(named, digits));
        writeTextFile(plantsPath, selectionPlantsCsv(named, digits));
        size_t statsRows = 0, plantRows = 0;
        for (const SelectionResult& r : results) statsRows += r.hasStats, plantRows += r.traits.size();
        report("selection statistics", statsPath, statsRows);
        report("selection plants", plantsPath, plantRows);
      }
      // Always written (an empty collection when there is none), so a script can rely on the file.
      const std::string annotationsPath = (fs::path(o->out) / "annotations.geojson").string();
      writeAnnotationsGeoJson(p.annotations, annotationsPath, m.crs);
      report("annotations", annotationsPath, p.annotations.size());
      if (o->json) std::cout << nlohmann::json{{"project", o->project}, {"map", mapPath}, {"written", written}}.dump(2)
                             << "\n";
      return kOk;
    };
  });
}

}  // namespace cc::cli
