// Tools menu and toolbar: one checkable action per tool in an exclusive group; the checked one is the view's
// active tool ("Navigate" = none).
#pragma once
#include <QObject>

class QMainWindow;
class QAction;
class QActionGroup;
class QMenu;
class QToolBar;

namespace cc::ui {
class CloudView;
class ProjectModel;
class ScenePresenter;
class SelectTool;
class AnnotateTool;
class PlotGridTool;
class Tool;
class TreeTool;
class ZRefTool;

class ToolActions : public QObject {
  Q_OBJECT
 public:
  ToolActions(QMainWindow* window, ProjectModel* model, CloudView* view, ScenePresenter* scene);
  QAction* navigate() const { return navigate_; }
  QAction* zref() const { return zrefAction_; }
  QAction* trees() const { return treesAction_; }
  TreeTool* treeTool() const { return treeTool_; }
  QAction* select() const { return selectAction_; }
  SelectTool* selectTool() const { return selectTool_; }
  QAction* plotGrid() const { return plotGridAction_; }
  QAction* annotate() const { return annotateAction_; }
  PlotGridTool* plotGridTool() const { return plotGridTool_; }
  AnnotateTool* annotateTool() const { return annotateTool_; }

 signals:
  void message(const QString& text);

 private:
  QAction* add(const QString& text, const QKeySequence& key, Tool* tool, const QString& tip);
  CloudView* view_;
  ScenePresenter* scene_;
  QMainWindow* window_;
  QActionGroup* group_;
  QMenu* menu_;
  QToolBar* bar_;
  ZRefTool* zrefTool_;
  TreeTool* treeTool_;
  QAction *navigate_, *zrefAction_, *treesAction_;
  SelectTool* selectTool_;
  QAction* selectAction_;
  PlotGridTool* plotGridTool_;
  AnnotateTool* annotateTool_;
  QAction *plotGridAction_, *annotateAction_;
};

}  // namespace cc::ui
