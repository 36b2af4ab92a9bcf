#include "MainWindow.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include "DocumentController.h"
#include "ProjectModel.h"
#include "actions/FileActions.h"
#include "actions/HelpActions.h"
#include "actions/ToolActions.h"
#include "actions/ViewActions.h"
#include "commands/ProjectCommands.h"
#include "cropcloud/ground_quality.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/units.h"
#include "jobs/JobRunner.h"
#include "panels/AnnotationsPanel.h"
#include "panels/DatedMapsPanel.h"
#include "panels/GrowthChartPanel.h"
#include "panels/GrowthComparisonPanel.h"
#include "panels/LayersPanel.h"
#include "panels/PlotsPanel.h"
#include "panels/ResultTableModel.h"
#include "panels/SelectionTables.h"
#include "panels/SelectionDocks.h"
#include "panels/TreesPanel.h"
#include "panels/ZRefPanel.h"
#include "tools/PlotGridTool.h"
#include "tools/TreeTool.h"
#include "view/CloudView.h"
#include "view/ScenePresenter.h"

namespace cc::ui {
namespace {
// Every length spin box of the window (those built with a " m" suffix) and table header says the map's unit: a tolerance or a pot
// height typed on a map in feet is in feet, since the core works in the map's coordinates.
// extraDecimals: decades by which the map's scale is finer than a field map's (tableDigits, units.h): the tables'
// lengths get that many more decimals, so a seedling's 0.1 mm do not show as whole millimetres.
void showLengthUnit(QWidget* root, const QString& unit, int extraDecimals) {
  for (QDoubleSpinBox* box : root->findChildren<QDoubleSpinBox*>()) {
    if (!box->property("ccLength").toBool() && box->suffix() != " m") continue;
    box->setProperty("ccLength", true);
    box->setSuffix(" " + unit);
  }
  // The tables' headers too ("Canopy height (ft)").
  for (ResultTableModel* t : root->findChildren<ResultTableModel*>()) t->setLengthUnit(unit, extraDecimals);
  for (LabelledTableModel* t : root->findChildren<LabelledTableModel*>()) t->setLengthUnit(unit, extraDecimals);
}
}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      dialogs_(Dialogs::interactive(this)),
      model_(new ProjectModel(this)),
      view_(new CloudView(this)),
      jobs_(new JobRunner(this)),
      scene_(new ScenePresenter(model_, view_, this)),
      docs_(new DocumentController(model_, jobs_, &dialogs_, this)) {
  dialogs_.status = [this](const QString& t) { statusBar()->showMessage(t, 8000); };
  setCentralWidget(view_);
  setAcceptDrops(true);
  fileActions_ = new FileActions(this, docs_, view_, &dialogs_);
  buildEditMenu();
  viewActions_ = new ViewActions(this, view_, scene_);
  tools_ = new ToolActions(this, model_, view_, scene_);
  connect(tools_, &ToolActions::message, this, [this](const QString& t) { statusBar()->showMessage(t, 10000); });
  buildDocks();
  new HelpActions(this, &dialogs_);  // last, so Help is the menu bar's last menu
  wireStatusBar();
  connect(model_, &ProjectModel::modifiedChanged, this, &MainWindow::updateTitle);
  connect(model_, &ProjectModel::pathChanged, this, &MainWindow::updateTitle);
  connect(model_, &ProjectModel::mapChanged, this, &MainWindow::updateTitle);
  connect(model_, &ProjectModel::mapChanged, this, [this] {
    showLengthUnit(this, QString::fromStdString(crsLengthUnit(model_->map()->crs).symbol),
                   tableDigits(model_->loaded().spacing).coordinate - TableDigits{}.coordinate);
    viewActions_->chooseColourFor(*model_->map());
  });
  // The project's ground (core's projectGround) when it needs a fitted model: a project saved with a fitted z-ref
  // stores the method, not the model; trees without a z-ref stand on the field ground.
  connect(model_, &ProjectModel::groundFitNeeded, this, [this](const QString& method) {
    if (!model_->hasMap()) return;
    auto map = model_->map();
    const Project project = model_->project();
    const std::string m = method.toStdString();
    jobs_->run<GroundModel>(
        tr("Fitting ground (%1)").arg(method),
        [map, project](Progress& p) { return cc::projectGround(project, *map, p).model; },
        [this, map, m](GroundModel& g) {
          if (model_->map() == map) model_->setFittedGround(m, g);
        },
        [this, map, m](const QString& msg) {
          if (model_->map() != map) return;
          model_->setGroundFailed(m, msg);
          // A z-ref the user chose deserves a dialog; the field ground's refusal shows in the Z-ref and Trees docks.
          if (model_->project().zref.mode == ZRef::Mode::Ground) dialogs_.error(tr("Ground fitting failed"), msg);
        });
  });
  connect(model_, &ProjectModel::plotLabelsNeeded, this, &MainWindow::computePlotLabels);
  updateTitle();
  resize(1500, 950);
}

namespace {
QString plotLabelsJob() { return MainWindow::tr("Colouring points by plot"); }

// A labels job's progress that also reads as cancelled once a newer request replaced it: a burst of grid edits
// leaves one job working, and a superseded one ends quietly (a cancelled job calls neither done nor failed).
class SupersededProgress : public Progress {
 public:
  SupersededProgress(Progress& job, const std::atomic<unsigned>& latest, unsigned mine)
      : job_(job), latest_(latest), mine_(mine) {}
  void report(double fraction, std::string_view stage) override { job_.report(fraction, stage); }
  bool cancelled() const override { return job_.cancelled() || latest_.load() != mine_; }

 private:
  Progress& job_;
  const std::atomic<unsigned>& latest_;
  unsigned mine_;
};
}  // namespace

void MainWindow::computePlotLabels() {
  if (!model_->hasMap() || !model_->plotGrid() || model_->plotLabelsCurrent()) return;
  std::shared_ptr<const Map> map = model_->map();
  const PlotGrid grid = *model_->plotGrid();
  const std::string json = model_->project().plotGridJson;
  const std::shared_ptr<std::atomic<unsigned>> latest = labelsRequest_;
  const unsigned mine = ++*latest;
  jobs_->run<std::vector<int>>(
      plotLabelsJob(),
      [map, grid, latest, mine](Progress& job) {
        SupersededProgress p(job, *latest, mine);
        return cc::plotLabels(*map, grid, p);
      },
      // The model takes them only if the map and the grid are still these.
      [this, map, json](std::vector<int>& labels) { model_->setPlotLabels(map, json, std::move(labels)); },
      [this](const QString& message) { dialogs_.error(tr("Colour by plot"), message); });
}

MainWindow::~MainWindow() {
  jobs_->cancelAll();
  // A clean exit leaves no recovery file behind; only a crash does.
  if (!model_->modified()) docs_->removeRecovery();
}

void MainWindow::setDialogs(const Dialogs& d) {
  dialogs_ = d;
  if (!dialogs_.status) dialogs_.status = [this](const QString& t) { statusBar()->showMessage(t, 8000); };
  // Without a way to ask, a map keeps the unit it was read in (the GUI tests and --screenshot answer themselves).
  if (!dialogs_.choose) dialogs_.choose = [](const QString&, const QString&, const QStringList&, int) { return QString(); };
}

void MainWindow::buildEditMenu() {
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = model_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = model_->undoStack()->createRedoAction(this, tr("&Redo"));
  // Ctrl+Shift+Z everywhere, plus the platform's own redo key when it differs (a duplicate would be ambiguous).
  QList<QKeySequence> redoKeys{QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)};
  for (const QKeySequence& k : QKeySequence::keyBindings(QKeySequence::Redo))
    if (!redoKeys.contains(k)) redoKeys << k;
  redo->setShortcuts(redoKeys);
  edit->addAction(undo);
  edit->addAction(redo);
}

void MainWindow::buildDocks() {
  auto dock = [this](const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(w);
    addDockWidget(area, d);
    return d;
  };
  layers_ = new LayersPanel(this);
  layers_->addLayer("map", tr("Map points"));
  layers_->addLayer("zref", tr("Z-ref (picked points, plane)"));
  layers_->addLayer("trees", tr("Trees and furrows"));
  layers_->addLayer("plots", tr("Plot grid"));
  layers_->addLayer("annotations", tr("Annotations"));
  layers_->addLayer("growth", tr("Growth region"));
  connect(layers_, &LayersPanel::layerToggled, scene_, &ScenePresenter::setLayerVisible);
  dock(tr("Layers"), "layersDock", layers_, Qt::LeftDockWidgetArea);
  zref_ = new ZRefPanel(model_, this);
  QDockWidget* zrefDock = dock(tr("Z-ref"), "zrefDock", zref_, Qt::LeftDockWidgetArea);
  resizeDocks({zrefDock}, {300}, Qt::Horizontal);
  connect(zref_, &ZRefPanel::fitRequested, this, &MainWindow::fitGround);
  connect(zref_, &ZRefPanel::hideBelowChanged, this,
          [this] { scene_->setHideBelow(zref_->hideBelow(), zref_->hideMarginM()); });
  trees_ = new TreesPanel(model_, this);
  QDockWidget* treesDock = dock(tr("Trees"), "treesDock", trees_, Qt::BottomDockWidgetArea);
  // The view is what users look at: the table starts short and the side panels narrow.
  resizeDocks({treesDock}, {230}, Qt::Vertical);
  connect(trees_, &TreesPanel::newFurrowRequested, this, [this] { tools_->treeTool()->newFurrow(); });
  connect(trees_, &TreesPanel::exportFailed, this, [this](const QString& m) { dialogs_.error(tr("Export"), m); });
  plots_ = new PlotsPanel(model_, jobs_, this);
  QDockWidget* plotsDock = dock(tr("Plots"), "plotsDock", plots_, Qt::BottomDockWidgetArea);
  tabifyDockWidget(treesDock, plotsDock);
  buildAnnotationDocks(plotsDock);
  treesDock->raise();
  connect(plots_, &PlotsPanel::failed, this, [this](const QString& t, const QString& m) { dialogs_.error(t, m); });
  selection_ = new SelectionDocks(this, model_, jobs_, view_, scene_, layers_, &dialogs_, plotsDock);
  buildGrowthDocks(zrefDock, plotsDock);
  treesDock->raise();
}

void MainWindow::buildAnnotationDocks(QDockWidget* tabWith) {
  // The plot grid tool's edits are measured and stored by the Plots panel, like its spin boxes' edits.
  connect(tools_->plotGridTool(), &PlotGridTool::gridEdited, plots_, &PlotsPanel::commitGrid);
  // (Not when the plot colouring's job ends: an edit sent meanwhile has not landed.)
  connect(jobs_, &JobRunner::jobFinished, tools_->plotGridTool(), [this](const QString& title) {
    if (title != plotLabelsJob()) tools_->plotGridTool()->clearPending();
  });
  annotations_ = new AnnotationsPanel(model_, tools_->annotateTool(), this);
  auto* d = new QDockWidget(tr("Annotations"), this);
  d->setObjectName("annotationsDock");
  d->setWidget(annotations_);
  addDockWidget(Qt::BottomDockWidgetArea, d);
  tabifyDockWidget(tabWith, d);
  connect(annotations_, &AnnotationsPanel::failed, this, [this](const QString& t, const QString& m) { dialogs_.error(t, m); });
  auto* exportAction = new QAction(tr("Export &annotations..."), this);
  connect(exportAction, &QAction::triggered, annotations_, &AnnotationsPanel::exportGeoJsonDialog);
  fileActions_->addExportAction(exportAction);
}

// Growth over time (issue 6): the dated maps beside the z-ref, the chart beside the plots table.
void MainWindow::buildGrowthDocks(QDockWidget* besideMaps, QDockWidget* besideChart) {
  datedMaps_ = new DatedMapsPanel(model_, jobs_, this);
  auto* mapsDock = new QDockWidget(tr("Dated maps"), this);
  mapsDock->setObjectName("datedMapsDock");
  mapsDock->setWidget(datedMaps_);
  tabifyDockWidget(besideMaps, mapsDock);
  besideMaps->raise();
  growth_ = new GrowthChartPanel(model_, jobs_, this);
  auto* growthDock = new QDockWidget(tr("Growth"), this);
  growthDock->setObjectName("growthDock");
  growthDock->setWidget(growth_);
  tabifyDockWidget(besideChart, growthDock);
  // Seed 000 table 4.5 beside the chart it compares.
  growthComparison_ = new GrowthComparisonPanel(model_, growth_, this);
  auto* comparisonDock = new QDockWidget(tr("Growth vs hand"), this);
  comparisonDock->setObjectName("growthComparisonDock");
  comparisonDock->setWidget(growthComparison_);
  tabifyDockWidget(growthDock, comparisonDock);
  auto error = [this](const QString& t, const QString& m) { dialogs_.error(t, m); };
  connect(datedMaps_, &DatedMapsPanel::failed, this, error);
  connect(growth_, &GrowthChartPanel::failed, this, error);
  connect(growthComparison_, &GrowthComparisonPanel::failed, this, error);
  connect(fileActions_, &FileActions::addDatedMapRequested, datedMaps_, &DatedMapsPanel::requestAddDatedMap);
  connect(fileActions_, &FileActions::addDatedMapRequested, mapsDock, &QDockWidget::raise);
  connect(growth_, &GrowthChartPanel::computed, growthDock, &QDockWidget::raise);
}

void MainWindow::wireStatusBar() {
  coords_ = new QLabel(this);
  coords_->setMinimumWidth(380);
  count_ = new QLabel(this);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(220);
  progress_->hide();
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->hide();
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  statusBar()->addPermanentWidget(coords_);
  statusBar()->addPermanentWidget(count_);
  connect(cancel_, &QPushButton::clicked, jobs_, &JobRunner::cancelAll);
  auto* poll = new QTimer(this);
  poll->setInterval(100);
  connect(poll, &QTimer::timeout, this, [this] {
    progress_->setValue(static_cast<int>(jobs_->fraction() * 1000));
    progress_->setFormat(jobs_->stage() + " %p%");
  });
  connect(jobs_, &JobRunner::busyChanged, this, [this, poll](bool busy, const QString& title) {
    progress_->setVisible(busy);
    cancel_->setVisible(busy);
    if (busy) poll->start(), statusBar()->showMessage(title);
    else poll->stop(), statusBar()->clearMessage();
  });
  connect(view_, &CloudView::cursorMoved, this, [this](const ViewEvent& ev) {
    if (!model_->hasMap() || !ev.valid) return coords_->clear();
    const Eigen::Vector3d o = ev.world + model_->map()->offset;
    const int d = tableDigits(model_->loaded().spacing).coordinate;  // 1 mm on fields, finer on plant scans
    coords_->setText(ev.onPoint ? QString("X %1  Y %2  Z %3").arg(o.x(), 0, 'f', d).arg(o.y(), 0, 'f', d).arg(o.z(), 0, 'f', d)
                                : QString("X %1  Y %2").arg(o.x(), 0, 'f', d).arg(o.y(), 0, 'f', d));
  });
  connect(scene_, &ScenePresenter::pointCountChanged, this, [this](size_t drawn, size_t total) {
    count_->setText(drawn == total ? tr("%L1 points").arg(total) : tr("%L1 of %L2 points shown").arg(drawn).arg(total));
  });
}

void MainWindow::updateTitle() {
  QString name = model_->path().isEmpty() ? tr("untitled") : QFileInfo(model_->path()).fileName();
  if (model_->hasMap()) name += " - " + QFileInfo(QString::fromStdString(model_->map()->sourcePath)).fileName();
  setWindowTitle(name + "[*] - cropcloud");
  setWindowModified(model_->modified());
}

void MainWindow::fitGround(const QString& method) {
  if (!model_->hasMap()) return dialogs_.error(tr("Fit ground"), tr("Open a map first."));
  auto map = model_->map();
  const std::string m = method.toStdString();
  jobs_->run<GroundModel>(
      tr("Fitting ground (%1)").arg(method),
      [map, m](Progress& p) { return groundFromZRef(ZRef{ZRef::Mode::Ground, 0, {}, m}, m, *map, "the z-ref", p).model; },
      [this, m](GroundModel& g) {
        model_->undoStack()->push(new SetZRefCommand(model_, ZRef{ZRef::Mode::Ground, 0, {}, m}, g,
                                                     tr("Fit ground (%1)").arg(QString::fromStdString(m))));
      },
      [this](const QString& msg) { dialogs_.error(tr("Ground fitting failed"), msg); });
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (docs_->confirmDiscard()) e->accept();
  else e->ignore();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (urls.isEmpty() || !urls.first().isLocalFile()) return;
  if (docs_->confirmDiscard()) fileActions_->openAny(urls.first().toLocalFile());
}

}  // namespace cc::ui
