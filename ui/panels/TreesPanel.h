// TreesPanel: seed 002's results, live — one row per tree (furrow, tree, x, y, radius, canopy height, crown
// diameter, tree-to-tree distance) and one per furrow (averages, furrow-to-furrow distance). Sortable, copyable
// (Ctrl+C), CSV export (core's treesCsv / furrowsCsv: the bytes `run` writes); selecting a tree row selects the tree
// in the view and back.
#pragma once
#include <QWidget>

class QTableView;
class QSortFilterProxyModel;
class QLabel;

namespace cc::ui {
class ProjectModel;
class ResultTableModel;

class TreesPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TreesPanel(ProjectModel* model, QWidget* parent = nullptr);
  ResultTableModel* treesTable() const { return trees_; }
  ResultTableModel* furrowsTable() const { return furrows_; }
  QTableView* treesView() const { return treesView_; }
  // What Export trees / furrows CSV writes: the project's tables as `run` writes them; throws cc::Error while the
  // heights have no ground.
  void writeTreesCsv(const QString& path) const;
  void writeFurrowsCsv(const QString& path) const;

 signals:
  void newFurrowRequested();
  void exportFailed(const QString& message);

 private:
  void refresh();
  void editCell(int row, int col, const QString& value);
  void exportCsv(bool furrows);
  ProjectModel* model_;
  ResultTableModel *trees_, *furrows_;
  QSortFilterProxyModel* treesSorted_;
  QTableView *treesView_, *furrowsView_;
  QLabel* summary_;
};

}  // namespace cc::ui
