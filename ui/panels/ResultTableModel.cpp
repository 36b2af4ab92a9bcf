#include "panels/ResultTableModel.h"

#include <cmath>

namespace cc::ui {

ResultTableModel::ResultTableModel(std::vector<ResultColumn> columns, QObject* parent)
    : QAbstractTableModel(parent), columns_(std::move(columns)) {}

void ResultTableModel::setRows(std::vector<std::vector<double>> rows) {
  beginResetModel();
  rows_ = std::move(rows);
  endResetModel();
}

int ResultTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}
int ResultTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(columns_.size());
}

QVariant ResultTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const double v = rows_[index.row()][index.column()];
  if (role == Qt::EditRole) return std::isfinite(v) ? QVariant(v) : QVariant(QString());
  if (role == Qt::DisplayRole)
    return std::isfinite(v) ? QString::number(v, 'f', columns_[index.column()].decimals) : QString();
  if (role == Qt::TextAlignmentRole) return int(Qt::AlignRight | Qt::AlignVCenter);
  return {};
}

QVariant ResultTableModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal || section < 0 || section >= static_cast<int>(columns_.size())) return {};
  if (role == Qt::DisplayRole) return columns_[section].title;
  if (role == Qt::UserRole) return columns_[section].csvName;
  return {};
}

}  // namespace cc::ui
