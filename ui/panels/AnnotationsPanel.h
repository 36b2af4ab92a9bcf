// AnnotationsPanel (issue 5 tool 5): how the Annotate tool places (marker or polygon) and with which label (an
// editable list of suggestions: "lodging", "missing plants", ...); the selected annotation's label and note; the
// annotations table (kind, label, note, position, area, the plots and trees it falls on), linked with the view; and
// the GeoJSON export. Every edit is one undo step.
#pragma once
#include <QWidget>

class QComboBox;
class QLineEdit;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;

namespace cc::ui {
class AnnotateTool;
class ProjectModel;
class ResultTableModel;

class AnnotationsPanel : public QWidget {
  Q_OBJECT
 public:
  AnnotationsPanel(ProjectModel* model, AnnotateTool* tool, QWidget* parent = nullptr);
  ResultTableModel* table() const { return table_; }
  QTableView* tableView() const { return view_; }
  QComboBox* labelEdit() const { return label_; }
  QLineEdit* noteEdit() const { return note_; }
  QPushButton* markerButton() const { return marker_; }
  QPushButton* polygonButton() const { return polygon_; }
  // Writes the project's annotations as GeoJSON (original frame, the map's CRS); throws cc::Error.
  void exportGeoJson(const QString& path) const;
  void exportGeoJsonDialog();

 signals:
  void failed(const QString& title, const QString& message);

 private:
  void refresh();
  void showSelection();
  void applyLabel();
  void applyNote();
  void editCell(int row, int col, const QString& value);
  ProjectModel* model_;
  AnnotateTool* tool_;
  ResultTableModel* table_;
  QSortFilterProxyModel* sorted_;
  QTableView* view_;
  QComboBox* label_;
  QLineEdit* note_;
  QPushButton *marker_, *polygon_, *delete_, *export_;
};

}  // namespace cc::ui
