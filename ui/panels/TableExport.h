// Copy and CSV export for any result table: what the user sees (sorted order, displayed columns) is what goes out.
#pragma once
#include <QAbstractItemView>
#include <QString>

class QAbstractItemModel;
class QSortFilterProxyModel;
class QTableView;
class QWidget;

namespace cc::ui {

// The look and behaviour every result table shares: whole rows selected, alternating rows, columns fitted to their
// contents, no row numbers, and Ctrl+C (also in the context menu) copying tableAsTsv.
void setUpResultTable(QTableView* view, QAbstractItemView::SelectionMode mode);
// A sortable result table over source: a proxy sorting on Qt::EditRole (numbers as numbers, not as text) between
// them, the view set up as setUpResultTable. *proxy receives the proxy (parented to parent).
QTableView* makeSortedResultTable(QAbstractItemModel* source, QAbstractItemView::SelectionMode mode, QWidget* parent,
                                  QSortFilterProxyModel** proxy);
// Tab-separated text of the selected cells (whole table when nothing is selected), with the header row.
QString tableAsTsv(const QTableView* view);

}  // namespace cc::ui
