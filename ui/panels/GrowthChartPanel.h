// GrowthChartPanel: height per date of the growth region (one line per percentile, seed 000's figure 4.7, with the
// hand-measured mean heights as a dashed "hand" line when entered), of the selected plots or of the selected trees
// (one line each), computed as a job by the same core request `cropcloud-cli run` uses (projectGrowthRequest +
// computeGrowth), and the long table exported as CSV.
#pragma once
#include <QWidget>
#include <QtCharts/QChartGlobal>

#include "cropcloud/growth.h"

QT_CHARTS_BEGIN_NAMESPACE
class QChart;
class QChartView;
QT_CHARTS_END_NAMESPACE

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace cc::ui {
class JobRunner;
class ProjectModel;

class GrowthChartPanel : public QWidget {
  Q_OBJECT
 public:
  GrowthChartPanel(ProjectModel* model, JobRunner* jobs, QWidget* parent = nullptr);
  QComboBox* subjectBox() const { return subject_; }
  QComboBox* statisticBox() const { return statistic_; }
  QListWidget* regionList() const { return regions_; }
  QPushButton* computeButton() const { return compute_; }
  QtCharts::QChart* chart() const { return chart_; }
  const GrowthTable& table() const { return table_; }
  bool hasTable() const { return !table_.maps.empty(); }
  // Runs the growth job for the chosen subject; the chart is drawn when it finishes.
  void compute();
  // The long table (region_id,map,date,statistic,height,growth), written atomically; false (failed emitted) on error.
  bool exportCsv(const QString& path);

 signals:
  void failed(const QString& title, const QString& message);
  void computed();
  void tableChanged();  // a table was computed or the last one no longer holds (the project changed)

 private:
  void refreshSubjects();
  void invalidate();
  void showTable();
  void redraw();
  ProjectModel* model_;
  JobRunner* jobs_;
  QComboBox *subject_, *statistic_;
  QListWidget* regions_;
  QPushButton *compute_, *export_;
  QLabel* status_;
  QtCharts::QChart* chart_;
  QtCharts::QChartView* chartView_;
  GrowthTable table_;
  GrowthSubject tableSubject_ = GrowthSubject::Region;
};

}  // namespace cc::ui
