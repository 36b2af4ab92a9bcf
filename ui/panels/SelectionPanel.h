// SelectionPanel: the "Selection" dock (issue 5, tool 4). Lists the selections (double-click renames, Delete
// removes; both undoable), and runs the routines on the current one as jobs: fit a ground model on its points,
// percentile heights above that ground (or the project's z-ref), and single plants by Euclidean clustering or
// k-means. Parameter defaults are those of the core parameter structs; the routine is saved with the selection.
#pragma once
#include <QWidget>

#include "cropcloud/selection.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace cc::ui {
class ProjectModel;
class SelectionResults;

class SelectionPanel : public QWidget {
  Q_OBJECT
 public:
  SelectionPanel(ProjectModel* model, SelectionResults* results, QWidget* parent = nullptr);
  QListWidget* list() const { return list_; }
  QCheckBox* removeOutliers() const { return outliers_; }
  QSpinBox* outlierK() const { return outlierK_; }
  QDoubleSpinBox* outlierSigma() const { return outlierSigma_; }  // the multiplier of either rule
  QComboBox* outlierRule() const { return outlierRule_; }  // data true: x median spacing, false: sd above mean
  QComboBox* groundMethod() const { return ground_; }
  QComboBox* clustering() const { return method_; }
  QDoubleSpinBox* tolerance() const { return tolerance_; }
  QSpinBox* minPoints() const { return minPoints_; }
  QSpinBox* k() const { return k_; }
  QDoubleSpinBox* minHeight() const { return minHeight_; }
  QDoubleSpinBox* potHeight() const { return potHeight_; }
  QPushButton* fitGroundButton() const { return fit_; }
  QPushButton* heightsButton() const { return heights_; }
  QPushButton* clusterButton() const { return cluster_; }
  // The routine the editors describe (what the buttons run, each enabling its own step).
  SelectionRoutine editedRoutine() const;

 private:
  void refreshList();
  void showRoutine();
  void setOutlierRule(const cc::StatisticalOutlierParams& p);  // k, multiplier and rule boxes
  void refreshSummary();
  void runStep(const QString& what);
  void rename(int row, const QString& name);
  ProjectModel* model_;
  SelectionResults* results_;
  QListWidget* list_;
  QLabel* summary_;
  QComboBox *ground_, *method_, *outlierRule_;
  QDoubleSpinBox *tolerance_, *minHeight_, *potHeight_, *outlierSigma_;
  QSpinBox *minPoints_, *maxPoints_, *k_, *outlierK_;
  QCheckBox *volume_, *outliers_;
  QPushButton *fit_, *heights_, *cluster_, *delete_;
  bool filling_ = false;
};

}  // namespace cc::ui
