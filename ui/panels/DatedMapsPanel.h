// DatedMapsPanel: the maps of one field flown on several dates (issue 6, seed 000's weekly pasture flights). Lists
// every map of the project with its date and the mean height measured by hand on that date (seed 000 table 4.3's
// first row; both cells are editable, each edit is one undo step), adds and removes dated maps, and holds the growth
// region (from a GeoJSON file or one of the project's selections) with the width of the perimeter band that gives
// each date's ground plane. "Align to first map..." registers a map onto the first by ICP (MapAligner); the
// Aligned column shows each stored alignment, which growth applies.
#pragma once
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableWidget;
class QTableWidgetItem;

namespace cc::ui {
class JobRunner;
class MapAligner;
class ProjectModel;

class DatedMapsPanel : public QWidget {
  Q_OBJECT
 public:
  DatedMapsPanel(ProjectModel* model, JobRunner* jobs, QWidget* parent = nullptr);
  QTableWidget* table() const { return table_; }
  static constexpr int kDateColumn = 1, kHandColumn = 2, kAlignColumn = 3;
  MapAligner* aligner() const { return aligner_; }
  QPushButton* alignButton() const { return align_; }
  QLabel* alignmentResult() const { return alignment_; }
  QDoubleSpinBox* perimeterWidth() const { return width_; }
  // Asks for a file and its date (proposed from the LAS header), then adds it.
  void requestAddDatedMap();
  // Adds path with date (ISO; "" = set later) as one undo step; false (and failed emitted) on a bad date.
  bool addDatedMap(const QString& path, const QString& date);
  // The first polygon of a GeoJSON file becomes the growth region (one undo step); false on failure.
  bool setRegionFromGeoJson(const QString& path);

 signals:
  void failed(const QString& title, const QString& message);

 private:
  void refresh();
  void cellEdited(QTableWidgetItem* item);
  void dateEdited(int row, const QString& text);
  void handEdited(int row, const QString& text);
  void regionFromSelection();
  ProjectModel* model_;
  QTableWidget* table_;
  void updateButtons();
  QPushButton *remove_, *fromSelection_, *align_, *clearAlign_;
  MapAligner* aligner_;
  QLabel* alignment_;
  QComboBox* selections_;
  QDoubleSpinBox* width_;
  QLabel* region_;
  bool refreshing_ = false;
};

}  // namespace cc::ui
