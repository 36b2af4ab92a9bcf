#include "panels/GrowthComparisonPanel.h"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>
#include <cmath>

#include "ProjectModel.h"
#include "cropcloud/error.h"
#include "cropcloud/growth.h"
#include "cropcloud/plots.h"
#include "panels/GrowthChartPanel.h"
#include "panels/SelectionTables.h"
#include "panels/TableExport.h"

namespace cc::ui {

GrowthComparisonPanel::GrowthComparisonPanel(ProjectModel* model, GrowthChartPanel* growth, QWidget* parent)
    : QWidget(parent), model_(model), growth_(growth) {
  table_ = new LabelledTableModel({{tr("Region"), -1},
                                   {tr("Statistic"), -1},
                                   {tr("Row"), -1},
                                   {tr("From"), -1},
                                   {tr("To"), -1},
                                   {tr("Hand growth (m)"), 4},
                                   {tr("LiDAR growth (m)"), 4},
                                   {tr("Difference (%)"), 2}},
                                  this);
  view_ = makeSortedResultTable(table_, QAbstractItemView::ExtendedSelection, this, &sorted_);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  export_ = new QPushButton(tr("Export CSV..."), this);
  connect(export_, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export comparison"), "growth_comparison.csv", tr("CSV (*.csv)"));
    if (!path.isEmpty()) exportCsv(path);
  });
  auto* top = new QHBoxLayout;
  top->addWidget(summary_, 1);
  top->addWidget(export_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(view_, 1);
  connect(growth_, &GrowthChartPanel::tableChanged, this, &GrowthComparisonPanel::refresh);
  connect(model_, &ProjectModel::handHeightsChanged, this, &GrowthComparisonPanel::refresh);
  refresh();
}

void GrowthComparisonPanel::refresh() {
  csv_.clear();
  std::vector<LabelledTableModel::Row> rows;
  const Project& p = model_->project();
  size_t entered = 0;
  for (size_t k = 0; k < std::min(p.mapHandHeightsM.size(), p.mapPaths.size()); ++k)
    entered += std::isfinite(p.mapHandHeightsM[k]);
  const std::vector<double> hand = projectHandHeights(p);
  if (hand.empty()) {
    summary_->setText(tr("Type the hand-measured mean height of every map in the Dated maps dock (%1 of %2 entered); "
                         "growth is then compared with it (seed 000 table 4.5).")
                          .arg(entered)
                          .arg(p.mapPaths.size()));
  } else if (!growth_->hasTable()) {
    summary_->setText(tr("Press Compute growth in the Growth dock to compare its growth with the hand measurements."));
  } else {
    try {
      const GrowthTable& t = growth_->table();
      const std::vector<HandComparison> cmp = compareAllWithHand(t, hand);
      csv_ = handComparisonCsv(t, cmp);
      const HandComparison* headline = nullptr;
      for (const HandComparison& c : cmp) {
        for (size_t i = 0; i < c.growthM.size(); ++i)
          rows.push_back({{QString::fromStdString(c.regionId), QString::fromStdString(c.statistic), "interval",
                           QString::fromStdString(t.dates[i]), QString::fromStdString(t.dates[i + 1])},
                          {c.handGrowthM[i], c.growthM[i], c.percentDifference[i]}});
        rows.push_back({{QString::fromStdString(c.regionId), QString::fromStdString(c.statistic), "mean_abs",
                         QString::fromStdString(t.dates.front()), QString::fromStdString(t.dates.back())},
                        {NAN, NAN, c.meanAbsPercentDifference}});
        if (!headline && (c.statistic == "p99" || t.statistics.size() == 1)) headline = &c;
      }
      const QString head =
          headline && std::isfinite(headline->meanAbsPercentDifference)
              ? tr("%1 %2 growth differs from the hand measurements by %3 % on average. ")
                    .arg(QString::fromStdString(headline->regionId), QString::fromStdString(headline->statistic))
                    .arg(headline->meanAbsPercentDifference, 0, 'f', 2)
              : QString();
      summary_->setText(head + tr("Percent difference 100 |e - h| / ((e + h) / 2), seed 000."));
    } catch (const Error& e) {
      summary_->setText(QString::fromStdString(e.what()));
    }
  }
  table_->setRows(std::move(rows));
  export_->setEnabled(hasComparison());
}

bool GrowthComparisonPanel::exportCsv(const QString& path) {
  try {
    if (!hasComparison())
      throwUsage("export", "there is no comparison yet",
                 "enter a hand-measured height for every map and compute growth first");
    writeTextFile(path.toStdString(), csv_);
    return true;
  } catch (const Error& e) {
    emit failed(tr("Export comparison"), QString::fromStdString(e.what()));
    return false;
  }
}

}  // namespace cc::ui
