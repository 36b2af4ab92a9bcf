// PlotsPanel: the plot grid of a row-crop trial (seed 000, issue 5 tool 3). "Detect plots" runs detectPlots and the
// project's plots table (core's projectPlots, as `run` computes it) as a job on the project's ground (the z-ref, else
// the field ground) and stores the grid through one undo command; a change of ground remeasures the table; the table lists every enabled plot's heights (sortable, Ctrl+C, CSV) and selecting a row
// highlights that plot's outline in the view.
#pragma once
#include <QTimer>
#include <QWidget>
#include <memory>
#include <string>

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSortFilterProxyModel;
class QSpinBox;
class QTableView;

namespace cc {
struct GroundModel;
struct PlotGrid;
}
namespace cc::ui {
class JobRunner;
class ProjectModel;
class ResultTableModel;

class PlotsPanel : public QWidget {
  Q_OBJECT
 public:
  PlotsPanel(ProjectModel* model, JobRunner* jobs, QWidget* parent = nullptr);
  ResultTableModel* table() const { return table_; }
  QTableView* tableView() const { return view_; }
  QSpinBox* expectedCount() const { return count_; }
  QDoubleSpinBox* minHeight() const { return minHeight_; }
  QPushButton* detectButton() const { return detect_; }
  void detect();
  // Grid editors (rows, cols, pitches, plot size, angle): each settled change is one undo step, measured as a job.
  QSpinBox* rowsEdit() const { return rows_; }
  QSpinBox* colsEdit() const { return cols_; }
  QDoubleSpinBox* angleEdit() const { return angle_; }
  // Measures grid as a job and stores it with its table through one undo command (text names the step): the path
  // of the spin boxes, and of the plot grid tool's drags, clicks and nudges.
  void commitGrid(const PlotGrid& grid, const QString& text);
  // The wide CSV of the table with the annotation columns (what Export CSV writes); throws cc::Error.
  void writeCsv(const QString& path) const;
  // The plots as GeoJSON polygons with the table's columns (what Export GeoJSON writes); throws cc::Error.
  void writeGeoJson(const QString& path) const;
  // Lays a grid by hand from the spin boxes (rows, columns, sizes, pitches, angle), centred on the map, replacing
  // any grid: one undoable step, measured like every grid edit.
  void layGridByHand();
  QPushButton* layButton() const { return lay_; }

 signals:
  void failed(const QString& title, const QString& message);

 private:
  void refresh();
  void exportCsv();
  void exportGeoJson();
  void applyEdits();
  void measureIfUnmeasured();
  void remeasure();
  std::string groundKey() const;
  void editCell(int row, int col, const QString& value);
  void showSelectedPlot();
  ProjectModel* model_;
  JobRunner* jobs_;
  ResultTableModel* table_;
  QSortFilterProxyModel* sorted_;
  QTableView* view_;
  QSpinBox* count_;
  QDoubleSpinBox* minHeight_;
  QPushButton *detect_, *export_, *lay_, *exportGeo_;
  QLabel* summary_;
  QSpinBox *rows_, *cols_;
  QDoubleSpinBox *colPitch_, *rowPitch_, *length_, *width_, *angle_;
  QTimer editTimer_;
  bool measuring_ = false;
  std::string unmeasurable_;  // grid JSON whose measurement came back empty: not retried
  std::string measuredOn_;    // groundKey() of the table shown
};

}  // namespace cc::ui
