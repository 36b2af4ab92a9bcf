#include "panels/ResultTableModel.h"

#include <cmath>

namespace cc::ui {

ResultTableModel::ResultTableModel(std::vector<ResultColumn> columns, QObject* parent)
    : QAbstractTableModel(parent), columns_(std::move(columns)) {}

void ResultTableModel::setRows(std::vector<std::vector<double>> rows) { setRows(std::move(rows), {}); }

void ResultTableModel::setRows(std::vector<std::vector<double>> rows, std::vector<std::vector<QString>> text) {
  beginResetModel();
  rows_ = std::move(rows);
  text_ = std::move(text);
  endResetModel();
}

QString ResultTableModel::text(int row, int col) const {
  if (row < 0 || row >= static_cast<int>(text_.size()) || col < 0 || col >= static_cast<int>(text_[row].size()))
    return {};
  return text_[row][col];
}

Qt::ItemFlags ResultTableModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (!index.isValid() || !columns_[index.column()].editable) return f;
  return columns_[index.column()].kind == ResultColumn::Kind::Check ? f | Qt::ItemIsUserCheckable
                                                                    : f | Qt::ItemIsEditable;
}

bool ResultTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!index.isValid() || !columns_[index.column()].editable) return false;
  const ResultColumn::Kind kind = columns_[index.column()].kind;
  if (kind == ResultColumn::Kind::Check && role == Qt::CheckStateRole)
    emit cellEdited(index.row(), index.column(), value.toInt() == Qt::Checked ? "1" : "0");
  else if (kind == ResultColumn::Kind::Text && role == Qt::EditRole)
    emit cellEdited(index.row(), index.column(), value.toString());
  else
    return false;
  return true;
}

int ResultTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}
int ResultTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(columns_.size());
}

QVariant ResultTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const ResultColumn::Kind kind = columns_[index.column()].kind;
  if (kind == ResultColumn::Kind::Check) {
    const bool on = text(index.row(), index.column()) == "1";
    if (role == Qt::CheckStateRole) return on ? Qt::Checked : Qt::Unchecked;
    if (role == Qt::EditRole) return on ? "1" : "0";
    return {};
  }
  if (kind == ResultColumn::Kind::Text) {
    if (role == Qt::DisplayRole || role == Qt::EditRole || role == Qt::ToolTipRole) return text(index.row(), index.column());
    return {};
  }
  const double v = rows_[index.row()][index.column()];
  if (role == Qt::EditRole) return std::isfinite(v) ? QVariant(v) : QVariant(QString());
  if (role == Qt::DisplayRole)
    return std::isfinite(v) ? QString::number(v, 'f', decimalsOf(index.column())) : QString();
  if (role == Qt::TextAlignmentRole) return int(Qt::AlignRight | Qt::AlignVCenter);
  return {};
}

QVariant ResultTableModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal || section < 0 || section >= static_cast<int>(columns_.size())) return {};
  if (role == Qt::DisplayRole) return titleInUnit(columns_[section].title, unit_);
  if (role == Qt::UserRole) return columns_[section].csvName;
  return {};
}

void ResultTableModel::setLengthUnit(const QString& unit, int extraDecimals) {
  if (unit == unit_ && extraDecimals == extraDecimals_) return;
  unit_ = unit;
  extraDecimals_ = extraDecimals;
  if (columns_.empty()) return;
  emit headerDataChanged(Qt::Horizontal, 0, static_cast<int>(columns_.size()) - 1);
  if (!rows_.empty()) emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1), {Qt::DisplayRole});
}

int ResultTableModel::decimalsOf(int column) const {
  const ResultColumn& c = columns_[size_t(column)];
  return c.decimals + (isLengthTitle(c.title) ? extraDecimals_ : 0);
}

bool isLengthTitle(const QString& title) {
  return title.contains("(m)") || title.contains(QString::fromUtf8("(m²)")) || title.contains(QString::fromUtf8("(m³)"));
}

QString titleInUnit(const QString& title, const QString& unit) {
  if (unit == "m") return title;
  QString t = title;
  t.replace("(m)", "(" + unit + ")");
  t.replace(QString::fromUtf8("(m²)"), "(" + unit + QString::fromUtf8("²)"));
  t.replace(QString::fromUtf8("(m³)"), "(" + unit + QString::fromUtf8("³)"));
  return t;
}

}  // namespace cc::ui
