// ResultTableModel: a read-only numeric table (trees, furrows, plots, selection statistics). Display shows the
// column's decimals, EditRole gives the full-precision value (sorting, CSV), NaN shows as an empty cell.
#pragma once
#include <QAbstractTableModel>
#include <vector>

namespace cc::ui {

struct ResultColumn {
  QString title;    // shown in the header ("Canopy height (m)")
  QString csvName;  // CSV header ("canopy_height")
  int decimals = 3;
};

class ResultTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  explicit ResultTableModel(std::vector<ResultColumn> columns, QObject* parent = nullptr);
  void setRows(std::vector<std::vector<double>> rows);
  double value(int row, int col) const { return rows_.at(row).at(col); }
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation o, int role) const override;

 private:
  std::vector<ResultColumn> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace cc::ui
