#include "actions/ToolActions.h"

#include <QAction>
#include <QActionGroup>
#include <QMainWindow>
#include <QMenuBar>
#include <QToolBar>

#include "tools/SelectTool.h"
#include "tools/AnnotateTool.h"
#include "tools/PlotGridTool.h"
#include "tools/TreeTool.h"
#include "tools/ZRefTool.h"
#include "view/CloudView.h"
#include "view/ScenePresenter.h"

namespace cc::ui {

ToolActions::ToolActions(QMainWindow* w, ProjectModel* model, CloudView* view, ScenePresenter* scene)
    : QObject(w), view_(view), scene_(scene), window_(w) {
  group_ = new QActionGroup(this);
  menu_ = w->menuBar()->addMenu(tr("&Tools"));
  bar_ = w->addToolBar(tr("Tools"));
  bar_->setObjectName("toolsToolbar");
  zrefTool_ = new ZRefTool(model, this);
  treeTool_ = new TreeTool(model, this);
  navigate_ = add(tr("&Navigate"), Qt::Key_N, nullptr, tr("Orbit, pan and zoom (N)"));
  zrefAction_ = add(tr("&Z-ref"), Qt::Key_Z, zrefTool_, tr("Click ground points to set the reference plane (Z)"));
  treesAction_ = add(tr("T&rees"), Qt::Key_C, treeTool_,
                     tr("Top view: click a tree centre and drag its canopy radius; Space = new furrow (C)"));
  selectTool_ = new SelectTool(model, this);
  selectAction_ = add(tr("&Select"), Qt::Key_S, selectTool_,
                      tr("Top view: drag a box, or click a lasso and double-click (Enter) to close it (S)"));
  connect(selectTool_, &Tool::message, this, &ToolActions::message);
  plotGridTool_ = new PlotGridTool(model, this);
  plotGridAction_ = add(tr("&Plot grid"), Qt::Key_G, plotGridTool_,
                        tr("Top view: drag the grid to move it, its handle to rotate it; click a plot to select it, "
                           "Ctrl+click to disable or enable it, Shift+drag or arrow keys to nudge it (G)"));
  annotateTool_ = new AnnotateTool(model, this);
  annotateAction_ = add(tr("&Annotate"), Qt::Key_A, annotateTool_,
                        tr("Top view: click to place a marker, or the vertices of a polygon (double-click or Enter "
                           "closes); drag to move, Delete removes (A)"));
  for (Tool* t : {static_cast<Tool*>(plotGridTool_), static_cast<Tool*>(annotateTool_)})
    connect(t, &Tool::message, this, &ToolActions::message);
  navigate_->setChecked(true);
  for (Tool* t : {static_cast<Tool*>(zrefTool_), static_cast<Tool*>(treeTool_)})
    connect(t, &Tool::message, this, &ToolActions::message);
}

QAction* ToolActions::add(const QString& text, const QKeySequence& key, Tool* tool, const QString& tip) {
  QAction* a = menu_->addAction(text);
  a->setCheckable(true);
  a->setShortcut(key);
  a->setToolTip(tip);
  a->setStatusTip(tip);
  group_->addAction(a);
  bar_->addAction(a);
  connect(a, &QAction::toggled, this, [this, tool](bool on) {
    if (!on) return;
    view_->setTool(tool);
    scene_->setTool(tool);
    if (tool) emit message(tool->name() + ": " + qobject_cast<QAction*>(sender())->statusTip());
  });
  return a;
}

}  // namespace cc::ui
