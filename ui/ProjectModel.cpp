#include "ProjectModel.h"

#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <limits>

#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "cropcloud/units.h"

namespace cc::ui {
namespace {
// Points drawn while the camera moves: enough to read the scene, few enough for software OpenGL (bench_ui measured
// about 1.5 us per drawn point under Xvfb/llvmpipe on the shared 2-core machine).
constexpr size_t kLodPoints = 400000;
}  // namespace

LoadedMap loadMapForView(const std::string& path, const std::string& units, Progress& progress) {
  LoadedMap m;
  ReadOptions read;
  read.units = units;
  m.map = std::make_shared<Map>(readMap(path, read, progress));
  if (m.map->empty()) throwInput(path, "the map holds no points");
  progress.check(0.85, "measuring the point spacing");
  m.spacing = medianPointSpacing(*m.map);
  m.looksLikeMillimetres = looksLikeMillimetres(*m.map, m.spacing);
  progress.check(0.9, "indexing points");
  m.index = std::make_shared<PickIndex>(*m.map);
  progress.check(0.95, "preparing the view");
  m.geometry = buildPointGeometry(*m.map, kLodPoints);
  return m;
}

ProjectModel::ProjectModel(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

void ProjectModel::setMap(LoadedMap m) {
  const std::string path = QFileInfo(QString::fromStdString(m.map->sourcePath)).absoluteFilePath().toStdString();
  const std::string shown = path.empty() ? m.map->sourcePath : path;
  // Another map replaces the dated series; the same map keeps its date.
  const bool same = !project_.mapPaths.empty() && project_.mapPaths.front() == shown;
  // The edits of another map (trees, grid, selections, z-ref) are in its coordinates and mean nothing on this
  // one; the user has already been asked whether to save them. Cleared while the old map is still loaded, so
  // every view redraws against the map it was built for.
  if (loaded_.map && !same) resetProject(Project{}, QString());
  loaded_ = std::move(m);
  // Labels of the map shown before would index other points; the views redraw on mapChanged below.
  plotLabels_.clear();
  labelsMap_.reset();
  // Models fitted on the map shown before are not this map's.
  fitted_.clear();
  fitFailed_.clear();
  fitRequested_.clear();
  const std::string date = same && !project_.mapDates.empty() ? project_.mapDates.front() : std::string();
  const double hand = same && !project_.mapHandHeightsM.empty() ? project_.mapHandHeightsM.front()
                                                               : std::numeric_limits<double>::quiet_NaN();
  project_.mapPaths = {shown};
  project_.mapDates = date.empty() ? std::vector<std::string>{} : std::vector<std::string>{date};
  project_.mapHandHeightsM = std::isfinite(hand) ? std::vector<double>{hand} : std::vector<double>{};
  project_.mapTransforms.clear();
  syncShownMapUnit();
  emit handHeightsChanged();
  emit mapsChanged();
  project_.offset = loaded_.map->offset;
  emit mapChanged();
  recomputeGround();
  recomputeTrees();
  requestPlotLabels();
}

void ProjectModel::syncShownMapUnit() {
  // The project says how its first map is read: as the map on show was (its unit may have been asked on opening).
  if (!loaded_.map || project_.mapPaths.empty()) return;
  const std::string& unit = loaded_.map->declaredUnit;
  if (unit.empty() && project_.mapUnits.empty()) return;
  project_.mapUnits.resize(project_.mapPaths.size());
  project_.mapUnits.front() = unit;
  if (std::all_of(project_.mapUnits.begin(), project_.mapUnits.end(), [](const std::string& u) { return u.empty(); }))
    project_.mapUnits.clear();
}

void ProjectModel::resetProject(const Project& p, const QString& path) {
  project_ = p;
  syncShownMapUnit();
  if (loaded_.map) project_.offset = loaded_.map->offset;
  selectedTree_ = -1;
  undo_.clear();
  setPath(path);
  grid_.reset();
  plotTable_ = {};
  selectedPlot_ = -1;
  selectedSelection_ = -1;
  if (!project_.plotGridJson.empty()) grid_ = plotGridFromJson(project_.plotGridJson, path.toStdString());
  requestPlotLabels();
  selectedAnnotation_ = -1;
  emit projectReset();
  emit plotGridChanged();
  emit selectionsChanged();
  emit selectedSelectionChanged(-1);
  emit annotationsChanged();
  recomputeGround();
  recomputeTrees();
  emit activeFurrowChanged(project_.activeFurrow);
  emit mapsChanged();
  emit growthRegionChanged();
  emit handHeightsChanged();
}

void ProjectModel::insertMap(int index, const std::string& path, const std::string& date, double handHeightM,
                             const Eigen::Matrix4d& transform) {
  project_.mapDates.resize(project_.mapPaths.size());
  index = std::clamp(index, 1, int(project_.mapPaths.size()));
  project_.mapPaths.insert(project_.mapPaths.begin() + index, path);
  project_.mapDates.insert(project_.mapDates.begin() + index, date);
  // A dated map of the same field is read in the shown map's unit.
  if (!project_.mapUnits.empty()) {
    project_.mapUnits.resize(project_.mapPaths.size() - 1);
    project_.mapUnits.insert(project_.mapUnits.begin() + index, project_.mapUnits.front());
  }
  // The hand heights stay empty until one is entered, so projects without them save as before.
  if (!project_.mapHandHeightsM.empty() || std::isfinite(handHeightM)) {
    project_.mapHandHeightsM.resize(project_.mapPaths.size() - 1, std::numeric_limits<double>::quiet_NaN());
    project_.mapHandHeightsM.insert(project_.mapHandHeightsM.begin() + index, handHeightM);
  }
  if (!project_.mapTransforms.empty() || transform != Eigen::Matrix4d::Identity()) {
    project_.mapTransforms.resize(project_.mapPaths.size() - 1, Eigen::Matrix4d::Identity());
    project_.mapTransforms.insert(project_.mapTransforms.begin() + index, transform);
  }
  emit mapsChanged();
  emit handHeightsChanged();
}

void ProjectModel::removeMap(int index) {
  if (index < 1 || index >= int(project_.mapPaths.size())) return;
  project_.mapPaths.erase(project_.mapPaths.begin() + index);
  if (index < int(project_.mapDates.size())) project_.mapDates.erase(project_.mapDates.begin() + index);
  if (index < int(project_.mapUnits.size())) project_.mapUnits.erase(project_.mapUnits.begin() + index);
  if (index < int(project_.mapHandHeightsM.size()))
    project_.mapHandHeightsM.erase(project_.mapHandHeightsM.begin() + index);
  if (index < int(project_.mapTransforms.size())) project_.mapTransforms.erase(project_.mapTransforms.begin() + index);
  emit mapsChanged();
  emit handHeightsChanged();
}

void ProjectModel::setMapTransform(int index, const Eigen::Matrix4d& transform) {
  if (index < 1 || index >= int(project_.mapPaths.size())) return;
  project_.mapTransforms.resize(project_.mapPaths.size(), Eigen::Matrix4d::Identity());
  project_.mapTransforms[size_t(index)] = transform;
  emit mapsChanged();
}

void ProjectModel::setMapHandHeight(int index, double heightM) {
  if (index < 0 || index >= int(project_.mapPaths.size())) return;
  project_.mapHandHeightsM.resize(project_.mapPaths.size(), std::numeric_limits<double>::quiet_NaN());
  project_.mapHandHeightsM[size_t(index)] = heightM;
  emit handHeightsChanged();
}

void ProjectModel::setMapDate(int index, const std::string& date) {
  if (index < 0 || index >= int(project_.mapPaths.size())) return;
  project_.mapDates.resize(project_.mapPaths.size());
  project_.mapDates[size_t(index)] = date;
  emit mapsChanged();
}

void ProjectModel::setGrowthRegion(const std::vector<Eigen::Vector2d>& polygon) {
  project_.growthRegion = polygon;
  emit growthRegionChanged();
}

void ProjectModel::setPath(const QString& path) {
  path_ = path;
  emit pathChanged(path);
}

void ProjectModel::setZRef(const ZRef& z, std::optional<GroundModel> fitted) {
  project_.zref = z;
  if (fitted && z.mode == ZRef::Mode::Ground) fitted_[z.groundMethod] = *fitted;
  recomputeGround();
  recomputeTrees();
}

void ProjectModel::setFieldGround(const std::string& method) {
  project_.fieldGround = method;
  recomputeGround();
  recomputeTrees();
}

std::string ProjectModel::pendingGroundMethod() const {
  if (ground_ || !loaded_.map) return "";
  const std::string method = projectGroundMethod(project_);
  return fitFailed_.count(method) ? "" : method;
}

void ProjectModel::setFittedGround(const std::string& method, const GroundModel& g) {
  fitRequested_.erase(method);
  fitted_[method] = g;
  if (ground_ || projectGroundMethod(project_) != method) return;
  recomputeGround();
  recomputeTrees();
}

void ProjectModel::setGroundFailed(const std::string& method, const QString& message) {
  fitRequested_.erase(method);
  fitFailed_[method] = message;
  if (projectGroundMethod(project_) == method) recomputeGround();
}

void ProjectModel::recomputeGround() {
  ground_.reset();
  groundProblem_.clear();
  heights_.clear();
  if (loaded_.map) {
    const std::string method = projectGroundMethod(project_);
    try {
      if (method.empty()) {
        ground_ = cc::projectGround(project_, *loaded_.map);
      } else if (auto it = fitted_.find(method); it != fitted_.end()) {
        ground_ = ProjectGround{it->second, method, false, {}};
      } else if (auto f = fitFailed_.find(method); f != fitFailed_.end()) {
        groundProblem_ = f->second;
      } else if (project_.zref.mode == ZRef::Mode::Ground) {
        groundProblem_ = tr("The ground model (%1) is being fitted.").arg(QString::fromStdString(method));
      }
    } catch (const Error& e) {
      groundProblem_ = QString::fromStdString(e.what());
    }
    if (ground_) heights_ = heightsAboveGround(*loaded_.map, allIndices(*loaded_.map), ground_->model);
  }
  requestGroundIfNeeded();
  emit zrefChanged();
}

void ProjectModel::requestGroundIfNeeded() {
  // A z-ref model is fitted at once, the field ground when the trees need it (fitting every map on opening would
  // cost a plant scan a refusal it never asked for); the plot and selection jobs fit it themselves when they run.
  const std::string method = pendingGroundMethod();
  if (method.empty() || fitRequested_.count(method)) return;
  const bool needed = project_.zref.mode == ZRef::Mode::Ground || !project_.trees.empty();
  if (!needed) return;
  fitRequested_.insert(method);
  emit groundFitNeeded(QString::fromStdString(method));
}

void ProjectModel::recomputeTrees() {
  metrics_ = {};
  if (loaded_.map && ground_)
    metrics_ = computeTreeMetrics(*loaded_.map, *loaded_.index, ground_->model, project_);
  else
    for (size_t k = 0; k < project_.trees.size(); ++k) {
      // Without a ground the positions and radii are still shown; heights wait for it.
      TreeRow r;
      r.furrow = project_.trees[k].furrow;
      r.tree = treeNumbers(project_.trees)[k];
      r.centre = project_.trees[k].centre;
      r.radiusM = project_.trees[k].radiusM;
      r.crownDiameterM = 2 * r.radiusM;
      r.canopyHeightM = r.treeToTreeM = std::numeric_limits<double>::quiet_NaN();
      metrics_.trees.push_back(r);
    }
  if (selectedTree_ >= static_cast<int>(project_.trees.size())) selectTree(-1);
  requestGroundIfNeeded();
  emit treesChanged();
}

void ProjectModel::insertTree(int index, const TreeMark& t) {
  project_.trees.insert(project_.trees.begin() + index, t);
  recomputeTrees();
}

void ProjectModel::removeTree(int index) {
  project_.trees.erase(project_.trees.begin() + index);
  if (selectedTree_ == index) selectTree(-1);
  recomputeTrees();
}

void ProjectModel::setTree(int index, const TreeMark& t) {
  project_.trees[static_cast<size_t>(index)] = t;
  recomputeTrees();
}

void ProjectModel::setActiveFurrow(int furrow) {
  project_.activeFurrow = furrow;
  emit activeFurrowChanged(furrow);
}

void ProjectModel::setParameter(const std::string& name, double value) {
  project_.parameters[name] = value;
  emit parametersChanged();
  recomputeTrees();
}

void ProjectModel::selectTree(int index) {
  if (index == selectedTree_) return;
  selectedTree_ = index;
  emit selectedTreeChanged(index);
}

void ProjectModel::setPlotGrid(const std::string& gridJson, const PlotTable& table) {
  project_.plotGridJson = gridJson;
  grid_.reset();
  if (!gridJson.empty()) grid_ = plotGridFromJson(gridJson);
  // The selection follows the plot (by id) through edits of the grid, so a nudged plot stays selected.
  std::string selectedId;
  if (selectedPlot_ >= 0 && selectedPlot_ < static_cast<int>(plotTable_.plots.size()))
    selectedId = plotTable_.plots[selectedPlot_].cell.id;
  plotTable_ = grid_ ? table : PlotTable{};
  const int before = selectedPlot_;
  selectedPlot_ = -1;
  for (size_t k = 0; k < plotTable_.plots.size() && !selectedId.empty(); ++k)
    if (plotTable_.plots[k].cell.id == selectedId) selectedPlot_ = static_cast<int>(k);
  requestPlotLabels();
  emit plotGridChanged();
  if (selectedPlot_ != before) emit selectedPlotChanged(selectedPlot_);
}

bool ProjectModel::plotLabelsCurrent() const {
  if (!grid_ || !loaded_.map) return plotLabels_.empty();
  return labelsMap_.lock() == loaded_.map && labelsGrid_ == project_.plotGridJson;
}

void ProjectModel::requestPlotLabels() {
  if (!grid_ || !loaded_.map) {
    labelsMap_.reset();
    labelsGrid_.clear();
    if (plotLabels_.empty()) return;
    plotLabels_.clear();
    emit plotLabelsChanged();
    return;
  }
  if (!plotLabelsCurrent()) emit plotLabelsNeeded();
}

bool ProjectModel::setPlotLabels(const std::shared_ptr<const Map>& map, const std::string& gridJson,
                                 std::vector<int> labels) {
  if (!grid_ || !map || map != loaded_.map || gridJson != project_.plotGridJson || labels.size() != map->size())
    return false;
  plotLabels_ = std::move(labels);
  labelsMap_ = map;
  labelsGrid_ = gridJson;
  emit plotLabelsChanged();
  return true;
}

void ProjectModel::setPlotTableFor(const std::string& gridJson, const PlotTable& table) {
  if (!grid_ || gridJson != project_.plotGridJson) return;
  plotTable_ = table;
  emit plotGridChanged();
}

void ProjectModel::selectPlot(int index) {
  if (index == selectedPlot_) return;
  selectedPlot_ = index;
  emit selectedPlotChanged(index);
}

}  // namespace cc::ui

namespace cc::ui {

void ProjectModel::insertSelection(int index, const SelectionShape& s) {
  project_.selections.insert(project_.selections.begin() + index, s);
  emit selectionsChanged();
}

void ProjectModel::removeSelection(int index) {
  project_.selections.erase(project_.selections.begin() + index);
  if (selectedSelection_ == index) selectSelection(-1);
  else if (selectedSelection_ > index) selectSelection(selectedSelection_ - 1);
  emit selectionsChanged();
}

void ProjectModel::setSelection(int index, const SelectionShape& s) {
  project_.selections.at(static_cast<size_t>(index)) = s;
  emit selectionsChanged();
}

void ProjectModel::selectSelection(int index) {
  if (index == selectedSelection_) return;
  selectedSelection_ = index;
  emit selectedSelectionChanged(index);
}

void ProjectModel::insertAnnotation(int index, const Annotation& a) {
  project_.annotations.insert(project_.annotations.begin() + index, a);
  if (selectedAnnotation_ >= index) ++selectedAnnotation_;
  emit annotationsChanged();
}

void ProjectModel::removeAnnotation(int index) {
  project_.annotations.erase(project_.annotations.begin() + index);
  if (selectedAnnotation_ == index) selectedAnnotation_ = -1;
  else if (selectedAnnotation_ > index) --selectedAnnotation_;
  emit annotationsChanged();
  emit selectedAnnotationChanged(selectedAnnotation_);
}

void ProjectModel::setAnnotation(int index, const Annotation& a) {
  project_.annotations.at(static_cast<size_t>(index)) = a;
  emit annotationsChanged();
}

void ProjectModel::setPlotNote(const std::string& plotId, const ItemNote& note) {
  if (note.empty()) project_.plotNotes.erase(plotId);
  else project_.plotNotes[plotId] = note;
  emit annotationsChanged();
}

void ProjectModel::selectAnnotation(int index) {
  if (index == selectedAnnotation_) return;
  selectedAnnotation_ = index;
  emit selectedAnnotationChanged(index);
}

}  // namespace cc::ui
