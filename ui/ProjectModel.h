// ProjectModel: the QObject wrapper of cc::Project and of what is derived from it (the loaded map, the z-ref
// ground model, heights above it, the tree metrics). The one source of truth: views and panels observe its
// fine-grained signals; edits arrive only through QUndoCommands (commands/) calling the mutators below.
#pragma once
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <limits>
#include <memory>
#include <map>
#include <optional>
#include <set>

#include "cropcloud/ground.h"
#include "cropcloud/plots.h"
#include "cropcloud/project.h"
#include "cropcloud/project_tables.h"
#include "jobs/TreeMetrics.h"
#include "view/PickIndex.h"
#include "view/PointLayer.h"

namespace cc::ui {

// A map as the load job delivers it: the data, its pick index and the VTK geometry, all built off the UI thread.
struct LoadedMap {
  std::shared_ptr<Map> map;
  std::shared_ptr<PickIndex> index;
  PointGeometry geometry;
  double spacing = 0;                 // median point spacing (units.h): the tables' digits
  bool looksLikeMillimetres = false;  // nobody stated the unit and it does not look like metres (units.h)
};
// units: the declared unit of a file that cannot say its own ("" = none; units.h).
LoadedMap loadMapForView(const std::string& path, const std::string& units, Progress& progress);

class ProjectModel : public QObject {
  Q_OBJECT
 public:
  explicit ProjectModel(QObject* parent = nullptr);

  const Project& project() const { return project_; }
  const LoadedMap& loaded() const { return loaded_; }
  std::shared_ptr<const Map> map() const { return loaded_.map; }
  bool hasMap() const { return loaded_.map != nullptr; }
  QUndoStack* undoStack() { return &undo_; }
  const QString& path() const { return path_; }
  bool modified() const { return !undo_.isClean(); }

  // The ground heights are measured above (core's projectGround: the z-ref, else the project's field ground), local
  // frame, once it is there; heights above it per point. A fitted model arrives from a job (groundFitNeeded).
  const GroundModel* ground() const { return ground_ ? &ground_->model : nullptr; }
  const ProjectGround* projectGround() const { return ground_ ? &*ground_ : nullptr; }
  // The method still to be fitted for the project's ground ("" when it is there or is a level or picks).
  std::string pendingGroundMethod() const;
  // A fit of method finished (by MainWindow's job or by a panel's job that needed the ground first).
  void setFittedGround(const std::string& method, const GroundModel& g);
  void setGroundFailed(const std::string& method, const QString& message);
  const std::vector<float>& heights() const { return heights_; }
  QString groundProblem() const { return groundProblem_; }
  const TreeMetrics& treeMetrics() const { return metrics_; }
  double canopyMinHeightM() const { return projectTreeParams(project_).canopyMinHeightM; }
  // The plot grid (parsed from the project's plotGridJson) and its measured table; empty when there is none.
  const std::optional<PlotGrid>& plotGrid() const { return grid_; }
  const PlotTable& plotTable() const { return plotTable_; }
  int selectedPlot() const { return selectedPlot_; }
  // Per point: plot number - 1 of the enabled plot holding it, -1 outside every plot (for ColourBy::Plot): core's
  // plotLabels, computed off the UI thread (plotLabelsNeeded; MainWindow runs the job, setPlotLabels hands them
  // back). While they are computed the grid before's labels stay on the same map; another map has none until its
  // own arrive. Always empty or one entry per point of map().
  const std::vector<int>& plotLabels() const { return plotLabels_; }
  // Whether plotLabels() are those of the map and grid shown (empty ones are, without a grid).
  bool plotLabelsCurrent() const;
  // The labels a job computed for map and the grid gridJson; ignored (false) unless both are still the ones shown,
  // so an older job never overwrites a newer grid's labels.
  bool setPlotLabels(const std::shared_ptr<const Map>& map, const std::string& gridJson, std::vector<int> labels);
  void selectPlot(int index);  // index into plotTable().plots, -1 = none

  // Whole-document operations (not undoable; they clear the undo stack).
  void setMap(LoadedMap m);  // the same map keeps the project's edits, another starts a new project
  void resetProject(const Project& p, const QString& path);
  void setPath(const QString& path);
  void markSaved() { undo_.setClean(); }

  // Mutators for commands/ only.
  void setZRef(const ZRef& z, std::optional<GroundModel> fitted = std::nullopt);
  void setFieldGround(const std::string& method);
  void insertTree(int index, const TreeMark& t);
  void removeTree(int index);
  void setTree(int index, const TreeMark& t);
  void setActiveFurrow(int furrow);
  void setParameter(const std::string& name, double value);
  // gridJson "" removes the grid; table is the measurement of that grid (derived, kept so undo/redo is instant).
  void setPlotGrid(const std::string& gridJson, const PlotTable& table);
  // The measurement of a grid that arrived without one (an opened project); ignored when the grid has changed since.
  void setPlotTableFor(const std::string& gridJson, const PlotTable& table);
  void insertAnnotation(int index, const Annotation& a);
  void removeAnnotation(int index);
  void setAnnotation(int index, const Annotation& a);
  void setPlotNote(const std::string& plotId, const ItemNote& note);  // an empty note removes it

  void insertSelection(int index, const SelectionShape& s);
  void removeSelection(int index);
  void setSelection(int index, const SelectionShape& s);

  // Dated maps and the growth region (issue 6). index 0 is the shown map; dates are ISO text, "" = not set; hand
  // heights in metres, NaN = not measured.
  void insertMap(int index, const std::string& path, const std::string& date,
                 double handHeightM = std::numeric_limits<double>::quiet_NaN(),
                 const Eigen::Matrix4d& transform = Eigen::Matrix4d::Identity());
  void removeMap(int index);  // index >= 1: the shown map stays
  void setMapDate(int index, const std::string& date);
  void setGrowthRegion(const std::vector<Eigen::Vector2d>& polygon);
  void setMapHandHeight(int index, double heightM);
  void setMapTransform(int index, const Eigen::Matrix4d& transform);  // index >= 1; identity = as flown
  // The project's maps as readable paths: those relative to the project file are taken from its folder, as run does.
  std::vector<std::string> readableMapPaths() const { return projectMapPaths(project_, path_.toStdString()); }

  // View state shared by the table and the tree tool (not part of the document).
  int selectedTree() const { return selectedTree_; }
  void selectTree(int index);
  // The selection the Selection dock, the histogram and the select tool work on; -1 = none.
  int selectedSelection() const { return selectedSelection_; }
  void selectSelection(int index);
  int selectedAnnotation() const { return selectedAnnotation_; }
  void selectAnnotation(int index);  // index into project().annotations, -1 = none

 signals:
  void mapChanged();
  void zrefChanged();  // the z-ref, the field ground, or the ground they give
  // The project's ground needs a model fitted (method); MainWindow runs the job.
  void groundFitNeeded(const QString& method);
  void treesChanged();
  void activeFurrowChanged(int furrow);
  void projectReset();
  void pathChanged(const QString& path);
  void modifiedChanged(bool modified);
  void selectedTreeChanged(int index);
  void parametersChanged();
  void plotGridChanged();
  // The map or the grid changed and plotLabels() are not theirs: MainWindow computes them as a job.
  void plotLabelsNeeded();
  void plotLabelsChanged();
  void selectedPlotChanged(int index);
  void selectionsChanged();
  void selectedSelectionChanged(int index);
  // Annotations or the notes of plots changed (trees' notes come with treesChanged).
  void annotationsChanged();
  void selectedAnnotationChanged(int index);
  void mapsChanged();  // the list of maps, their dates or their alignments
  void growthRegionChanged();
  // A map's hand-measured height changed (the growth table stays valid; only its comparison changes).
  void handHeightsChanged();

 private:
  void syncShownMapUnit();
  void recomputeGround();
  void requestGroundIfNeeded();
  void recomputeTrees();
  void requestPlotLabels();
  Project project_;
  LoadedMap loaded_;
  std::optional<ProjectGround> ground_;
  std::map<std::string, GroundModel> fitted_;  // fitted models of this map, by method (undo and redo are instant)
  std::map<std::string, QString> fitFailed_;   // methods whose fit was refused on this map, and why
  std::set<std::string> fitRequested_;
  QString groundProblem_;
  std::vector<float> heights_;
  TreeMetrics metrics_;
  QUndoStack undo_;
  QString path_;
  int selectedTree_ = -1;
  std::optional<PlotGrid> grid_;
  PlotTable plotTable_;
  std::vector<int> plotLabels_;
  std::weak_ptr<const Map> labelsMap_;  // the map and grid (JSON) plotLabels_ were computed for
  std::string labelsGrid_;
  int selectedPlot_ = -1;
  int selectedSelection_ = -1;
  int selectedAnnotation_ = -1;
};

}  // namespace cc::ui
