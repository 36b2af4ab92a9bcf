// A project's tables (project_tables.h): the functions the desktop app, `run` and the table subcommands share.
#include "cropcloud/project_tables.h"

#include <algorithm>
#include <map>
#include <optional>

#include "cropcloud/csv_format.h"
#include "cropcloud/error.h"

namespace cc {

TableDigits mapTableDigits(const Map& map) { return tableDigits(medianPointSpacing(map)); }

// ---- trees --------------------------------------------------------------------------------------------------------

TreeParams projectTreeParams(const Project& project) {
  TreeParams tp;
  const auto it = project.parameters.find("canopy_min_height_m");
  if (it != project.parameters.end()) tp.canopyMinHeightM = it->second;
  return tp;
}

std::vector<TreeInput> projectTreeInputs(const Project& project, const Map& map) {
  const std::vector<int> numbers = treeNumbers(project.trees);
  std::vector<TreeInput> in(project.trees.size());
  for (size_t k = 0; k < project.trees.size(); ++k) {
    in[k].furrow = project.trees[k].furrow;
    in[k].tree = numbers[k];
    in[k].centreLocal = project.trees[k].centre - map.offset.head<2>();
    in[k].radiusM = project.trees[k].radiusM;
  }
  return in;
}

TreesTable treesTable(const Map& map, const XYGridIndex& index, const std::vector<TreeInput>& trees,
                      const GroundModel& ground, const TreeParams& params, Progress& progress) {
  TreesTable t;
  t.result = measureOrchard(map, index, trees, ground, params, progress);
  t.notes.assign(t.result.trees.size(), AnnotationColumns{"", "", "0"});
  t.projectIndex.assign(t.result.trees.size(), -1);
  return t;
}

TreesTable projectTrees(const Project& project, const Map& map, const XYGridIndex& index, const GroundModel& ground,
                        Progress& progress) {
  const std::vector<TreeInput> in = projectTreeInputs(project, map);
  TreesTable t = treesTable(map, index, in, ground, projectTreeParams(project), progress);
  // Core sorts the trees by (furrow, tree); the annotation columns and the GUI's selection follow the project's
  // order, and (furrow, tree) is unique within a project (treeNumbers).
  const std::vector<AnnotationColumns> byTree = treeAnnotationColumns(project);
  std::map<std::pair<int, int>, int> inputOf;
  for (size_t k = 0; k < in.size(); ++k) inputOf[{in[k].furrow, in[k].tree}] = int(k);
  for (size_t r = 0; r < t.result.trees.size(); ++r) {
    const int k = inputOf.at({t.result.trees[r].furrow, t.result.trees[r].tree});
    t.projectIndex[r] = k;
    t.notes[r] = byTree[size_t(k)];
  }
  return t;
}

std::string treesCsv(const TreesTable& table, const TableDigits& d) {
  std::vector<std::vector<std::string>> rows;
  for (size_t r = 0; r < table.result.trees.size(); ++r) {
    const TreeResult& t = table.result.trees[r];
    const AnnotationColumns& n = table.notes[r];
    rows.push_back({std::to_string(t.furrow), std::to_string(t.tree), csvNumber(t.centre.x(), d.coordinate),
                    csvNumber(t.centre.y(), d.coordinate), csvNumber(t.radiusM, d.length),
                    csvNumber(t.canopyHeightM, d.length), csvNumber(t.crownDiameterM, d.length),
                    csvNumber(t.crownDiameterPointsM, d.length), csvNumber(t.treeToTreeM, d.length), n.labels, n.note,
                    n.flag});
  }
  return csvTable({"furrow", "tree", "x", "y", "radius", "canopy_height", "crown_diameter", "crown_diameter_points",
                   "tree_to_tree", kAnnotationColumnNames[0], kAnnotationColumnNames[1], kAnnotationColumnNames[2]},
                  rows);
}

std::string furrowsCsv(const TreesTable& table, const TableDigits& d) {
  std::vector<std::vector<std::string>> rows;
  for (const FurrowResult& f : table.result.furrows)
    rows.push_back({std::to_string(f.furrow), std::to_string(f.trees), csvNumber(f.meanCanopyHeightM, d.length),
                    csvNumber(f.meanCrownDiameterM, d.length), csvNumber(f.meanTreeToTreeM, d.length),
                    csvNumber(f.furrowToNextM, d.length)});
  return csvTable({"furrow", "n_trees", "mean_canopy_height", "mean_crown_diameter", "mean_tree_to_tree",
                   "furrow_to_next"},
                  rows);
}

// ---- plots --------------------------------------------------------------------------------------------------------

PlotMeasureParams plotMeasureParams(const ProjectGround& ground, const PlotGrid& grid) {
  PlotMeasureParams mp;
  // The user's level or picks are the soil: heights straight above them, not above planes through the points near
  // them (which would take the plants' lowest leaves for soil on a scan without any).
  mp.groundMode = ground.userLevel ? PlotGroundMode::FieldModel : PlotGroundMode::PlotPlane;
  mp.canopyThresholdM = grid.canopyThresholdM;
  return mp;
}

PlotTable plotsTable(const Map& map, const PlotGrid& grid, const ProjectGround& ground,
                     const PlotMeasureParams& params, Progress& progress) {
  return measurePlots(map, grid, ground.model, params, progress);
}

PlotTable projectPlots(const PlotGrid& grid, const Map& map, const ProjectGround& ground, Progress& progress) {
  return plotsTable(map, grid, ground, plotMeasureParams(ground, grid), progress);
}

std::string plotsCsv(const PlotTable& measured, const Project& project) {
  PlotTable t = measured;
  joinAnnotations(t, project);
  return plotTableWideCsv(t);
}

// ---- selections ---------------------------------------------------------------------------------------------------

std::vector<NamedSelectionResult> SelectionTables::named() const {
  std::vector<NamedSelectionResult> out;
  for (size_t k = 0; k < results.size(); ++k) out.push_back({names[k], &results[k]});
  return out;
}

bool projectSelectionsNeedGround(const Project& project) {
  return std::any_of(project.selections.begin(), project.selections.end(), [](const SelectionShape& s) {
    return s.routine.any() && s.routine.groundMethod.empty();
  });
}

SelectionTables projectSelections(const Project& project, const Map& map, const GroundModel* ground,
                                  Progress& progress) {
  SelectionTables t;
  for (const SelectionShape& s : project.selections) {
    if (!s.routine.any()) continue;
    t.results.push_back(analyseSelection(map, s.polygon, s.routine, ground, progress));
    t.names.push_back(s.name);
  }
  return t;
}

// ---- growth -------------------------------------------------------------------------------------------------------

PastureGrowthParams projectPastureParams(const Project& project) {
  PastureGrowthParams pp;
  const auto it = project.parameters.find("growth_perimeter_width_m");
  if (it != project.parameters.end()) pp.perimeterWidthM = it->second;
  return pp;
}

std::vector<GrowthTables> projectGrowth(const Project& project, const std::string& projectFile, Progress& progress) {
  std::vector<GrowthTables> out;
  const std::vector<std::string> paths = projectMapPaths(project, projectFile);
  const std::vector<double> hand = projectHandHeights(project);
  for (const GrowthSubject subject : projectGrowthSubjects(project)) {
    GrowthTables g{subject, computeGrowth(projectGrowthRequest(project, subject, paths), progress), {}};
    // Seed 000 table 4.5 when every map has a hand-measured height.
    if (!hand.empty()) g.comparison = compareAllWithHand(g.table, hand);
    out.push_back(std::move(g));
  }
  return out;
}

// ---- the whole project --------------------------------------------------------------------------------------------

namespace {
bool anySelectionRoutine(const Project& p) {
  return std::any_of(p.selections.begin(), p.selections.end(), [](const SelectionShape& s) { return s.routine.any(); });
}
}  // namespace

void requireProjectTables(const Project& p, const std::string& projectFile) {
  if (p.trees.empty() && p.plotGridJson.empty() && projectGrowthSubjects(p).empty() && !anySelectionRoutine(p) &&
      p.annotations.empty())
    throwInput(projectFile, "the project holds no trees, no plot grid, no annotation, no analysed selection and no "
                            "dated maps with a growth region: there is nothing to compute");
}

ProjectTables projectTables(const Project& p, const std::string& projectFile, const Map& map, Progress& progress) {
  requireProjectTables(p, projectFile);
  const bool selections = anySelectionRoutine(p);
  if (map.empty()) throwInput(projectFile, "the project's map holds no points");
  ProjectTables out;
  const TableDigits digits = mapTableDigits(map);
  // Fitted once, and only when a table needs it.
  std::optional<ProjectGround> ground;
  auto theGround = [&]() -> const ProjectGround& {
    if (!ground) {
      ground = projectGround(p, map, progress);
      out.notes.insert(out.notes.end(), ground->notes.begin(), ground->notes.end());
    }
    return *ground;
  };
  if (!p.trees.empty()) {
    const XYGridIndex index(map);
    const TreesTable t = projectTrees(p, map, index, theGround().model, progress);
    out.files.push_back({"trees.csv", "trees", treesCsv(t, digits), t.result.trees.size()});
    out.files.push_back({"furrows.csv", "furrows", furrowsCsv(t, digits), t.result.furrows.size()});
  }
  if (!p.plotGridJson.empty()) {
    const PlotGrid grid = plotGridFromJson(p.plotGridJson, projectFile + ": plot_grid");
    const PlotTable t = projectPlots(grid, map, theGround(), progress);
    out.notes.insert(out.notes.end(), t.notes.begin(), t.notes.end());
    out.files.push_back({"plots.csv", "plots", plotsCsv(t, p), t.plots.size()});
  }
  for (const GrowthTables& g : projectGrowth(p, projectFile, progress)) {
    const std::string name = growthSubjectName(g.subject);
    out.files.push_back({name + ".csv", name, growthTableCsv(g.table),
                         g.table.regionIds.size() * g.table.maps.size() * g.table.statistics.size()});
    if (!g.comparison.empty())
      out.files.push_back({name + "_comparison.csv", name + " comparison", handComparisonCsv(g.table, g.comparison),
                           g.comparison.size() * g.table.maps.size()});
  }
  if (selections) {
    const SelectionTables t =
        projectSelections(p, map, projectSelectionsNeedGround(p) ? &theGround().model : nullptr, progress);
    size_t statsRows = 0, plantRows = 0;
    for (size_t k = 0; k < t.results.size(); ++k) {
      statsRows += t.results[k].hasStats, plantRows += t.results[k].traits.size();
      for (const std::string& n : t.results[k].notes) out.notes.push_back("selection " + t.names[k] + ": " + n);
    }
    out.files.push_back({"selection_stats.csv", "selection statistics", selectionStatsCsv(t.named(), digits),
                         statsRows});
    out.files.push_back({"selection_plants.csv", "selection plants", selectionPlantsCsv(t.named(), digits),
                         plantRows});
  }
  // Always written (an empty collection when there is none), so a script can rely on the file.
  out.files.push_back({"annotations.geojson", "annotations", annotationsGeoJson(p.annotations, map.crs),
                       p.annotations.size()});
  return out;
}

}  // namespace cc
