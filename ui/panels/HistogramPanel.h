// HistogramPanel: the "Height histogram" dock (issue 5): the distribution of heights with a vertical line at each
// reported percentile (Qt Charts), for whatever the user picked last: a selection (its heights as the statistics
// table measured them, the same percentile values), a plot (row of the Plots table) or a tree (row of the Trees
// table); plots and trees use the heights above the z-ref of the points in the plot box / canopy cylinder.
#pragma once
#include <QWidget>
#include <vector>

namespace QtCharts {
class QChart;
class QChartView;
}
class QLabel;

namespace cc::ui {
class ProjectModel;
class SelectionResults;

class HistogramPanel : public QWidget {
  Q_OBJECT
 public:
  enum class Subject { None, Selection, Plot, Tree };
  HistogramPanel(ProjectModel* model, SelectionResults* results, QWidget* parent = nullptr);
  Subject subject() const { return subject_; }
  QString title() const;
  // What is drawn: the bins' counts (lowest bin first), bin width and start, and the percentile lines.
  const std::vector<int>& counts() const { return counts_; }
  double binStartM() const { return binStart_; }
  double binWidthM() const { return binWidth_; }
  const std::vector<std::pair<double, double>>& lines() const { return lines_; }  // (percentile, height m)
  QtCharts::QChartView* chartView() const { return view_; }

 private:
  void follow(Subject s);
  void refresh();
  void draw(std::vector<float> heights, std::vector<std::pair<double, double>> lines, const QString& title);
  ProjectModel* model_;
  SelectionResults* results_;
  Subject subject_ = Subject::None;
  QtCharts::QChart* chart_;
  QtCharts::QChartView* view_;
  QLabel* note_;
  std::vector<int> counts_;
  double binStart_ = 0, binWidth_ = 0;
  std::vector<std::pair<double, double>> lines_;
  QString title_;
};

}  // namespace cc::ui
