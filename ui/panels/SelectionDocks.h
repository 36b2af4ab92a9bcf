// SelectionDocks: builds and wires everything of the selection workflow in the main window (the results cache,
// the view layer, the Selection dock, the statistics and plants tables, the height histogram, the two layer rows),
// so MainWindow stays a layout shell.
#pragma once
#include <QObject>

class QDockWidget;
class QMainWindow;

namespace cc::ui {
class CloudView;
class HistogramPanel;
class JobRunner;
class LayersPanel;
class ProjectModel;
class ScenePresenter;
class SelectionLayer;
class SelectionPanel;
class SelectionResults;
class SelectionTablePanel;
struct Dialogs;

class SelectionDocks : public QObject {
  Q_OBJECT
 public:
  // Tables go into the bottom area tabbed with tabWith; the Selection dock and the histogram to the right.
  SelectionDocks(QMainWindow* window, ProjectModel* model, JobRunner* jobs, CloudView* view, ScenePresenter* scene,
                 LayersPanel* layers, const Dialogs* dialogs, QDockWidget* tabWith);
  SelectionResults* results() const { return results_; }
  SelectionLayer* layer() const { return layer_; }
  SelectionPanel* panel() const { return panel_; }
  SelectionTablePanel* statistics() const { return stats_; }
  SelectionTablePanel* plants() const { return plants_; }
  HistogramPanel* histogram() const { return histogram_; }

 private:
  SelectionResults* results_;
  SelectionLayer* layer_;
  SelectionPanel* panel_;
  SelectionTablePanel *stats_, *plants_;
  HistogramPanel* histogram_;
};

}  // namespace cc::ui
