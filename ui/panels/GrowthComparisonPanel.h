// GrowthComparisonPanel: seed 000's table 4.5 for the growth table on show: per region and statistic, the growth
// between consecutive dates by hand (the Dated maps dock's hand-measured mean heights) and by LiDAR, their percent
// difference, and the mean absolute difference. Rows and CSV come from compareAllWithHand / handComparisonCsv, so
// the export is the text `cropcloud-cli run` writes (growth_comparison.csv ...).
#pragma once
#include <QWidget>
#include <string>

class QLabel;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;

namespace cc::ui {
class GrowthChartPanel;
class LabelledTableModel;
class ProjectModel;

class GrowthComparisonPanel : public QWidget {
  Q_OBJECT
 public:
  GrowthComparisonPanel(ProjectModel* model, GrowthChartPanel* growth, QWidget* parent = nullptr);
  LabelledTableModel* table() const { return table_; }
  QTableView* view() const { return view_; }
  QLabel* summary() const { return summary_; }
  bool hasComparison() const { return !csv_.empty(); }
  // The CSV the export writes; "" when there is no comparison (no growth table or a map without a hand height).
  const std::string& csvText() const { return csv_; }
  bool exportCsv(const QString& path);

 signals:
  void failed(const QString& title, const QString& message);

 private:
  void refresh();
  ProjectModel* model_;
  GrowthChartPanel* growth_;
  LabelledTableModel* table_;
  QSortFilterProxyModel* sorted_;
  QTableView* view_;
  QLabel* summary_;
  QPushButton* export_;
  std::string csv_;
};

}  // namespace cc::ui
