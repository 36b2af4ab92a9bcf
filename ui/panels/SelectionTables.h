// The result tables of the selections (issue 5): "Selection statistics" (one row per selection with percentile
// heights: name, points, ground, max, mean, p50..p99.5) and "Plants" (one row per cluster: selection, id, x, y in
// the original frame, points, height, crown width, crown area, hull volume). Sortable, Ctrl+C copies, and the
// CSV export writes the same text as `cropcloud-cli run` (selection_stats.csv, selection_plants.csv).
#pragma once
#include <QAbstractTableModel>
#include <QWidget>
#include <vector>

class QLabel;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;

namespace cc::ui {
class ProjectModel;
class SelectionResults;

// A read-only table whose first columns are text (names) and the rest numbers (shown with fixed decimals,
// EditRole = full precision for sorting; NaN shows empty).
class LabelledTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  struct Column {
    QString title;
    int decimals = 3;  // < 0: a text column
  };
  struct Row {
    QStringList text;            // one per text column
    std::vector<double> values;  // one per numeric column
    int selection = -1;          // index of the selection the row belongs to
  };
  explicit LabelledTableModel(std::vector<Column> columns, QObject* parent = nullptr);
  void setColumns(std::vector<Column> columns);
  void setRows(std::vector<Row> rows);
  const Row& row(int r) const { return rows_.at(static_cast<size_t>(r)); }
  // The value of column c (counted over all columns) of row r; NaN for text columns.
  double value(int r, int c) const;
  int column(const QString& title) const;
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation o, int role) const override;
  // The map's length unit symbol for the headers ("m" by default) and the decimals its scale adds to the length
  // columns (ResultTableModel::setLengthUnit); column() still takes the metre titles.
  void setLengthUnit(const QString& unit, int extraDecimals = 0);

 private:
  int textColumns() const;
  std::vector<Column> columns_;
  std::vector<Row> rows_;
  QString unit_ = "m";
  int extraDecimals_ = 0;
};

class SelectionTablePanel : public QWidget {
  Q_OBJECT
 public:
  enum class Kind { Statistics, Plants };
  SelectionTablePanel(Kind kind, ProjectModel* model, SelectionResults* results, QWidget* parent = nullptr);
  LabelledTableModel* table() const { return table_; }
  QTableView* view() const { return view_; }
  // The CSV text the export writes (also what `cropcloud-cli run` writes).
  std::string csvText() const;
  bool exportCsv(const QString& path);

 signals:
  void failed(const QString& title, const QString& message);

 private:
  void refresh();
  Kind kind_;
  ProjectModel* model_;
  SelectionResults* results_;
  LabelledTableModel* table_;
  QSortFilterProxyModel* sorted_;
  QTableView* view_;
  QLabel* summary_;
  QPushButton* export_;
};

}  // namespace cc::ui
