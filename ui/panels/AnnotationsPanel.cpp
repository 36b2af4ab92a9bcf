#include "panels/AnnotationsPanel.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

#include "panels/TableExport.h"
#include "ProjectModel.h"
#include "commands/AnnotationCommands.h"
#include "cropcloud/annotations.h"
#include "panels/ResultTableModel.h"
#include "tools/AnnotateTool.h"

namespace cc::ui {
namespace {
// What agronomists mark on trial maps; any other text can be typed.
const char* const kSuggestions[] = {"lodging", "missing plants", "flooded", "weeds", "disease", "hail damage",
                                    "bird damage", "sprayer miss", "wheel track", "border effect"};
enum Column { Number, Kind, Label, Note, X, Y, Area, Plots, Trees };
}  // namespace

AnnotationsPanel::AnnotationsPanel(ProjectModel* model, AnnotateTool* tool, QWidget* parent)
    : QWidget(parent), model_(model), tool_(tool) {
  using K = ResultColumn::Kind;
  table_ = new ResultTableModel({{tr("#"), "id", 0},
                                 {tr("Kind"), "kind", 0, K::Text},
                                 {tr("Label"), "label", 0, K::Text, true},
                                 {tr("Note"), "note", 0, K::Text, true},
                                 {tr("X"), "x", 3},
                                 {tr("Y"), "y", 3},
                                 {tr("Area (m\u00b2)"), "area_m2", 2},
                                 {tr("Plots"), "plots", 0, K::Text},
                                 {tr("Trees"), "trees", 0, K::Text}},
                                this);
  connect(table_, &ResultTableModel::cellEdited, this, &AnnotationsPanel::editCell);
  view_ = makeSortedResultTable(table_, QAbstractItemView::SingleSelection, this, &sorted_);
  view_->sortByColumn(Number, Qt::AscendingOrder);
  view_->horizontalHeader()->setStretchLastSection(true);

  marker_ = new QPushButton(tr("Marker"), this);
  polygon_ = new QPushButton(tr("Polygon"), this);
  marker_->setToolTip(tr("A click places a marker"));
  polygon_->setToolTip(tr("Clicks place a polygon's vertices; double-click or Enter closes it"));
  auto* shapes = new QButtonGroup(this);
  for (QPushButton* b : {marker_, polygon_}) b->setCheckable(true), shapes->addButton(b);
  marker_->setChecked(true);
  connect(marker_, &QPushButton::toggled, this, [this](bool on) {
    tool_->setShape(on ? AnnotateTool::Shape::Marker : AnnotateTool::Shape::Polygon);
  });
  label_ = new QComboBox(this);
  label_->setEditable(true);
  label_->setInsertPolicy(QComboBox::NoInsert);
  for (const char* s : kSuggestions) label_->addItem(s);
  label_->setToolTip(tr("Label of the selected annotation, or of the next one placed"));
  note_ = new QLineEdit(this);
  note_->setPlaceholderText(tr("free note on the selected annotation"));
  delete_ = new QPushButton(tr("Delete"), this);
  export_ = new QPushButton(tr("Export GeoJSON..."), this);
  // A label is applied when picked from the list or when typing ends, so typing one is one undo step.
  connect(label_, qOverload<int>(&QComboBox::activated), this, &AnnotationsPanel::applyLabel);
  connect(label_->lineEdit(), &QLineEdit::editingFinished, this, &AnnotationsPanel::applyLabel);
  connect(note_, &QLineEdit::editingFinished, this, &AnnotationsPanel::applyNote);
  connect(delete_, &QPushButton::clicked, this, [this] {
    if (model_->selectedAnnotation() >= 0)
      model_->undoStack()->push(new RemoveAnnotationCommand(model_, model_->selectedAnnotation()));
  });
  connect(export_, &QPushButton::clicked, this, &AnnotationsPanel::exportGeoJsonDialog);

  auto* shapeRow = new QHBoxLayout;
  shapeRow->addWidget(marker_);
  shapeRow->addWidget(polygon_);
  shapeRow->addStretch();
  auto* form = new QFormLayout;
  form->addRow(tr("Place"), shapeRow);
  form->addRow(tr("Label"), label_);
  form->addRow(tr("Note"), note_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(delete_);
  buttons->addStretch();
  buttons->addWidget(export_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(view_, 1);

  connect(model_, &ProjectModel::annotationsChanged, this, &AnnotationsPanel::refresh);
  connect(model_, &ProjectModel::plotGridChanged, this, &AnnotationsPanel::refresh);
  connect(model_, &ProjectModel::treesChanged, this, &AnnotationsPanel::refresh);
  connect(model_, &ProjectModel::selectedAnnotationChanged, this, &AnnotationsPanel::showSelection);
  connect(view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& cur) {
    if (cur.isValid()) model_->selectAnnotation(sorted_->mapToSource(cur).row());
  });
  tool_->setLabel(label_->currentText());
  refresh();
}

void AnnotationsPanel::refresh() {
  const Project& p = model_->project();
  const double none = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::vector<int>> onPlots(p.annotations.size()), onTrees(p.annotations.size());
  std::vector<PlotCell> cells;
  if (model_->plotGrid()) cells = enabledPlots(*model_->plotGrid());
  const auto byPlot = annotationsOnPlots(p.annotations, cells);
  for (size_t c = 0; c < cells.size(); ++c)
    for (int k : byPlot[c]) onPlots[static_cast<size_t>(k)].push_back(static_cast<int>(c));
  const auto byTree = annotationsOnTrees(p.annotations, p.trees);
  for (size_t t = 0; t < p.trees.size(); ++t)
    for (int k : byTree[t]) onTrees[static_cast<size_t>(k)].push_back(static_cast<int>(t));
  const std::vector<int> numbers = treeNumbers(p.trees);
  std::vector<std::vector<double>> rows;
  std::vector<std::vector<QString>> text;
  for (size_t k = 0; k < p.annotations.size(); ++k) {
    const Annotation& a = p.annotations[k];
    const bool polygon = a.kind == "polygon";
    const Eigen::Vector2d at = polygon ? ringCentroid(a.vertices) : a.vertices.front();
    rows.push_back({double(k + 1), none, none, none, at.x(), at.y(), polygon ? std::abs(ringArea(a.vertices)) : none,
                    none, none});
    QStringList plots, trees;
    for (int c : onPlots[k]) plots << QString::fromStdString(cells[static_cast<size_t>(c)].id);
    for (int t : onTrees[k]) trees << QString("F%1 T%2").arg(p.trees[static_cast<size_t>(t)].furrow).arg(numbers[static_cast<size_t>(t)]);
    std::vector<QString> s(9);
    s[Kind] = QString::fromStdString(a.kind);
    s[Label] = QString::fromStdString(a.label);
    s[Note] = QString::fromStdString(a.note);
    s[Plots] = plots.join(", ");
    s[Trees] = trees.join(", ");
    text.push_back(std::move(s));
  }
  table_->setRows(std::move(rows), std::move(text));
  showSelection();
}

void AnnotationsPanel::showSelection() {
  const int sel = model_->selectedAnnotation();
  const auto& all = model_->project().annotations;
  const bool has = sel >= 0 && sel < static_cast<int>(all.size());
  delete_->setEnabled(has);
  note_->setEnabled(has);
  export_->setEnabled(!all.empty());
  {
    const QSignalBlocker b1(label_), b2(note_);
    if (has) label_->setCurrentText(QString::fromStdString(all[static_cast<size_t>(sel)].label));
    note_->setText(has ? QString::fromStdString(all[static_cast<size_t>(sel)].note) : QString());
  }
  if (!has) return view_->clearSelection();
  const QModelIndex at = sorted_->mapFromSource(table_->index(sel, 0));
  if (!view_->selectionModel()->isRowSelected(at.row(), {})) view_->selectRow(at.row());
}

void AnnotationsPanel::applyLabel() {
  const QString text = label_->currentText().trimmed();
  tool_->setLabel(text);
  const int sel = model_->selectedAnnotation();
  if (sel < 0 || sel >= static_cast<int>(model_->project().annotations.size())) return;
  Annotation a = model_->project().annotations[static_cast<size_t>(sel)];
  if (a.label == text.toStdString()) return;
  a.label = text.toStdString();
  model_->undoStack()->push(new EditAnnotationCommand(model_, sel, a, tr("Label annotation")));
}

void AnnotationsPanel::applyNote() {
  const int sel = model_->selectedAnnotation();
  if (sel < 0 || sel >= static_cast<int>(model_->project().annotations.size())) return;
  Annotation a = model_->project().annotations[static_cast<size_t>(sel)];
  const std::string text = note_->text().trimmed().toStdString();
  if (a.note == text) return;
  a.note = text;
  model_->undoStack()->push(new EditAnnotationCommand(model_, sel, a, tr("Annotation note")));
}

void AnnotationsPanel::editCell(int row, int col, const QString& value) {
  if (row < 0 || row >= static_cast<int>(model_->project().annotations.size())) return;
  Annotation a = model_->project().annotations[static_cast<size_t>(row)];
  const std::string v = value.trimmed().toStdString();
  std::string& field = col == Label ? a.label : a.note;
  if (field == v) return;
  field = v;
  model_->undoStack()->push(
      new EditAnnotationCommand(model_, row, a, col == Label ? tr("Label annotation") : tr("Annotation note")));
}

void AnnotationsPanel::exportGeoJson(const QString& path) const {
  writeAnnotationsGeoJson(model_->project().annotations, path.toStdString(),
                          model_->hasMap() ? model_->map()->crs : std::string());
}

void AnnotationsPanel::exportGeoJsonDialog() {
  if (model_->project().annotations.empty())
    return emit failed(tr("Export annotations"), tr("There are no annotations to export yet."));
  const QString path = QFileDialog::getSaveFileName(this, tr("Export annotations"), "annotations.geojson",
                                                    tr("GeoJSON (*.geojson *.json)"));
  if (path.isEmpty()) return;
  try {
    exportGeoJson(path);
  } catch (const std::exception& e) {
    emit failed(tr("Export annotations"), QString::fromStdString(e.what()));
  }
}

}  // namespace cc::ui
