#include "panels/SelectionDocks.h"

#include <QDockWidget>
#include <QMainWindow>

#include "Dialogs.h"
#include "jobs/SelectionResults.h"
#include "panels/HistogramPanel.h"
#include "panels/LayersPanel.h"
#include "panels/SelectionPanel.h"
#include "panels/SelectionTables.h"
#include "view/SelectionLayer.h"

namespace cc::ui {

SelectionDocks::SelectionDocks(QMainWindow* w, ProjectModel* model, JobRunner* jobs, CloudView* view,
                               ScenePresenter* scene, LayersPanel* layers, const Dialogs* dialogs, QDockWidget* tabWith)
    : QObject(w) {
  results_ = new SelectionResults(model, jobs, this);
  layer_ = new SelectionLayer(model, results_, view, scene, this);
  layers->addLayer("selections", tr("Selections"));
  layers->addLayer("clusters", tr("Clusters and plants"));
  connect(layers, &LayersPanel::layerToggled, layer_, &SelectionLayer::setLayerVisible);
  auto error = [dialogs](const QString& t, const QString& m) { dialogs->error(t, m); };
  connect(results_, &SelectionResults::failed, this, error);

  auto dock = [w](const QString& title, const QString& name, QWidget* content, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, w);
    d->setObjectName(name);
    d->setWidget(content);
    w->addDockWidget(area, d);
    return d;
  };
  panel_ = new SelectionPanel(model, results_, w);
  QDockWidget* panelDock = dock(tr("Selection"), "selectionDock", panel_, Qt::RightDockWidgetArea);
  histogram_ = new HistogramPanel(model, results_, w);
  QDockWidget* histDock = dock(tr("Height histogram"), "histogramDock", histogram_, Qt::RightDockWidgetArea);
  w->splitDockWidget(panelDock, histDock, Qt::Vertical);
  w->resizeDocks({panelDock}, {340}, Qt::Horizontal);
  stats_ = new SelectionTablePanel(SelectionTablePanel::Kind::Statistics, model, results_, w);
  plants_ = new SelectionTablePanel(SelectionTablePanel::Kind::Plants, model, results_, w);
  QDockWidget* statsDock = dock(tr("Selection statistics"), "selectionStatsDock", stats_, Qt::BottomDockWidgetArea);
  QDockWidget* plantsDock = dock(tr("Plants"), "plantsDock", plants_, Qt::BottomDockWidgetArea);
  if (tabWith) {
    w->tabifyDockWidget(tabWith, statsDock);
    w->tabifyDockWidget(statsDock, plantsDock);
    tabWith->raise();
  }
  for (SelectionTablePanel* p : {stats_, plants_}) connect(p, &SelectionTablePanel::failed, this, error);
}

}  // namespace cc::ui
