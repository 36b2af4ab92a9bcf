// MainWindow: the layout shell. It owns the model, the view, the job runner and the docks, and wires them;
// menu and toolbar behaviour lives in actions/, document handling in DocumentController.
#pragma once
#include <QMainWindow>
#include <atomic>
#include <memory>

#include "Dialogs.h"

class QDockWidget;
class QLabel;
class QProgressBar;
class QPushButton;

namespace cc::ui {
class AnnotationsPanel;
class CloudView;
class DocumentController;
class FileActions;
class JobRunner;
class DatedMapsPanel;
class GrowthChartPanel;
class GrowthComparisonPanel;
class LayersPanel;
class PlotsPanel;
class ProjectModel;
class ScenePresenter;
class SelectionDocks;
class ToolActions;
class TreesPanel;
class ViewActions;
class ZRefPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Replaces the message boxes (tests, --screenshot).
  void setDialogs(const Dialogs& d);
  CloudView* view() const { return view_; }
  ProjectModel* model() const { return model_; }
  JobRunner* jobs() const { return jobs_; }
  DocumentController* documents() const { return docs_; }
  ScenePresenter* scene() const { return scene_; }
  ToolActions* tools() const { return tools_; }
  ViewActions* viewActions() const { return viewActions_; }
  TreesPanel* treesPanel() const { return trees_; }
  PlotsPanel* plotsPanel() const { return plots_; }
  ZRefPanel* zrefPanel() const { return zref_; }
  LayersPanel* layersPanel() const { return layers_; }
  FileActions* fileActions() const { return fileActions_; }
  SelectionDocks* selection() const { return selection_; }
  AnnotationsPanel* annotationsPanel() const { return annotations_; }
  DatedMapsPanel* datedMapsPanel() const { return datedMaps_; }
  GrowthChartPanel* growthPanel() const { return growth_; }
  GrowthComparisonPanel* growthComparisonPanel() const { return growthComparison_; }

 protected:
  void closeEvent(QCloseEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void buildDocks();
  void buildAnnotationDocks(class QDockWidget* tabWith);
  void buildGrowthDocks(QDockWidget* besideMaps, QDockWidget* besideChart);
  void buildEditMenu();
  void wireStatusBar();
  void updateTitle();
  void fitGround(const QString& method);
  // Runs core's plotLabels for the model's map and grid (ProjectModel::plotLabelsNeeded).
  void computePlotLabels();
  Dialogs dialogs_;
  ProjectModel* model_;
  CloudView* view_;
  JobRunner* jobs_;
  ScenePresenter* scene_;
  DocumentController* docs_;
  FileActions* fileActions_ = nullptr;
  ViewActions* viewActions_ = nullptr;
  ToolActions* tools_ = nullptr;
  TreesPanel* trees_ = nullptr;
  PlotsPanel* plots_ = nullptr;
  ZRefPanel* zref_ = nullptr;
  LayersPanel* layers_ = nullptr;
  SelectionDocks* selection_ = nullptr;
  AnnotationsPanel* annotations_ = nullptr;
  DatedMapsPanel* datedMaps_ = nullptr;
  GrowthChartPanel* growth_ = nullptr;
  GrowthComparisonPanel* growthComparison_ = nullptr;
  QLabel *coords_, *count_;
  QProgressBar* progress_;
  QPushButton* cancel_;
  std::shared_ptr<std::atomic<unsigned>> labelsRequest_ = std::make_shared<std::atomic<unsigned>>(0);  // the latest
};

}  // namespace cc::ui
