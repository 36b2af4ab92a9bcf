#include "panels/TreesPanel.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QFileDialog>
#include <QHeaderView>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

#include "ProjectModel.h"
#include "commands/ProjectCommands.h"
#include "cropcloud/annotations.h"
#include "cropcloud/error.h"
#include "cropcloud/plots.h"
#include "cropcloud/project_tables.h"
#include "cropcloud/units.h"
#include "panels/ResultTableModel.h"
#include "panels/TableExport.h"

namespace cc::ui {
namespace {
QTableView* makeView(QAbstractItemModel* m, QWidget* parent) {
  auto* v = new QTableView(parent);
  v->setModel(m);
  v->setSortingEnabled(true);
  v->sortByColumn(0, Qt::AscendingOrder);  // furrow 1 first (Qt's default indicator sorts descending)
  setUpResultTable(v, QAbstractItemView::ExtendedSelection);
  return v;
}
}  // namespace

TreesPanel::TreesPanel(ProjectModel* model, QWidget* parent) : QWidget(parent), model_(model) {
  trees_ = new ResultTableModel({{tr("Furrow"), "furrow", 0}, {tr("Tree"), "tree", 0}, {tr("X"), "x", 3},
                                 {tr("Y"), "y", 3}, {tr("Radius (m)"), "radius", 2},
                                 {tr("Canopy height (m)"), "canopy_height", 2},
                                 {tr("Crown diameter (m)"), "crown_diameter", 2},
                                 {tr("Crown, points (m)"), "crown_diameter_points", 2},
                                 {tr("Tree-to-tree (m)"), "tree_to_tree", 2},
                                 {tr("Annotations"), kAnnotationColumnNames[0], 0, ResultColumn::Kind::Text},
                                 {tr("Note"), kAnnotationColumnNames[1], 0, ResultColumn::Kind::Text, true},
                                 {tr("Flag"), kAnnotationColumnNames[2], 0, ResultColumn::Kind::Check, true}},
                                this);
  connect(trees_, &ResultTableModel::cellEdited, this, &TreesPanel::editCell);
  furrows_ = new ResultTableModel({{tr("Furrow"), "furrow", 0}, {tr("Trees"), "n_trees", 0},
                                   {tr("Mean canopy height (m)"), "mean_canopy_height", 2},
                                   {tr("Mean crown diameter (m)"), "mean_crown_diameter", 2},
                                   {tr("Mean tree-to-tree (m)"), "mean_tree_to_tree", 2},
                                   {tr("To next furrow (m)"), "furrow_to_next", 2}},
                                  this);
  treesSorted_ = new QSortFilterProxyModel(this);
  treesSorted_->setSourceModel(trees_);
  treesSorted_->setSortRole(Qt::EditRole);
  treesView_ = makeView(treesSorted_, this);
  furrowsView_ = makeView(furrows_, this);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);

  auto* newFurrow = new QPushButton(tr("New furrow (Space)"), this);
  auto* exportTrees = new QPushButton(tr("Export trees CSV..."), this);
  auto* exportFurrows = new QPushButton(tr("Export furrows CSV..."), this);
  connect(newFurrow, &QPushButton::clicked, this, &TreesPanel::newFurrowRequested);
  connect(exportTrees, &QPushButton::clicked, this, [this] { exportCsv(false); });
  connect(exportFurrows, &QPushButton::clicked, this, [this] { exportCsv(true); });
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(newFurrow);
  buttons->addStretch();
  buttons->addWidget(exportTrees);
  buttons->addWidget(exportFurrows);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(summary_);
  layout->addWidget(treesView_, 3);
  layout->addWidget(furrowsView_, 1);
  layout->addLayout(buttons);

  connect(model_, &ProjectModel::treesChanged, this, &TreesPanel::refresh);
  connect(model_, &ProjectModel::annotationsChanged, this, &TreesPanel::refresh);
  connect(model_, &ProjectModel::activeFurrowChanged, this, &TreesPanel::refresh);
  connect(treesView_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& cur) {
            if (cur.isValid()) model_->selectTree(treesSorted_->mapToSource(cur).row());
          });
  connect(model_, &ProjectModel::selectedTreeChanged, this, [this](int i) {
    if (i < 0 || i >= trees_->rowCount()) return treesView_->clearSelection();
    treesView_->selectRow(treesSorted_->mapFromSource(trees_->index(i, 0)).row());
  });
  refresh();
}

void TreesPanel::refresh() {
  const TreeMetrics& m = model_->treeMetrics();
  std::vector<std::vector<double>> rows;
  std::vector<std::vector<QString>> text;
  const std::vector<AnnotationColumns> notes = treeAnnotationColumns(model_->project());
  const double none = std::numeric_limits<double>::quiet_NaN();
  for (size_t k = 0; k < m.trees.size(); ++k) {
    const TreeRow& t = m.trees[k];
    rows.push_back({double(t.furrow), double(t.tree), t.centre.x(), t.centre.y(), t.radiusM, t.canopyHeightM,
                    t.crownDiameterM, t.crownDiameterPointsM, t.treeToTreeM, none, none, none});
    std::vector<QString> s(9);
    if (k < notes.size())
      s.insert(s.end(), {QString::fromStdString(notes[k].labels), QString::fromStdString(notes[k].note),
                         QString::fromStdString(notes[k].flag)});
    text.push_back(std::move(s));
  }
  trees_->setRows(std::move(rows), std::move(text));
  std::vector<std::vector<double>> frows;
  for (const FurrowRow& f : m.furrows)
    frows.push_back({double(f.furrow), double(f.trees), f.meanCanopyHeightM, f.meanCrownDiameterM, f.meanTreeToTreeM,
                     f.furrowToNextM});
  furrows_->setRows(std::move(frows));
  QString s = tr("Active furrow: %1. %2 trees.").arg(model_->project().activeFurrow).arg(m.trees.size());
  if (!model_->ground() && !m.trees.empty())
    s += model_->groundProblem().isEmpty()
             ? tr(" Fitting the ground (%1) the heights stand on...")
                   .arg(QString::fromStdString(projectGroundMethod(model_->project())))
             : " " + model_->groundProblem();
  summary_->setText(s);
  const int sel = model_->selectedTree();
  if (sel >= 0 && sel < trees_->rowCount()) treesView_->selectRow(treesSorted_->mapFromSource(trees_->index(sel, 0)).row());
}

void TreesPanel::editCell(int row, int col, const QString& value) {
  if (row < 0 || row >= static_cast<int>(model_->project().trees.size())) return;
  TreeMark t = model_->project().trees[static_cast<size_t>(row)];
  const QString csvName = trees_->headerData(col, Qt::Horizontal, Qt::UserRole).toString();
  if (csvName == kAnnotationColumnNames[1]) {
    if (t.note == value.trimmed().toStdString()) return;
    t.note = value.trimmed().toStdString();
  } else if (csvName == kAnnotationColumnNames[2]) {
    if (t.flagged == (value == "1")) return;
    t.flagged = value == "1";
  } else {
    return;
  }
  // A negative drag id never matches the tree tool's, so a note is its own undo step.
  static int noteEdits = 0;
  model_->undoStack()->push(new EditTreeCommand(model_, row, t, --noteEdits, tr("Tree note")));
}

void TreesPanel::exportCsv(bool furrows) {
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Export CSV"), furrows ? "furrows.csv" : "trees.csv", tr("CSV (*.csv)"));
  if (path.isEmpty()) return;
  try {
    furrows ? writeFurrowsCsv(path) : writeTreesCsv(path);
  } catch (const std::exception& e) {
    emit exportFailed(QString::fromStdString(e.what()));
  }
}

namespace {
const TreesTable& measuredTrees(const ProjectModel& model) {
  if (!model.ground())
    throwProcessing("trees table", model.groundProblem().isEmpty()
                                       ? "the ground the heights stand on is still being fitted"
                                       : model.groundProblem().toStdString(),
                    "set a z-ref (Z-ref panel) or wait for the fit");
  return model.treeMetrics().table;
}
}  // namespace

void TreesPanel::writeTreesCsv(const QString& path) const {
  writeTextFile(path.toStdString(), treesCsv(measuredTrees(*model_), tableDigits(model_->loaded().spacing)));
}

void TreesPanel::writeFurrowsCsv(const QString& path) const {
  writeTextFile(path.toStdString(), furrowsCsv(measuredTrees(*model_), tableDigits(model_->loaded().spacing)));
}

}  // namespace cc::ui
