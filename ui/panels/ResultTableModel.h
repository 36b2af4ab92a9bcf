// ResultTableModel: a numeric table (trees, furrows, plots, selection statistics). Display shows the column's
// decimals, EditRole gives the full-precision value (sorting, CSV), NaN shows as an empty cell. Text columns (ids,
// annotation labels, notes) and check columns (flags, "1"/"0" in CSV) take their cells from setRows' text; an
// editable column reports the user's edit as cellEdited and changes only when the owner sets new rows.
#pragma once
#include <QAbstractTableModel>
#include <vector>

namespace cc::ui {

// A column title in the map's length unit: "(m)", "(m²)" and "(m³)" become "(ft)", "(ft²)", "(ft³)" on a map in feet.
QString titleInUnit(const QString& title, const QString& unit);
// Whether a column title is in the map's length unit ("(m)", "(m²)", "(m³)"): those get the map's extra decimals.
bool isLengthTitle(const QString& title);

struct ResultColumn {
  QString title;    // shown in the header ("Canopy height (m)")
  QString csvName;  // CSV header ("canopy_height")
  int decimals = 3;
  enum class Kind { Number, Text, Check };
  Kind kind = Kind::Number;
  bool editable = false;
};

class ResultTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  explicit ResultTableModel(std::vector<ResultColumn> columns, QObject* parent = nullptr);
  void setRows(std::vector<std::vector<double>> rows);
  // text[r][c] is the cell of a Text or Check column (rows and columns as in rows; numeric cells ignored).
  void setRows(std::vector<std::vector<double>> rows, std::vector<std::vector<QString>> text);
  double value(int row, int col) const { return rows_.at(row).at(col); }
  QString text(int row, int col) const;
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation o, int role) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  // The map's length unit symbol for the headers ("m" by default), and the decimals its scale adds to the length
  // columns (tableDigits, units.h: 0 on field maps).
  void setLengthUnit(const QString& unit, int extraDecimals = 0);
  int decimalsOf(int column) const;

 signals:
  // The user edited a cell of an editable column (a Check column gives "1" or "0").
  void cellEdited(int row, int col, const QString& value);

 private:
  std::vector<ResultColumn> columns_;
  std::vector<std::vector<double>> rows_;
  std::vector<std::vector<QString>> text_;
  QString unit_ = "m";
  int extraDecimals_ = 0;
};

}  // namespace cc::ui
