#include "panels/TableExport.h"

#include <QAbstractItemModel>
#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <set>


namespace cc::ui {
void setUpResultTable(QTableView* view, QAbstractItemView::SelectionMode mode) {
  view->setSelectionBehavior(QAbstractItemView::SelectRows);
  view->setSelectionMode(mode);
  view->setAlternatingRowColors(true);
  view->verticalHeader()->hide();
  view->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  auto* copy = new QAction(QObject::tr("Copy"), view);
  copy->setShortcut(QKeySequence::Copy);
  copy->setShortcutContext(Qt::WidgetShortcut);
  QObject::connect(copy, &QAction::triggered, view, [view] { QApplication::clipboard()->setText(tableAsTsv(view)); });
  view->addAction(copy);
  view->setContextMenuPolicy(Qt::ActionsContextMenu);
}

QTableView* makeSortedResultTable(QAbstractItemModel* source, QAbstractItemView::SelectionMode mode, QWidget* parent,
                                  QSortFilterProxyModel** proxy) {
  auto* sorted = new QSortFilterProxyModel(parent);
  sorted->setSourceModel(source);
  sorted->setSortRole(Qt::EditRole);
  auto* view = new QTableView(parent);
  view->setModel(sorted);
  view->setSortingEnabled(true);
  setUpResultTable(view, mode);
  *proxy = sorted;
  return view;
}

QString tableAsTsv(const QTableView* view) {
  const QAbstractItemModel* m = view->model();
  std::set<int> rows, cols;
  for (const QModelIndex& i : view->selectionModel()->selectedIndexes()) rows.insert(i.row()), cols.insert(i.column());
  if (rows.empty())
    for (int r = 0; r < m->rowCount(); ++r) rows.insert(r);
  if (cols.empty())
    for (int c = 0; c < m->columnCount(); ++c) cols.insert(c);
  QStringList lines, header;
  for (int c : cols) header << m->headerData(c, Qt::Horizontal).toString();
  lines << header.join('\t');
  for (int r : rows) {
    QStringList f;
    for (int c : cols) {
      // Check columns (flags) show a box, not text: copy their 1/0.
      const QVariant shown = m->index(r, c).data(Qt::DisplayRole);
      f << (shown.isValid() ? shown : m->index(r, c).data(Qt::EditRole)).toString();
    }
    lines << f.join('\t');
  }
  return lines.join('\n') + '\n';
}

}  // namespace cc::ui
