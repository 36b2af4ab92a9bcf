#include "panels/SelectionTables.h"

#include "panels/ResultTableModel.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

#include "ProjectModel.h"
#include "cropcloud/plots.h"
#include "jobs/SelectionResults.h"
#include "panels/TableExport.h"

namespace cc::ui {

LabelledTableModel::LabelledTableModel(std::vector<Column> columns, QObject* parent)
    : QAbstractTableModel(parent), columns_(std::move(columns)) {}

void LabelledTableModel::setColumns(std::vector<Column> columns) {
  beginResetModel();
  columns_ = std::move(columns);
  rows_.clear();
  endResetModel();
}

void LabelledTableModel::setRows(std::vector<Row> rows) {
  beginResetModel();
  rows_ = std::move(rows);
  endResetModel();
}

int LabelledTableModel::textColumns() const {
  int n = 0;
  for (const Column& c : columns_) n += c.decimals < 0;
  return n;
}

double LabelledTableModel::value(int r, int c) const {
  const int t = textColumns();
  if (c < t) return std::numeric_limits<double>::quiet_NaN();
  return rows_.at(static_cast<size_t>(r)).values.at(static_cast<size_t>(c - t));
}

int LabelledTableModel::column(const QString& title) const {
  for (size_t c = 0; c < columns_.size(); ++c)
    if (columns_[c].title == title) return static_cast<int>(c);
  return -1;
}

int LabelledTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}
int LabelledTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(columns_.size());
}

QVariant LabelledTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const int t = textColumns();
  const Row& row = rows_[static_cast<size_t>(index.row())];
  if (index.column() < t) {
    if (role == Qt::DisplayRole || role == Qt::EditRole) return row.text.value(index.column());
    return {};
  }
  const double v = row.values[static_cast<size_t>(index.column() - t)];
  if (role == Qt::EditRole) return std::isfinite(v) ? QVariant(v) : QVariant(QString());
  const Column& c = columns_[size_t(index.column())];
  const int decimals = c.decimals + (isLengthTitle(c.title) ? extraDecimals_ : 0);
  if (role == Qt::DisplayRole) return std::isfinite(v) ? QString::number(v, 'f', decimals) : QString();
  if (role == Qt::TextAlignmentRole) return int(Qt::AlignRight | Qt::AlignVCenter);
  return {};
}

QVariant LabelledTableModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal || section < 0 || section >= static_cast<int>(columns_.size())) return {};
  if (role == Qt::DisplayRole) return titleInUnit(columns_[section].title, unit_);
  return {};
}

void LabelledTableModel::setLengthUnit(const QString& unit, int extraDecimals) {
  if (unit == unit_ && extraDecimals == extraDecimals_) return;
  unit_ = unit;
  extraDecimals_ = extraDecimals;
  if (columns_.empty()) return;
  emit headerDataChanged(Qt::Horizontal, 0, static_cast<int>(columns_.size()) - 1);
  if (!rows_.empty()) emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1), {Qt::DisplayRole});
}

SelectionTablePanel::SelectionTablePanel(Kind kind, ProjectModel* model, SelectionResults* results, QWidget* parent)
    : QWidget(parent), kind_(kind), model_(model), results_(results) {
  table_ = new LabelledTableModel({}, this);
  view_ = makeSortedResultTable(table_, QAbstractItemView::ExtendedSelection, this, &sorted_);
  summary_ = new QLabel(this);
  export_ = new QPushButton(tr("Export CSV..."), this);
  connect(export_, &QPushButton::clicked, this, [this] {
    const QString name = kind_ == Kind::Statistics ? "selection_stats.csv" : "selection_plants.csv";
    const QString path = QFileDialog::getSaveFileName(this, tr("Export CSV"), name, tr("CSV (*.csv)"));
    if (!path.isEmpty()) exportCsv(path);
  });
  auto* top = new QHBoxLayout;
  top->addWidget(summary_, 1);
  top->addWidget(export_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(view_, 1);
  // Selecting a row makes its selection the current one (outline, histogram), as the plots table does.
  connect(view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& cur) {
    if (cur.isValid()) model_->selectSelection(table_->row(sorted_->mapToSource(cur).row()).selection);
  });
  connect(results_, &SelectionResults::resultsChanged, this, &SelectionTablePanel::refresh);
  refresh();
}

void SelectionTablePanel::refresh() {
  const auto& sel = model_->project().selections;
  std::vector<LabelledTableModel::Row> rows;
  std::vector<int> owner;
  std::vector<std::shared_ptr<const SelectionResult>> res;
  for (int k = 0; k < static_cast<int>(sel.size()); ++k)
    if (auto r = results_->result(k)) res.push_back(r), owner.push_back(k);
  if (kind_ == Kind::Statistics) {
    std::vector<NamedSelectionResult> named;
    for (size_t i = 0; i < res.size(); ++i) named.push_back({sel[owner[i]].name, res[i].get()});
    const std::vector<double> ps = selectionStatsPercentiles(named);
    std::vector<LabelledTableModel::Column> cols{{tr("Selection"), -1}, {tr("Ground"), -1}, {tr("Points"), 0},
                                                 {tr("h max (m)"), 3}, {tr("h mean (m)"), 3}};
    for (double p : ps) cols.push_back({tr("h p%1 (m)").arg(p), 3});
    table_->setColumns(cols);
    for (size_t i = 0; i < res.size(); ++i) {
      if (!res[i]->hasStats) continue;
      const HeightStats& s = res[i]->stats;
      LabelledTableModel::Row row;
      row.selection = owner[i];
      row.text = QStringList{QString::fromStdString(sel[owner[i]].name), QString::fromStdString(res[i]->groundName)};
      row.values = std::vector<double>{double(s.count), s.maxM, s.meanM};
      for (double p : ps) {
        double v = std::numeric_limits<double>::quiet_NaN();
        for (size_t j = 0; j < s.percentiles.size(); ++j)
          if (s.percentiles[j] == p) v = s.valuesM[j];
        row.values.push_back(v);
      }
      rows.push_back(std::move(row));
    }
    summary_->setText(rows.empty() ? tr("No statistics yet: select a selection and run Percentile heights.")
                                   : tr("%n selection(s); heights in metres above the ground named.", "", int(rows.size())));
  } else {
    if (table_->columnCount() == 0)
      table_->setColumns({{tr("Selection"), -1}, {tr("Plant"), 0}, {tr("X"), 3}, {tr("Y"), 3}, {tr("Points"), 0},
                          {tr("Height (m)"), 3}, {tr("Crown width (m)"), 3}, {tr("Crown area (m²)"), 4},
                          {tr("Volume (m³)"), 5}});
    size_t total = 0;
    for (size_t i = 0; i < res.size(); ++i)
      for (size_t p = 0; p < res[i]->traits.size(); ++p) {
        const PlantTraits& t = res[i]->traits[p];
        LabelledTableModel::Row row;
        row.selection = owner[i];
        row.text = QStringList{QString::fromStdString(sel[owner[i]].name)};
        row.values = {double(p + 1), t.position.x(), t.position.y(), double(t.points), t.heightM, t.crownWidthM,
                      t.crownAreaM2, t.hullVolumeM3};
        rows.push_back(std::move(row));
        ++total;
      }
    summary_->setText(total == 0 ? tr("No plants yet: select a selection and run Cluster.")
                                 : tr("%n plant(s); x, y in the map's original frame.", "", int(total)));
  }
  table_->setRows(std::move(rows));
  export_->setEnabled(table_->rowCount() > 0);
}

std::string SelectionTablePanel::csvText() const {
  const auto named = results_->named();
  // The digits `cropcloud-cli run` writes for this map (units.h).
  const TableDigits digits = tableDigits(model_->loaded().spacing);
  return kind_ == Kind::Statistics ? selectionStatsCsv(named, digits) : selectionPlantsCsv(named, digits);
}

bool SelectionTablePanel::exportCsv(const QString& path) {
  try {
    writeTextFile(path.toStdString(), csvText());
    return true;
  } catch (const std::exception& e) {
    emit failed(tr("Export"), QString::fromStdString(e.what()));
    return false;
  }
}

}  // namespace cc::ui
